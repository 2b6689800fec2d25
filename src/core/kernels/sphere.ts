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
import type { Ellipsoid, Sphere } from '../types';
import { ROUNDING_TOLERANCE } from '../tolerance';
import { rangeScale } from '../intersections/results';
import {
  HIT, MISS_BEHIND, MISS_NO_ROOTS, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_TOO_FLAT, MISS_ZERO_DIRECTION, isFiniteRayPoint,
} from './scalar';

/** The length of a prepared quadric `[cx, cy, cz, r, a, b, c, kind]`. */
export const QUADRIC_LENGTH = 8;
const SPHERE = 0, ELLIPSOID = 1;

/** Prepares a validated sphere (C, r) into `q`. */
export function prepareSphere(sphere: Sphere, q: Float64Array): Float64Array {
  const c = sphere.center;
  q[0] = c[0]; q[1] = c[1]; q[2] = c[2]; q[3] = sphere.radius; q[4] = 1; q[5] = 1; q[6] = 1; q[7] = SPHERE;
  return q;
}

/** Prepares a validated ellipsoid (C, half-axes a, b, c > 0) into `q`: the unit sphere in scaled space. */
export function prepareEllipsoid(ellipsoid: Ellipsoid, q: Float64Array): Float64Array {
  const c = ellipsoid.center, r = ellipsoid.radii;
  q[0] = c[0]; q[1] = c[1]; q[2] = c[2]; q[3] = 1; q[4] = r[0]; q[5] = r[1]; q[6] = r[2]; q[7] = ELLIPSOID;
  return q;
}

/** The length of the quadric kernel's `out`, with the last ray's code: `[t, other, inside, code]`. */
export const QUADRIC_RAYS_OUT_LENGTH = 4;

/**
 * Rays `first … first + count − 1` (origins in `o`, directions in `d`, 3 numbers a ray) against
 * a prepared sphere or ellipsoid `q`: the smallest root t ≥ 0 of
 * `|w|² t² − 2 (A • w) t + (|A|² − r²) = 0` (the far one when P0 is inside), with A = C − P0 and
 * w = v for the sphere, `A = (C − P0) M`, `w = v M`, r = 1 for the ellipsoid (topic 20), into
 * `tOut[i]` (Infinity for a miss). Returns the number of hits; `out` holds the last ray's
 * `[t, other root, inside, HIT or miss code]` (the per-call functions pass one ray).
 *
 * The loop is inside the kernel (performance): the tracer calls it once per object and wave,
 * so nothing depends on V8 inlining a kernel into the tracer's loops (a kernel it does not
 * inline gets its doubles boxed, one allocation each). Its one call of {@link sphereRoots} is
 * inlined here (a small function, the only call site of this loop). Extremes go to cold functions.
 */
