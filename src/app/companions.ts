/**
 * The companion panels a demo can ask for with `panels: ['<name>']` (src/demos/types.ts): each
 * name maps to a lazy import of a module exporting `createPanel` (src/ui/panel-section.ts says
 * how to write one). Loaded the first time a demo asks for it, so demos without companions never
 * download them. Add one line per panel, e.g. `task: () => import('../ui/task-panel'),`.
 */
import type { PanelFactory } from '../ui/panel-section';

export type CompanionLoader = () => Promise<{ readonly createPanel: PanelFactory }>;

export const COMPANIONS: Readonly<Record<string, CompanionLoader>> = {
  tracer: () => import('../ui/traced-image-panel'),
};
