/**
 * The shape of a task a course page poses with a demo: plain JSON, data only. A demo
 * declares its built-in tasks with these types (`tasks` in types.ts); src/tasks validates specs
 * from outside (`parseTaskSpec`), checks states against them (`checkTask`) and re-exports these
 * types. Types only: nothing here runs.
 *
 * ```json
 * { "id": "graze", "prompt": "Drag v until the ray just grazes the sphere.",
 *   "goals": [ { "readout": "Δ", "equals": 0, "tol": 0.5,
 *                "feedback": { "high": "the ray still cuts the sphere twice", "low": "the ray misses the sphere" } } ],
 *   "lock": ["P0", "C", "r"], "hints": ["Δ < 0 is a miss, Δ > 0 two hits."],
 *   "solution": { "v": [0, -2, 0] }, "attempts": 3 }
 * ```
 */
import type { DemoState } from './state-value';

/**
 * Which number of a tuple readout a goal compares, instead of the whole tuple: its length
 * `|v|` ("length"), or one coordinate ("x", "y", "z": entries 0, 1, 2).
 */
export type GoalOf = 'length' | 'x' | 'y' | 'z';

/**
 * Words for the feedback, in the notes' terms. The message reads "‹readout› = ‹value›: ‹words›",
 * e.g. "Δ = 1.3: the ray still cuts the sphere twice". Each is optional; without it a plain
 * default says what the goal wants.
 */
export interface GoalFeedback {
  /** The value is below the goal (below `equals − tol`, or below `min`). */
  readonly low?: string;
  /** The value is above the goal (above `equals + tol`, or above `max`). */
  readonly high?: string;
  /** A tuple that differs from `equals`, an `exists` goal that fails, and the fallback for `low` / `high`. */
  readonly off?: string;
  /** The readout does not exist in this state (it is null: no hit, a degenerate case…). */
  readonly missing?: string;
  /** The goal holds. */
  readonly ok?: string;
}

interface GoalBase {
  /** A readout of the demo, by its name in `readouts()` ("Δ", "u•v", "A + kB"). */
  readonly readout: string;
  /** For a tuple readout: compare this number of it instead of the whole tuple (see {@link GoalOf}). */
  readonly of?: GoalOf;
  readonly feedback?: GoalFeedback;
}

/**
 * The readout equals a number (or, for a tuple readout without `of`, a tuple of the same length,
 * component by component). It holds when every difference is at most
 * `max(tol, relTol · |equals|)` (for a tuple, `|equals|` is its largest |component|). Neither
 * given: the panel's precision (half of its last decimal, 0.0005).
 */
export interface EqualsGoal extends GoalBase {
  readonly equals: number | readonly number[];
  /** Absolute tolerance (≥ 0). */
  readonly tol?: number;
  /** Relative tolerance (0 to 1), a fraction of |equals|. */
  readonly relTol?: number;
}

/** The readout (a number, or a tuple's `of`) lies in [min, max]; at least one bound is given. */
export interface RangeGoal extends GoalBase {
  readonly min?: number;
  readonly max?: number;
}

/**
 * The readout exists (`true`: not null) or does not (`false`): "the ray misses the cube" is
 * `{ "readout": "t", "exists": false }`.
 */
export interface ExistsGoal {
  readonly readout: string;
  readonly exists: boolean;
  readonly feedback?: GoalFeedback;
}

/** One condition on one readout; a task is solved when all its goals hold. */
export type TaskGoal = EqualsGoal | RangeGoal | ExistsGoal;

/** A task: what the student is asked to do with a demo, and how the answer is checked. */
export interface TaskSpec {
  /** Unique among the demo's tasks: letters, digits, `-`, `_`, `.` (e.g. "graze"); it names the task in links and in xAPI. */
  readonly id: string;
  /** What to do, in the notes' terms (plain text). */
  readonly prompt: string;
  /** All must hold (1 to 8). */
  readonly goals: readonly TaskGoal[];
  /** Inputs the student cannot change: they keep their start values (also when a submitted state says otherwise). */
  readonly lock?: readonly string[];
  /** Shown one at a time (plain text). */
  readonly hints?: readonly string[];
  /** A partial state, merged over the start state, in which every goal holds ("Show solution" moves there). */
  readonly solution?: DemoState;
  /** A partial state merged over the demo's defaults where the task begins (default: the defaults). */
  readonly start?: DemoState;
  /** How many checks the student has (1 to 100); omitted: unlimited. */
  readonly attempts?: number;
}
