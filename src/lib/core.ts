/**
 * The library's math-only entry (`vector-geometry-lab/core`; dist/lib/core.js in the copied
 * folder): the core (src/core, pure math) plus the pure task checker (src/tasks) — no
 * three.js, no DOM, no runtime dependency at all, so it runs in Node 20 and in browsers. A
 * server (an LMS, a STACK question) re-checks a student's submitted state with the page's own
 * verdict:
 *
 * ```js
 * import { checkTask } from 'vector-geometry-lab/core';  // or './vector-lab/lib/core.js'
 * const result = checkTask('graze', 'ray-sphere', submittedState); // or a JSON spec instead of 'graze'
 * if (result.passed) { ... }  // result.score, result.goals[i].message ...
 * ```
 */
import { loadDemoCodes } from '../demos/load';
import { demos } from '../demos/registry';
import { registerTaskDemos } from '../tasks/api';

// The task checker finds demos by id among those registered (src/tasks/demo-lookup.ts): here,
// every demo. In this entry's own body, so that no build drops it as a side-effect-free import.
registerTaskDemos(demos);
// Every demo's deferred code (DemoDefinition.load, e.g. the ray tracer's ray tree) before the
// first call: checkTask is synchronous, and needs each demo's complete readouts.
await loadDemoCodes(demos);

export * from '../core/index';
export { buildXapiStatement, builtInTasks, checkTask, parseTaskSpec } from '../tasks/index';
export type {
  CheckOptions, EqualsGoal, ExistsGoal, GoalFeedback, GoalOf, GoalResult, ParsedTaskSpec, RangeGoal, TaskGoal, TaskResult,
  TaskSpec, XapiOptions, XapiStatement,
} from '../tasks/index';
