/**
 * The construction model (`vector-geometry-lab/construct`): a figure of the user's own, as a
 * pure document and operations on it — a headless editor model that a UI subscribes to. Pure
 * TypeScript over src/core: no three.js, no DOM; it runs in Node.
 *
 * The JSON format, version 1:
 *
 * ```json
 * { "version": 1, "dimension": 3,
 *   "objects": [ { "id": "u", "type": "vector", "value": [3, 1, 0] },
 *                { "id": "v", "type": "vector", "value": [1, 2, 2], "color": "input2" },
 *                { "id": "n", "op": "cross", "args": ["u", "v"], "label": "u × v" } ],
 *   "camera": { "position": [6, 4, 8], "target": [0, 0, 0] }, "answer": "n" }
 * ```
 *
 * - `dimension` 3, or 2 (every z is 0; 3D-only ops and planes are refused).
 * - A free object has `type` and `value`: scalar `2.5` (with optional `min`, `max`, `step`);
 *   point / vector `[x, y, z]` (`[x, y]` in 2D; a vector may have `tail`: a point's id it is
 *   drawn from); line / ray / segment `{ "origin", "direction" }` or `{ "points": [p, q] }`;
 *   plane `{ "normal", "d" }`, `{ "point", "normal" }` or `{ "points": [a, b, c] }`; sphere
 *   `{ "center", "radius" }`; polygon `[[x, y, z], …]` (3 to 64 vertices in one plane).
 * - A derived object has `op` (a row of the op table, {@link OPS}) and `args` (ids); `type` is
 *   optional and must then be the op's result type.
 * - Every object may have `label` (plain text), `color` (a palette name or #rrggbb), `hidden`.
 * - At most 500 objects; ids are short plain text (a letter, then letters, digits, _, ′);
 *   numbers finite and within ±1e15; no cycles. `answer` marks one object (a task's answer).
 * May import: src/core only.
 */
export type {
  Camera, ConstructObject, Construction, DefinedResult, DerivedObject, Display, FreeObject, FreeScalar, FreeVector, ObjectResult,
  ObjectType, UndefinedResult, Value, ValueOf,
} from './types';
export { OBJECT_TYPES, isDerived } from './types';
export { parseConstruction, type ConstructionError, type ParsedConstruction } from './parse';
export { serialize, serializeText } from './serialize';
export { Evaluation, evaluate, reevaluate } from './evaluate';
export {
  addDerived, addFree, dependentsOf, emptyConstruction, freshId, removeWithDependents, renameObject, replaceObject, setAnswer,
  setCamera, setDisplay, setValue, type EditResult,
} from './edit';
export { OPS, accepts, arity, opRow, opsFor, slotOf, slotWords } from './ops/table';
export type { ArgType, OpArg, OpGroup, OpOutcome, OpRow } from './ops/define';
export { formulaOf, texValue, type ObjectFormula } from './formula';
export { texName } from './tex';
export { constructionFromDemo, demoConversion, demosWithConstructions, type DemoConversion, type ReadoutLink } from './from-demo/index';
export { MAX_OBJECTS, NUMBER_LIMIT } from './limits';
export { matchModesFor, sameValue, type MatchMode } from './compare';
