/**
 * Tasks a course page can pose with any demo, and check: the spec (plain JSON), its
 * validation, the pure check (also for servers: dist/lib/tasks.js exports it), the session state
 * machine the Task panel renders, and the xAPI statement a host forwards to an LRS.
 * Construction tasks (kind `construct`, construct/*.ts) grade a construction of the student's own
 * (src/construct) against a hidden reference at seeded positions.
 * Pure: imports src/core, src/demos and src/construct only; no DOM. Demos are found by id among those
 * registered (demo-lookup.ts); the lab imports this module, Node and servers index.ts, which
 * registers every demo of the registry.
 */
export type { EqualsGoal, ExistsGoal, GoalFeedback, GoalOf, RangeGoal, TaskGoal, TaskSpec } from '../demos/task-spec';
export { parseTaskSpec, type ParsedTaskSpec } from './spec';
export { parseTaskParam, type ParsedTaskParam } from './param';
export { evaluateGoal, evaluateGoals, goalLabel, goalWants, type GoalResult, type GoalsResult } from './goals';
export { checkTask, taskStartState, taskSolutionState, taskState, type CheckOptions, type TaskResult } from './check';
export { builtInTasks, findBuiltInTask } from './builtins';
export {
  attemptsLeft, attemptsText, canCheck, checkSession, getMaxScore, getScore, hasMoreHints, resetTaskSession,
  restoreTaskSession, saveTaskSession, showNextHint, showSolution, shownHints, startTaskSession, tryAgain, sessionStartState,
  type AnySession, type RefusalReason, type SavedTaskSession, type SessionCheck, type SessionResult, type SessionSpec, type TaskSession,
  type TaskStatus,
} from './session';
export { buildXapiStatement, XAPI_EXTENSIONS, type XapiOptions, type XapiStatement, type XapiTaskResult } from './xapi';
export { DEFAULT_TOL, MAX_GOALS, MAX_HINTS, MAX_SPEC_TEXT, NUMBER_LIMIT } from './limits';
export { registerTaskDemos } from './demo-lookup';
export { checkConstructionTask, constructTaskSolution, constructTaskStart } from './construct/check';
export { parseConstructTaskSpec, DEFAULT_TRIALS, MAX_TRIALS, type ParsedConstructTaskSpec } from './construct/spec';
export { CONSTRUCT_TASKS, builtInConstructTask } from './construct/builtins';
export { CONSTRUCT_TASK_DEMO, parseConstructTaskParam, type ParsedConstructTaskParam } from './construct/param';
export {
  checkConstructSession, constructSessionSolution, restoreConstructSession, startConstructSession, type ConstructTaskSession,
} from './construct/session';
export {
  constructTaskOpening, constructTaskRules, differenceScene, type ConstructTaskRules, type DifferenceScene,
} from './construct/opening';
export { seededRandom } from './construct/seeded';
export type { ConstructCounterexample, ConstructRange, ConstructTaskResult, ConstructTaskSpec } from './construct/task';
