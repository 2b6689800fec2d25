/**
 * The ray–sphere and ray–ellipsoid kernels (SPEC topics 18, 20), shared by intersectRaySphere /
 * intersectRayEllipsoid and intersectRaysSphere / intersectRaysEllipsoid.
 *
 * The roots of `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0`, `A = C − P0`, in the stable form of
 * Haines et al., "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7):
 * the discriminant from the distance between the centre and the line (as `|A × v|² / |v|²`),
 * instead of `b² − ac`; the near root from the product of the roots, `c / far`, instead of a
 * difference of nearly equal numbers; inputs scaled by exact powers of two when their squares
 * could leave the floating-point range. An ellipsoid (half-axes a, b, c) is the unit sphere at
 * `C M` seen from `P0 M` along `v M`, `M = diag(1/a, 1/b, 1/c)`: the same t (topic 20).
 *
 * Each kernel writes `out = [t, other root, 1 when P0 is inside else 0]` and
 * returns HIT or a miss code (scalar.ts).
 * @internal
 */
import { rangeScale } from '../intersections/results';
import {
  HIT, MISS_BEHIND, MISS_NO_ROOTS, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_TOO_FLAT, MISS_ZERO_DIRECTION, isFiniteRayPoint,
} from './scalar';

/** The length of a quadric kernel's `out`. */
export const QUADRIC_OUT_LENGTH = 3;

/**
 * The ray `P0 + t v` against the axis-aligned ellipsoid (C, half-axes a, b, c > 0): the unit
 * sphere at C M seen from P0 M along v M, i.e. {@link quadricRoots} with `A = (C − P0) M`,
 * `w = v M`, r = 1, its points on the unscaled ray.
 */
export function rayEllipsoid(
  ox: number, oy: number, oz: number, vx: number, vy: number, vz: number,
  cx: number, cy: number, cz: number, a: number, b: number, c: number, out: Float64Array,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  const ax = (cx - ox) / a, ay = (cy - oy) / b, az = (cz - oz) / c;
  const wx = vx / a, wy = vy / b, wz = vz / c;
  if (!(wx - wx + (wy - wy) + (wz - wz) + (ax - ax) + (ay - ay) + (az - az) === 0) || (wx === 0 && wy === 0 && wz === 0)) return MISS_TOO_FLAT;
  const code = quadricRoots(ax, ay, az, wx, wy, wz, 1, Math.abs(ox) + Math.abs(oy) + Math.abs(oz), out);
  return code === CHECK_ROOTS ? checkRoots(ox, oy, oz, vx, vy, vz, out) : code;
}

/**
 * Not a result: {@link quadricRoots} could not rule out that a root or a point overflows; its
 * roots are in `out` for {@link checkRoots}, which the caller runs with the unscaled ray.
 */
export const CHECK_ROOTS = -100;

/**
 * The smallest root t ≥ 0 of `|w|² t² − 2 (A • w) t + (|A|² − r²) = 0` (the far one when P0 is
 * inside): HIT with `out = [t, other root, 1 when P0 is inside else 0]`, a miss code, or
 * CHECK_ROOTS. `om` is |P0|₁ (for the overflow bound). The ray–sphere kernel is this with
 * `A = C − P0`, `w = v`. The ordinary range only, small enough for V8 to inline (so that no
 * double is boxed); extremes, and w = 0, go to {@link quadricRootsScaled}.
 */
