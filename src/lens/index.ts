/**
 * The precision lens's pure computations (loaded on demand: nothing on the app's first load
 * imports this folder). For a demo state, its main result three ways — the notes' textbook
 * formula in float64 and in float32, and our stable core — against the exact value, with errors
 * in ulps and bits lost and verdicts in words ({@link lensReport}); the "farther" control and
 * its error series ({@link fartherState}, {@link fartherSeries}); the ulp map ({@link ulpMap}).
 */
export * from './types';
export { lensReport, hasLens, LENS_DEMOS } from './report';
export { fartherState, fartherSeries, FARTHER_STEPS, type FartherSeries, type PerMethod } from './farther';
export { ulpMap, ulpMapCell, edgeMapCentre, type UlpMap, type UlpMapInput, type UlpGrid, type OrientationMapInput, type HalfPlaneMapInput } from './ulp-map';
export { pointInPolygonUlpMap, type PolygonUlpMapOptions } from './point-in-polygon';
export { METHOD_LABELS } from './measure';
