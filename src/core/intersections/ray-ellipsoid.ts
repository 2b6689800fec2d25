/**
 * Ray–ellipsoid intersection (SPEC topic 20): scale space by `M = diag(1/a, 1/b, 1/c)` so the
 * ellipsoid becomes the unit sphere at the origin, intersect there, and keep t — a scaling maps
 * `P0 + t v` to `P0 M + t (v M)`, so the same t works unscaled.
 */
import type { Ellipsoid, Miss, Ray, Vec3 } from '../types';
import { assertVec3 } from '../validate';
import { miss, assertRay } from './results';
import { rootsToResult, sphereQuadraticRoots, type RaySphereHit } from './ray-sphere';

export type RayEllipsoidResult = RaySphereHit | Miss<'no-real-roots' | 'behind-origin' | 'degenerate'>;

/**
 * Ray–ellipsoid intersection (SPEC topic 20). Centre C, half-axes `radii = [a, b, c]` along x,
 * y, z. With `v1 = v M`, `P1 = P0 M − C M`: `|v1|² t² + 2 (P1 • v1) t + |P1|² − 1 = 0`, solved
 * like the sphere (stable form). Returns the smallest `t ≥ 0` and the other root. Misses as for
 * the sphere; a zero half-axis (a flat ellipsoid) or v = 0 is `'degenerate'`.
 */
export function intersectRayEllipsoid(ray: Ray, ellipsoid: Ellipsoid): RayEllipsoidResult {
  assertRay('intersectRayEllipsoid', ray);
  if (!ellipsoid || typeof ellipsoid !== 'object') throw new TypeError('intersectRayEllipsoid: ellipsoid must be { center, radii }');
  assertVec3('intersectRayEllipsoid', 'ellipsoid.center', ellipsoid.center);
  assertVec3('intersectRayEllipsoid', 'ellipsoid.radii', ellipsoid.radii);
  const { center: c, radii } = ellipsoid;
  radii.forEach((x, i) => {
    if (x < 0) throw new RangeError(`intersectRayEllipsoid: ellipsoid.radii[${i}] must be ≥ 0, got ${x}`);
  });
  if (radii.some((x) => x === 0)) return miss('degenerate', 'a half-axis of the ellipsoid is zero, so it is flat and M = diag(1/a, 1/b, 1/c) does not exist');
  const v = ray.direction;
  if (v[0] === 0 && v[1] === 0 && v[2] === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  const o = ray.origin;
  const v1: Vec3 = [v[0] / radii[0], v[1] / radii[1], v[2] / radii[2]];
  // A = C M − P0 M = −P1: the unit sphere's centre seen from the scaled origin.
  const a: Vec3 = [(c[0] - o[0]) / radii[0], (c[1] - o[1]) / radii[1], (c[2] - o[2]) / radii[2]];
  if (!v1.every(Number.isFinite) || !a.every(Number.isFinite) || v1.every((x) => x === 0)) {
    return miss('degenerate', 'the ellipsoid is too flat for the floating-point range (v M or P0 M overflows)');
  }
  return rootsToResult(ray, sphereQuadraticRoots(a, v1, 1), 'ellipsoid');
}
