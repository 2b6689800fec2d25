/**
 * Which side (SPEC topics 3 and 14): the sign of a signed distance or of a 2D determinant, with
 * zero decided by the tolerance module, so that "on the plane" and "no turn" are answers too.
 * +1 and −1 follow the sign conventions of orientation.ts and distances.ts.
 */
import type { Built, Plane, Vec } from './types';
import { assertVec, assertVec3 } from './validate';
import { isNegligible } from './tolerance';
import { lengthUnchecked } from './vectors';
import { signedDistancePointPlane } from './distances';
import { signedParallelogramArea } from './orientation';

/** −1, 0 or +1. */
export type Sign = -1 | 0 | 1;

/**
 * The side of the plane `N • P = d` that p is on: +1 on the side N points to, −1 on the other,
 * 0 on the plane (its signed distance negligible relative to `|p| + |d| / |N|`). A zero normal
 * is no plane: `reason: 'zero-vector'`.
 */
export function sideOfPlane(p: Vec, plane: Plane): Built<Sign, 'zero-vector'> {
  assertVec3('sideOfPlane', 'p', p);
  const s = signedDistancePointPlane(p as readonly [number, number, number], plane);
  if (s.kind !== 'ok') return s;
  const scale = lengthUnchecked(p) + Math.abs(plane.d) / lengthUnchecked(plane.normal);
  return { kind: 'ok', value: isNegligible(s.value, scale) ? 0 : s.value > 0 ? 1 : -1 };
}

/**
 * The turn from u to v seen from +z (2D vectors, or the x and y of 3D ones): +1 when v is
 * counter-clockwise from u (`det [u; v] > 0`), −1 clockwise, 0 when they are parallel or one
 * is zero (the determinant negligible relative to `|u| |v|`, i.e. the sine of the angle negligible).
 */
export function turnSign(u: Vec, v: Vec): Sign {
  assertVec('turnSign', 'u', u);
  assertVec('turnSign', 'v', v, u.length);
  if (u.length !== 2 && u.length !== 3) throw new TypeError(`turnSign: u must have 2 or 3 components, got ${u.length}`);
  const la = lengthUnchecked([u[0], u[1]]), lb = lengthUnchecked([v[0], v[1]]);
  if (la === 0 || lb === 0) return 0;
  // The determinant of the unit vectors: the same sign, and |u| |v| cannot overflow.
  const det = signedParallelogramArea([u[0] / la, u[1] / la], [v[0] / lb, v[1] / lb]);
  return isNegligible(det, 1) ? 0 : det > 0 ? 1 : -1;
}
