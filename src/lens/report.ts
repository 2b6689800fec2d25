/**
 * The lens of any demo it knows: one entry point ({@link lensReportOf}), each lens with its own
 * plain input (the geometry and the demo's method choices). Reading those inputs from a demo's
 * state is the caller's business (src/features/lens/lens-states.ts), so the lens depends on src/core only.
 */
import { lineLineLens, type LineLineLensInput } from './line-line';
import { pointInPolygonLens, type PointInPolygonLensInput } from './point-in-polygon';
import { rayPlaneLens, type RayPlaneLensInput } from './ray-plane';
import { rayPolygonLens, type RayPolygonLensInput } from './ray-polygon';
import { raySphereLens, type RaySphereLensInput } from './ray-sphere';
import type { LensDemoId, LensReport } from './types';

/** Each demo's lens input. */
export interface LensInputs {
  readonly 'ray-sphere': RaySphereLensInput;
  readonly 'ray-plane': RayPlaneLensInput;
  readonly 'ray-polygon': RayPolygonLensInput;
  readonly 'point-in-polygon': PointInPolygonLensInput;
  readonly 'line-line': LineLineLensInput;
}

const LENSES: { readonly [D in LensDemoId]: (input: LensInputs[D]) => LensReport } = {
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

/** The lens report of a demo's input. Pure; never throws for finite inputs. */
export function lensReportOf<D extends LensDemoId>(demo: D, input: LensInputs[D]): LensReport {
  return LENSES[demo](input);
}
