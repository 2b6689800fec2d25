/**
 * Whether two values of one type are the same, within a tolerance — what a construction task
 * compares (src/tasks): numbers and tuples entry by entry; figures as the sets of points they
 * are (a line given by other points or a longer direction is the same line, a plane with −2N
 * the same plane), by the core's distances and normalize. For vectors a task may ask only for
 * the direction (`direction`: a positive multiple) or the line of it (`parallel`: any non-zero
 * multiple); for numbers only the sign (`sign`).
 */
import { closestPointOnPlane, distancePointLine, normalize, pointAt, scale as scaleVec, signedDistancePointPlane } from '../core';
import type { Line, Plane, Sphere, Vec3 } from '../core';
import type { ObjectType, Value } from './types';

/** How an answer is compared with the reference. */
export type MatchMode = 'value' | 'direction' | 'parallel' | 'sign';

/** The modes that make sense for a type ('value' for every type). */
export function matchModesFor(type: ObjectType): readonly MatchMode[] {
  if (type === 'vector') return ['value', 'direction', 'parallel'];
  if (type === 'scalar') return ['value', 'sign'];
  return ['value'];
}

const maxAbs = (v: Vec3) => Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));

/** |a − b| ≤ tol · max(1, scale). */
function near(a: number, b: number, tol: number, scale: number): boolean {
  return Math.abs(a - b) <= tol * Math.max(1, scale);
}

function nearVec(a: Vec3, b: Vec3, tol: number, scale = Math.max(maxAbs(a), maxAbs(b))): boolean {
  return near(a[0], b[0], tol, scale) && near(a[1], b[1], tol, scale) && near(a[2], b[2], tol, scale);
}

/** The unit vector of v, or null for a vector within tol of zero (relative to `scale`). */
function unit(v: Vec3, tol: number, scale: number): Vec3 | null {
  if (maxAbs(v) <= tol * Math.max(1, scale)) return null;
  const n = normalize(v);
  return n.kind === 'ok' ? n.value : null;
}

function sameDirection(a: Vec3, b: Vec3, tol: number, either: boolean): boolean {
  const scale = Math.max(maxAbs(a), maxAbs(b));
  const ua = unit(a, tol, scale), ub = unit(b, tol, scale);
  if (ua === null || ub === null) return ua === ub;
  return nearVec(ua, ub, tol, 1) || (either && nearVec(ua, scaleVec(ub, -1), tol, 1));
}

const signOf = (x: number, tol: number) => (Math.abs(x) <= tol ? 0 : Math.sign(x));

function sameLine(a: Line<Vec3>, b: Line<Vec3>, tol: number): boolean {
  if (!sameDirection(a.direction, b.direction, tol, true)) return false;
  const d = distancePointLine(a.origin, b);
  return d.kind === 'ok' && d.value <= tol * Math.max(1, maxAbs(a.origin), maxAbs(b.origin));
}

function samePlane(a: Plane, b: Plane, tol: number): boolean {
  if (!sameDirection(a.normal, b.normal, tol, true)) return false;
  // A point of a (its point nearest the origin) must lie on b.
  const p = closestPointOnPlane([0, 0, 0], a);
  if (p.kind !== 'ok') return false;
  const s = signedDistancePointPlane(p.value, b);
  return s.kind === 'ok' && Math.abs(s.value) <= tol * Math.max(1, maxAbs(p.value));
}

function samePolygon(a: readonly Vec3[], b: readonly Vec3[], tol: number): boolean {
  if (a.length !== b.length) return false;
  const n = a.length;
  const scale = Math.max(...a.map(maxAbs), ...b.map(maxAbs));
  for (const dir of [1, -1]) {
    for (let shift = 0; shift < n; shift++) {
      let all = true;
      for (let i = 0; i < n && all; i++) all = nearVec(a[i], b[(((shift + dir * i) % n) + n) % n], tol, scale);
      if (all) return true;
    }
  }
  return false;
}

/**
 * True when `a` (an answer) is the same `type` value as `b` (the reference) within `tol`
 * (absolute below 1, relative to the values' size above), in the `match` mode.
 */
export function sameValue(type: ObjectType, a: Value, b: Value, tol: number, match: MatchMode = 'value'): boolean {
  switch (type) {
    case 'scalar': {
      const x = a as number, y = b as number;
      return match === 'sign' ? signOf(x, tol) === signOf(y, tol) : near(x, y, tol, Math.max(Math.abs(x), Math.abs(y)));
    }
    case 'point': return nearVec(a as Vec3, b as Vec3, tol);
    case 'vector':
      if (match === 'direction' || match === 'parallel') return sameDirection(a as Vec3, b as Vec3, tol, match === 'parallel');
      return nearVec(a as Vec3, b as Vec3, tol);
    case 'line': return sameLine(a as Line<Vec3>, b as Line<Vec3>, tol);
    case 'ray': {
      const x = a as Line<Vec3>, y = b as Line<Vec3>;
      return nearVec(x.origin, y.origin, tol) && sameDirection(x.direction, y.direction, tol, false);
    }
    case 'segment': {
      const x = a as Line<Vec3>, y = b as Line<Vec3>;
      const xEnd = pointAt(x, 1), yEnd = pointAt(y, 1);
      return (nearVec(x.origin, y.origin, tol) && nearVec(xEnd, yEnd, tol)) || (nearVec(x.origin, yEnd, tol) && nearVec(xEnd, y.origin, tol));
    }
    case 'plane': return samePlane(a as Plane, b as Plane, tol);
    case 'sphere': {
      const x = a as Sphere, y = b as Sphere;
      return nearVec(x.center, y.center, tol) && near(x.radius, y.radius, tol, Math.max(x.radius, y.radius));
    }
    case 'polygon': return samePolygon(a as readonly Vec3[], b as readonly Vec3[], tol);
  }
}
