/**
 * What a task reports, as plain JSON: a check's result (`check()`, the `task` event, the iframe's
 * `vector-lab:task` message) and where the task stands (`getTask()`). Part of the library's
 * public types (src/surfaces/types.ts re-exports them).
 */
import type { ConstructTaskResult, GoalResult, TaskResult } from '../../tasks/index';

/** Where a task stands: open (being worked on), solved, out of checks, or its solution shown. */
export type TaskStatusJSON = 'open' | 'solved' | 'out-of-attempts' | 'revealed';

/** The verdict on one goal of a task: its readout, passed, the value compared, and feedback in words ("Δ = 1.3: the ray still cuts the sphere twice"). */
export type TaskGoalResultJSON = GoalResult;

/**
 * The result of a check (`check()`, the `task` event, the iframe's `vector-lab:task` message):
 * the object `checkTask(spec, demo, state)` of lib/core.js returns for the same state — passed,
 * score (0 or 1) and maxScore (1), attempts and attemptsLeft, hintsShown, solutionShown, one
 * verdict per goal, a message, the state checked and what of it was ignored.
 */
export type TaskResultJSON = DemoTaskResultJSON | ConstructTaskResultJSON;

/** Why a check was refused, counting nothing (see {@link DemoTaskResultJSON.refused}). */
export type RefusedJSON = 'solved' | 'no-attempts-left' | 'solution-shown';

/** A demo task's check: the state checked is the demo's. */
export interface DemoTaskResultJSON extends TaskResult {
  /**
   * Only when the check was refused and nothing was counted (solved already, no checks left,
   * the solution shown): `passed` and `score` are then the task's standing (its last check), and
   * the other fields describe that last check (or, before any, the current state).
   */
  readonly refused?: RefusedJSON;
}

/**
 * A construction task's check (`demo: 'construct'`): what `checkConstructionTask(spec,
 * construction)` of lib/tasks.js returns — the construction checked as `state`, the positions
 * compared, and the counterexample where the answer differs from the reference.
 */
export interface ConstructTaskResultJSON extends ConstructTaskResult {
  readonly refused?: RefusedJSON;
}

/** The task being worked on (`getTask()`). */
export interface TaskInfoJSON {
  readonly demo: string;
  readonly id: string;
  readonly prompt: string;
  readonly status: TaskStatusJSON;
  readonly attempts: number;
  /** Checks left (null: unlimited). */
  readonly attemptsLeft: number | null;
  readonly hintsShown: number;
  /** Hints the task has. */
  readonly hints: number;
  /** The task has a solution to show. */
  readonly hasSolution: boolean;
  readonly solutionShown: boolean;
  /** The last check's score (0 before any). */
  readonly score: number;
  /** Inputs the student cannot change. */
  readonly locked: readonly string[];
  /** The persist key in use, if any. */
  readonly persist: string | null;
}
