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
import { rangeScale } from '../scale';
import {
  HIT, MISS_BEHIND, MISS_NO_ROOTS, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, isFiniteRayPoint,
} from './scalar';

/** The length of a prepared quadric `[cx, cy, cz, r, a, b, c, kind]`. */
export const QUADRIC_LENGTH = 8;
const SPHERE = 0;
/** `q[7]` of a prepared ellipsoid (0 for a sphere). */
export const ELLIPSOID = 1;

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

/** Not a result: the roots are in `out` but overflow is not ruled out ({@link checkRoots} decides). */
export const CHECK_ROOTS = -100;
/** Not a result: outside the ordinary range ({@link quadricRootsScaled} decides). */
export const OUT_OF_RANGE = -101;

/**
 * The quadric's roots in the ordinary range (`A = C − P0` or its scaled form, `w` = v or v M,
 * `r` and `rr = r²`): HIT with `out = [t, other root, 1 when P0 is inside]` (for |P0| below
 * 1e300: the callers check it), MISS_NO_ROOTS, MISS_BEHIND, or CHECK_ROOTS / OUT_OF_RANGE
 * (then {@link quadricCold}). Small, so that V8 inlines it into its callers (intersectRaySphere,
 * the ellipsoid loop, and each ray of the sphere loop that its fast path leaves: the two loops
 * are in quadric-rays.ts). In the ordinary range every input is finite (|v|² and |A|² + r²
 * are), which is what lets intersectRaySphere check finiteness only on the cold path.
 */
export function sphereRoots(
  ax: number, ay: number, az: number, wx: number, wy: number, wz: number, r: number, rr: number, out: Float64Array,
): number {
  const qa = wx * wx + wy * wy + wz * wz; // |v|²
  const aa = ax * ax + ay * ay + az * az; // |A|²
  const qb = ax * wx + ay * wy + az * wz; // A • v (the notes' "b", without the factor −2)
  if (!isOrdinary(qa, aa + rr)) return OUT_OF_RANGE;
  if (isClearMiss(qa, aa, qb, rr)) return MISS_NO_ROOTS;
  return sphereHit(ax, ay, az, wx, wy, wz, qa, aa, qb, rr, out);
}

/**
 * The ordinary range, from `qa = |v|²` and `m = |A|² + r²` (the scale of the problem, about
 * max(|A|, r)²): their sum below 2e100, their product above 1e-200 (so each lies within
 * 1e-300 … 2e100; it holds wherever both lie within 1e±100). No square or product below then
 * overflows, and none that matters underflows. (v = 0 fails it: the scaled path reports it; so
 * do NaN and ±Infinity.) Two comparisons, not four: the sphere loop makes them for every ray.
 */
export function isOrdinary(qa: number, m: number): boolean {
  return qa + m < 2e100 && qa * m > 1e-200;
}

/**
 * A clear miss, with as few operations as a miss can take (performance: most rays of a scene
 * miss a given sphere), from `qa = |v|²`, `aa = |A|²`, `qb = A • v` and `rr = r²` in the ordinary
 * range. |A|² |v|² − (A • v)² is |A × v|² (Lagrange's identity) up to cancellation, within 15 u
 * |A|² |v|² of it (u = 2⁻⁵³), and the robust |A × v|² of {@link sphereHit} within 9 u |A|² |v|².
 * So (|A|² (1 − 64 u) − r²) |v|² > (A • v)² as computed (its own roundings: another 9 u) means
 * |A × v|² − r² |v|² > 48 u |A|² |v|² exactly, and the robust discriminant is negative too —
 * the same decision, in 4 operations after the three dot products. (A claim needs |A|² above
 * r² (1 − 64 u)⁻¹, so above half the range's m: |A|² |v|² is then far from underflow.)
 */
export function isClearMiss(qa: number, aa: number, qb: number, rr: number): boolean {
  return (aa * CLEAR_MISS - rr) * qa > qb * qb;
}

/** 1 − 64 u, exactly (ROUNDING_TOLERANCE is 64 u = 32 ε): {@link isClearMiss}' margin. */
export const CLEAR_MISS = 1 - ROUNDING_TOLERANCE;

/**
 * The roots of a ray in the ordinary range that is not a clear miss ({@link sphereRoots} has
 * the arguments; qa, aa, qb as in {@link isClearMiss}), as sphereRoots returns them. The sphere
 * loop's fast path (quadric-rays.ts) makes the same operations in the same order for the rays
 * whose near root is below 1e250 (big ≠ 0), and leaves the others to this function.
 */
export function sphereHit(
  ax: number, ay: number, az: number, wx: number, wy: number, wz: number, qa: number, aa: number, qb: number, rr: number, out: Float64Array,
): number {
  // Discriminant (b² − a c) = |v|² (r² − l²), l = |A − (b/a) v| the distance from C to the
  // line (Haines et al., eq. 7.5), with |v|² l² = |A × v|² (Lagrange's identity): no
  // cancellation between b² and a c, and no division before the square root.
  const px = ay * wz - az * wy, py = az * wx - ax * wz, pz = ax * wy - ay * wx;
  const disc = qa * rr - (px * px + py * py + pz * pz);
  if (!(disc >= 0)) return MISS_NO_ROOTS;
  const qc = aa - rr; // |A|² − r²
  // big = b + sign(b) sqrt(disc) adds same signs (no cancellation). The far root big / |v|²
  // has the sign of big, the near root (|A|² − r²) / big the sign of qc · big: the signs say
  // which is the smallest t ≥ 0. big = 0: a tangent at the origin, both roots 0.
  const big = qb >= 0 ? qb + Math.sqrt(disc) : qb - Math.sqrt(disc);
  if (big < 0 && qc > 0) return MISS_BEHIND;
  const near = big === 0 ? 0 : qc / big;
  const hitIsFar = big > 0 && qc < 0;
  // `+ 0` turns a root of −0 (P0 on the surface) into 0, so a hit never reports t = −0.
  out[0] = (hitIsFar ? big / qa : near) + 0;
  out[1] = (hitIsFar ? near : big === 0 ? 0 : big / qa) + 0;
  out[2] = qc < 0 || big < 0 ? 1 : 0;
  // |A|, r < 1.5e50 bound the far root's |t v| = |big| / |v| by 3e50: a near root below 1e250
  // and |P0| < 1e300 make both points P0 + t v finite without computing them.
  return Math.abs(near) < 1e250 ? HIT : CHECK_ROOTS;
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
  const big = qb >= 0 ? qb + Math.sqrt(disc) : qb - Math.sqrt(disc);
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
