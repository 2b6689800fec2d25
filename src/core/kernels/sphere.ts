/**
 * The ray–sphere and ray–ellipsoid kernels (SPEC topics 18, 20), shared by intersectRaySphere /
 * intersectRayEllipsoid and the batch functions intersectRaysSphere / intersectRaysEllipsoid.
 *
 * The roots of `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0`, `A = C − P0`, in the stable form of
 * Haines et al., "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7):
 * the discriminant from the distance between the centre and the line, `|A − (A • v / |v|²) v|`,
 * instead of `b² − ac`; the near root from the product of the roots, `c / far`, instead of a
 * difference of nearly equal numbers; inputs scaled by exact powers of two when their squares
 * could leave the floating-point range.
 * @internal
 */
import { rangeScale } from '../intersections/results';
import {
  MISS_BEHIND, MISS_NO_ROOTS, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, isFiniteRayPoint,
} from './scalar';

/** An ellipsoid too flat for the floating-point range (`v M` or `P0 M` overflows, or `v M = 0`). */
export const MISS_TOO_FLAT = -10;

/**
 * Set by every kernel below on a hit: `[other root, 1 when P0 is inside else 0]`, for the
 * per-call results (`other`, `inside`).
 */
export const rootsKernelOut = new Float64Array(2);

/** Ray `P0 + t v` against the sphere (C, r): the smallest t ≥ 0, or a miss code (scalar.ts). */
export function raySphereKernel(
  ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, cx: number, cy: number, cz: number, r: number,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  return quadraticHit(cx - ox, cy - oy, cz - oz, vx, vy, vz, r, ox, oy, oz, vx, vy, vz);
}

/**
 * Ray against the axis-aligned ellipsoid (C, half-axes a, b, c > 0), SPEC topic 20: with
 * `M = diag(1/a, 1/b, 1/c)` the unit sphere at C M seen from P0 M along `v M`; the same t.
 */
export function rayEllipsoidKernel(
  ox: number, oy: number, oz: number, vx: number, vy: number, vz: number,
  cx: number, cy: number, cz: number, a: number, b: number, c: number,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  const wx = vx / a, wy = vy / b, wz = vz / c;
  // A = C M − P0 M: the unit sphere's centre seen from the scaled origin.
  const ax = (cx - ox) / a, ay = (cy - oy) / b, az = (cz - oz) / c;
  if (!(wx - wx + (wy - wy) + (wz - wz) + (ax - ax) + (ay - ay) + (az - az) === 0) || (wx === 0 && wy === 0 && wz === 0)) return MISS_TOO_FLAT;
  return quadraticHit(ax, ay, az, wx, wy, wz, 1, ox, oy, oz, vx, vy, vz);
}

/**
 * The smallest root t ≥ 0 of `|w|² t² − 2 (A • w) t + (|A|² − r²) = 0` (stable form, see the
 * module comment), its point taken on the unscaled ray (o, v).
 */
function quadraticHit(
  ax0: number, ay0: number, az0: number, vx0: number, vy0: number, vz0: number, r: number,
  ox: number, oy: number, oz: number, vx: number, vy: number, vz: number,
): number {
  // Exact power-of-two scaling: A and r by ka, v by kv; then t = t_s · kv / ka.
  const ka = rangeScale(Math.max(Math.abs(ax0), Math.abs(ay0), Math.abs(az0), r));
  const kv = rangeScale(Math.max(Math.abs(vx0), Math.abs(vy0), Math.abs(vz0)));
  const ax = ax0 * ka, ay = ay0 * ka, az = az0 * ka, rs = r * ka;
  const wx = vx0 * kv, wy = vy0 * kv, wz = vz0 * kv;
  const qa = wx * wx + wy * wy + wz * wz; // |v|²
  const qb = ax * wx + ay * wy + az * wz; // A • v (the notes' "b", without the factor −2)
  const la = Math.sqrt(ax * ax + ay * ay + az * az);
  const qc = (la - rs) * (la + rs); // |A|² − r², factored so it does not cancel near the surface
  // Discriminant / |v|² = r² − |A − (b/a) v|²  (Haines et al., eq. 7.5).
  const k = qb / qa;
  const dx = ax - k * wx, dy = ay - k * wy, dz = az - k * wz;
  const dist = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (!(dist <= rs)) return MISS_NO_ROOTS; // (also for NaN inputs)
  const disc = qa * (rs - dist) * (rs + dist);
  const big = qb + (qb >= 0 ? 1 : -1) * Math.sqrt(disc); // no cancellation: same signs added
  let t0 = 0, t1 = 0; // big = 0: tangent at the origin
  if (big !== 0) {
    t0 = big / qa;
    t1 = qc / big;
  }
  // Undo the scaling one factor at a time (the single factor kv / ka could overflow to
  // Infinity, turning a root of 0 — P0 on the surface — into NaN).
  const r0 = (t0 * kv) / ka, r1 = (t1 * kv) / ka;
  return r0 <= r1 ? pickRoot(r0, r1, ox, oy, oz, vx, vy, vz) : pickRoot(r1, r0, ox, oy, oz, vx, vy, vz);
}

/**
 * Of two sorted roots, the smallest t ≥ 0 (the far one when P0 is inside): its t, or a miss
 * code. Both points `P0 + t v` must be finite (the per-call result reports both).
 */
export function pickRoot(t0: number, t1: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number): number {
  if (t1 < 0) return MISS_BEHIND;
  if (!(Math.abs(t0) < Infinity && Math.abs(t1) < Infinity)) return MISS_T_OVERFLOW;
  const inside = t0 < 0;
  // `+ 0` turns a root of −0 (P0 on the surface) into 0, so a hit never reports t = −0.
  const t = (inside ? t1 : t0) + 0;
  const other = (inside ? t0 : t1) + 0;
  if (!isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t) || !isFiniteRayPoint(ox, oy, oz, vx, vy, vz, other)) return MISS_POINT_OVERFLOW;
  rootsKernelOut[0] = other;
  rootsKernelOut[1] = inside ? 1 : 0;
  return t;
}
