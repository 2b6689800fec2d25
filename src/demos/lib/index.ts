/**
 * The room demos/lib. What several demos share: the ray helpers, the solids, the tracer demo's
 * scene and ray tree, the lens toggle's declaration. May import: src/core, src/scene's drawable
 * types, src/trace, and src/demos.
 */
export {};