export function quadricRoots(
  ax: number, ay: number, az: number, wx: number, wy: number, wz: number, r: number, om: number, out: Float64Array,
): number {
  const qa = wx * wx + wy * wy + wz * wz; // |v|²
  const aa = ax * ax + ay * ay + az * az; // |A|²
  // The scale of the problem, max(|A|, r)², and |v|² within 1e±100: no square overflows, and
  // none that matters underflows.
  const m = aa + r * r;
  if (!(qa > 1e-100 && qa < 1e100 && m > 1e-100 && m < 1e100)) return quadricRootsScaled(ax, ay, az, wx, wy, wz, r, out);
  const qb = ax * wx + ay * wy + az * wz; // A • v (the notes' "b", without the factor −2)
  const qc = aa - r * r; // |A|² − r²
  // Discriminant (b² − a c) = |v|² (r² − l²), l = |A − (b/a) v| the distance from C to the line
  // (Haines et al., eq. 7.5), with |v|² l² = |A × v|² (Lagrange's identity): no cancellation
  // between b² and a c, and no division before the square root.
  const px = ay * wz - az * wy, py = az * wx - ax * wz, pz = ax * wy - ay * wx;
  const disc = qa * r * r - (px * px + py * py + pz * pz);
  if (!(disc >= 0)) return MISS_NO_ROOTS; // (also for NaN inputs)
  // big = b + sign(b) sqrt(disc) adds same signs (no cancellation). The far root big / |v|² has
  // the sign of big, the near root (|A|² − r²) / big the sign of qc · big: the signs say which
  // is the smallest t ≥ 0. big = 0: a tangent at the origin, both roots 0.
  const big = qb + (qb >= 0 ? 1 : -1) * Math.sqrt(disc);
  if (big < 0 && qc > 0) return MISS_BEHIND;
  const far = big === 0 ? 0 : big / qa, near = big === 0 ? 0 : qc / big;
  const hitIsFar = big > 0 && qc < 0;
  // `+ 0` turns a root of −0 (P0 on the surface) into 0, so a hit never reports t = −0.
  out[0] = (hitIsFar ? far : near) + 0;
  out[1] = (hitIsFar ? near : far) + 0;
  out[2] = qc < 0 || big < 0 ? 1 : 0;
  // |A|, r < 1e50 and |v| > 1e-50 bound the far root's |t v| by 3e50: a near root below 1e250
  // and |P0| < 1e300 make both points P0 + t v finite without computing them.
  return Math.abs(near) < 1e250 && om < 1e300 ? HIT : CHECK_ROOTS;
}

/**
 * {@link quadricRoots} outside the ordinary range: A and r scaled by ka, v by kv, exact powers of
 * two, then `t = t_s · kv / ka` (one factor at a time: the single factor kv / ka could overflow
 * to Infinity, turning a root of 0 — P0 on the surface — into NaN). Always CHECK_ROOTS on success.
 */
function quadricRootsScaled(ax0: number, ay0: number, az0: number, wx0: number, wy0: number, wz0: number, r0: number, out: Float64Array): number {
  if (wx0 === 0 && wy0 === 0 && wz0 === 0) return MISS_ZERO_DIRECTION;
  const ka = rangeScale(Math.max(Math.abs(ax0), Math.abs(ay0), Math.abs(az0), r0));
  const kv = rangeScale(Math.max(Math.abs(wx0), Math.abs(wy0), Math.abs(wz0)));
  const ax = ax0 * ka, ay = ay0 * ka, az = az0 * ka, r = r0 * ka;
  const wx = wx0 * kv, wy = wy0 * kv, wz = wz0 * kv;
  const qa = wx * wx + wy * wy + wz * wz;
  const qb = ax * wx + ay * wy + az * wz;
  const qc = ax * ax + ay * ay + az * az - r * r;
  const px = ay * wz - az * wy, py = az * wx - ax * wz, pz = ax * wy - ay * wx;
  const disc = qa * r * r - (px * px + py * py + pz * pz);
  if (!(disc >= 0)) return MISS_NO_ROOTS;
  const big = qb + (qb >= 0 ? 1 : -1) * Math.sqrt(disc);
  if (big < 0 && qc > 0) return MISS_BEHIND;
  const far = big === 0 ? 0 : (big / qa * kv) / ka;
  const near = big === 0 ? 0 : (qc / big * kv) / ka;
  const hitIsFar = big > 0 && qc < 0;
  out[0] = (hitIsFar ? far : near) + 0;
  out[1] = (hitIsFar ? near : far) + 0;
  out[2] = qc < 0 || big < 0 ? 1 : 0;
  return CHECK_ROOTS;
}

/** After CHECK_ROOTS: HIT when both roots in `out` and both points `P0 + t v` are finite. */
export function checkRoots(ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array): number {
  const t = out[0], other = out[1];
  if (!(Math.abs(t) < Infinity && Math.abs(other) < Infinity)) return MISS_T_OVERFLOW;
  return isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t) && isFiniteRayPoint(ox, oy, oz, vx, vy, vz, other) ? HIT : MISS_POINT_OVERFLOW;
}

/**
 * Of two sorted roots, the smallest t ≥ 0 (the far one when P0 is inside): HIT with
 * `out = [t, other, inside]`, or a miss code (for the geometric method of topic 19, which finds
 * its roots its own way).
 */
export function pickRoot(lo: number, hi: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array): number {
  if (hi < 0) return MISS_BEHIND;
  const inside = lo < 0;
  out[0] = (inside ? hi : lo) + 0;
  out[1] = (inside ? lo : hi) + 0;
  out[2] = inside ? 1 : 0;
  return checkRoots(ox, oy, oz, vx, vy, vz, out);
}
