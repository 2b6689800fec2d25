/**
 * Exact point-in-convex-polygon half-space signs (SPEC topic 15) and ray–polygon intersection
 * (SPEC topic 22) for double inputs, with the core's conventions (src/core/polygons.ts):
 * the plane normal is the fan sum `N = Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)` (= e(0) × e(1) for a triangle),
 * edge i's outward normal is `n(i) = e(i) × N` with `e(i) = p(i+1) − p(i)`, and p is inside iff
 * `n(i) • p ≤ n(i) • p(i)` for every edge — here decided as the exact sign of
 * `n(i) • (p − p(i))`, with no tolerance (the core's has one: 1e-12 relative). Points exactly on
 * an edge count as inside. 2D polygons lie in z = 0.
 */
import type { Degenerate, Miss, Polygon, Ray, Vec, Vec3 } from '../types';
import { assertLine, assertVec } from '../validate';
import { qCompare, qDiv, qNeg, qSign, Q_ONE, Q_ZERO, type Rational } from './rational';
import { exactRayPlane, type ExactRayPlaneResult } from './ray-plane';
import { qCross, qDot, qPointAt, qVAdd, qVec3, qVIsZero, qVSub, type QVec3 } from './vec';

/** One edge's test: `side = n(i) • (p − p(i))`, exactly; it passes when side ≤ 0. */
export interface ExactHalfSpaceTest {
  readonly index: number;
  /** `n(i) = e(i) × N`, exactly. */
  readonly normal: QVec3;
  /** `n(i) • (p − p(i)) = n(i) • p − n(i) • p(i)`, exactly. */
  readonly side: Rational;
  /** The sign of side: 1 outside edge i's line, 0 on it, −1 inside. */
  readonly sign: -1 | 0 | 1;
  readonly passes: boolean;
}

/** Inside or outside, with each edge's exact test; `onBoundary` when inside with some side exactly 0. */
export type ExactContainment =
  | {
      readonly kind: 'inside' | 'outside';
      /** The fan-sum plane normal N, exactly. */
      readonly normal: QVec3;
      readonly tests: readonly ExactHalfSpaceTest[];
      readonly onBoundary: boolean;
    }
  | Degenerate<'too-few-vertices' | 'collinear'>;

function assertPolygon(fn: string, polygon: Polygon<Vec>): void {
  if (!Array.isArray(polygon) || polygon.length === 0) throw new TypeError(`${fn}: polygon must be a non-empty array of vertices`);
  const dim = Array.isArray(polygon[0]) ? polygon[0].length : 0;
  if (dim !== 2 && dim !== 3) throw new TypeError(`${fn}: polygon[0] must be a 2D or 3D point`);
  polygon.forEach((p, i) => assertVec(fn, `polygon[${i}]`, p, dim));
}

/** The fan-sum normal `N = Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)` of exact vertices (twice the area vector). */
export function exactFanNormal(pts: readonly QVec3[]): QVec3 {
  let n: QVec3 = [Q_ZERO, Q_ZERO, Q_ZERO];
  for (let i = 1; i + 1 < pts.length; i++) n = qVAdd(n, qCross(qVSub(pts[i], pts[0]), qVSub(pts[i + 1], pts[0])));
  return n;
}

/** The half-space tests of an exact point against exact vertices with normal N (all edges). */
function halfSpaceTests(q: QVec3, pts: readonly QVec3[], N: QVec3): ExactHalfSpaceTest[] {
  return pts.map((pi, index) => {
    const normal = qCross(qVSub(pts[(index + 1) % pts.length], pi), N);
    const side = qDot(normal, qVSub(q, pi));
    const sign = qSign(side);
    return { index, normal, side, sign, passes: sign <= 0 };
  });
}

/**
 * Which polygon normal N the half-space tests use: `'fan'`, the fan sum over every vertex
 * (Newell's normal, the core's), or `'first-edges'`, the notes' N = e(0) × e(1) with
 * e(i) = p(i+1) − p(i). For a convex counter-clockwise polygon both point the same way, so the
 * signs agree; the test values differ by a positive factor.
 */
export type ExactNormalRule = 'fan' | 'first-edges';

function containment(q: QVec3, pts: readonly QVec3[], fn: string, rule: ExactNormalRule = 'fan'): ExactContainment {
  if (pts.length < 3) return { kind: 'degenerate', reason: 'too-few-vertices', message: 'a polygon needs at least 3 vertices' };
  const normal = rule === 'fan' ? exactFanNormal(pts) : qCross(qVSub(pts[1], pts[0]), qVSub(pts[2], pts[1]));
  if (qVIsZero(normal)) return { kind: 'degenerate', reason: 'collinear', message: `${fn}: the polygon has no area: N = 0 exactly (its vertices lie on one line)` };
  const tests = halfSpaceTests(q, pts, normal);
  const inside = tests.every((t) => t.passes);
  return { kind: inside ? 'inside' : 'outside', normal, tests, onBoundary: inside && tests.some((t) => t.sign === 0) };
}

