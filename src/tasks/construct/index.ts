/**
 * The room tasks/construct. Construction tasks: the student builds an object from given ones,
 * and the check moves the given objects to seeded random positions and compares the student's
 * construction with the reference at each (check.ts), with its spec (spec.ts, task.ts), its
 * trials (trials.ts, seeded.ts) and the built-in tasks from the notes (builtins.ts). May import:
 * src/core, src/construct, and src/tasks.
 */
export {};
