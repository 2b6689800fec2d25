/**
 * Convex polygons (SPEC topics 11 and 15). A polygon is its vertex list, counter-clockwise seen
 * from the tip of its normal; 2D polygons lie in z = 0 and are seen from +z.
 *
 * Sign convention: the plane normal is the sum of the fan cross products
 * `Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)` (twice the area vector). For a triangle this is exactly the notes'
 * `e(0) × e(1)`; for more vertices it does not fail when three consecutive vertices happen to be
 * collinear. Edge i's outward normal in the plane is `n(i) = e(i) × N`, `e(i) = p(i+1) − p(i)`.
 */
import type { Vec, Vec2, Vec3, Polygon, Built, Degenerate } from './types';
import { assertVec } from './validate';
import { isAtMost, isNegligible } from './tolerance';
import { cross, crossSafe, crossUnchecked, degenerate, dot, dotSafe, dotUnchecked, length, lengthUnchecked, vectorBetween } from './vectors';
import { powerOfTwoBelow } from './scale';

/** @internal Lifts a 2D point to z = 0; leaves 3D points alone. */
export function lift(p: Vec): Vec3 {
  return p.length === 2 ? [p[0], p[1], 0] : (p as unknown as Vec3);
}

/** @internal Validates a polygon's vertices: at least 3, all 2D or all 3D, finite. */
export function assertPolygon(fn: string, name: string, polygon: readonly Vec[]): void {
  if (!Array.isArray(polygon)) throw new TypeError(`${fn}: ${name} must be an array of vertices`);
  if (polygon.length === 0) throw new TypeError(`${fn}: ${name} has no vertices`);
  const dim = Array.isArray(polygon[0]) ? polygon[0].length : 0;
  if (dim !== 2 && dim !== 3) throw new TypeError(`${fn}: ${name}[0] must be a 2D or 3D point`);
  polygon.forEach((p, i) => assertVec(fn, `${name}[${i}]`, p, dim));
}

/** @internal The fan-sum normal of lifted vertices, plus the scale a non-degenerate one would have. */
export function polygonNormalUnchecked(pts: readonly Vec3[]): { normal: Vec3; scale: number } {
  const p0 = pts[0];
  let nx = 0, ny = 0, nz = 0, scale = 0;
  // Work relative to p0 (translation-invariant rounding). Far outside the ordinary range, rescale:
  // huge coordinates by an exact power of two before subtracting (so p − p0 cannot overflow), tiny
  // differences by a power of two after subtracting (so 1 / extent stays finite), then to about 1.
  let ext = 0;
  for (const p of pts) for (let j = 0; j < 3; j++) ext = Math.max(ext, Math.abs(p[j] - p0[j]));
  if (ext >= 1e-140 && ext <= 1e140) return fanNormalOrdinary(pts);
  const pre = ext > 1e140 ? 2 ** -600 : 1;
  const diff = (p: Vec3): Vec3 => [p[0] * pre - p0[0] * pre, p[1] * pre - p0[1] * pre, p[2] * pre - p0[2] * pre];
  let ext1 = 0;
  for (const p of pts) for (const x of diff(p)) ext1 = Math.max(ext1, Math.abs(x));
  const boost = ext1 > 0 && ext1 < 1e-140 ? 2 ** 600 : 1;
  const ext2 = ext1 * boost;
  // A power of two, like pre and boost: every factor is exact, so the rescaled differences are
  // those of the ordinary range times a power of two, and the normal's direction is the same
  // double at any scale.
  const post = ext2 > 1e140 || (ext2 > 0 && ext2 < 1e-140) ? 1 / powerOfTwoBelow(ext2) : 1;
  // (d · boost) · post, in that order: boost · post itself can overflow.
  const rel = (p: Vec3): Vec3 => {
    const d = diff(p);
    return [d[0] * boost * post, d[1] * boost * post, d[2] * boost * post];
  };
  for (let i = 1; i + 1 < pts.length; i++) {
    const a = rel(pts[i]);
    const b = rel(pts[i + 1]);
    const c = crossUnchecked(a, b);
    nx += c[0]; ny += c[1]; nz += c[2];
    scale += lengthUnchecked(a) * lengthUnchecked(b);
  }
  return { normal: [nx, ny, nz], scale };
}

