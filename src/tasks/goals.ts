/**
 * Goal evaluation: does one readout of a demo do what a task's goal asks, and the
 * feedback in words ("Δ = 1.3: the ray still cuts the sphere twice"). Pure: readouts in, a
 * verdict and a message out; numbers are shown with the lab's one display rule (src/demos/format.ts).
 */
import { isAtMost } from '../core/tolerance';
import { numText, vecText } from '../demos/format';
import type { EqualsGoal, ExistsGoal, GoalFeedback, GoalOf, RangeGoal, TaskGoal, TaskSpec } from '../demos/task-spec';
import type { Readout } from '../demos/types';
import { DEFAULT_TOL } from './limits';
import type { Readouts } from './readouts';

/** The verdict on one goal. */
export interface GoalResult {
  /** The readout the goal is about. */
  readonly readout: string;
  readonly passed: boolean;
  /**
   * The value compared: the readout, or its length / coordinate when the goal has `of`; null when
   * the readout does not exist in this state.
   */
  readonly value: number | readonly number[] | null;
  /** Plain text for the student: "Δ = 1.3: the ray still cuts the sphere twice". */
  readonly message: string;
}

/** The verdict on all the goals of a task: passed when every goal holds. */
export interface GoalsResult {
  readonly passed: boolean;
  readonly goals: readonly GoalResult[];
}

const COMPONENT_NAMES = ['x', 'y', 'z', 'w'];

/** The entry a coordinate `of` picks (x → 0, y → 1, z → 2); −1 for "length". */
export function coordinateIndex(of: GoalOf): number {
  return of === 'length' ? -1 : COMPONENT_NAMES.indexOf(of);
}

