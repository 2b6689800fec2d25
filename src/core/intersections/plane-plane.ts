/**
 * Two planes `N1 • P = d1` and `N2 • P = d2` (SPEC topic 10) meet in a line with direction
 * `L = N1 × N2`. Its point nearest the origin is `(d1 (N2 × L) + d2 (L × N1)) / |L|²` (it
 * satisfies both equations and is perpendicular to L), computed with the unit normals and
 * d / |N|, so that long or short normals neither overflow nor underflow.
 */
import type { Built, Line, Plane, Vec3 } from '../types';
import { assertPlane } from '../validate';
import { isNegligible } from '../tolerance';
import { crossSafe, crossUnchecked, degenerate, lengthUnchecked } from '../vectors';

/**
 * The line where two planes meet: direction `N1 × N2`, origin its point nearest the origin.
 * Parallel planes do not meet (`reason: 'parallel'`), or are the same plane
 * (`reason: 'coincident'`); a zero normal is no plane (`reason: 'zero-vector'`).
 */
export function intersectPlanes(first: Plane, second: Plane): Built<Line<Vec3>, 'zero-vector' | 'parallel' | 'coincident'> {
  const fn = 'intersectPlanes';
  assertPlane(fn, 'first', first);
  assertPlane(fn, 'second', second);
  const l1 = lengthUnchecked(first.normal), l2 = lengthUnchecked(second.normal);
  if (l1 === 0 || l2 === 0) return degenerate('zero-vector', `the normal ${l1 === 0 ? 'N1' : 'N2'} is the zero vector, so it is no plane`);
  const n1: Vec3 = [first.normal[0] / l1, first.normal[1] / l1, first.normal[2] / l1];
  const n2: Vec3 = [second.normal[0] / l2, second.normal[1] / l2, second.normal[2] / l2];
  const e1 = first.d / l1, e2 = second.d / l2;
  const L = crossUnchecked(n1, n2);
  const lL = lengthUnchecked(L);
  if (isNegligible(lL, 1)) {
    // Parallel: the same plane when the signed offsets along one unit normal agree.
    const same = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2] > 0 ? e2 : -e2;
    if (isNegligible(e1 - same, Math.abs(e1) + Math.abs(e2))) {
      return degenerate('coincident', 'the two planes are the same plane: they meet everywhere, not in one line');
    }
    return degenerate('parallel', 'the planes are parallel (N1 × N2 = 0) and distinct: they never meet');
  }
  const a = crossUnchecked(n2, L), b = crossUnchecked(L, n1);
  const k = lL * lL;
  const origin: Vec3 = [(e1 * a[0] + e2 * b[0]) / k + 0, (e1 * a[1] + e2 * b[1]) / k + 0, (e1 * a[2] + e2 * b[2]) / k + 0];
  const direction = crossSafe(first.normal, second.normal);
  return { kind: 'ok', value: { origin, direction: direction.every(Number.isFinite) ? direction : L } };
}
