/**
 * Two lines in a plane (SPEC topic 23): `P = P0 + t v0` and `P = P1 + s v1`, with different
 * parameters. `N = v0 × v1`, `n1 = v1 × N` (normal to v1, in the plane):
 * `t = (n1 • P1 − n1 • P0) / (n1 • v0)`; likewise `n0 = v0 × N`, `s = (n0 • P0 − n0 • P1) / (n0 • v1)`.
 */
import type { Line, Miss, Vec, Vec3 } from '../types';
import { assertVec } from '../validate';
import { isNegligible } from '../tolerance';
import { crossUnchecked, dotUnchecked, lengthUnchecked } from '../vectors';
import { lift } from '../polygons';
import { isFinitePoint, miss, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE } from './results';

/** Where two lines meet: t on the first, s on the second, and the point. */
export interface LinesHit<V extends Vec = Vec> {
  readonly kind: 'hit';
  readonly t: number;
  readonly s: number;
  readonly point: V;
}

export type LinesMiss =
  | Miss<'parallel' | 'coincident' | 'degenerate'>
  | (Miss<'skew'> & { readonly distance: number })
  | (Miss<'behind-origin'> & { readonly t: number; readonly s: number });

export type LinesResult<V extends Vec = Vec> = LinesHit<V> | LinesMiss;

/** Which of the two are rays (`t ≥ 0` / `s ≥ 0`) rather than lines. */
export interface LinesOptions {
  readonly firstIsRay?: boolean;
  readonly secondIsRay?: boolean;
}

/**
 * The intersection of two lines or rays in 2D or 3D (SPEC topic 23). Misses: `'parallel'`
 * (`N = v0 × v1 = 0`, distinct lines), `'coincident'` (the same line: every point is common),
 * `'skew'` (3D lines that are not coplanar, with their distance), `'behind-origin'` (the crossing
 * has t < 0 on a ray, or s < 0 on a second ray), `'degenerate'` (a zero direction).
 * 2D lines are read in z = 0; the point has the input's dimension.
 */
export function intersectLines<V extends Vec>(first: Line<V>, second: Line<V>, options: LinesOptions = {}): LinesResult<V> {
  const fn = 'intersectLines';
  assertVec(fn, 'first.origin', first?.origin);
  const dim = first.origin.length;
  if (dim !== 2 && dim !== 3) throw new TypeError(`${fn}: lines must be 2D or 3D, got ${dim} components`);
  assertVec(fn, 'first.direction', first.direction, dim);
  assertVec(fn, 'second.origin', second?.origin, dim);
  assertVec(fn, 'second.direction', second.direction, dim);
  const p0 = lift(first.origin), v0 = lift(first.direction);
  const p1 = lift(second.origin), v1 = lift(second.direction);
  const l0 = lengthUnchecked(v0), l1 = lengthUnchecked(v1);
  if (l0 === 0 || l1 === 0) return miss('degenerate', `the direction ${l0 === 0 ? 'v0' : 'v1'} is the zero vector, so it is no line`);
  // Unit directions: t and s are rescaled by |v0|, |v1| at the end (t does not depend on |v|).
  const u0: Vec3 = [v0[0] / l0, v0[1] / l0, v0[2] / l0];
  const u1: Vec3 = [v1[0] / l1, v1[1] / l1, v1[2] / l1];
  const w: Vec3 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
  const lw = lengthUnchecked(w);
  const n = crossUnchecked(u0, u1);
  const ln = lengthUnchecked(n);
  if (isNegligible(ln, 1)) {
    const off = lengthUnchecked(crossUnchecked(u0, w));
    if (isNegligible(off, lw + lengthUnchecked(p0) + lengthUnchecked(p1))) {
      return miss('coincident', 'the two lines are the same line: every point is common');
    }
    return miss('parallel', 'the lines are parallel (N = v0 × v1 = 0) and distinct: they never meet');
  }
  const un: Vec3 = [n[0] / ln, n[1] / ln, n[2] / ln];
  const gap = dotUnchecked(un, w);
  if (!isNegligible(gap, lw + lengthUnchecked(p0) + lengthUnchecked(p1))) {
    // (Object literals, not `{ ...miss(…), extra }`: V8 builds such a spread ~100× slower.)
    return { kind: 'miss', reason: 'skew', message: 'the lines are skew: not in one plane, so they never meet', distance: Math.abs(gap) };
  }
  const n1 = crossUnchecked(u1, un);
  const n0 = crossUnchecked(u0, un);
  const t = dotUnchecked(n1, w) / dotUnchecked(n1, u0) / l0;
  const s = -dotUnchecked(n0, w) / dotUnchecked(n0, u1) / l1;
  if (!Number.isFinite(t) || !Number.isFinite(s)) return miss('degenerate', OVERFLOW_MESSAGE);
  if ((options.firstIsRay && t < 0) || (options.secondIsRay && s < 0)) {
    const which = options.firstIsRay && t < 0 ? 'first ray (t < 0)' : 'second ray (s < 0)';
    return { kind: 'miss', reason: 'behind-origin', message: `the lines cross behind the origin of the ${which}`, t, s };
  }
  const q = first.origin.map((x, i) => x + t * first.direction[i]) as unknown as V;
  // Finite t and s can still give an infinite point (inputs near ±1.8e308): report it.
  if (!isFinitePoint(q)) return miss('degenerate', POINT_OVERFLOW_MESSAGE);
  return { kind: 'hit', t, s, point: q };
}
