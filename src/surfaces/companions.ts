/**
 * The companion panels a demo can ask for with `panels: ['<name>']` (src/demos/types.ts): each
 * name maps to a lazy import of a module exporting `createPanel` (src/shell/panel/panel-section.ts says
 * how to write one). Loaded the first time a demo asks for it, so demos without companions never
 * download them. Add one line per panel, e.g. `task: () => import('../ui/task-picker'),`.
 */
import type { DemoState } from '../demos/types';
import type { PanelFactory } from '../shell/panel/panel-section';

export type CompanionLoader = () => Promise<{ readonly createPanel: PanelFactory }>;

export const COMPANIONS: Readonly<Record<string, CompanionLoader>> = {
  task: () => import('../features/tasks/task-picker'),
  lens: () => import('../features/lens/lens-panel'),
  tracer: () => import('../features/tracer/traced-image-panel'),
};

/**
 * Companions shown only in some states: loaded the first time a demo that asks for one is in a
 * state where its condition holds, hidden (and asked nothing) while it does not. The precision
 * lens (src/features/lens/lens-panel.ts, src/lens, src/core/exact) so adds nothing to a page until its
 * toggle is first turned on, or a link opens with `lens: true`.
 */
export const COMPANION_CONDITIONS: Readonly<Record<string, (state: DemoState) => boolean>> = {
  lens: (state) => state.lens === true,
};