/**
 * The exact half-space signs of p against a convex polygon (SPEC topic 15): for each edge, the
 * sign of `n(i) • (p − p(i))` with `n(i) = e(i) × N` (see the module comment). A 3D point off the
 * polygon's plane is judged by its projection (the prism test, as in the core). `normal` picks N
 * (see {@link ExactNormalRule}; default the fan sum). Degenerate: fewer than 3 vertices, or N = 0 exactly.
 */
export function exactHalfSpaceSigns(p: Vec, polygon: Polygon<Vec>, options: { readonly normal?: ExactNormalRule } = {}): ExactContainment {
  assertPolygon('exactHalfSpaceSigns', polygon);
  assertVec('exactHalfSpaceSigns', 'p', p, polygon[0].length);
  return containment(qVec3(p), polygon.map((v) => qVec3(v)), 'exactHalfSpaceSigns', options.normal ?? 'fan');
}

/** The ray–polygon result, exactly: a hit (t, point, the point's tests) or a miss with the plane step. */
export type ExactRayPolygonResult =
  | { readonly kind: 'hit'; readonly t: Rational; readonly point: QVec3; readonly inPlane: boolean; readonly plane: ExactRayPlaneResult; readonly tests: ExactContainment | null }
  | (Miss<'parallel' | 'in-plane' | 'behind-origin' | 'outside' | 'degenerate'> & { readonly plane: ExactRayPlaneResult | null; readonly tests: ExactContainment | null });

/**
 * Ray–convex polygon intersection, exactly (SPEC topic 22): the ray against the polygon's plane
 * (through p₀ with the fan-sum normal, topic 21), then the exact half-space signs of the point
 * (topic 15). A ray lying in the plane (exactly) is intersected with each edge (topic 23): the
 * smallest t ≥ 0 whose point lies on an edge (t = 0 when P0 is inside), unless `reportInPlane`.
 * Misses as in the core's intersectRayPolygon.
 */
export function exactRayPolygon(ray: Ray, polygon: Polygon<Vec3>, options: { readonly reportInPlane?: boolean } = {}): ExactRayPolygonResult {
  const fn = 'exactRayPolygon';
  assertLine(fn, 'ray', ray);
  assertPolygon(fn, polygon);
  const pts = polygon.map((v) => qVec3(v));
  if (pts.length < 3) return { kind: 'miss', reason: 'degenerate', message: 'a polygon needs at least 3 vertices', plane: null, tests: null };
  const N = exactFanNormal(pts);
  if (qVIsZero(N)) return { kind: 'miss', reason: 'degenerate', message: 'the polygon has no area: N = 0 exactly', plane: null, tests: null };
  const plane = exactRayPlane(ray, { normal: N, d: qDot(N, pts[0]) });
  if (plane.kind === 'hit') {
    const tests = containment(plane.point, pts, fn);
    if (tests.kind === 'inside') return { kind: 'hit', t: plane.t, point: plane.point, inPlane: false, plane, tests };
    return { kind: 'miss', reason: 'outside', message: "the ray meets the polygon's plane outside the polygon (exactly)", plane, tests };
  }
  if (plane.reason === 'behind-origin') return { kind: 'miss', reason: 'behind-origin', message: "the polygon's plane is behind the ray origin (t < 0 exactly)", plane, tests: null };
  if (plane.reason !== 'in-plane' || options.reportInPlane) return { kind: 'miss', reason: plane.reason, message: plane.message, plane, tests: null };
  return inPlane(ray, pts, N, plane);
}

/** The first point of the polygon along a ray lying (exactly) in its plane. */
function inPlane(ray: Ray, pts: readonly QVec3[], N: QVec3, plane: ExactRayPlaneResult): ExactRayPolygonResult {
  const o = qVec3(ray.origin);
  const v = qVec3(ray.direction);
  const start = containment(o, pts, 'exactRayPolygon');
  if (start.kind === 'inside') return { kind: 'hit', t: Q_ZERO, point: o, inPlane: true, plane, tests: start };
  let best: Rational | null = null;
  for (let i = 0; i < pts.length; i++) {
    const a = pts[i];
    const e = qVSub(pts[(i + 1) % pts.length], a);
    // Topic 23 in the plane: ne ⟂ e and nv ⟂ v, both in the plane; P0 + t v = a + u e.
    const ne = qCross(e, N);
    const nv = qCross(v, N);
    const denT = qDot(ne, v);
    const denU = qDot(nv, e);
    if (qSign(denT) === 0 || qSign(denU) === 0) continue; // parallel to this edge: its ends are met on the neighbours
    const w = qVSub(a, o);
    const t = qDiv(qDot(ne, w), denT);
    const u = qDiv(qNeg(qDot(nv, w)), denU);
    if (qSign(t) >= 0 && qSign(u) >= 0 && qCompare(u, Q_ONE) <= 0 && (best === null || qCompare(t, best) < 0)) best = t;
  }
  if (best === null) return { kind: 'miss', reason: 'outside', message: "the ray runs in the polygon's plane but never crosses the polygon (exactly)", plane, tests: start };
  const point = qPointAt(o, v, best);
  return { kind: 'hit', t: best, point, inPlane: true, plane, tests: containment(point, pts, 'exactRayPolygon') };
}
