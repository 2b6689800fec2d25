/**
 * `checkTask(spec, demoId, state)`: the one check of a task, pure and Node-friendly —
 * the lab's Check button, the embed's `vector-lab:task` message and a server re-checking a
 * submitted state all call it, so they agree. The state is validated and merged over the task's
 * start as the lab does (src/demos/state.ts); locked inputs keep their start values whatever the
 * submitted state says; the readouts come from the demo's own compute / readouts.
 */
import { lookupDemo as findDemo } from './demo-lookup';
import { sameValue, validatePartial, type MutableState } from '../demos/state';
import type { TaskSpec } from '../demos/task-spec';
import type { DemoDefinition, DemoState } from '../demos/types';
import { evaluateGoals, type GoalResult } from './goals';
import { computeReadouts, overDefaults } from './readouts';
import { isValidatedSpec, parseTaskSpec } from './spec';

/** The result of one check: the object a host receives (`check()`, the `task` event, `vector-lab:task`). */
export interface TaskResult {
  /** The demo's id. */
  readonly demo: string;
  readonly taskId: string;
  /** Every goal holds. */
  readonly passed: boolean;
  /** 1 when passed, else 0 (H5P's getScore()). */
  readonly score: number;
  /** Always 1 (H5P's getMaxScore()). */
  readonly maxScore: number;
  /** The checks made so far, this one included. */
  readonly attempts: number;
  /** Checks left after this one (null: unlimited). */
  readonly attemptsLeft: number | null;
  /** Hints shown before this check. */
  readonly hintsShown: number;
  /** Whether the solution had been shown before this check. */
  readonly solutionShown: boolean;
  /** One verdict per goal, in the spec's order. */
  readonly goals: readonly GoalResult[];
  /** Plain-text summary: "Solved: every goal holds." / "Not yet: 1 of 2 goals holds." */
  readonly message: string;
  /** The state that was checked: the submitted one, validated, over the task's start, with locked inputs at their start values. */
  readonly state: DemoState;
  /** What of the submitted state was ignored or changed (refused values, clamped scalars, locked inputs), as plain text. */
  readonly problems: readonly string[];
}

/** Where the session stands, for {@link checkTask}'s bookkeeping fields (all optional: a lone check is attempt 1). */
export interface CheckOptions {
  /** This check's number (default 1). */
  readonly attempt?: number;
  readonly hintsShown?: number;
  readonly solutionShown?: boolean;
}

/** The score and the session's counts a result carries: TaskResult's fields past the verdict. */
export type CheckBookkeeping = Pick<TaskResult, 'passed' | 'score' | 'maxScore' | 'attempts' | 'attemptsLeft' | 'hintsShown' | 'solutionShown'>;

/**
 * The bookkeeping fields of a check — of a demo task and of a construction task alike: the
 * score of the verdict `passed`, this check's number (at least 1), the checks left of a task
 * allowing `maxAttempts` (undefined: unlimited), and the hints and solution shown before it.
 */
export function checkBookkeeping(passed: boolean, maxAttempts: number | undefined, options: CheckOptions = {}): CheckBookkeeping {
  const attempts = Math.max(1, Math.floor(options.attempt ?? 1));
  return {
    passed,
    score: passed ? 1 : 0,
    maxScore: 1,
    attempts,
    attemptsLeft: maxAttempts === undefined ? null : Math.max(0, maxAttempts - attempts),
    hintsShown: options.hintsShown ?? 0,
    solutionShown: options.solutionShown ?? false,
  };
}

/** The demo with this id; throws naming `fn` when there is none (for the task API's callers). */
export function requireDemo(fn: string, demoId: string): DemoDefinition<any> {
  const demo = typeof demoId === 'string' ? findDemo(demoId) : undefined;
  if (!demo) throw new Error(`${fn}: demoId ${JSON.stringify(String(demoId)).slice(0, 60)} is not a demo of the lab`);
  return demo;
}

const builtInCache = new WeakMap<object, TaskSpec>();

/**
 * A task spec ready to check: a spec from {@link parseTaskSpec} as is, a built-in task by id, or
 * any other object validated now. Misuse (an unknown id, an invalid spec) throws, naming `fn`.
 */
