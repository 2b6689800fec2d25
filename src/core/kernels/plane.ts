/**
 * The ray–plane kernel (SPEC topic 21), shared by intersectRayPlane and intersectRaysPlane:
 * plane `N • P = d`, ray `P0 + t v`, `t = (d − N • P0) / (N • v)`.
 *
 * In the ordinary range (|N|², |v|² within 1e±100, |P0| and |d| far from overflow) the notes'
 * formula is used as it stands — the fewest roundings, exact for small integers — with the
 * parallel test `(N • v)² ≤ tol² |N|² |v|²` (no square root). Elsewhere the unit normal and
 * the unit direction keep every product in range (t rescaled by |v| at the end).
 * @internal
 */
import type { Plane } from '../types';
import { RELATIVE_TOLERANCE } from '../tolerance';
import {
  HIT, MISS_BEHIND, MISS_IN_PLANE, MISS_PARALLEL, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, MISS_ZERO_NORMAL,
  isFiniteRayPoint, norm3,
} from './scalar';

const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/** The length of a prepared plane `[Nx, Ny, Nz, d]`. */
export const PLANE_LENGTH = 4;

/** Prepares a validated plane into `p`. */
export function preparePlane(plane: Plane, p: Float64Array): Float64Array {
  const n = plane.normal;
  p[0] = n[0]; p[1] = n[1]; p[2] = n[2]; p[3] = plane.d;
  return p;
}

/** The length of the plane kernel's `out`: `[t, code]` of the last ray. */
export const PLANE_OUT_LENGTH = 2;

/**
 * Rays `first … first + count − 1` (origins in `o`, directions in `v`) against the prepared
 * plane `N • P = d`: t into `tOut[i]` (Infinity for a miss); returns the number of hits. `out`
 * holds the last ray's `[t, HIT or miss code]` (on MISS_BEHIND, t is the negative t at which
 * the line meets the plane). The loop is inside the kernel, as for the sphere (sphere.ts); its
 * one call of {@link planeRoot} is inlined.
 */
export function planeRays(
  p: Float64Array, o: Float64Array, v: Float64Array, first: number, count: number, tOut: Float64Array, out: Float64Array,
): number {
  const nx = p[0], ny = p[1], nz = p[2], d = p[3];
  const nn = nx * nx + ny * ny + nz * nz;
  let hits = 0;
  for (let i = first, j = 3 * first, end = first + count; i < end; i++, j += 3) {
    const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = v[j], vy = v[j + 1], vz = v[j + 2];
    let code = planeRoot(nx, ny, nz, nn, d, ox, oy, oz, vx, vy, vz, out);
    if (code === PLANE_COLD) code = planeCold(nx, ny, nz, d, ox, oy, oz, vx, vy, vz, out);
    out[1] = code;
    if (code === HIT) { tOut[i] = out[0]; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/** Not a result: outside the ordinary range, or a t that may overflow ({@link planeCold} decides). */
export const PLANE_COLD = -100;

/**
 * The ray `P0 + t v` against the plane `N • P = d` (`nn = |N|²`) in the ordinary range: HIT with
 * t in `out[0]`, MISS_BEHIND (the negative t in `out[0]`), MISS_PARALLEL, MISS_IN_PLANE, or
 * PLANE_COLD. Small, so that V8 inlines it into its two callers (the loop above and
 * intersectRayPlane), which therefore give the same doubles. In the ordinary range every input
 * is finite (|N|², |v|², |d| and |P0| are bounded), so intersectRayPlane checks finiteness only
 * on the cold path.
 */
export function planeRoot(
  nx: number, ny: number, nz: number, nn: number, d: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  const vv = vx * vx + vy * vy + vz * vz;
  if (!(nn > 1e-100 && nn < 1e100 && Math.abs(d) < 1e250 && vv > 1e-100 && vv < 1e100 &&
      Math.abs(ox) < 1e200 && Math.abs(oy) < 1e200 && Math.abs(oz) < 1e200)) return PLANE_COLD;
  const dn = nx * vx + ny * vy + nz * vz;
  const gap = d - (nx * ox + ny * oy + nz * oz);
  if (dn * dn <= TOL2 * nn * vv) {
    // Parallel. In the plane when N̂ • P0 = d / |N| relative to |P0| + |d| / |N|.
    return Math.abs(gap) <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) * Math.sqrt(nn) + Math.abs(d)) ? MISS_IN_PLANE : MISS_PARALLEL;
  }
  // `+ 0`: P0 on the plane gives gap = 0 and, when N • v < 0, t = −0; a hit reports t = 0.
  const t = gap / dn + 0;
  out[0] = t;
  // |t v| ≤ |gap| |v| / |N • v| is finite here unless the ray is all but parallel: check t.
  // A t that underflowed to 0 (gap ≠ 0) has lost its sign: the cold path decides from gap.
  return Math.abs(t) < 1e250 && (t !== 0 || gap === 0) ? (t < 0 ? MISS_BEHIND : HIT) : PLANE_COLD;
}

/** After {@link planeRoot} gave PLANE_COLD: the final code (cold). */
function planeCold(
  nx: number, ny: number, nz: number, d: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  const nn = nx * nx + ny * ny + nz * nz, vv = vx * vx + vy * vy + vz * vz;
  if (!(nn > 1e-100 && nn < 1e100 && Math.abs(d) < 1e250 && vv > 1e-100 && vv < 1e100 &&
      Math.abs(ox) < 1e200 && Math.abs(oy) < 1e200 && Math.abs(oz) < 1e200)) return rayPlaneScaled(nx, ny, nz, d, ox, oy, oz, vx, vy, vz, out);
  return finishPlane(out[0], d - (nx * ox + ny * oy + nz * oz), nx * vx + ny * vy + nz * vz, ox, oy, oz, vx, vy, vz);
}

/** {@link planeRoot} outside the ordinary range: with the unit normal and the unit direction. */
function rayPlaneScaled(
  nx: number, ny: number, nz: number, d: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  if (nx === 0 && ny === 0 && nz === 0) return MISS_ZERO_NORMAL;
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  const ln = norm3(nx, ny, nz);
  const lv = norm3(vx, vy, vz);
  const ux = nx / ln, uy = ny / ln, uz = nz / ln;
  const dd = d / ln;
  const cos = (ux * vx + uy * vy + uz * vz) / lv; // N̂ • v̂
  const gap = dd - (ux * ox + uy * oy + uz * oz); // signed distance from P0 to the plane, along N̂
  if (!(Math.abs(cos) > RELATIVE_TOLERANCE)) {
    return Math.abs(gap) <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) + Math.abs(dd)) ? MISS_IN_PLANE : MISS_PARALLEL;
  }
  const t = gap / cos / lv + 0;
  out[0] = t;
  return finishPlane(t, gap, cos, ox, oy, oz, vx, vy, vz);
}

/**
 * The checks of a t = gap / dn that may be extreme: overflow (either sign: a behind-origin miss
 * carries its t), behind the origin (decided by the signs of gap and dn, which a t that
 * underflowed to 0 no longer has), a point that overflows.
 */
function finishPlane(t: number, gap: number, dn: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number): number {
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  if (gap !== 0 && gap < 0 !== dn < 0) return MISS_BEHIND;
  return isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t) ? HIT : MISS_POINT_OVERFLOW;
}
