/**
 * What parseConstruction reports and reads besides the objects themselves: the problem list
 * (each problem with its place and object), key checks, display fields and the camera.
 */
import { COLOR_PATTERN, FORBIDDEN_KEYS, MAX_LABEL, MAX_PROBLEMS } from './limits';
import type { Camera } from './types';
import { isPlainObject, kindOf, readTuple } from './values';

/** One problem of a construction: where (`objects[3]`, its id when it has one) and what. */
export interface ConstructionError {
  /** The place: "version", "objects[3].args[1]", "camera.position". */
  readonly path: string;
  /** The id of the object it is about, when there is one. */
  readonly id?: string;
  /** What is wrong ("unknown op “crosss”"). */
  readonly message: string;
  /** Place and problem in one line: "objects[3] “n”: unknown op “crosss”". */
  readonly text: string;
}

/** An own property (never one from the prototype). */
export const own = (o: Record<string, unknown>, k: string): unknown => (Object.prototype.hasOwnProperty.call(o, k) ? o[k] : undefined);
/** Outside text quoted in a message, shortened. */
export const quote = (s: string, max = 30) => `“${s.length > max ? `${s.slice(0, max)}…` : s}”`;

/** Collects problems (up to MAX_PROBLEMS, then counts the rest). */
export class Problems {
  readonly list: ConstructionError[] = [];
  private extra = 0;
  add(path: string, message: string, id?: string): void {
    if (this.list.length >= MAX_PROBLEMS) {
      this.extra++;
      return;
    }
    const where = id === undefined ? path : `${path} ${quote(id)}`.trim();
    const text = where ? `${where}: ${message}` : message;
    this.list.push(id === undefined ? { path, message, text } : { path, id, message, text });
  }
  done(): readonly ConstructionError[] {
    if (this.extra > 0) this.list.push({ path: '', message: `… and ${this.extra} more problems`, text: `… and ${this.extra} more problems` });
    return this.list;
  }
}

/** Refuses prototype keys and keys outside `allowed`. */
export function checkKeys(o: Record<string, unknown>, allowed: readonly string[], path: string, p: Problems, id?: string): void {
  for (const k of Object.keys(o)) {
    if (FORBIDDEN_KEYS.has(k)) p.add(path, `the key ${quote(k)} is not allowed`, id);
    else if (!allowed.includes(k)) p.add(path, `unknown key ${quote(k)} (expected one of ${allowed.join(', ')})`, id);
  }
}

/** The display fields of `o`, checked, as stored. */
export function readDisplay(o: Record<string, unknown>, path: string, id: string, p: Problems): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  const label = own(o, 'label');
  if (label !== undefined) {
    if (typeof label !== 'string' || label.length > MAX_LABEL || /[\u0000-\u001f\u007f]/.test(label)) {
      p.add(`${path}.label`, `expected plain text of at most ${MAX_LABEL} characters, got ${typeof label === 'string' ? `${label.length} characters or control characters` : kindOf(label)}`, id);
    } else out.label = label;
  }
  const color = own(o, 'color');
  if (color !== undefined) {
    if (typeof color !== 'string' || !COLOR_PATTERN.test(color)) p.add(`${path}.color`, `expected a palette name or #rrggbb, got ${typeof color === 'string' ? quote(color) : kindOf(color)}`, id);
    else out.color = color;
  }
  const hidden = own(o, 'hidden');
  if (hidden !== undefined) {
    if (typeof hidden !== 'boolean') p.add(`${path}.hidden`, `expected true or false, got ${kindOf(hidden)}`, id);
    else if (hidden) out.hidden = true;
  }
  return out;
}

/** The saved camera, checked. */
export function readCamera(v: unknown, p: Problems): Camera | undefined {
  if (v === undefined) return undefined;
  if (!isPlainObject(v)) {
    p.add('camera', `expected an object, got ${kindOf(v)}`);
    return undefined;
  }
  checkKeys(v, ['position', 'target'], 'camera', p);
  const out: { position?: unknown; target?: unknown } = {};
  for (const k of ['position', 'target'] as const) {
    if (own(v, k) === undefined) continue;
    const t = readTuple(own(v, k), 3);
    if (!t.ok) p.add(`camera.${k}`, t.message);
    else out[k] = t.value;
  }
  return Object.freeze(out) as Camera;
}

