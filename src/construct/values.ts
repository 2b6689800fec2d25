/**
 * Values from outside: reading a free object's value in any of the format's forms (a line from
 * a point and a direction or two points, a plane from a point and a normal, three points or a
 * normal and d…) into the one stored form, with the format's rules (finite numbers within the
 * limit, z = 0 in 2D, no zero direction or normal, polygons flat). Also the finiteness check
 * of computed values.
 */
import { lineThrough, planeFromPointNormal, planeFromPoints } from '../core';
import type { Line, Plane, Sphere, Vec3 } from '../core';
import { FORBIDDEN_KEYS, MAX_VERTICES, NUMBER_LIMIT } from './limits';
import { planarPolygon } from './planar';
import type { ObjectType, Value } from './types';

/** A value read, or what was wrong with it (a phrase: "z must be 0 in a 2D construction"). */
export type ValueRead<T = Value> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly message: string };

const bad = (message: string): ValueRead<never> => ({ ok: false, message });
const good = <T>(value: T): ValueRead<T> => ({ ok: true, value });

/** True for a plain object (JSON's `{}`), not an array, null or a class instance. */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

/** What `v` is, for a message. */
export function kindOf(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'string') return 'text';
  if (typeof v === 'number') return String(v);
  if (typeof v !== 'object') return `a ${typeof v}`;
  // Only a script can hand over a class instance or an object with another prototype: not JSON data.
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null ? 'an object' : 'an object that is not plain JSON data';
}

/** A finite number within ±NUMBER_LIMIT (−0 read as 0). */
export function readNumber(v: unknown): ValueRead<number> {
  if (typeof v !== 'number') return bad(`expected a number, got ${kindOf(v)}`);
  if (!Number.isFinite(v)) return bad(`${v} is not a finite number`);
  if (Math.abs(v) > NUMBER_LIMIT) return bad(`${v} is too large (the limit is ±${NUMBER_LIMIT})`);
  return good(v + 0);
}

/** `[x, y, z]` (or `[x, y]` in 2D), with z = 0 in a 2D construction. */
export function readTuple(v: unknown, dimension: 2 | 3): ValueRead<Vec3> {
  if (!Array.isArray(v) || !(v.length === 3 || (dimension === 2 && v.length === 2))) {
    return bad(`expected ${dimension === 2 ? '[x, y] or [x, y, 0]' : '[x, y, z]'}, got ${Array.isArray(v) ? `a list of ${v.length}` : kindOf(v)}`);
  }
  const out: number[] = [];
  for (let i = 0; i < v.length; i++) {
    const x = readNumber(v[i]);
    if (!x.ok) return bad(`${'xyz'[i]}: ${x.message}`);
    out.push(x.value);
  }
  if (out.length === 2) out.push(0);
  if (dimension === 2 && out[2] !== 0) return bad(`z = ${out[2]}, but every z is 0 in a 2D construction`);
  return good(Object.freeze(out) as unknown as Vec3);
}

/** The fields of a value object, each read by `read`; unknown keys refused. */
function fields<K extends string>(v: unknown, keys: readonly K[], what: string): ValueRead<Record<K, unknown>> {
  if (!isPlainObject(v)) return bad(`expected ${what}, got ${kindOf(v)}`);
  for (const k of Object.keys(v)) if (FORBIDDEN_KEYS.has(k) || !keys.includes(k as K)) return bad(`unknown key “${k.slice(0, 30)}” (expected ${what})`);
  return good(v as Record<K, unknown>);
}

function readPoints(v: unknown, n: number, dimension: 2 | 3): ValueRead<Vec3[]> {
  if (!Array.isArray(v) || v.length !== n) return bad(`points: expected ${n} points, got ${Array.isArray(v) ? v.length : kindOf(v)}`);
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) {
    const p = readTuple(v[i], dimension);
    if (!p.ok) return bad(`points[${i}]: ${p.message}`);
    out.push(p.value);
  }
  return good(out);
}

function readLine(v: unknown, dimension: 2 | 3): ValueRead<Line<Vec3>> {
  const what = '{ origin, direction } or { points: [p, q] }';
  const f = fields(v, ['origin', 'direction', 'points'], what);
  if (!f.ok) return f;
  if (f.value.points !== undefined) {
    if (f.value.origin !== undefined || f.value.direction !== undefined) return bad(`give either points or origin and direction (${what})`);
    const pts = readPoints(f.value.points, 2, dimension);
    if (!pts.ok) return pts;
    const l = lineThrough(pts.value[0], pts.value[1]);
    return l.kind === 'ok' ? good(Object.freeze({ origin: l.value.origin, direction: Object.freeze(l.value.direction) })) : bad('the two points coincide, so they fix no line');
  }
  const o = readTuple(f.value.origin, dimension);
  if (!o.ok) return bad(`origin: ${o.message}`);
  const d = readTuple(f.value.direction, dimension);
  if (!d.ok) return bad(`direction: ${d.message}`);
  if (d.value.every((x) => x === 0)) return bad('direction: the zero vector gives no direction');
  return good(Object.freeze({ origin: o.value, direction: d.value }));
}

