/**
 * The limits a construction from outside must keep: anything beyond them is a broken or
 * hostile file and is refused with a message before anything is evaluated.
 */

/** Objects in one construction. */
export const MAX_OBJECTS = 500;
/** The largest magnitude of a number in a construction (the demos' state limit is far below). */
export const NUMBER_LIMIT = 1e15;
/** Vertices of a polygon (free or built by the polygon op). */
export const MAX_VERTICES = 64;
/** Characters of a label. */
export const MAX_LABEL = 80;
/** Characters of a construction given as JSON text. */
export const MAX_TEXT = 500_000;
/** Problems reported for one construction (the rest are counted). */
export const MAX_PROBLEMS = 40;

/**
 * An id: a letter, then up to 23 letters, digits, `_` or primes — the notes' symbols ("P0",
 * "v", "α", "N_2", "P′"). Plain text only: no spaces, no markup, no punctuation.
 */
export const ID_PATTERN = /^\p{L}[\p{L}\p{N}_'′]{0,23}$/u;

/** A colour: a palette name ("result", "input2") or "#rrggbb". */
export const COLOR_PATTERN = /^(#[0-9a-fA-F]{6}|[a-z][a-z0-9-]{0,23})$/;

/** Keys that would reach an object's prototype if a consumer copied them naively: never accepted. */
export const FORBIDDEN_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);