/**
 * {@link polygonNormalUnchecked} when no rescaling is needed (every factor 1): the same sums on
 * plain numbers, without the per-vertex arrays (performance: the polyhedron kernels prepare
 * their faces with it on every call).
 */
function fanNormalOrdinary(pts: readonly Vec3[]): { normal: Vec3; scale: number } {
  const p0 = pts[0];
  let nx = 0, ny = 0, nz = 0, scale = 0;
  let ax = pts[1][0] - p0[0], ay = pts[1][1] - p0[1], az = pts[1][2] - p0[2];
  let la = plainLength(ax, ay, az);
  for (let i = 2; i < pts.length; i++) {
    const bx = pts[i][0] - p0[0], by = pts[i][1] - p0[1], bz = pts[i][2] - p0[2];
    // crossUnchecked's components, `+ 0` included.
    nx += ay * bz - az * by + 0; ny += az * bx - ax * bz + 0; nz += ax * by - ay * bx + 0;
    const lb = plainLength(bx, by, bz);
    scale += la * lb;
    ax = bx; ay = by; az = bz; la = lb;
  }
  return { normal: [nx, ny, nz], scale };
}

/** lengthUnchecked of (x, y, z): the same double, without an array in its ordinary range. */
function plainLength(x: number, y: number, z: number): number {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  return m === 0 ? 0 : m >= 1e-150 && m <= 1e150 ? Math.sqrt(x * x + y * y + z * z) : lengthUnchecked([x, y, z]);
}

/**
 * The normal of a planar polygon, counter-clockwise vertices seen from its tip (SPEC topic 15):
 * `N = Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)`, which equals `e(0) × e(1)` for a triangle and has length twice
 * the area. Fewer than 3 vertices: `reason: 'too-few-vertices'`; all on one line (zero area):
 * `reason: 'collinear'`. Always 3D (a 2D polygon's normal is `<0, 0, 2·area>`).
 */
export function polygonNormal(polygon: Polygon<Vec>): Built<Vec3, 'too-few-vertices' | 'collinear'> {
  assertPolygon('polygonNormal', 'polygon', polygon);
  if (polygon.length < 3) return degenerate('too-few-vertices', 'a polygon needs at least 3 vertices');
  const { normal, scale } = polygonNormalUnchecked(polygon.map(lift));
  if (scale === 0 || isNegligible(lengthUnchecked(normal), scale)) {
    return degenerate('collinear', 'the polygon has no area: its vertices lie on one line (or its parts cancel out)');
  }
  return { kind: 'ok', value: normal };
}

/**
 * Each edge's outward normal in the polygon's plane (SPEC topic 11): `n(i) = (p(i+1) − p(i)) × N`
 * for counter-clockwise vertices, N the polygon normal. Not normalized. For a 2D polygon the
 * normals are 2D. Degenerate polygons as in {@link polygonNormal}.
 */
export function edgeOutwardNormals<V extends Vec>(polygon: Polygon<V>): Built<V[], 'too-few-vertices' | 'collinear'> {
  // Validated here, not only inside polygonNormal, so misuse names this function.
  assertPolygon('edgeOutwardNormals', 'polygon', polygon);
  const n = polygonNormal(polygon);
  if (n.kind !== 'ok') return n;
  const pts = polygon.map(lift);
  const normals = pts.map((p, i) => {
    const q = pts[(i + 1) % pts.length];
    const e: Vec3 = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    // crossSafe, because the plain cross product is NaN when e × N overflows.
    const m = crossSafe(e, n.value);
    return (polygon[0].length === 2 ? [m[0], m[1]] : m) as unknown as V;
  });
  return { kind: 'ok', value: normals };
}

