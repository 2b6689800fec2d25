/**
 * Result shapes shared by the ray intersections (SPEC part IV). A ray is `P = P0 + t v`,
 * `t ≥ 0`; a hit reports the smallest such t and its point `P0 + t v`.
 */
import type { Miss, MissReason, Ray, Vec3 } from '../types';
import { lengthUnchecked } from '../vectors';

export { powerOfTwoBelow, rangeScale } from '../scale';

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

/**
 * @internal A table of frozen misses indexed by −(a kernel's miss code) (kernels/scalar.ts): the
 * per-call functions return `table[-code]`, so a miss allocates nothing.
 */
export function missTable<R extends MissReason>(entries: readonly (readonly [code: number, reason: R, message: string])[]): Miss<R>[] {
  const table: Miss<R>[] = [];
  for (const [code, reason, message] of entries) table[-code] = Object.freeze(miss(reason, message));
  return table;
}

/** @internal `P0 + t v`. */
export function rayPoint(ray: Ray, t: number): Vec3 {
  const o = ray.origin;
  const v = ray.direction;
  return [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]];
}

/**
 * @internal True when `v` is an array of 3 numbers — not that they are finite: the per-call
 * functions' shape check before they compute; a kernel's ordinary range implies finite inputs,
 * and anything else takes the path with the full, naming checks (performance).
 */
export function isVec3Shape(v: unknown): boolean {
  return Array.isArray(v) && v.length === 3 && typeof v[0] === 'number' && typeof v[1] === 'number' && typeof v[2] === 'number';
}

/** @internal True when `ray` is an object whose origin and direction pass {@link isVec3Shape}. */
export function isRayShape(ray: unknown): boolean {
  if (typeof ray !== 'object' || ray === null) return false;
  const r = ray as { origin?: unknown; direction?: unknown };
  return isVec3Shape(r.origin) && isVec3Shape(r.direction);
}

/**
 * @internal `|v|` of a 3-vector: bit-for-bit `lengthUnchecked(v)`, without its loops in the
 * ordinary range (there both compute `sqrt(x² + y² + z²)` in the same order); outside it, the
 * overflow-safe `lengthUnchecked` itself.
 */
export function length3(v: Vec3): number {
  const s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  return s > 1e-290 && s < 1e290 ? Math.sqrt(s) : lengthUnchecked(v);
}

/** @internal A hit whose t overflowed the floating-point range is reported, not returned as Infinity. */
export const OVERFLOW_MESSAGE = 'the intersection lies beyond the floating-point range (t overflows)';

/** @internal Likewise for a finite t whose point `P0 + t v` overflows (inputs near ±1.8e308). */
export const POINT_OVERFLOW_MESSAGE = 'the intersection point lies beyond the floating-point range (P0 + t v overflows)';

/** @internal True when every coordinate of p is finite. */
export function isFinitePoint(p: readonly number[]): boolean {
  for (let i = 0; i < p.length; i++) if (!Number.isFinite(p[i])) return false;
  return true;
}
