/**
 * The ids of the demos that can be opened as a construction, on their own: what a page needs to
 * know to offer "Edit as construction" without loading the construction model (a test keeps the
 * list in step with the conversions of index.ts).
 */
export const DEMOS_WITH_CONSTRUCTIONS: readonly string[] = [
  'dot-product', 'projection', 'cross-product', 'plane', 'distance-point-plane', 'reflection', 'ray-sphere', 'ray-polygon',
];
