/**
 * A batch of rays as structure-of-arrays: ray i is `P0 + t v` with P0 at
 * `origins[3i … 3i + 2]` and v at `directions[3i … 3i + 2]` (SPEC part IV; v need not be a unit
 * vector). The batch intersections (intersect.ts) test every ray of a batch against one shape
 * and write each ray's t into a Float64Array.
 */
import type { Ray } from '../types';
import { assertVec3 } from '../validate';

/** `count` rays: origins and directions, 3 numbers per ray (x, y, z). */
export interface RayBatch {
  readonly count: number;
  readonly origins: Float64Array;
  readonly directions: Float64Array;
}

/** A batch of `count` rays, all zero (fill origins and directions in place). */
export function createRayBatch(count: number): RayBatch {
  if (!Number.isInteger(count) || count < 0) throw new RangeError(`createRayBatch: count must be an integer ≥ 0, got ${String(count)}`);
  return { count, origins: new Float64Array(3 * count), directions: new Float64Array(3 * count) };
}

/** The batch of the given rays (each validated as the per-call functions do). */
export function rayBatchOf(rays: readonly Ray[]): RayBatch {
  if (!Array.isArray(rays)) throw new TypeError('rayBatchOf: rays must be an array of { origin, direction }');
  const batch = createRayBatch(rays.length);
  rays.forEach((r, i) => {
    if (!r || typeof r !== 'object') throw new TypeError(`rayBatchOf: rays[${i}] must be { origin, direction }`);
    assertVec3('rayBatchOf', `rays[${i}].origin`, r.origin);
    assertVec3('rayBatchOf', `rays[${i}].direction`, r.direction);
    batch.origins.set(r.origin, 3 * i);
    batch.directions.set(r.direction, 3 * i);
  });
  return batch;
}

/**
 * @internal Checks a batch call's shapes once (not per ray): `rays` is a RayBatch whose arrays
 * hold at least `3 · count` numbers, and `tOut` a Float64Array of at least `count`. The rays'
 * numbers themselves are not checked (that would cost a pass per call): a ray with a
 * non-finite component simply misses (t = Infinity).
 */
export function assertBatch(fn: string, rays: RayBatch, tOut: Float64Array): void {
  if (!rays || typeof rays !== 'object') throw new TypeError(`${fn}: rays must be a RayBatch { count, origins, directions }`);
  const { count, origins, directions } = rays;
  if (!Number.isInteger(count) || count < 0) throw new TypeError(`${fn}: rays.count must be an integer ≥ 0, got ${String(count)}`);
  if (!(origins instanceof Float64Array) || origins.length < 3 * count) {
    throw new TypeError(`${fn}: rays.origins must be a Float64Array of at least 3 · count = ${3 * count} numbers`);
  }
  if (!(directions instanceof Float64Array) || directions.length < 3 * count) {
    throw new TypeError(`${fn}: rays.directions must be a Float64Array of at least 3 · count = ${3 * count} numbers`);
  }
  if (!(tOut instanceof Float64Array) || tOut.length < count) throw new TypeError(`${fn}: tOut must be a Float64Array of at least count = ${count} numbers`);
}
