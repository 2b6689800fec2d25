/**
 * The limits a task spec from outside must keep: anything beyond them is a broken or
 * hostile spec and is refused with a message, before anything runs.
 */

/** The largest magnitude of a number in a spec (goal targets, tolerances, bounds). */
export const NUMBER_LIMIT = 1e15;
/** Goals per task. */
export const MAX_GOALS = 8;
/** Hints per task. */
export const MAX_HINTS = 10;
/** Characters of a prompt. */
export const MAX_PROMPT = 600;
/** Characters of a hint or of one feedback text. */
export const MAX_TEXT = 300;
/** Characters of a task id or a readout name. */
export const MAX_NAME = 64;
/** Entries of a tuple goal (a 4 × 4 matrix readout has 16). */
export const MAX_TUPLE = 16;
/** The largest `attempts`. */
export const MAX_ATTEMPTS = 100;
/** Characters of a `task=` parameter (a JSON spec in a link). */
export const MAX_SPEC_TEXT = 20_000;
/** Error messages reported for one spec (the rest are counted). */
export const MAX_ERRORS = 20;

/**
 * The tolerance of an `equals` goal that gives neither `tol` nor `relTol`: half of the last
 * decimal the readouts panel shows (3 decimals), so a value passes when the panel shows the target.
 */
export const DEFAULT_TOL = 5e-4;

/** Keys that would reach an object's prototype if a consumer ever copied them naively: never accepted. */
export const FORBIDDEN_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);
