/**
 * What the task spec readers (spec.ts for demo tasks, construct/spec.ts for construction tasks)
 * share to read outside JSON and word their messages: the id pattern, plain-object test, the
 * quoting and describing of a value in a message, and the deep freeze of a clean spec.
 */

/** A task id: letters, digits, `-`, `_`, `.`, starting with a letter or digit. */
export const ID_PATTERN = /^[A-Za-z0-9][A-Za-z0-9._-]*$/;

/** True for a plain object (`{…}` or Object.create(null)): not a list, a class instance or null. */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

/** Outside text quoted in a message, shortened to `max` characters (40 unless said). */
export function quote(text: string, max = 40): string {
  return `“${text.length > max ? `${text.slice(0, max)}…` : text}”`;
}

/** A value in a message ("got …"): nothing, null, a list, the text “…” (quoted to `quoteMax`), a number, an object… */
export function describeValue(v: unknown, quoteMax = 40): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'string') return `the text ${quote(v, quoteMax)}`;
  if (typeof v === 'number') return String(v);
  return typeof v === 'object' ? 'an object' : `a ${typeof v}`;
}

/** Freezes `v` and everything in it; returns it. */
export function deepFreeze<T>(v: T): T {
  if (v && typeof v === 'object') {
    for (const x of Object.values(v)) deepFreeze(x);
    Object.freeze(v);
  }
  return v;
}
