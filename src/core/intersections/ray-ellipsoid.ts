/**
 * Ray–ellipsoid intersection (SPEC topic 20): scale space by `M = diag(1/a, 1/b, 1/c)` so the
 * ellipsoid becomes the unit sphere at the origin, intersect there, and keep t — a scaling maps
 * `P0 + t v` to `P0 M + t (v M)`, so the same t works unscaled.
 */
import type { Ellipsoid, Miss, Ray } from '../types';
import { assertLine, assertVec3 } from '../validate';
import { HIT, stageRay } from '../kernels/scalar';
import { prepareEllipsoid } from '../kernels/sphere';
import { miss } from './results';
import { QUADRIC, quadraticHit, quadraticMisses, quadricCode, type RaySphereHit } from './ray-sphere';

export type RayEllipsoidResult = RaySphereHit | Miss<'no-real-roots' | 'behind-origin' | 'degenerate'>;

const ELLIPSOID_MISSES = quadraticMisses('ellipsoid');

/** @internal Throws unless `ellipsoid` is `{ center, radii }` with finite center and radii ≥ 0. */
export function assertEllipsoid(fn: string, ellipsoid: Ellipsoid): void {
  if (!ellipsoid || typeof ellipsoid !== 'object') throw new TypeError(`${fn}: ellipsoid must be { center, radii }`);
  assertVec3(fn, 'ellipsoid.center', ellipsoid.center);
  assertVec3(fn, 'ellipsoid.radii', ellipsoid.radii);
  const radii = ellipsoid.radii;
  for (let i = 0; i < 3; i++) {
    if (radii[i] < 0) throw new RangeError(`${fn}: ellipsoid.radii[${i}] must be ≥ 0, got ${radii[i]}`);
  }
}

/** @internal The miss of an ellipsoid with a zero half-axis. */
export const FLAT_ELLIPSOID_MESSAGE = 'a half-axis of the ellipsoid is zero, so it is flat and M = diag(1/a, 1/b, 1/c) does not exist';

/**
 * Ray–ellipsoid intersection (SPEC topic 20). Centre C, half-axes `radii = [a, b, c]` along x,
 * y, z. With `v1 = v M`, `P1 = P0 M − C M`: `|v1|² t² + 2 (P1 • v1) t + |P1|² − 1 = 0`, solved
 * like the sphere (stable form; kernels/sphere.ts, shared with intersectRaysEllipsoid). Returns
 * the smallest `t ≥ 0` and the other root. Misses as for the sphere; a zero half-axis (a flat
 * ellipsoid) or v = 0 is `'degenerate'`.
 */
export function intersectRayEllipsoid(ray: Ray, ellipsoid: Ellipsoid): RayEllipsoidResult {
  assertLine('intersectRayEllipsoid', 'ray', ray);
  assertEllipsoid('intersectRayEllipsoid', ellipsoid);
  const r = ellipsoid.radii;
  if (r[0] === 0 || r[1] === 0 || r[2] === 0) return miss('degenerate', FLAT_ELLIPSOID_MESSAGE);
  stageRay(ray.origin, ray.direction);
  const code = quadricCode(prepareEllipsoid(ellipsoid, QUADRIC));
  return code === HIT ? quadraticHit(ray) : ELLIPSOID_MISSES[-code];
}
