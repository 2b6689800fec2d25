/**
 * Result shapes shared by the ray intersections (SPEC part IV). A ray is `P = P0 + t v`,
 * `t ≥ 0`; a hit reports the smallest such t and its point `P0 + t v`.
 */
import type { Miss, MissReason, Ray, Vec3 } from '../types';
import { assertVec3 } from '../validate';

/** A point of a ray at parameter t. */
export interface RayPoint {
  readonly t: number;
  readonly point: Vec3;
}

/** The basic hit: the smallest `t ≥ 0` and its point. */
export interface Hit extends RayPoint {
  readonly kind: 'hit';
}

/** @internal */
export function miss<R extends MissReason>(reason: R, message: string): Miss<R> {
  return { kind: 'miss', reason, message };
}

/** @internal `P0 + t v`. */
export function rayPoint(ray: Ray, t: number): Vec3 {
  const o = ray.origin;
  const v = ray.direction;
  return [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]];
}

/** @internal Validates a 3D ray. */
export function assertRay(fn: string, ray: Ray): void {
  if (!ray || typeof ray !== 'object') throw new TypeError(`${fn}: ray must be { origin, direction }`);
  assertVec3(fn, 'ray.origin', ray.origin);
  assertVec3(fn, 'ray.direction', ray.direction);
}

/**
 * @internal The largest power of two not above `x` (x > 0): scaling by it is exact, so it keeps
 * squares of huge or tiny inputs inside the floating-point range without adding rounding.
 */
export function powerOfTwoBelow(x: number): number {
  return 2 ** Math.floor(Math.log2(x));
}

/** @internal A hit whose t overflowed the floating-point range is reported, not returned as Infinity. */
export const OVERFLOW_MESSAGE = 'the intersection lies beyond the floating-point range (t overflows)';
