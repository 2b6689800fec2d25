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
  MISS_BEHIND, MISS_IN_PLANE, MISS_PARALLEL, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, isFiniteRayPoint, norm3,
} from './scalar';

/** The plane's normal is the zero vector. */
export const MISS_ZERO_NORMAL = -11;

/** Set by {@link rayPlaneKernel} on MISS_BEHIND: the (negative) t at which the line meets the plane. */
export const planeKernelOut = new Float64Array(1);

const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/** The ray against the plane `N • P = d`: the hit's t, or a miss code (scalar.ts, and above). */
export function rayPlaneKernel(
  nx: number, ny: number, nz: number, d: number, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number,
): number {
  if (nx === 0 && ny === 0 && nz === 0) return MISS_ZERO_NORMAL;
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  const nn = nx * nx + ny * ny + nz * nz;
  const vv = vx * vx + vy * vy + vz * vz;
  let t: number;
  if (nn > 1e-100 && nn < 1e100 && vv > 1e-100 && vv < 1e100 && Math.abs(d) < 1e250 &&
      Math.abs(ox) < 1e200 && Math.abs(oy) < 1e200 && Math.abs(oz) < 1e200) {
    const dn = nx * vx + ny * vy + nz * vz;
    const gap = d - (nx * ox + ny * oy + nz * oz);
    if (dn * dn <= TOL2 * nn * vv) {
      // Parallel. In the plane when N̂ • P0 = d / |N| relative to |P0| + |d| / |N|.
      const ln = Math.sqrt(nn);
      return Math.abs(gap) <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) * ln + Math.abs(d)) ? MISS_IN_PLANE : MISS_PARALLEL;
    }
    // `+ 0`: P0 on the plane gives gap = 0 and, when N • v < 0, t = −0; a hit reports t = 0.
    t = gap / dn + 0;
  } else {
    const ln = norm3(nx, ny, nz);
    const lv = norm3(vx, vy, vz);
    const ux = nx / ln, uy = ny / ln, uz = nz / ln;
    const dd = d / ln;
    const cos = (ux * vx + uy * vy + uz * vz) / lv; // N̂ • v̂
    const gap = dd - (ux * ox + uy * oy + uz * oz); // signed distance from P0 to the plane, along N̂
    if (!(Math.abs(cos) > RELATIVE_TOLERANCE)) {
      return Math.abs(gap) <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) + Math.abs(dd)) ? MISS_IN_PLANE : MISS_PARALLEL;
    }
    t = gap / cos / lv + 0;
  }
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  if (t < 0) {
    planeKernelOut[0] = t;
    return MISS_BEHIND;
  }
  if (!isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t)) return MISS_POINT_OVERFLOW;
  return t;
}
