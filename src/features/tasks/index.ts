/**
 * The room features/tasks. The task machine of one lab (task-control.ts: the session of src/tasks,
 * the task bar, locks, the move to the solution, persist=), the lab page's task picker, and the
 * task results' public JSON types. May import: what src/features may import.
 */
export {};
