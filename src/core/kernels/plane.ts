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
import { RELATIVE_TOLERANCE } from '../tolerance';
import {
  HIT, MISS_BEHIND, MISS_IN_PLANE, MISS_PARALLEL, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, MISS_ZERO_NORMAL,
  isFiniteRayPoint, norm3,
} from './scalar';

const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/**
 * The ray `P0 + t v` against the plane `N • P = d`: HIT with t in out[0], or a miss code
 * (scalar.ts); on MISS_BEHIND out[0] is the (negative) t at which the line meets the plane.
 */
export function rayPlane(
  nx: number, ny: number, nz: number, d: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  const nn = nx * nx + ny * ny + nz * nz;
  const vv = vx * vx + vy * vy + vz * vz;
  if (!(nn > 1e-100 && nn < 1e100 && vv > 1e-100 && vv < 1e100 && Math.abs(d) < 1e250 &&
      Math.abs(ox) < 1e200 && Math.abs(oy) < 1e200 && Math.abs(oz) < 1e200)) {
    return rayPlaneScaled(nx, ny, nz, d, ox, oy, oz, vx, vy, vz, out);
  }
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
  if (!(Math.abs(t) < 1e250)) return finishPlane(t, ox, oy, oz, vx, vy, vz);
  return t < 0 ? MISS_BEHIND : HIT;
}

/** {@link rayPlane} outside the ordinary range: with the unit normal and the unit direction. */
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
  return finishPlane(t, ox, oy, oz, vx, vy, vz);
}

/** The checks of a t that may be extreme: overflow, behind the origin, a point that overflows. */
function finishPlane(t: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number): number {
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  if (t < 0) return MISS_BEHIND;
  return isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t) ? HIT : MISS_POINT_OVERFLOW;
}
