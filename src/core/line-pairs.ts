/**
 * Two lines in space (SPEC topics 13 and 23): the shortest segment between them and its length.
 * With `w = P1 − P0` and `N = v0 × v1`, the points `P0 + t v0` and `P1 + s v1` are closest when
 * the segment between them is parallel to N:
 * `t = ((w × v1) • N) / |N|²`, `s = ((w × v0) • N) / |N|²`, and its length is `|w • N| / |N|`.
 * The arithmetic runs on unit directions (t and s are rescaled at the end), so nothing overflows
 * for long or short direction vectors; parallel is judged by `|û0 × û1|` (tolerance module).
 */
import type { Built, Line, Vec3 } from './types';
import { assertLine } from './validate';
import { isNegligible } from './tolerance';
import { crossUnchecked, degenerate, dotUnchecked, lengthUnchecked } from './vectors';
import { distancePointLine } from './distances';

/** The closest points of two lines: `p = P0 + t v0` on the first, `q = P1 + s v1` on the second. */
export interface ClosestPointsOfLines {
  readonly p: Vec3;
  readonly q: Vec3;
  readonly t: number;
  readonly s: number;
  /** `|q − p|`, the distance between the lines. */
  readonly distance: number;
}

function unit(v: Vec3, l: number): Vec3 {
  return [v[0] / l, v[1] / l, v[2] / l];
}

/**
 * The closest points of two 3D lines (read as whole lines, every t and s). Parallel lines have
 * no single pair of closest points: `reason: 'parallel'` (their distance is
 * {@link distanceLineLine}); a zero direction is no line: `reason: 'zero-vector'`. Lines that
 * meet give `p = q` (distance 0).
 */
export function closestPointsOfLines(first: Line<Vec3>, second: Line<Vec3>): Built<ClosestPointsOfLines, 'zero-vector' | 'parallel'> {
  const fn = 'closestPointsOfLines';
  assertLine(fn, 'first', first);
  assertLine(fn, 'second', second);
  return closestPoints(first, second);
}

/** {@link closestPointsOfLines} on lines already checked (so misuse names the public function called). */
function closestPoints(first: Line<Vec3>, second: Line<Vec3>): Built<ClosestPointsOfLines, 'zero-vector' | 'parallel'> {
  const v0 = first.direction, v1 = second.direction;
  const l0 = lengthUnchecked(v0), l1 = lengthUnchecked(v1);
  if (l0 === 0 || l1 === 0) return degenerate('zero-vector', `the direction ${l0 === 0 ? 'v0' : 'v1'} is the zero vector, so it is no line`);
  const u0 = unit(v0, l0), u1 = unit(v1, l1);
  const n = crossUnchecked(u0, u1);
  const ln = lengthUnchecked(n);
  if (isNegligible(ln, 1)) return degenerate('parallel', 'the lines are parallel (v0 × v1 = 0): every point of one is equally close to the other');
  const P0 = first.origin, P1 = second.origin;
  const w: Vec3 = [P1[0] - P0[0], P1[1] - P0[1], P1[2] - P0[2]];
  const n2 = ln * ln;
  const t = dotUnchecked(crossUnchecked(w, u1), n) / n2 / l0;
  const s = dotUnchecked(crossUnchecked(w, u0), n) / n2 / l1;
  const p: Vec3 = [P0[0] + t * v0[0], P0[1] + t * v0[1], P0[2] + t * v0[2]];
  const q: Vec3 = [P1[0] + s * v1[0], P1[1] + s * v1[1], P1[2] + s * v1[2]];
  return { kind: 'ok', value: { p, q, t, s, distance: Math.abs(dotUnchecked(w, n)) / ln } };
}

/**
 * The distance between two 3D lines: `|w • N| / |N|` for lines that are not parallel, and the
 * distance from a point of one to the other (SPEC topic 13) for parallel ones. A zero direction
 * is no line: `reason: 'zero-vector'`.
 */
export function distanceLineLine(first: Line<Vec3>, second: Line<Vec3>): Built<number, 'zero-vector'> {
  const fn = 'distanceLineLine';
  assertLine(fn, 'first', first);
  assertLine(fn, 'second', second);
  const c = closestPoints(first, second);
  if (c.kind === 'ok') return { kind: 'ok', value: c.value.distance };
  if (c.reason === 'zero-vector') return degenerate('zero-vector', c.message);
  return distancePointLine(second.origin, first);
}