/** One half-plane test of {@link pointInConvexPolygon}: edge i passes when `n(i) • p ≤ n(i) • p(i)`. */
export interface HalfSpaceTest {
  readonly index: number;
  /** The outward normal n(i). */
  readonly normal: Vec3;
  /** `n(i) • p`. */
  readonly value: number;
  /** `n(i) • p(i)`. */
  readonly limit: number;
  readonly passes: boolean;
}

/** Inside or outside, with every edge's (or face's) test, or why the shape is degenerate. */
export type Containment<R extends string = 'too-few-vertices' | 'collinear'> =
  | { readonly kind: 'inside' | 'outside'; readonly tests: readonly HalfSpaceTest[] }
  | Degenerate<R>;

/**
 * Whether p lies inside a convex polygon (SPEC topic 15): inside iff `n(i) • p ≤ n(i) • p(i)` for
 * every edge i, `n(i) = e(i) × N`. Points on an edge count as inside (≤, up to the tolerance
 * relative to `|n(i)|` times the coordinates' size). A 3D point off the polygon's plane is judged
 * by its projection onto the plane (the test is a prism). Degenerate polygons as in
 * {@link polygonNormal}.
 */
export function pointInConvexPolygon(p: Vec, polygon: Polygon<Vec>): Containment {
  assertPolygon('pointInConvexPolygon', 'polygon', polygon);
  assertVec('pointInConvexPolygon', 'p', p, polygon[0].length);
  const n = polygonNormal(polygon);
  if (n.kind !== 'ok') return n;
  const pts = polygon.map(lift);
  const q = lift(p);
  const nUnit = unitOrZero(n.value);
  const tests = pts.map((pi, index) => {
    const pj = pts[(index + 1) % pts.length];
    const e: Vec3 = [pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]];
    // The decision uses the unit direction ê × N̂, which neither overflows nor underflows
    // (e × N itself is of the order |e|³ and leaves the floating-point range for polygons
    // about 1e77 or 1e-77 across). A zero-length edge (repeated vertex) constrains nothing.
    const unit = unitOrZero(crossUnchecked(unitOrZero(e), nUnit));
    // The reported n(i) is e(i) × N as in the notes; only if that overflows (a polygon beyond
    // ~1e100 across) is it reported as the unit outward normal, so value and limit stay numbers.
    const raw = crossSafe(e, n.value);
    const normal = raw.every(Number.isFinite) ? raw : unit;
    return halfSpaceTest(index, normal, q, pi, unit);
  });
  return { kind: tests.every((t) => t.passes) ? 'inside' : 'outside', tests };
}

/** @internal `v / |v|`, or the zero vector for a zero v. */
function unitOrZero(v: Vec3): Vec3 {
  const l = lengthUnchecked(v);
  return l === 0 ? [0, 0, 0] : [v[0] / l, v[1] / l, v[2] / l];
}

/**
 * @internal The test `normal • p ≤ normal • onPlane`, decided as `n̂ • (p − onPlane) ≤ 0` up to
 * the tolerance relative to `|p| + |onPlane|`, n̂ the unit normal (`unit`, or normal / |normal|).
 *
 * The unit form is used because the same test in raw units,
 * `normal • (p − onPlane) ≤ tol · |normal| (|p| + |onPlane|)`, leaves the floating-point range.
 * Its side value is of the order size³ for a polygon (size² for a polyhedron face normal times
 * size), so for small shapes it underflows to 0 and every point passes (a square 1e-90 across, a
 * cube 1e-110 across "contains" everything), and for large ones the tolerance overflows to
 * Infinity and again every point passes (square 1e90, cube 1e110), or the side becomes NaN and
 * inside points fail (square 1e130). The unit form is the same inequality divided by
 * |normal| > 0, and stays in range. `value` and `limit` are still `n • p` and
 * `n • p(i)` with the given normal (overflow-safe: ±Infinity, never NaN, when not representable).
 */
