/**
 * The pages' {@link TaskSource} (index.html, embed.html): the task machinery
 * (src/features/tasks/task-control.ts) as a lazy chunk, loaded the first time a page needs it —
 * a task link (its entry starts loading it beside the lab), a task opened later, the lab page's
 * Tasks section (after the first frame). A deep link without a task so never downloads it before
 * its demo is drawn (see module-source.ts).
 */
import { lazyModule } from '../shell/lab/module-source';
import type { TaskSource } from '../shell/lab/lab-tasks';

/** The task machinery, loaded on demand (once per page; a failed load is tried again next time). */
export const lazyTasks: TaskSource = lazyModule(() => import('../features/tasks/task-control'));
