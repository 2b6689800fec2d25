/**
 * Distances from a point to a line and to a plane (SPEC topics 13 and 14). Sign convention for
 * planes: the signed distance is positive on the side the normal points to.
 */
import type { Line, Plane, Vec, Vec3, Built } from './types';
import { assertVec, assertVec3, assertFinite } from './validate';
import { crossUnchecked, degenerate, dotUnchecked, lengthUnchecked } from './vectors';

function assertLine(fn: string, line: Line<Vec>, dim: number): void {
  assertVec(fn, 'line.origin', line?.origin, dim);
  assertVec(fn, 'line.direction', line.direction, dim);
}

function assertPlane(fn: string, plane: Plane): void {
  assertVec3(fn, 'plane.normal', plane?.normal);
  assertFinite(fn, 'plane.d', plane.d);
}

/** The point of a line nearest p, and its parameter t. */
export interface ClosestPoint<V extends Vec = Vec> {
  readonly point: V;
  readonly t: number;
}

/**
 * The foot of the perpendicular from p to the line `p1 + t v`: `t = (w • v) / |v|²` with
 * `w = p − p1` (any dimension). A zero direction is no line: `reason: 'zero-vector'`.
 */
export function closestPointOnLine<V extends Vec>(p: V, line: Line<V>): Built<ClosestPoint<V>, 'zero-vector'> {
  assertVec('closestPointOnLine', 'p', p);
  assertLine('closestPointOnLine', line, p.length);
  const v = line.direction;
  const lv = lengthUnchecked(v);
  if (lv === 0) return degenerate('zero-vector', 'the line direction v is the zero vector');
  const u = v.map((x) => x / lv);
  const w = p.map((x, i) => x - line.origin[i]);
  const t = dotUnchecked(w, u) / lv;
  const point = line.origin.map((x, i) => x + t * v[i]) as unknown as V;
  return { kind: 'ok', value: { point, t } };
}

/**
 * The distance from p to the line `x = p1 + t v` (SPEC topic 13): `|v × w| / |v|` with
 * `w = p − p1` (the parallelogram's area over its base). In 2D the cross product is the
 * determinant `v₁w₂ − v₂w₁`; in other dimensions the length of w's rejection from v. A zero
 * direction is no line: `reason: 'zero-vector'`.
 */
export function distancePointLine(p: Vec, line: Line<Vec>): Built<number, 'zero-vector'> {
  assertVec('distancePointLine', 'p', p);
  assertLine('distancePointLine', line, p.length);
  const v = line.direction;
  const lv = lengthUnchecked(v);
  if (lv === 0) return degenerate('zero-vector', 'the line direction v is the zero vector, so there is no line');
  const u = v.map((x) => x / lv);
  const w = p.map((x, i) => x - line.origin[i]);
  let d: number;
  if (p.length === 3) d = lengthUnchecked(crossUnchecked(u, w));
  else if (p.length === 2) d = Math.abs(u[0] * w[1] - u[1] * w[0]);
  else {
    const k = dotUnchecked(w, u);
    d = lengthUnchecked(w.map((x, i) => x - k * u[i]));
  }
  return { kind: 'ok', value: d };
}

/**
 * The signed distance from p to the plane `N • P = d` (SPEC topic 14):
 * `(N • p − d) / |N|`, positive on the side N points to. A zero normal is no plane:
 * `reason: 'zero-vector'`.
 */
export function signedDistancePointPlane(p: Vec3, plane: Plane): Built<number, 'zero-vector'> {
  assertVec3('signedDistancePointPlane', 'p', p);
  assertPlane('signedDistancePointPlane', plane);
  const ln = lengthUnchecked(plane.normal);
  if (ln === 0) return degenerate('zero-vector', 'the plane normal N is the zero vector, so there is no plane');
  // The notes' formula, exact for small integers; through the unit normal if it overflows.
  const direct = (dotUnchecked(plane.normal, p) - plane.d) / ln;
  if (Number.isFinite(direct)) return { kind: 'ok', value: direct };
  const n = plane.normal.map((x) => x / ln);
  return { kind: 'ok', value: dotUnchecked(n, p) - plane.d / ln };
}

/**
 * The distance from p to the plane `Ax + By + Cz = D` (SPEC topic 14):
 * `|A p₁ + B p₂ + C p₃ − D| / sqrt(A² + B² + C²)`.
 */
export function distancePointPlane(p: Vec3, plane: Plane): Built<number, 'zero-vector'> {
  assertVec3('distancePointPlane', 'p', p);
  assertPlane('distancePointPlane', plane);
  const s = signedDistancePointPlane(p, plane);
  return s.kind === 'ok' ? { kind: 'ok', value: Math.abs(s.value) } : s;
}

/** The point of the plane nearest p: `p − signedDistance · N / |N|`. */
export function closestPointOnPlane(p: Vec3, plane: Plane): Built<Vec3, 'zero-vector'> {
  const s = signedDistancePointPlane(p, plane);
  if (s.kind !== 'ok') return s;
  const ln = lengthUnchecked(plane.normal);
  return { kind: 'ok', value: p.map((x, i) => x - (s.value * plane.normal[i]) / ln) as unknown as Vec3 };
}
