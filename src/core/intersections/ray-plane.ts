/**
 * Ray–plane intersection (SPEC topic 21): plane `N • P = D`, ray `P0 + t v`:
 * `t = (D − N • P0) / (N • v)`.
 */
import type { Miss, Plane, Ray, Vec3 } from '../types';
import { assertFinite, assertVec3 } from '../validate';
import { isNegligible } from '../tolerance';
import { assertRay, isFinitePoint, length3, miss, rayPoint, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE, type Hit } from './results';

/** Why a ray misses a plane. `behind-origin` carries the (negative) t at which the line meets it. */
export type RayPlaneMiss =
  | Miss<'parallel' | 'in-plane' | 'degenerate'>
  | (Miss<'behind-origin'> & { readonly t: number });

export type RayPlaneResult = Hit | RayPlaneMiss;

/**
 * Ray–plane intersection (SPEC topic 21): `t = (D − N • P0) / (N • v)`.
 * When `N • v = 0` (relative to `|N| |v|`) the ray is parallel: `'in-plane'` if P0 lies in the
 * plane (`N • P0 = D`), `'parallel'` if it misses it. `t < 0`: `'behind-origin'` (with that t).
 * A zero normal or a zero direction: `'degenerate'`. Neither N nor v needs to be a unit vector.
 */
export function intersectRayPlane(ray: Ray, plane: Plane): RayPlaneResult {
  assertRay('intersectRayPlane', ray);
  if (!plane || typeof plane !== 'object') throw new TypeError('intersectRayPlane: plane must be { normal, d }');
  assertVec3('intersectRayPlane', 'plane.normal', plane.normal);
  assertFinite('intersectRayPlane', 'plane.d', plane.d);
  return rayPlaneUnchecked(ray, plane.normal, plane.d);
}

/** @internal {@link intersectRayPlane} on validated inputs (used by polygons and polyhedra). */
export function rayPlaneUnchecked(ray: Ray, n: Vec3, planeD: number): RayPlaneResult {
  const v = ray.direction;
  const p0 = ray.origin;
  const ln = length3(n);
  const lv = length3(v);
  if (ln === 0) return miss('degenerate', 'the plane normal N is the zero vector, so there is no plane');
  if (lv === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  // Unit normal and direction keep the products in range; t is rescaled by |v| at the end.
  const nx = n[0] / ln, ny = n[1] / ln, nz = n[2] / ln;
  const d = planeD / ln;
  const nu = (nx * v[0] + ny * v[1] + nz * v[2]) / lv; // N̂ • v̂ = cos of the angle to the normal
  const gap = d - (nx * p0[0] + ny * p0[1] + nz * p0[2]); // signed distance from P0 to the plane, along N̂
  if (isNegligible(nu, 1)) {
    const scale = length3(p0) + Math.abs(d);
    if (isNegligible(gap, scale)) return miss('in-plane', 'the ray lies in the plane: N • v = 0 and N • P0 = D');
    return miss('parallel', 'the ray is parallel to the plane: N • v = 0, and P0 is not on it');
  }
  // `+ 0`: P0 on the plane gives gap = 0 and, when N • v < 0, t = −0; a hit reports t = 0.
  const t = gap / nu / lv + 0;
  if (!Number.isFinite(t)) return miss('degenerate', OVERFLOW_MESSAGE);
  // (An object literal, not `{ ...miss(…), t }`: V8 builds a spread with an extra key ~100× slower.)
  if (t < 0) return { kind: 'miss', reason: 'behind-origin', message: 'the plane is behind the ray origin (t < 0)', t };
  const point = rayPoint(ray, t);
  // Fix: a finite t could still give an infinite point (inputs near ±1.8e308): report it.
  if (!isFinitePoint(point)) return miss('degenerate', POINT_OVERFLOW_MESSAGE);
  return { kind: 'hit', t, point };
}

/** @internal Same test on a plane given by a point and a normal (used by polygons and polyhedra). */
export function planeOf(normal: Vec3, vertex: Vec3): Plane {
  return { normal, d: normal[0] * vertex[0] + normal[1] * vertex[1] + normal[2] * vertex[2] };
}
