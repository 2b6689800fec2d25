/**
 * What the course parser's readers share: the problem list, quoting, the plain-object test,
 * unknown-key checks and the text and id fields' rules. Pure; nothing here throws.
 */
import { parseCamera } from '../util/camera';
import { COURSE_LIMITS } from './format';

/** Keys never read from outside: they would reach an object's prototype. */
export const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);
/** A course's or a step's id. */
export const ID_PATTERN = /^[A-Za-z0-9][A-Za-z0-9._-]*$/;
/** C0 and C1 control characters, except tab and line breaks: nothing a title needs, and XML 1.0 cannot carry most of them. */
export const CONTROL = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\u007F-\u009F\uFFFE\uFFFF]/;
/** Line breaks have no place in a title or an id. */
export const LINE_BREAK = /[\r\n\u2028\u2029]/;

/** Shortens outside text quoted in a message. */
export function quote(text: string, max = 40): string {
  return `“${text.length > max ? `${text.slice(0, max)}…` : text}”`;
}

/** A plain object (not an array, a class instance or a proxy of one): what JSON gives. */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

/** The problems found so far, each a sentence that starts with where it is. */
export class Problems {
  readonly list: string[] = [];
  add(where: string, message: string): void {
    this.list.push(where ? `${where}: ${message}` : message);
  }
}

/** Unknown and prototype keys of an object, as problems. */
export function checkKeys(obj: Record<string, unknown>, allowed: readonly string[], where: string, p: Problems): void {
  for (const key of Object.keys(obj)) {
    if (FORBIDDEN.has(key)) p.add(where, `the key ${quote(key)} is not allowed`);
    else if (!allowed.includes(key)) p.add(where, `unknown key ${quote(key, 30)} (expected ${allowed.join(', ')})`);
  }
}

/** A text field: a string within `max` characters, no control characters (and, for a `line`, no line break). */
export function readText(v: unknown, where: string, max: number, p: Problems, opts: { required: boolean; line: boolean }): string | null {
  if (v === undefined && !opts.required) return null;
  if (typeof v !== 'string') {
    p.add(where, v === undefined ? 'missing (expected a text)' : 'expected a text');
    return null;
  }
  if (v.length > max) p.add(where, `longer than ${max} characters (${v.length})`);
  else if (CONTROL.test(v)) p.add(where, 'contains a control character');
  else if (opts.line && LINE_BREAK.test(v)) p.add(where, 'contains a line break');
  else if (opts.required && !v.trim()) p.add(where, 'is empty');
  else return v.trim();
  return null;
}

/** An id field ({@link ID_PATTERN}, at most the course limit), or null with its problem. */
export function readId(v: unknown, where: string, p: Problems): string | null {
  if (typeof v !== 'string' || !ID_PATTERN.test(v) || v.length > COURSE_LIMITS.id) {
    p.add(where, `expected letters, digits, ".", "_" or "-" (at most ${COURSE_LIMITS.id}, starting with a letter or digit), got ${typeof v === 'string' ? quote(v, 20) : typeof v}`);
    return null;
  }
  return v;
}

/** A step's camera field: absent (null), or six numbers "px,py,pz,tx,ty,tz" the lab accepts as its links' camera. */
export function readCamera(v: unknown, where: string, p: Problems): string | null {
  if (v === undefined) return null;
  const c = typeof v === 'string' ? parseCamera(v) : null;
  if (c?.ok) return v as string;
  p.add(where, `expected six numbers "px,py,pz,tx,ty,tz" (as in the lab's links)${c ? `: ${c.reason}` : ''}`);
  return null;
}
