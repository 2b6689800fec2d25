/**
 * The room shell/state. A demo's state: its defaults, the validation of values from outside, a
 * task's locks (session.ts: the one place that refuses edits of locked inputs), undo / redo, and
 * one guarded run of a demo (run-demo.ts) with what the companions contribute. May import:
 * src/core, src/demos, and src/shell/dom.
 */
export {};
