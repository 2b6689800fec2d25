/**
 * The library's construction-model entry (`vector-geometry-lab/construct`; dist/lib/construct.js
 * in the copied folder): a figure of one's own as a pure document (src/construct) — parse,
 * evaluate, edit, serialize — over the math core. No three.js, no DOM; it runs in Node 20:
 *
 * ```js
 * import { evaluate, parseConstruction } from 'vector-geometry-lab/construct';
 * const parsed = parseConstruction(json);          // { kind: 'ok', construction } or { kind: 'invalid', errors }
 * if (parsed.kind === 'ok') console.log(evaluate(parsed.construction).toJSON());
 * ```
 */
export * from '../construct/index';