/** A readout's name as an operand: "Δ", "P" — or "(A + kB)" when it is an expression. */
function operand(name: string): string {
  return /^[\p{L}\p{N}_'′]+$/u.test(name) ? name : `(${name})`;
}

/** How the goal names what it compares: "Δ", "|A + kB|", "P.z". */
export function goalLabel(goal: TaskGoal): string {
  const of = 'exists' in goal ? undefined : goal.of;
  if (of === 'length') return `|${goal.readout}|`;
  if (of) return `${operand(goal.readout)}.${of}`;
  return goal.readout;
}

function valueText(v: number | readonly number[]): string {
  return typeof v === 'number' ? numText(v) : vecText(v);
}

/** The effective absolute tolerance of an equals goal: max(tol, relTol · |equals|), or the panel's precision. */
export function equalsTolerance(goal: EqualsGoal): number {
  if (goal.tol === undefined && goal.relTol === undefined) return DEFAULT_TOL;
  const size = typeof goal.equals === 'number' ? Math.abs(goal.equals) : Math.max(0, ...goal.equals.map(Math.abs));
  return Math.max(goal.tol ?? 0, (goal.relTol ?? 0) * size);
}

/** What the goal wants, in words: "0 ± 0.5", "5" (default tolerance), "at least 2", "between 1 and 3", "to exist". */
export function goalWants(goal: TaskGoal): string {
  if ('exists' in goal) return goal.exists ? 'to exist' : 'not to exist';
  if ('equals' in goal && goal.equals !== undefined) {
    const g = goal as EqualsGoal;
    // Without tol / relTol the tolerance is the panel's own precision: the target alone says it.
    return g.tol === undefined && g.relTol === undefined ? valueText(g.equals) : `${valueText(g.equals)} ± ${numText(equalsTolerance(g))}`;
  }
  const { min, max } = goal as RangeGoal;
  if (min !== undefined && max !== undefined) return `between ${numText(min)} and ${numText(max)}`;
  return min !== undefined ? `at least ${numText(min)}` : `at most ${numText(max ?? 0)}`;
}

/** The number or tuple a goal compares, or a reason why the readout has none. */
function compared(goal: EqualsGoal | RangeGoal, value: number | readonly number[]): { ok: true; value: number | readonly number[] } | { ok: false; why: string } {
  if (goal.of === undefined) return { ok: true, value };
  if (typeof value === 'number') return { ok: false, why: `${goal.readout} is a number, not a tuple with ${goal.of === 'length' ? 'a length' : `a ${goal.of}`}` };
  if (goal.of === 'length') return { ok: true, value: Math.hypot(...value) };
  const i = coordinateIndex(goal.of);
  if (i >= value.length) return { ok: false, why: `${goal.readout} has no ${goal.of} (it has ${value.length} entries)` };
  return { ok: true, value: value[i] };
}

function present(v: Readout | undefined): v is number | readonly number[] {
  if (typeof v === 'number') return Number.isFinite(v);
  return Array.isArray(v) && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

function fail(readout: string, value: number | readonly number[] | null, message: string): GoalResult {
  return { readout, passed: false, value, message };
}

function pass(goal: TaskGoal, value: number | readonly number[] | null, fb: GoalFeedback): GoalResult {
  const head = value === null ? `${goalLabel(goal)} does not exist in this state` : `${goalLabel(goal)} = ${valueText(value)}`;
  return { readout: goal.readout, passed: true, value, message: fb.ok ? `${head}: ${fb.ok}` : `${head}, as asked (${goalWants(goal)})` };
}

function evaluateExists(goal: ExistsGoal, value: number | readonly number[] | null, fb: GoalFeedback): GoalResult {
  const exists = value !== null;
  if (exists === goal.exists) return pass(goal, value, fb);
  return exists
    ? fail(goal.readout, value, `${goalLabel(goal)} = ${valueText(value)}: ${fb.off ?? 'the goal is for it not to exist'}`)
    : fail(goal.readout, null, `${goalLabel(goal)} does not exist in this state: ${fb.missing ?? fb.off ?? 'the goal needs it'}`);
}

/**
 * |a − b| ≤ tol, forgiving the rounding of the subtraction itself (1.3 − 1 is 0.30000000000000004):
 * a value on the boundary holds.
 */
function within(a: number, b: number, tol: number): boolean {
  return isAtMost(Math.abs(a - b), tol, Math.max(1, Math.abs(a), Math.abs(b)));
}

/** `value` is below `limit` by more than rounding noise. */
function below(value: number, limit: number): boolean {
  return !isAtMost(limit, value, Math.max(1, Math.abs(value), Math.abs(limit)));
}

/** The largest difference of two tuples of the same length, and where. */
function worstComponent(value: readonly number[], target: readonly number[]): { i: number; diff: number } {
  let worst = { i: 0, diff: -1 };
  for (let i = 0; i < target.length; i++) {
    const d = Math.abs(value[i] - target[i]);
    if (d > worst.diff) worst = { i, diff: d };
  }
  return worst;
}

function evaluateEquals(goal: EqualsGoal, value: number | readonly number[], fb: GoalFeedback): GoalResult {
  const label = goalLabel(goal);
  const tol = equalsTolerance(goal);
  const target = goal.equals;
  const head = `${label} = ${valueText(value)}`;
  if (typeof target === 'number') {
    if (typeof value !== 'number') return fail(goal.readout, value, `${head}: a tuple, but the goal compares a number (${goalWants(goal)})`);
    const diff = value - target;
    if (within(value, target, tol)) return pass(goal, value, fb);
    const words = diff < 0 ? fb.low ?? fb.off : fb.high ?? fb.off;
    return fail(goal.readout, value, `${head}: ${words ?? `too ${diff < 0 ? 'low' : 'high'}; the goal is ${goalWants(goal)}`}`);
  }
  if (typeof value === 'number' || value.length !== target.length) {
    const what = typeof value === 'number' ? 'a number' : `${value.length} entries`;
    return fail(goal.readout, value, `${head}: ${what}, but the goal compares ${target.length} entries (${goalWants(goal)})`);
  }
  const worst = worstComponent(value, target);
  if (value.every((x, i) => within(x, target[i], tol))) return pass(goal, value, fb);
  const where = target.length <= COMPONENT_NAMES.length ? COMPONENT_NAMES[worst.i] : `entry ${worst.i + 1}`;
  return fail(goal.readout, value, `${head}: ${fb.off ?? `not yet ${goalWants(goal)} (${where} is off by ${numText(worst.diff)})`}`);
}

function evaluateRange(goal: RangeGoal, value: number | readonly number[], fb: GoalFeedback): GoalResult {
  const head = `${goalLabel(goal)} = ${valueText(value)}`;
  if (typeof value !== 'number') return fail(goal.readout, value, `${head}: a tuple, but the goal compares a number (${goalWants(goal)})`);
  const low = goal.min !== undefined && below(value, goal.min);
  const high = goal.max !== undefined && below(goal.max, value);
  if (!low && !high) return pass(goal, value, fb);
  const words = low ? fb.low ?? fb.off : fb.high ?? fb.off;
  return fail(goal.readout, value, `${head}: ${words ?? `too ${low ? 'low' : 'high'}; the goal is ${goalWants(goal)}`}`);
}

/**
 * Whether one goal holds for these readouts, with the message. A readout that is null (or absent,
 * or not finite) holds only an `exists: false` goal; otherwise the goal fails and the message says
 * the quantity does not exist in this state (in the goal's `missing` words when it has them).
 */
export function evaluateGoal(goal: TaskGoal, readouts: Readouts): GoalResult {
  const fb = goal.feedback ?? {};
  const raw = Object.prototype.hasOwnProperty.call(readouts, goal.readout) ? readouts[goal.readout] : undefined;
  const value = present(raw) ? raw : null;
  if ('exists' in goal) return evaluateExists(goal, value, fb);
  if (value === null) {
    return fail(goal.readout, null, `${goalLabel(goal)} does not exist in this state: ${fb.missing ?? `the goal is ${goalWants(goal)}`}`);
  }
  const c = compared(goal, value);
  if (!c.ok) return fail(goal.readout, null, `${goalLabel(goal)}: ${c.why}`);
  return 'equals' in goal && goal.equals !== undefined ? evaluateEquals(goal as EqualsGoal, c.value, fb) : evaluateRange(goal as RangeGoal, c.value, fb);
}

/** Every goal of the task against these readouts (the demo's `readouts()` for the state being checked). */
export function evaluateGoals(spec: Pick<TaskSpec, 'goals'>, readouts: Readouts): GoalsResult {
  const goals = spec.goals.map((g) => evaluateGoal(g, readouts));
  return { passed: goals.every((g) => g.passed), goals };
}
