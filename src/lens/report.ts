/**
 * The lens of any demo it knows: one entry point for the lens UI (`lensReport(demo, state)`).
 */
import type { DemoState } from '../demos/types';
import { lineLineLens } from './line-line';
import { pointInPolygonLens } from './point-in-polygon';
import { rayPlaneLens } from './ray-plane';
import { rayPolygonLens } from './ray-polygon';
import { raySphereLens } from './ray-sphere';
import type { LensDemoId, LensReport } from './types';

const LENSES: Readonly<Record<LensDemoId, (state: DemoState) => LensReport>> = {
  'ray-sphere': raySphereLens,
  'ray-plane': rayPlaneLens,
  'ray-polygon': rayPolygonLens,
  'point-in-polygon': pointInPolygonLens,
  'line-line': lineLineLens,
};

/** The demos that have a lens, in the notes' order. */
export const LENS_DEMOS: readonly LensDemoId[] = ['point-in-polygon', 'ray-sphere', 'ray-plane', 'ray-polygon', 'line-line'];

/** True when the demo id has a lens. */
export function hasLens(demo: string): demo is LensDemoId {
  return Object.prototype.hasOwnProperty.call(LENSES, demo);
}

/**
 * The lens report for a demo state (a complete state: the demo's defaults merged with its
 * inputs, as the shell holds it). Pure; never throws for a finite state.
 */
export function lensReport(demo: LensDemoId, state: DemoState): LensReport {
  return LENSES[demo](state);
}
