/**
 * What the embedding APIs (window.vectorLab, mount's instance, the element, embed.html's
 * messages) read of a lab, as plain data: its outputs from the last snapshot, the handles on
 * screen, the task machine once it has loaded (undefined before: there is no task then).
 */
import type { FormulaView } from '../demos/types';
import type { Drawable } from '../scene/drawables';
import type { Lab } from '../shell/lab/lab';
import type { ConstructionJSON } from './types';
import type { LabCore } from '../shell/lab/lab-types';
import { plainReadouts } from '../shell/state/run-demo';
import type { GuiPanel } from '../shell/panel/gui-panel';
import type { FormulaSection } from '../shell/panel/panels';
import type { TaskControl } from '../features/tasks/task-control';
import { CONSTRUCT_DEMO_ID } from '../features/construct/ui/names';
import type { ConstructSession } from '../features/construct/ui/session';

/** The current readouts as plain JSON (copies; numbers stay numbers, even NaN), or null on the home page. */
export function readouts(lab: Lab): Record<string, number | number[] | null> | null {
  const s = lab.snapshot;
  return s ? plainReadouts(s.readouts) : null;
}

/** The formula view of the last update, or null. */
export function formula(lab: Lab): FormulaView | null {
  return lab.snapshot?.formula ?? null;
}

/** The drawables of the last update (none on the home page). */
export function drawables(lab: Lab): readonly Drawable[] {
  return lab.snapshot?.drawables ?? [];
}

/** The error the demo raised in its last update, or why the 3D view could not start; null when all is well. */
export function labError(lab: Lab): string | null {
  return lab.snapshot ? lab.snapshot.error ?? lab.stage.error : null;
}

/** Every handle's screen position (CSS pixels, relative to the viewport), then the points a task locks. */
export function handlePositions(lab: Lab): { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] {
  return lab.handles.screenPositions();
}

/** The task machine, once a task has been opened in this lab (undefined before: no task). */
export function taskMachine(lab: Lab): TaskControl | undefined {
  return lab.parts.get<TaskControl>('task');
}

/** Messages under number fields that refused bad text (field → message). */
export function fieldErrors(lab: Lab): ReadonlyMap<string, string> {
  return lab.panels.sections.get<GuiPanel>('fields')?.errors ?? new Map();
}

/** ms of each KaTeX typesetting pass, and when each started (performance.now()). */
export function typesetTimes(lab: Lab): { times: readonly number[]; starts: readonly number[] } {
  const panel = lab.panels.sections.get<FormulaSection>('formula panel')?.panel;
  return { times: panel?.typesetTimes ?? [], starts: panel?.typesetStarts ?? [] };
}

/** The scene's text alternative: the demo's sentence for the current state ('' on the home page). */
export function sceneSentence(lab: Lab): string {
  return lab.snapshot ? lab.description.text : '';
}

/**
 * The construction the lab shows (Construct mode), as JSON with the camera; null when it shows a
 * demo. Read from the lab's Construct session, which is there whenever a construction is.
 */
export function constructionOf(lab: LabCore): ConstructionJSON | null {
  const session = lab.parts.get<ConstructSession>(CONSTRUCT_DEMO_ID);
  return session?.shown ? (session.json() as unknown as ConstructionJSON) : null;
}
