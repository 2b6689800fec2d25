/**
 * The demos' built-in tasks (declared in each demo file, `tasks: [...]`), validated like any
 * other spec: what `task=<id>` in a link and `checkTask('<id>', …)` refer to.
 */
import { lookupDemo as findDemo } from './demo-lookup';
import type { TaskSpec } from '../demos/task-spec';
import type { DemoDefinition } from '../demos/types';
import { resolveTask } from './check';

function demoOf(demo: DemoDefinition<any> | string): DemoDefinition<any> | undefined {
  return typeof demo === 'string' ? findDemo(demo) : demo;
}

/** A demo's built-in tasks, validated (empty for an unknown demo). Throws if a demo file declares an invalid one (a bug the tests catch). */
export function builtInTasks(demo: DemoDefinition<any> | string): readonly TaskSpec[] {
  const def = demoOf(demo);
  return def ? (def.tasks ?? []).map((t) => resolveTask('builtInTasks', t, def)) : [];
}

/** The built-in task with this id, validated, or undefined. */
export function findBuiltInTask(demo: DemoDefinition<any> | string, id: string): TaskSpec | undefined {
  const def = demoOf(demo);
  const task = def?.tasks?.find((t) => t.id === id);
  return def && task ? resolveTask('findBuiltInTask', task, def) : undefined;
}
