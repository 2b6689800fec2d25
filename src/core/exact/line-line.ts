/**
 * Exact closest points of two lines (SPEC topic 23) for double inputs: `P0 + t v0` and
 * `P1 + s v1`, `N = v0 × v1`, `n1 = v1 × N`, `n0 = v0 × N`:
 * `t = (n1 • P1 − n1 • P0) / (n1 • v0)`, `s = (n0 • P0 − n0 • P1) / (n0 • v1)`.
 * For lines in one plane these are where they meet; for skew lines in space they are the feet of
 * the common perpendicular (n1 • (P0 + t v0 − P1) = 0 puts the point in the plane of line 1 and
 * N), so the two closest points differ by a multiple of N — exactly perpendicular to both lines.
 * t and s are exact rationals; "parallel" (N = 0), "coplanar" (N • (P1 − P0) = 0) and
 * "behind the origin" (t < 0 on a ray) are decided exactly, with no tolerance.
 */
import type { Line, Vec } from '../types';
import { assertVec } from '../validate';
import { qDiv, qSign, type Rational } from './rational';
import { surdNeg, surdSqrt, surdScale, type Surd } from './surd';
import { qCross, qDot, qPointAt, qVec3, qVIsZero, qVSub, type QVec3 } from './vec';

/** The closest points: t on the first line, s on the second, both points and their distance. */
export interface ExactClosestPoints<K extends string> {
  readonly kind: K;
  readonly t: Rational;
  readonly s: Rational;
  /** `P0 + t v0`, exactly. */
  readonly point0: QVec3;
  /** `P1 + s v1`, exactly (= point0 when the lines meet). */
  readonly point1: QVec3;
  /** `|N • (P1 − P0)| / |N|`, the distance between the lines (0 when they meet). */
  readonly distance: Surd;
}

/** The exact answer of {@link exactClosestPoints}: closest points (hit, skew, behind an origin), or why there are none. */
export type ExactLinesResult =
  | ExactClosestPoints<'hit' | 'skew'>
  | (ExactClosestPoints<'miss'> & { readonly reason: 'behind-origin'; readonly message: string })
  | { readonly kind: 'parallel' | 'coincident'; readonly distance: Surd; readonly message: string }
  | { readonly kind: 'degenerate'; readonly message: string };

/** Which of the two are rays (`t ≥ 0` / `s ≥ 0`), as in the core's intersectLines. */
export interface ExactLinesOptions {
  readonly firstIsRay?: boolean;
  readonly secondIsRay?: boolean;
}

/** `|w × u| / |u|`, the distance of w's tip from the line through 0 along u (u ≠ 0), as a surd. */
function distanceFromLine(w: QVec3, u: QVec3): Surd {
  const c = qCross(w, u);
  return surdSqrt(qDiv(qDot(c, c), qDot(u, u)));
}

/**
 * Two lines or rays in 2D or 3D, exactly (SPEC topic 23). Kinds: `'hit'` (coplanar and crossing;
 * point0 = point1), `'skew'` (3D, not coplanar: t, s give the closest points), `'miss'` with
 * reason `'behind-origin'` (a ray's parameter is < 0, also for skew rays), `'parallel'` /
 * `'coincident'` (N = 0: distinct or the same line, with their distance), `'degenerate'` (a zero
 * direction). 2D lines are read in z = 0.
 */
export function exactClosestPoints(first: Line<Vec>, second: Line<Vec>, options: ExactLinesOptions = {}): ExactLinesResult {
  const fn = 'exactClosestPoints';
  assertVec(fn, 'first.origin', first?.origin);
  const dim = first.origin.length;
  assertVec(fn, 'first.direction', first.direction, dim);
  assertVec(fn, 'second.origin', second?.origin, dim);
  assertVec(fn, 'second.direction', second.direction, dim);
  const p0 = qVec3(first.origin, fn, 'first.origin'), v0 = qVec3(first.direction, fn, 'first.direction');
  const p1 = qVec3(second.origin, fn, 'second.origin'), v1 = qVec3(second.direction, fn, 'second.direction');
  if (qVIsZero(v0) || qVIsZero(v1)) return { kind: 'degenerate', message: `the direction ${qVIsZero(v0) ? 'v0' : 'v1'} is the zero vector, so it is no line` };
  const w = qVSub(p1, p0);
  const N = qCross(v0, v1);
  if (qVIsZero(N)) {
    const distance = distanceFromLine(w, v0);
    return qSign(distance.r) === 0
      ? { kind: 'coincident', distance, message: 'the two lines are the same line (exactly)' }
      : { kind: 'parallel', distance, message: 'the lines are parallel (N = v0 × v1 = 0 exactly) and distinct' };
  }
  const n1 = qCross(v1, N);
  const n0 = qCross(v0, N);
  const t = qDiv(qDot(n1, w), qDot(n1, v0));
  const s = qDiv(qDot(n0, qVSub(p0, p1)), qDot(n0, v1));
  const point0 = qPointAt(p0, v0, t);
  const point1 = qPointAt(p1, v1, s);
  const nn = qDot(N, N);
  const gap = qDot(N, w); // N • (P1 − P0): 0 exactly when coplanar
  const distance = surdScale(surdSqrt(nn), qDiv(gap, nn));
  const absDistance = qSign(gap) < 0 ? surdNeg(distance) : distance;
  const base = { t, s, point0, point1, distance: absDistance };
  if (qSign(gap) !== 0) return { kind: 'skew', ...base };
  if ((options.firstIsRay && qSign(t) < 0) || (options.secondIsRay && qSign(s) < 0)) {
    const which = options.firstIsRay && qSign(t) < 0 ? 'first ray (t < 0)' : 'second ray (s < 0)';
    return { kind: 'miss', reason: 'behind-origin', message: `the lines cross behind the origin of the ${which}, exactly`, ...base };
  }
  return { kind: 'hit', ...base };
}
