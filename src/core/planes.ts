/**
 * Planes (SPEC topic 10): `{ normal: N, d }` means `N • P = d`, i.e. `Ax + By + Cz = D` with
 * `N = <A, B, C>`. The normal is kept as built (not normalized).
 */
import type { Plane, Vec3, Built } from './types';
import { assertVec3 } from './validate';
import { isNegligible } from './tolerance';
import { degenerate, dotSafe, lengthUnchecked, crossOfEdges, normalScale } from './vectors';

/**
 * The plane with normal N through the point a: `N • P = N • a` (SPEC topic 10).
 * A zero normal defines no plane: `reason: 'zero-vector'`.
 */
export function planeFromPointNormal(point: Vec3, normal: Vec3): Built<Plane, 'zero-vector'> {
  assertVec3('planeFromPointNormal', 'point', point);
  assertVec3('planeFromPointNormal', 'normal', normal);
  if (lengthUnchecked(normal) === 0) return degenerate('zero-vector', 'the normal N is the zero vector, so it defines no plane');
  // dotSafe, not the plain sum, which is NaN when N • a overflows with mixed signs.
  return { kind: 'ok', value: { normal, d: dotSafe(normal, point) } };
}

/**
 * The plane through three points (SPEC topic 10): `N = (b − a) × (c − a)`, `d = N • a`. The
 * normal points toward the side from which a → b → c runs counter-clockwise. (The notes' example
 * crosses `a − b` with `c − a` and gets `<1, 0, −1>` for (1,1,1), (1,0,1), (2,1,2); this
 * convention gives `<−1, 0, 1>`: the same plane `x − z = 0`, seen from the other side.)
 * Two equal points: `reason: 'coincident'`; three points on one line: `reason: 'collinear'`
 * (judged relative to the edge lengths).
 */
export function planeFromPoints(a: Vec3, b: Vec3, c: Vec3): Built<Plane, 'coincident' | 'collinear'> {
  assertVec3('planeFromPoints', 'a', a);
  assertVec3('planeFromPoints', 'b', b);
  assertVec3('planeFromPoints', 'c', c);
  const ab: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const ac: Vec3 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const bc: Vec3 = [c[0] - b[0], c[1] - b[1], c[2] - b[2]];
  const lab = lengthUnchecked(ab);
  const lac = lengthUnchecked(ac);
  if (lab === 0 || lac === 0 || lengthUnchecked(bc) === 0) {
    return degenerate('coincident', 'two of the three points coincide, so they define no plane');
  }
  const normal = crossOfEdges(ab, ac, lab, lac);
  if (isNegligible(lengthUnchecked(normal), normalScale(lab, lac))) {
    return degenerate('collinear', 'the three points lie on one line (their edges are parallel), so they define no plane');
  }
  // `N • a` can overflow (N up to 1e280 for edges in range, a up to the float limit). When it
  // does, the plane is stated with the unit normal, whose d is at most |a|.
  const d = dotSafe(normal, a);
  if (Number.isFinite(d)) return { kind: 'ok', value: { normal, d } };
  const ln = lengthUnchecked(normal);
  const unit: Vec3 = [normal[0] / ln, normal[1] / ln, normal[2] / ln];
  return { kind: 'ok', value: { normal: unit, d: dotSafe(unit, a) } };
}