export function halfSpaceTest(index: number, normal: Vec3, p: Vec3, onPlane: Vec3, unit: Vec3 = unitOrZero(normal)): HalfSpaceTest {
  const rel: Vec3 = [p[0] - onPlane[0], p[1] - onPlane[1], p[2] - onPlane[2]];
  const side = dotUnchecked(unit, rel);
  const scale = lengthUnchecked(p) + lengthUnchecked(onPlane);
  return {
    index,
    normal,
    value: dotSafe(normal, p),
    limit: dotSafe(normal, onPlane),
    passes: isAtMost(side, 0, scale),
  };
}

/** {@link pointInConvexPolygonNotes}'s answer: the notes' normal N, every edge's n(i), and the tests. */
export interface NotesContainment {
  /** `N = e(0) × e(1)`. */
  readonly N: Built<Vec3, 'too-few-vertices' | 'collinear'>;
  /** `n(i) = e(i) × N`, in the polygon's plane (2D). */
  readonly n: Built<Vec2[], 'too-few-vertices' | 'collinear'>;
  readonly test: Containment;
}

/** Why e(0) × e(1) vanishes: a zero edge, or p(0), p(1), p(2) on one line (named P0, P1, P2 as in the notes). */
function notesNormalProblem(P: readonly Vec2[]): string {
  if (length(vectorBetween(P[0], P[1])) === 0) return 'P0 and P1 coincide, so e(0) = 0';
  if (length(vectorBetween(P[1], P[2])) === 0) return 'P1 and P2 coincide, so e(1) = 0';
  return 'P0, P1 and P2 lie on one line, so e(0) and e(1) are parallel';
}

/**
 * The notes' own point-in-polygon test of a 2D polygon (SPEC topic 15), their normal and all:
 * `N = e(0) × e(1)`, `n(i) = e(i) × N`, p inside iff `n(i) • p ≤ n(i) • p(i)` for every edge,
 * each comparison up to the tolerance relative to `|n(i)| (|p| + |p(i)|)`. Unlike
 * {@link pointInConvexPolygon} (the fan-sum normal, decided with unit normals) it fails when the
 * first two edges are parallel (`reason: 'collinear'`), and a reflex corner at p(1) turns N
 * against the vertex order and so every n(i) inward — both what the notes' formula does.
 */
export function pointInConvexPolygonNotes(p: Vec2, polygon: Polygon<Vec2>): NotesContainment {
  assertPolygon('pointInConvexPolygonNotes', 'polygon', polygon);
  if (polygon[0].length !== 2) throw new TypeError('pointInConvexPolygonNotes: polygon must hold 2D points (the notes test a polygon in the plane)');
  assertVec('pointInConvexPolygonNotes', 'p', p, 2);
  if (polygon.length < 3) {
    const none = degenerate('too-few-vertices', 'a polygon needs at least 3 vertices');
    return { N: none, n: none, test: none };
  }
  const P = polygon;
  const e = P.map((q, i) => lift(vectorBetween(q, P[(i + 1) % P.length])));
  const N = cross(e[0], e[1]);
  if (isNegligible(length(N), length(e[0]) * length(e[1])) || length(N) === 0) {
    const none = degenerate('collinear', `${notesNormalProblem(P)}, and the notes' normal N = e(0) × e(1) is the zero vector`);
    return { N: none, n: none, test: none };
  }
  const normals = e.map((ei) => cross(ei, N));
  const tests: HalfSpaceTest[] = normals.map((normal, index) => {
    const value = dot(normal, lift(p));
    const limit = dot(normal, lift(P[index]));
    const size = length(normal) * (length(p) + length(P[index]));
    return { index, normal, value, limit, passes: isAtMost(value, limit, size) };
  });
  return {
    N: { kind: 'ok', value: N },
    n: { kind: 'ok', value: normals.map((m): Vec2 => [m[0], m[1]]) },
    test: { kind: tests.every((t) => t.passes) ? 'inside' : 'outside', tests },
  };
}
