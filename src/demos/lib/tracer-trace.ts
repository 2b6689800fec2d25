/**
 * What the ray-tracer demo needs for its complete result but not for its first picture (a deep
 * link's first frame must not wait for it): the ray tree of the picked pixel (src/trace
 * tracePixel, with the core's intersections, SPEC topics 17–24) and the tree taken apart for the
 * picture, the formula panel and the text (tracer-tree.ts). ray-tracer.ts loads this module with
 * `import()` in its `load` (DemoDefinition.load, types.ts) and never imports it statically.
 */
export { tracePixel } from '../../trace/pixel';
export { rayChain, stepLines, treeDrawables, treeText } from './tracer-tree';
