/**
 * `serialize`: a construction as plain JSON data (a fresh, mutable copy), in the stored form
 * `parseConstruction` reads back to an equal construction.
 */
import type { Construction } from './types';

/** The JSON form of a construction: `parseConstruction(serialize(c))` gives back c (deeply equal). */
export function serialize(c: Construction): Record<string, unknown> {
  // The stored form is plain JSON data already (numbers finite, −0 stored as 0): a deep copy.
  return JSON.parse(JSON.stringify(c)) as Record<string, unknown>;
}

/** {@link serialize} as text, two-space indented. */
export function serializeText(c: Construction): string {
  return JSON.stringify(c, null, 2);
}
