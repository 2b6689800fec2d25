/**
 * The shapes of a construction task (a task of kind `construct`): the spec a course author
 * writes (plain JSON: the given objects, the hidden reference, the allowed tools, the ranges
 * the given objects move in), its compiled form, and the result of a check. Types, and the
 * id construction tasks are reported under.
 *
 * ```json
 * { "kind": "construct", "id": "projection-dot-scale",
 *   "prompt": "Build the projection of v onto u with dot products, a ratio and scaling only.",
 *   "start": { "version": 1, "dimension": 3, "objects": [
 *     { "id": "u", "type": "vector", "value": [3, 1, 0] }, { "id": "v", "type": "vector", "value": [1, 2, 2] } ] },
 *   "locked": ["u", "v"],
 *   "reference": [ { "id": "p", "op": "project", "args": ["v", "u"] } ], "answer": "p",
 *   "tools": ["dot", "ratio", "scale"],
 *   "ranges": { "u": { "min": -4, "max": 4 }, "v": { "min": [-4, -4, -4], "max": [4, 4, 4] } },
 *   "trials": 24, "seed": 1, "tol": 1e-6,
 *   "hints": ["proj_u v = ((u • v) / (u • u)) u"],
 *   "solution": [ { "id": "uv", "op": "dot", "args": ["u", "v"] }, { "id": "uu", "op": "dot", "args": ["u", "u"] },
 *                 { "id": "k", "op": "ratio", "args": ["uv", "uu"] }, { "id": "p", "op": "scale", "args": ["u", "k"] } ] }
 * ```
 */
import type { Construction, MatchMode, ObjectResult, ObjectType, Value } from '../../construct';
import type { TaskResult } from '../check';

/** The demo id a construction task reports (`result.demo`), and the lab shows its construction under. */
export const CONSTRUCT_TASK_DEMO = 'construct';

/** Where a given point, vector or number moves in the trials: numbers, or per coordinate. */
export interface ConstructRange {
  readonly min: number | readonly number[];
  readonly max: number | readonly number[];
}

/** A construction task, as its author writes it. */
export interface ConstructTaskSpec {
  readonly kind: 'construct';
  /** Letters, digits, `-`, `_`, `.`: names the task in links and xAPI. */
  readonly id: string;
  /** What to build, in the notes' terms (plain text). */
  readonly prompt: string;
  /** The construction the student starts from: the given objects (a construction in the JSON format). */
  readonly start: Readonly<Record<string, unknown>>;
  /** Given objects the student may not change (their values are put back; derived ones must stay as given). */
  readonly locked?: readonly string[];
  /** The objects, added to the start, that build the answer: the reference, hidden from the student. */
  readonly reference: readonly Readonly<Record<string, unknown>>[];
  /** The reference's answer object (an id in `reference`). */
  readonly answer: string;
  /** The ops the student may use (default: all); `forbid` takes some away. */
  readonly tools?: readonly string[];
  readonly forbid?: readonly string[];
  /**
   * The free given points, vectors and numbers that move in the trials, and where. Omitted:
   * every free given point and vector moves within ±3 of its start value per coordinate (z stays
   * 0 in 2D), every free given number within its slider range (or ±3). Given, even `{}`: only those.
   */
  readonly ranges?: Readonly<Record<string, ConstructRange>>;
  /** Positions besides the submitted one (default 24, at most 200). */
  readonly trials?: number;
  /** The seed of the positions (default 1). */
  readonly seed?: number;
  /** The tolerance of the comparison: absolute below 1, relative above (default 1e-6). */
  readonly tol?: number;
  /** How the answer is compared: by value (default), or a vector's direction / line, or a number's sign. */
  readonly match?: MatchMode;
  readonly hints?: readonly string[];
  /** Objects added to the start that solve the task (Show solution); its answer is the object named `answer`. */
  readonly solution?: readonly Readonly<Record<string, unknown>>[];
  /** How many checks the student has (1 to 100); omitted: unlimited. */
  readonly attempts?: number;
}

/** A given object that moves in the trials, with its box. */
export interface MovingObject {
  readonly id: string;
  readonly type: 'scalar' | 'point' | 'vector';
  readonly min: readonly number[];
  readonly max: readonly number[];
}

/** A validated task, compiled. */
export interface CompiledConstructTask {
  readonly spec: ConstructTaskSpec;
  readonly start: Construction;
  readonly reference: Construction;
  readonly solution: Construction | null;
  readonly locked: ReadonlySet<string>;
  /** The ops the student may use. */
  readonly allowed: ReadonlySet<string>;
  readonly moving: readonly MovingObject[];
  readonly answerType: ObjectType;
  readonly trials: number;
  readonly seed: number;
  readonly tol: number;
  readonly match: MatchMode;
}

/** Where the student's answer and the reference differ: what the UI loads into the scene. */
export interface ConstructCounterexample {
  /** 0: the construction as submitted; 1 to `trials`: a moved position. */
  readonly position: number;
  /** The moving given objects' values there. */
  readonly given: Readonly<Record<string, Value>>;
  /** The student's answer there. */
  readonly student: ObjectResult;
  /** The reference's answer there. */
  readonly reference: ObjectResult;
  /** The student's construction at that position (JSON; parseConstruction reads it). */
  readonly construction: Readonly<Record<string, unknown>>;
}

/** The result of checking a construction task: TaskResult's fields (its own demo and state), and the counterexample. */
export interface ConstructTaskResult extends Omit<TaskResult, 'demo' | 'state'> {
  /** Always "construct" (where a demo task has its demo's id). */
  readonly demo: typeof CONSTRUCT_TASK_DEMO;
  /** The construction that was checked (given objects put back as the task has them), as JSON; null when it could not be read. */
  readonly state: Readonly<Record<string, unknown>> | null;
  /** The positions compared (the submitted one and the trials; fewer when one differed, 0 when none could be). */
  readonly positions: number;
  readonly counterexample: ConstructCounterexample | null;
}
