/**
 * The library's task entry (`vector-geometry-lab/tasks`; dist/lib/tasks.js in the copied
 * folder): the pure task checker (src/tasks) with every demo findable by id — no three.js, no
 * DOM, so it runs in Node 20 and in browsers. A server (an LMS, a STACK question) re-checks a
 * student's submitted state with the page's own verdict:
 *
 * ```js
 * import { checkTask } from 'vector-geometry-lab/tasks';  // or './vector-lab/lib/tasks.js'
 * const result = checkTask('graze', 'ray-sphere', submittedState); // or a JSON spec instead of 'graze'
 * if (result.passed) { ... }  // result.score, result.goals[i].message ...
 * ```
 *
 * It carries every demo's declaration (the checks compute the demo's readouts), and awaits each
 * demo's deferred code at the top level: the checks are synchronous. The math alone is
 * `core.ts`. New checkers of src/tasks are exported here, next to checkTask.
 */
import { loadDemoCodes } from '../demos/load';
import { demos } from '../demos/registry';
import { registerTaskDemos } from '../tasks/api';

// The task checker finds demos by id among those registered (src/tasks/demo-lookup.ts): here,
// every demo. In this entry's own body, not by importing tasks/index.ts (which does the same),
// so that no build drops it as a side-effect-free import (package.json's sideEffects).
registerTaskDemos(demos);
// Every demo's deferred code (DemoDefinition.load, e.g. the ray tracer's ray tree) before the
// first call: checkTask is synchronous, and needs each demo's complete readouts.
await loadDemoCodes(demos);

export { buildXapiStatement, builtInTasks, checkTask, parseTaskSpec } from '../tasks/api';
export {
  builtInConstructTask, checkConstructionTask, CONSTRUCT_TASKS, constructTaskSolution, constructTaskStart, parseConstructTaskSpec,
} from '../tasks/api';
export type { ConstructCounterexample, ConstructRange, ConstructTaskResult, ConstructTaskSpec, ParsedConstructTaskSpec } from '../tasks/api';
export type {
  CheckOptions, EqualsGoal, ExistsGoal, GoalFeedback, GoalOf, GoalResult, ParsedTaskSpec, RangeGoal, TaskGoal, TaskResult,
  TaskSpec, XapiOptions, XapiStatement,
} from '../tasks/api';
