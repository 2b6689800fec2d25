/**
 * What the scalar kernels share. A kernel is the arithmetic of one intersection, with no
 * validation and no allocation; the per-call functions (src/core/intersections) and the batch
 * functions (src/core/batch) both call it, so that both give the same double.
 *
 * Calling convention (performance): a kernel takes the ray and the shape as plain numbers (or a
 * prepared Float64Array), writes its numbers into `out` (`out[0]` = the hit's t, ≥ 0 and never
 * −0; further slots per kernel) and returns {@link HIT} or one of the negative miss codes below
 * (small integers). Its ordinary path is kept small enough for V8 to inline it into the caller's
 * loop: a function that is not inlined gets every double argument boxed (a heap allocation
 * each), which made a ten-argument kernel four times slower. Extreme inputs take separate
 * (cold) functions. Non-finite inputs (which the per-call functions reject before) give a miss
 * code, never NaN.
 * @internal
 */
/** The ray hits; its t is in `out[0]`. */
export const HIT = 0;
/** The ray misses the shape (the line passes it by, or the plane's point is off the polygon). */
export const MISS_OUTSIDE = -1;
/** The shape is behind the ray's origin (t < 0). */
export const MISS_BEHIND = -2;
/** The ray is parallel to the plane and off it. */
export const MISS_PARALLEL = -3;
/** The ray lies in the plane (reported only where the caller asks for it). */
export const MISS_IN_PLANE = -4;
/** The ray's direction is the zero vector. */
export const MISS_ZERO_DIRECTION = -5;
/** t overflows the floating-point range. */
export const MISS_T_OVERFLOW = -6;
/** t is finite but the point `P0 + t v` overflows. */
export const MISS_POINT_OVERFLOW = -7;
/** The ray runs in the polygon's plane but never crosses the polygon. */
export const MISS_IN_PLANE_OUTSIDE = -8;
/** The line meets the sphere or ellipsoid nowhere (negative discriminant). */
export const MISS_NO_ROOTS = -9;
/** An ellipsoid too flat for the floating-point range (`v M` or `P0 M` overflows, or `v M = 0`). */
export const MISS_TOO_FLAT = -10;
/** The plane's normal is the zero vector. */
export const MISS_ZERO_NORMAL = -11;

/**
 * `|(x, y, z)|` without overflow or underflow: the plain square root in the ordinary range,
 * otherwise scaled by the largest component (±Infinity gives Infinity, NaN gives NaN).
 */
export function norm3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  if (s > 1e-290 && s < 1e290) return Math.sqrt(s);
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0 || m === Infinity) return m;
  const a = x / m, b = y / m, c = z / m;
  return m * Math.sqrt(a * a + b * b + c * c);
}

/** True when `P0 + t v` has three finite coordinates (`x − x` is 0 only for a finite x). */
export function isFiniteRayPoint(ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, t: number): boolean {
  const px = ox + t * vx, py = oy + t * vy, pz = oz + t * vz;
  return px - px + (py - py) + (pz - pz) === 0;
}

/** One ray as the kernels read it (origin, direction at index 0), for the per-call functions. */
export const RAY_ORIGIN = new Float64Array(3);
export const RAY_DIRECTION = new Float64Array(3);

/**
 * Copies a validated ray into {@link RAY_ORIGIN} and {@link RAY_DIRECTION}: the per-call
 * functions then call the same kernel as the batch ones, on the same kind of arrays.
 */
export function stageRay(origin: readonly number[], direction: readonly number[]): void {
  RAY_ORIGIN[0] = origin[0]; RAY_ORIGIN[1] = origin[1]; RAY_ORIGIN[2] = origin[2];
  RAY_DIRECTION[0] = direction[0]; RAY_DIRECTION[1] = direction[1]; RAY_DIRECTION[2] = direction[2];
}