export function resolveTask(fn: string, spec: TaskSpec | string, demo: DemoDefinition<any>): TaskSpec {
  if (typeof spec === 'string') {
    const builtIn = demo.tasks?.find((t) => t.id === spec);
    if (!builtIn) throw new Error(`${fn}: ${JSON.stringify(spec).slice(0, 60)} is not a task of ${demo.id} (its tasks: ${(demo.tasks ?? []).map((t) => t.id).join(', ') || 'none'})`);
    spec = builtIn;
  }
  if (isValidatedSpec(spec)) return spec;
  const cached = builtInCache.get(spec);
  if (cached) return cached;
  const parsed = parseTaskSpec(spec, demo);
  if (parsed.kind === 'invalid') throw new Error(`${fn}: invalid task spec for ${demo.id}: ${parsed.errors.join('; ')}`);
  if (demo.tasks?.includes(spec)) builtInCache.set(spec, parsed.spec);
  return parsed.spec;
}

/** The state a task begins in: its `start` over the demo's defaults. */
export function taskStartState(spec: TaskSpec, demo: DemoDefinition<any>): MutableState {
  return overDefaults(demo, spec.start);
}

/** The state "Show solution" moves to: the solution over the start state; null when the task has none. */
export function taskSolutionState(spec: TaskSpec, demo: DemoDefinition<any>): MutableState | null {
  return spec.solution ? { ...taskStartState(spec, demo), ...validatePartial(demo, spec.solution).values } : null;
}

/**
 * A submitted state as the task sees it: validated (refused values dropped, scalars clamped),
 * merged over the start state, locked inputs reset to their start values; with a line of text
 * for each thing that was ignored or changed, and the names of the locked inputs it put back.
 */
export function taskState(spec: TaskSpec, demo: DemoDefinition<any>, submitted: unknown): { state: MutableState; problems: string[]; lockedKept: string[] } {
  const start = taskStartState(spec, demo);
  const { values, rejected, clamped } = validatePartial(demo, submitted);
  const problems = [
    ...rejected.map((r) => `${r.name.slice(0, 40)}: ignored (${r.reason})`),
    ...clamped.map((r) => `${r.name}: ${r.reason}`),
  ];
  const state: MutableState = { ...start, ...values };
  const lockedKept: string[] = [];
  for (const name of spec.lock ?? []) {
    if (Object.prototype.hasOwnProperty.call(values, name) && !sameValue(values[name], start[name])) {
      problems.push(`${name}: locked, kept at its task value`);
      lockedKept.push(name);
    }
    state[name] = start[name];
  }
  return { state, problems, lockedKept };
}

function summary(goals: readonly GoalResult[]): string {
  const held = goals.filter((g) => g.passed).length;
  if (held === goals.length) return 'Solved: every goal holds.';
  return goals.length === 1 ? 'Not yet: the goal does not hold.' : `Not yet: ${held} of ${goals.length} goals ${held === 1 ? 'holds' : 'hold'}.`;
}

/** {@link checkTask} with the demo and the task already resolved. */
export function evaluateTask(spec: TaskSpec, demo: DemoDefinition<any>, submitted: unknown, options: CheckOptions = {}): TaskResult {
  const { state, problems } = taskState(spec, demo, submitted);
  const readouts = computeReadouts(demo, state);
  const goals = readouts
    ? evaluateGoals(spec, readouts).goals
    : spec.goals.map((g) => ({ readout: g.readout, passed: false, value: null, message: `${demo.id} could not compute this state` }));
  return {
    demo: demo.id,
    taskId: spec.id,
    ...checkBookkeeping(goals.every((g) => g.passed), spec.attempts, options),
    goals,
    message: summary(goals),
    state,
    problems,
  };
}

/**
 * Checks a student's state against a task: the spec (from {@link parseTaskSpec}, a plain object,
 * or the id of one of the demo's built-in tasks), the demo's id, and the state (anything: it is
 * validated like a link's state; what is refused is listed in `problems`). Pure and
 * deterministic, so a server re-checking a submitted state gets the page's verdict.
 *
 * ```ts
 * import { checkTask } from './vector-lab/lib/tasks.js';
 * checkTask('graze', 'ray-sphere', { v: [0, -2, 0] }).passed; // true
 * ```
 *
 * Throws (naming the argument) only on misuse by the caller: an unknown demo, an unknown task
 * id, an invalid spec — never because of the state.
 */
export function checkTask(spec: TaskSpec | string, demoId: string, state: unknown, options?: CheckOptions): TaskResult {
  const demo = requireDemo('checkTask', demoId);
  return evaluateTask(resolveTask('checkTask', spec, demo), demo, state, options);
}

