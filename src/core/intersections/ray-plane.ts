/**
 * Ray–plane intersection (SPEC topic 21): plane `N • P = D`, ray `P0 + t v`:
 * `t = (D − N • P0) / (N • v)`.
 */
import type { Miss, Plane, Ray } from '../types';
import { assertLine, assertPlane } from '../validate';
import {
  HIT, MISS_BEHIND, MISS_IN_PLANE, MISS_PARALLEL, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, MISS_ZERO_NORMAL, RAY_DIRECTION, RAY_ORIGIN, stageRay,
} from '../kernels/scalar';
import { PLANE_COLD, PLANE_LENGTH, PLANE_OUT_LENGTH, planeRays, planeRoot, preparePlane } from '../kernels/plane';
import { isRayShape, isVec3Shape, miss, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE, type Hit } from './results';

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
 * The arithmetic is kernels/plane.ts, shared with intersectRaysPlane.
 */
export function intersectRayPlane(ray: Ray, plane: Plane): RayPlaneResult {
  // Compute first (performance): with the shapes right, the kernel's ordinary range implies
  // finite inputs (kernels/plane.ts, planeRoot); anything else — extremes, misuse — takes
  // intersectRayPlaneChecked, with the naming checks and the same kernel as the batch.
  if (isRayShape(ray) && isPlaneShape(plane)) {
    const o = ray.origin, v = ray.direction, n = plane.normal;
    const nx = n[0], ny = n[1], nz = n[2];
    const code = planeRoot(nx, ny, nz, nx * nx + ny * ny + nz * nz, plane.d, o[0], o[1], o[2], v[0], v[1], v[2], OUT);
    if (code !== PLANE_COLD) return planeResult(ray, code);
  }
  return intersectRayPlaneChecked(ray, plane);
}

/** {@link intersectRayPlane} with the naming checks, through the batch kernel (cold). */
function intersectRayPlaneChecked(ray: Ray, plane: Plane): RayPlaneResult {
  assertLine('intersectRayPlane', 'ray', ray);
  assertPlane('intersectRayPlane', 'plane', plane);
  stageRay(ray.origin, ray.direction);
  planeRays(preparePlane(plane, PLANE), RAY_ORIGIN, RAY_DIRECTION, 0, 1, T_OUT, OUT);
  return planeResult(ray, OUT[1]);
}

/** True when `plane` is `{ normal: 3 numbers, d: a number }` (finite or not: see above). */
function isPlaneShape(plane: unknown): boolean {
  if (typeof plane !== 'object' || plane === null) return false;
  const p = plane as { normal?: unknown; d?: unknown };
  return isVec3Shape(p.normal) && typeof p.d === 'number';
}

/** The result for the kernel's code (t in OUT[0]). */
function planeResult(ray: Ray, code: number): RayPlaneResult {
  const t = OUT[0];
  if (code === HIT) {
    const o = ray.origin, v = ray.direction;
    return { kind: 'hit', t, point: [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]] };
  }
  switch (code) {
    // (An object literal, not `{ ...miss(…), t }`: V8 builds a spread with an extra key ~100× slower.)
    case MISS_BEHIND: return { kind: 'miss', reason: 'behind-origin', message: 'the plane is behind the ray origin (t < 0)', t };
    case MISS_PARALLEL: return PARALLEL;
    case MISS_IN_PLANE: return IN_PLANE;
    case MISS_ZERO_NORMAL: return ZERO_NORMAL;
    case MISS_ZERO_DIRECTION: return ZERO_DIRECTION;
    case MISS_T_OVERFLOW: return T_OVERFLOW;
    default: return POINT_OVERFLOW;
  }
}

const PLANE = new Float64Array(PLANE_LENGTH);
const OUT = new Float64Array(PLANE_OUT_LENGTH), T_OUT = new Float64Array(1);

// The misses that carry no numbers, built once (frozen).
const PARALLEL = Object.freeze(miss('parallel', 'the ray is parallel to the plane: N • v = 0, and P0 is not on it'));
const IN_PLANE = Object.freeze(miss('in-plane', 'the ray lies in the plane: N • v = 0 and N • P0 = D'));
const ZERO_NORMAL = Object.freeze(miss('degenerate', 'the plane normal N is the zero vector, so there is no plane'));
const ZERO_DIRECTION = Object.freeze(miss('degenerate', 'the ray direction v is the zero vector'));
const T_OVERFLOW = Object.freeze(miss('degenerate', OVERFLOW_MESSAGE));
const POINT_OVERFLOW = Object.freeze(miss('degenerate', POINT_OVERFLOW_MESSAGE));
