/**
 * Distances from a point to a line and to a plane (SPEC topics 13 and 14). Sign convention for
 * planes: the signed distance is positive on the side the normal points to.
 */
import type { Line, Plane, Vec, Vec3, Built } from './types';
import { assertLine, assertPlane, assertVec, assertVec3 } from './validate';
import { crossUnchecked, degenerate, dotUnchecked, lengthUnchecked, inSafeRange } from './vectors';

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
  assertLine('closestPointOnLine', 'line', line, p.length);
  const v = line.direction;
  const lv = lengthUnchecked(v);
  if (lv === 0) return degenerate('zero-vector', 'the line direction v is the zero vector');
  const w = p.map((x, i) => x - line.origin[i]);
  // The notes' `(w • v) / |v|²` is used whenever |v| and |w| are in range, because the form
  // through the unit vector u, `(w • u) / |v|`, is not the notes' formula and is not exact on small
  // integers (p = <1, 0, 0>, v = <1, 1, 0> gives t = 0.49999999999999994 instead of 1/2). The
  // unit-vector form is taken only near overflow or underflow.
  const lw = lengthUnchecked(w);
  const u = v.map((x) => x / lv);
  const t = inSafeRange(lv) && inSafeRange(lw) ? dotUnchecked(w, v) / dotUnchecked(v, v) : dotUnchecked(w, u) / lv;
  let point = line.origin.map((x, i) => x + t * v[i]);
  // For a very short v, t (≈ |w| / |v|) overflows and `origin + t v` is NaN (∞ · 0), though
  // the foot of the perpendicular is representable: then it is `origin + (w • u) u`.
  if (!point.every(Number.isFinite)) {
    const k = dotUnchecked(w, u);
    point = line.origin.map((x, i) => x + k * u[i]);
  }
  return { kind: 'ok', value: { point: point as unknown as V, t } };
}

/**
 * The distance from p to the line `x = p1 + t v` (SPEC topic 13): `|v × w| / |v|` with
 * `w = p − p1` (the parallelogram's area over its base). In 2D the cross product is the
 * determinant `v₁w₂ − v₂w₁`; in other dimensions the length of w's rejection from v. A zero
 * direction is no line: `reason: 'zero-vector'`.
 */
export function distancePointLine(p: Vec, line: Line<Vec>): Built<number, 'zero-vector'> {
  assertVec('distancePointLine', 'p', p);
  assertLine('distancePointLine', 'line', line, p.length);
  const v = line.direction;
  const lv = lengthUnchecked(v);
  if (lv === 0) return degenerate('zero-vector', 'the line direction v is the zero vector, so there is no line');
  const w = p.map((x, i) => x - line.origin[i]);
  // The notes' `|v × w| / |v|` whenever |v| and |w| are in range (it is exact on small
  // integers: p = <0, 0, 2>, v = <1, 1, 0> gives 2, where the unit-vector form gives
  // 1.9999999999999998); through the unit vector u only near overflow or underflow.
  if (inSafeRange(lv) && inSafeRange(lengthUnchecked(w))) {
    if (p.length === 3) return { kind: 'ok', value: lengthUnchecked(crossUnchecked(v, w)) / lv };
    if (p.length === 2) return { kind: 'ok', value: Math.abs(v[0] * w[1] - v[1] * w[0]) / lv };
  }
  const u = v.map((x) => x / lv);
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
  assertPlane('signedDistancePointPlane', 'plane', plane);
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
  assertPlane('distancePointPlane', 'plane', plane);
  const s = signedDistancePointPlane(p, plane);
  return s.kind === 'ok' ? { kind: 'ok', value: Math.abs(s.value) } : s;
}

/** The point of the plane nearest p: `p − signedDistance · N / |N|`. */
export function closestPointOnPlane(p: Vec3, plane: Plane): Built<Vec3, 'zero-vector'> {
  // Validated here, not only inside signedDistancePointPlane, so misuse names this function.
  assertVec3('closestPointOnPlane', 'p', p);
  assertPlane('closestPointOnPlane', 'plane', plane);
  const s = signedDistancePointPlane(p, plane);
  if (s.kind !== 'ok') return s;
  const ln = lengthUnchecked(plane.normal);
  const plain = p.map((x, i) => x - (s.value * plane.normal[i]) / ln);
  if (plain.every(Number.isFinite)) return { kind: 'ok', value: plain as unknown as Vec3 };
  // `s · N` overflows (to −Infinity components, or NaN) for long normals although the foot is
  // representable: then go through the unit normal, and keep p's coordinate where N has none.
  return {
    kind: 'ok',
    value: p.map((x, i) => (plane.normal[i] === 0 ? x : x - s.value * (plane.normal[i] / ln))) as unknown as Vec3,
  };
}
