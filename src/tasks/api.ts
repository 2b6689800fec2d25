/**
 * Tasks a course page can pose with any demo, and check (issue 10): the spec (plain JSON), its
 * validation, the pure check (also for servers: dist/lib/tasks.js exports it), the session state
 * machine the Task panel renders, and the xAPI statement a host forwards to an LRS.
 * Pure: imports src/core and src/demos only; no DOM. Demos are found by id among those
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
  type RefusalReason, type SavedTaskSession, type SessionCheck, type TaskSession, type TaskStatus,
} from './session';
export { buildXapiStatement, XAPI_EXTENSIONS, type XapiOptions, type XapiStatement } from './xapi';
export { DEFAULT_TOL, MAX_GOALS, MAX_HINTS, MAX_SPEC_TEXT, NUMBER_LIMIT } from './limits';
export { registerTaskDemos } from './demo-lookup';
