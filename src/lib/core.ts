/**
 * The library's math entry (`vector-geometry-lab/core`; dist/lib/core.js in the copied folder):
 * the core (src/core) and nothing else — pure functions on tuples, no three.js, no DOM, no
 * demo, no top-level await and no runtime dependency, so it runs in Node 20 and in browsers and
 * costs a page only the math it imports:
 *
 * ```js
 * import { cross, intersectRaySphere } from 'vector-geometry-lab/core';  // or './vector-lab/lib/core.js'
 * const hit = intersectRaySphere({ origin: [0, 0, 0], direction: [0, 0, 2] }, { center: [0, 0, 10], radius: 1 });
 * ```
 *
 * The task checker, which needs every demo's declaration, is the separate entry `tasks.ts`.
 */
export * from '../core/index';
