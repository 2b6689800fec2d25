/**
 * The optional parts the surfaces assemble their labs with (the shell imports none of them, it
 * loads them through {@link LabFeatures}): Construct mode (src/features/construct), the companion panels a demo can ask for with
 * `panels: ['<name>']` — each a lazy import of a feature's module exporting `createPanel` (see
 * src/shell/panel/panel-section.ts), so demos without companions never download them — the
 * states some of them are shown in, and where the task machinery comes from.
 */
import { DEMOS_WITH_CONSTRUCTIONS } from '../construct/from-demo/ids';
import { CONSTRUCT_DEMO_ID } from '../features/construct/ui/names';
import type { DemoDefinition, DemoState } from '../demos/types';
import type { CompanionLoader, LabFeatures } from '../shell/lab/lab-types';
import type { TaskSource } from '../shell/lab/lab-tasks';
import { constructOpener, type ConstructSource } from './with-construct';

/** The companion panels by name: one line each. */
export const COMPANIONS: Readonly<Record<string, CompanionLoader>> = {
  task: () => import('../features/tasks/task-picker'),
  lens: () => import('../features/lens/lens-panel'),
  tracer: () => import('../features/tracer/traced-image-panel'),
  construct: () => import('../features/construct/ui/construct-panel'),
  'construct-entry': () => import('../features/construct/ui/edit-entry'),
};

/**
 * Companions shown only in some states: loaded the first time a demo that asks for one is in a
 * state where its condition holds, hidden (and asked nothing) while it does not. The precision
 * lens (src/features/lens, src/lens, src/core/exact) so adds nothing to a page until its toggle
 * is first turned on, or a link opens with `lens: true`.
 */
export const COMPANION_CONDITIONS: Readonly<Record<string, (state: DemoState, demo: DemoDefinition<any>) => boolean>> = {
  lens: (state) => state.lens === true,
  // "Edit as construction" is offered on the demos the construction model can express.
  'construct-entry': (_state, demo) => DEMOS_WITH_CONSTRUCTIONS.includes(demo.id),
  // A construction has no built-in tasks to pick from: the lab page's Tasks section stays away in Construct mode.
  task: (_state, demo) => demo.id !== CONSTRUCT_DEMO_ID,
};

/**
 * The features of a lab whose task machinery comes from `tasks` and Construct mode from
 * `construct` (lazy on the pages, at once in the library), with `more` (the lab page's Tasks section and "Edit as construction", Share & export).
 */
export function labFeatures(tasks: TaskSource, construct: ConstructSource, more: Partial<LabFeatures> = {}): LabFeatures {
  return { companions: COMPANIONS, conditions: COMPANION_CONDITIONS, tasks, construct: constructOpener(construct), ...more };
}