export function quadricRays(
  q: Float64Array, o: Float64Array, d: Float64Array, first: number, count: number, tOut: Float64Array, out: Float64Array,
): number {
  const cx = q[0], cy = q[1], cz = q[2], r = q[3], ea = q[4], eb = q[5], ec = q[6];
  const rr = r * r;
  let hits = 0;
  if (q[7] !== ELLIPSOID) {
    // The sphere: A = C − P0, w = v.
    for (let i = first, j = 3 * first, end = first + count; i < end; i++, j += 3) {
      const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
      const ax = cx - ox, ay = cy - oy, az = cz - oz;
      let code = sphereRoots(ax, ay, az, vx, vy, vz, r, rr, Math.abs(ox) + Math.abs(oy) + Math.abs(oz), out);
      if (code <= CHECK_ROOTS) code = quadricCold(code, ax, ay, az, vx, vy, vz, r, ox, oy, oz, vx, vy, vz, out);
      out[3] = code;
      if (code === HIT) { tOut[i] = out[0]; hits++; } else tOut[i] = Infinity;
    }
    return hits;
  }
  for (let i = first, j = 3 * first, end = first + count; i < end; i++, j += 3) {
    const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
    let code = HIT;
    ray: {
      // The ellipsoid: the unit sphere in the space scaled by M = diag(1/a, 1/b, 1/c).
      if (vx === 0 && vy === 0 && vz === 0) { code = MISS_ZERO_DIRECTION; break ray; }
      const ax = (cx - ox) / ea, ay = (cy - oy) / eb, az = (cz - oz) / ec, wx = vx / ea, wy = vy / eb, wz = vz / ec;
      if (!(wx - wx + (wy - wy) + (wz - wz) + (ax - ax) + (ay - ay) + (az - az) === 0) || (wx === 0 && wy === 0 && wz === 0)) { code = MISS_TOO_FLAT; break ray; }
      code = sphereRoots(ax, ay, az, wx, wy, wz, r, rr, Math.abs(ox) + Math.abs(oy) + Math.abs(oz), out);
      if (code <= CHECK_ROOTS) code = quadricCold(code, ax, ay, az, wx, wy, wz, r, ox, oy, oz, vx, vy, vz, out);
    }
    out[3] = code;
    if (code === HIT) { tOut[i] = out[0]; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/** Not a result: the roots are in `out` but overflow is not ruled out ({@link checkRoots} decides). */
export const CHECK_ROOTS = -100;
/** Not a result: outside the ordinary range ({@link quadricRootsScaled} decides). */
export const OUT_OF_RANGE = -101;

/**
 * The quadric's roots in the ordinary range (`A = C − P0` or its scaled form, `w` = v or v M,
 * `r` and `rr = r²`, `om = |P0|₁`): HIT with `out = [t, other root, 1 when P0 is inside]`,
 * MISS_NO_ROOTS, MISS_BEHIND, or CHECK_ROOTS / OUT_OF_RANGE (then {@link quadricCold}). Small,
 * so that V8 inlines it into its two callers: the loop above and intersectRaySphere, which
 * therefore give the same doubles. In the ordinary range every input is finite (|v|² and
 * |A|² + r² are), which is what lets intersectRaySphere check finiteness only on the cold path.
 */
export function sphereRoots(
  ax: number, ay: number, az: number, wx: number, wy: number, wz: number, r: number, rr: number, om: number, out: Float64Array,
): number {
  const qa = wx * wx + wy * wy + wz * wz; // |v|²
  const aa = ax * ax + ay * ay + az * az; // |A|²
  // The scale of the problem, max(|A|, r)², and |v|² within 1e±100: no square overflows,
  // and none that matters underflows. (v = 0 fails it too: the scaled path reports it.)
  const m = aa + rr;
  if (!(qa > 1e-100 && qa < 1e100 && m > 1e-100 && m < 1e100)) return OUT_OF_RANGE;
  const qb = ax * wx + ay * wy + az * wz; // A • v (the notes' "b", without the factor −2)
  const lim = qa * rr; // |v|² r²
  // A clear miss first, cheaply (performance): |A|² |v|² − (A • v)² is |A × v|² (Lagrange's
  // identity) up to cancellation, within 15 u |A|² |v|² of it (u = 2⁻⁵³), as is the robust
  // |A × v|² below: a margin of ROUNDING_TOLERANCE (64 u) |A|² |v|² above |v|² r² means that
  // the robust discriminant below is negative too — the same decision, fewer operations.
  if (aa * qa - qb * qb - lim > ROUNDING_TOLERANCE * (aa * qa)) return MISS_NO_ROOTS;
  // Discriminant (b² − a c) = |v|² (r² − l²), l = |A − (b/a) v| the distance from C to the
  // line (Haines et al., eq. 7.5), with |v|² l² = |A × v|² (Lagrange's identity): no
  // cancellation between b² and a c, and no division before the square root.
  const px = ay * wz - az * wy, py = az * wx - ax * wz, pz = ax * wy - ay * wx;
  const disc = lim - (px * px + py * py + pz * pz);
  if (!(disc >= 0)) return MISS_NO_ROOTS;
  const qc = aa - rr; // |A|² − r²
  // big = b + sign(b) sqrt(disc) adds same signs (no cancellation). The far root big / |v|²
  // has the sign of big, the near root (|A|² − r²) / big the sign of qc · big: the signs say
  // which is the smallest t ≥ 0. big = 0: a tangent at the origin, both roots 0.
  const big = qb + (qb >= 0 ? 1 : -1) * Math.sqrt(disc);
  if (big < 0 && qc > 0) return MISS_BEHIND;
  const far = big === 0 ? 0 : big / qa, near = big === 0 ? 0 : qc / big;
  const hitIsFar = big > 0 && qc < 0;
  // `+ 0` turns a root of −0 (P0 on the surface) into 0, so a hit never reports t = −0.
  out[0] = (hitIsFar ? far : near) + 0;
  out[1] = (hitIsFar ? near : far) + 0;
  out[2] = qc < 0 || big < 0 ? 1 : 0;
  // |A|, r < 1e50 and |v| > 1e-50 bound the far root's |t v| by 3e50: a near root below
  // 1e250 and |P0| < 1e300 make both points P0 + t v finite without computing them.
  return Math.abs(near) < 1e250 && om < 1e300 ? HIT : CHECK_ROOTS;
}

/** After {@link sphereRoots} gave CHECK_ROOTS or OUT_OF_RANGE: the final code (cold). */
export function quadricCold(
  code: number, ax: number, ay: number, az: number, wx: number, wy: number, wz: number, r: number,
  ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  if (code === OUT_OF_RANGE) code = quadricRootsScaled(ax, ay, az, wx, wy, wz, r, out);
  return code === CHECK_ROOTS ? checkRoots(ox, oy, oz, vx, vy, vz, out) : code;
}

/**
 * {@link quadricRays} outside the ordinary range: A and r scaled by ka, v by kv, exact powers of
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

/** HIT when both roots in `out` and both points `P0 + t v` are finite (cold: its doubles are boxed). */
function checkRoots(ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array): number {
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