function readPlane(v: unknown): ValueRead<Plane> {
  const what = '{ normal, d }, { point, normal } or { points: [a, b, c] }';
  const f = fields(v, ['normal', 'd', 'point', 'points'], what);
  if (!f.ok) return f;
  const { normal, d, point, points } = f.value;
  let built;
  if (points !== undefined) {
    if (normal !== undefined || d !== undefined || point !== undefined) return bad(`give one form: ${what}`);
    const pts = readPoints(points, 3, 3);
    if (!pts.ok) return pts;
    built = planeFromPoints(pts.value[0], pts.value[1], pts.value[2]);
  } else {
    const n = readTuple(normal, 3);
    if (!n.ok) return bad(`normal: ${n.message}`);
    if (n.value.every((x) => x === 0)) return bad('normal: the zero vector is the normal of no plane');
    if ((point === undefined) === (d === undefined)) return bad(`give one form: ${what}`);
    if (d !== undefined) {
      const dd = readNumber(d);
      if (!dd.ok) return bad(`d: ${dd.message}`);
      return good(Object.freeze({ normal: n.value, d: dd.value }));
    }
    const a = readTuple(point, 3);
    if (!a.ok) return bad(`point: ${a.message}`);
    built = planeFromPointNormal(a.value, n.value);
  }
  if (built.kind !== 'ok') return bad(built.message);
  return good(Object.freeze({ normal: Object.freeze(built.value.normal), d: built.value.d + 0 }));
}

function readSphere(v: unknown, dimension: 2 | 3): ValueRead<Sphere> {
  const f = fields(v, ['center', 'radius'], '{ center, radius }');
  if (!f.ok) return f;
  const c = readTuple(f.value.center, dimension);
  if (!c.ok) return bad(`center: ${c.message}`);
  const r = readNumber(f.value.radius);
  if (!r.ok) return bad(`radius: ${r.message}`);
  if (r.value < 0) return bad(`radius: ${r.value} is negative`);
  return good(Object.freeze({ center: c.value, radius: r.value }));
}

function readPolygon(v: unknown, dimension: 2 | 3): ValueRead<readonly Vec3[]> {
  if (!Array.isArray(v) || v.length < 3 || v.length > MAX_VERTICES) {
    return bad(`expected a list of 3 to ${MAX_VERTICES} vertices, got ${Array.isArray(v) ? v.length : kindOf(v)}`);
  }
  const pts = readPoints(v, v.length, dimension);
  if (!pts.ok) return bad(pts.message.replace(/^points/, 'vertex'));
  const p = planarPolygon(pts.value);
  return p.kind === 'ok' ? good(Object.freeze(pts.value)) : bad(p.message);
}

/** A free object's value of type `type`, in any of the format's forms, as stored (frozen). */
export function readFreeValue(type: ObjectType, v: unknown, dimension: 2 | 3): ValueRead {
  switch (type) {
    case 'scalar': return readNumber(v);
    case 'point':
    case 'vector': return readTuple(v, dimension);
    case 'line':
    case 'ray':
    case 'segment': return readLine(v, dimension);
    case 'plane': return dimension === 2 ? bad('a 2D construction has no planes') : readPlane(v);
    case 'sphere': return readSphere(v, dimension);
    case 'polygon': return readPolygon(v, dimension);
  }
}

const finite3 = (v: Vec3) => Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]);

/** True when every number of a computed value is finite. */
export function isFiniteValue(type: ObjectType, v: Value): boolean {
  switch (type) {
    case 'scalar': return Number.isFinite(v as number);
    case 'point':
    case 'vector': return finite3(v as Vec3);
    case 'line':
    case 'ray':
    case 'segment': return finite3((v as Line<Vec3>).origin) && finite3((v as Line<Vec3>).direction);
    case 'plane': return finite3((v as Plane).normal) && Number.isFinite((v as Plane).d);
    case 'sphere': return finite3((v as Sphere).center) && Number.isFinite((v as Sphere).radius);
    case 'polygon': return (v as readonly Vec3[]).every(finite3);
  }
}
