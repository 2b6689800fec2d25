/**
 * The precision lens's pure computations (loaded on demand: nothing on the app's first load
 * imports this folder), on plain inputs of its own: it imports src/core only. For a demo's
 * input, its main result three ways — the notes' textbook formula in float64 and in float32, and
 * our stable core — against the exact value, with errors in ulps and bits lost and verdicts in
 * words ({@link lensReportOf}); the error series of the "farther" control
 * ({@link fartherSeriesOf}); the ulp map ({@link ulpMap}). Reading the inputs from a demo's
 * state, and moving a state farther, is src/features/lens/lens-states.ts.
 * May import: src/core only.
 */
export * from './types';
export { lensReportOf, hasLens, LENS_DEMOS, type LensInputs } from './report';
export { fartherSeriesOf, FARTHER_STEPS, type FartherSeries, type PerMethod } from './farther';
export { ulpMap, ulpMapCell, edgeMapCentre, type UlpMap, type UlpMapInput, type UlpGrid, type OrientationMapInput, type HalfPlaneMapInput } from './ulp-map';
export { pointInPolygonUlpMapOf, type PointInPolygonLensInput, type PolygonUlpMapOptions } from './point-in-polygon';
export type { RaySphereLensInput } from './ray-sphere';
export type { RayPlaneLensInput } from './ray-plane';
export type { RayPolygonLensInput } from './ray-polygon';
export type { LineLineLensInput } from './line-line';
export { METHOD_LABELS } from './measure';
