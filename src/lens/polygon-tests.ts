/**
 * The notes' half-plane tests of a convex polygon (SPEC topic 15) in a chosen float format, and
 * how they compare with the exact signs: shared by the ray-polygon and point-in-polygon lenses.
 * `N = Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)` (the demos' fan sum, = e(0) × e(1) for a triangle),
 * `n(i) = e(i) × N`, and edge i passes when `n(i) • p ≤ n(i) • p(i)`.
 */
import type { Vec3 } from '../core/types';
import { RELATIVE_TOLERANCE } from '../core/tolerance';
import { qToDouble, type ExactHalfSpaceTest } from '../core/exact';
import type { HalfSpaceTest } from '../core/polygons';
import { cross3, dot3, sign, sub3, type Arith } from './arith';
import type { LensEdge } from './types';

/** One edge's test in floats: `value = n(i) • p`, `limit = n(i) • p(i)`. */
export interface FloatEdgeTest {
  readonly value: number;
  readonly limit: number;
  /** The sign of value − limit (exact for the two doubles: 1 outside, 0 on, −1 inside). */
  readonly sign: -1 | 0 | 1;
  readonly passes: boolean;
}

/** The fan-sum normal of (already loaded) vertices, in the format of `ar`. */
export function fanNormal(ar: Arith, pts: readonly Vec3[]): Vec3 {
  const r = ar.round;
  let n: Vec3 = [0, 0, 0];
  for (let i = 1; i + 1 < pts.length; i++) {
    const c = cross3(ar, sub3(ar, pts[i], pts[0]), sub3(ar, pts[i + 1], pts[0]));
    n = [r(n[0] + c[0]), r(n[1] + c[1]), r(n[2] + c[2])];
  }
  return n;
}

/** The notes' normal N = e(0) × e(1), e(i) = p(i+1) − p(i), of (already loaded) vertices, in the format of `ar`. */
export function firstEdgesNormal(ar: Arith, pts: readonly Vec3[]): Vec3 {
  return cross3(ar, sub3(ar, pts[1], pts[0]), sub3(ar, pts[2], pts[1]));
}

/** The notes' tests of the point p against (loaded) vertices with normal N, in the format of `ar`. */
export function floatEdgeTests(ar: Arith, p: Vec3, pts: readonly Vec3[], N: Vec3): FloatEdgeTest[] {
  return pts.map((pi, i) => {
    const n = cross3(ar, sub3(ar, pts[(i + 1) % pts.length], pi), N);
    const value = dot3(ar, n, p);
    const limit = dot3(ar, n, pi);
    return { value, limit, sign: sign(value - limit), passes: value <= limit };
  });
}

/** The lens's edge table: each method's sign of `n(i) • p − n(i) • p(i)`. */
export function edgeTable(exact: readonly ExactHalfSpaceTest[], f64: readonly FloatEdgeTest[], f32: readonly FloatEdgeTest[], core: readonly HalfSpaceTest[]): LensEdge[] {
  return exact.map((e, i) => ({
    index: i,
    exactSign: e.sign,
    textbookSign: f64[i].sign,
    float32Sign: f32[i].sign,
    stablePasses: core[i].passes,
    exactSide: qToDouble(e.side),
    textbookSide: f64[i].value - f64[i].limit,
  }));
}

/** The first edge whose float decision differs from the exact one, or −1. */
export function firstWrongEdge(exact: readonly ExactHalfSpaceTest[], passes: readonly boolean[]): number {
  return exact.findIndex((e, i) => e.passes !== passes[i]);
}

/**
 * True when the core's tolerance (1e-12 relative) explains its decision on edge i: the exact
 * distance from the edge's line, `side / |n(i)|`, is within `1e-12 (|p| + |p(i)|)`.
 */
export function withinEdgeTolerance(e: ExactHalfSpaceTest, p: Vec3, pi: Vec3): boolean {
  const n = e.normal.map(qToDouble);
  const len = Math.hypot(n[0], n[1], n[2]);
  if (len === 0) return false;
  return Math.abs(qToDouble(e.side) / len) <= RELATIVE_TOLERANCE * (Math.hypot(...p) + Math.hypot(...pi));
}

/** "edge 2's test n(2) • P ≤ n(2) • p(2)" for messages. */
export function edgeName(i: number, point: string): string {
  return `edge ${i}'s test n(${i}) • ${point} ≤ n(${i}) • p(${i})`;
}
