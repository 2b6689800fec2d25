/**
 * The ray–convex polygon kernel (SPEC topic 22), shared by intersectRayPolygon and
 * intersectRaysPolygon. The polygon is prepared once ({@link preparePolygon}: its plane and its
 * edges' outward normals, in coordinates relative to its first vertex p₀), then each ray is
 * tested against the prepared data ({@link rayPolygonKernel}).
 *
 * Why it is built this way (the three defects an exact-arithmetic audit found in the earlier
 * version, issue 8):
 * - Everything is relative to p₀, and every tolerance is relative to the polygon's own size
 *   (its extent from p₀), not to the coordinates' magnitude: a unit triangle 1e12 from the
 *   origin is tested like one at the origin (the earlier tolerance grew with the coordinates and
 *   accepted points 1.4 units outside a unit triangle).
 * - The plane comes from a normal computed to full precision even for a sliver: when the plain
 *   fan sum cancels (|N| below 1e-4 of its terms), N is recomputed with compensated products
 *   (compensated.ts). A rounded normal tilts a sliver's plane by about ε / aspect about any
 *   axis, which moved the hit of a ray aimed at the centroid off the sliver.
 * - A ray lying in the plane is clipped against the edges with the polygon's tolerance (the
 *   earlier in-plane test scaled its tolerance with the ray origin's distance over the edge's
 *   length, and accepted rays passing outside small polygons).
 *
 * Layout of a prepared polygon (a Float64Array of {@link preparedPolygonLength}(n)):
 * `[n, p₀x, p₀y, p₀z, N̂x, N̂y, N̂z, tol, then per edge i: m̂x, m̂y, m̂z, h]` — N̂ the unit normal,
 * `tol = RELATIVE_TOLERANCE · extent`, m̂ᵢ the unit outward normal of edge i in the plane
 * (`ê(i) × N̂`, SPEC topics 11 and 15) and `hᵢ = m̂ᵢ • (pᵢ − p₀)`: a point q (relative to p₀)
 * is inside edge i when `m̂ᵢ • q − hᵢ ≤ tol`.
 * @internal
 */
import type { Vec3 } from '../types';
import { RELATIVE_TOLERANCE, ROUNDING_TOLERANCE } from '../tolerance';
import { polygonNormalUnchecked } from '../polygons';
import { accurateFanNormal } from './compensated';
import {
  MISS_BEHIND, MISS_IN_PLANE, MISS_IN_PLANE_OUTSIDE, MISS_OUTSIDE, MISS_PARALLEL, MISS_POINT_OVERFLOW,
  MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, isFiniteRayPoint, norm3,
} from './scalar';

/** {@link preparePolygon} succeeded. */
export const POLYGON_OK = 0;
/** Fewer than 3 vertices. */
export const POLYGON_TOO_FEW = 1;
/** No area: the vertices lie on one line (relative to the fan sum's terms, as polygonNormal). */
export const POLYGON_COLLINEAR = 2;

const HEADER = 8;
const EDGE = 4;

/** Below this |N| / Σ|pᵢ − p₀| |pᵢ₊₁ − p₀| the plain normal has lost digits: recompute it. */
const THIN = 1e-4;

/** The length of the Float64Array that {@link preparePolygon} fills for n vertices. */
export function preparedPolygonLength(n: number): number {
  return HEADER + EDGE * n;
}

/**
 * Prepares a polygon of finite 3D vertices into `out` (long enough: {@link preparedPolygonLength}).
 * Returns POLYGON_OK, POLYGON_TOO_FEW or POLYGON_COLLINEAR (then `out` is not usable). Allocates
 * only for polygons outside the ordinary range (extent beyond 1e±70 from p₀).
 */
export function preparePolygon(pts: readonly Vec3[], out: Float64Array): number {
  const n = pts.length;
  if (n < 3) return POLYGON_TOO_FEW;
  const p0 = pts[0];
  const p0x = p0[0], p0y = p0[1], p0z = p0[2];
  // The plain fan sum Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀), its non-degenerate scale Σ |pᵢ − p₀| |pᵢ₊₁ − p₀|
  // (as polygonNormal), and the extent max |pᵢ − p₀| (max-norm).
  let nx = 0, ny = 0, nz = 0, scale = 0;
  let ax = pts[1][0] - p0x, ay = pts[1][1] - p0y, az = pts[1][2] - p0z;
  let la = Math.sqrt(ax * ax + ay * ay + az * az);
  let ext = Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az));
  for (let i = 2; i < n; i++) {
    const bx = pts[i][0] - p0x, by = pts[i][1] - p0y, bz = pts[i][2] - p0z;
    nx += ay * bz - az * by;
    ny += az * bx - ax * bz;
    nz += ax * by - ay * bx;
    const lb = Math.sqrt(bx * bx + by * by + bz * bz);
    scale += la * lb;
    ext = Math.max(ext, Math.abs(bx), Math.abs(by), Math.abs(bz));
    ax = bx; ay = by; az = bz; la = lb;
  }
  let ln: number;
  if (ext > 1e-70 && ext < 1e70) {
    // Ordinary sizes: no square above overflows or underflows.
    ln = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (scale === 0 || ln <= RELATIVE_TOLERANCE * scale) return POLYGON_COLLINEAR;
    if (ln < THIN * scale) {
      accurateFanNormal(pts, out, 4);
      nx = out[4]; ny = out[5]; nz = out[6];
      ln = Math.sqrt(nx * nx + ny * ny + nz * nz);
    }
  } else {
    if (ext === 0) return POLYGON_COLLINEAR;
    // Extreme sizes: polygonNormal's rescaled fan sum (allocates; only here).
    const r = polygonNormalUnchecked(pts);
    nx = r.normal[0]; ny = r.normal[1]; nz = r.normal[2];
    ln = norm3(nx, ny, nz);
    if (r.scale === 0 || ln <= RELATIVE_TOLERANCE * r.scale) return POLYGON_COLLINEAR;
  }
  const ux = nx / ln, uy = ny / ln, uz = nz / ln;
  out[0] = n;
  out[1] = p0x; out[2] = p0y; out[3] = p0z;
  out[4] = ux; out[5] = uy; out[6] = uz;
  out[7] = RELATIVE_TOLERANCE * (ext < Infinity ? ext : Number.MAX_VALUE);
  for (let i = 0, k = HEADER; i < n; i++, k += EDGE) {
    const a = pts[i];
    const b = pts[i + 1 === n ? 0 : i + 1];
    let ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
    // Only its direction matters: if the difference overflowed, take it of the halved points.
    if (!(ex - ex + (ey - ey) + (ez - ez) === 0)) {
      ex = b[0] * 2 ** -600 - a[0] * 2 ** -600; ey = b[1] * 2 ** -600 - a[1] * 2 ** -600; ez = b[2] * 2 ** -600 - a[2] * 2 ** -600;
    }
    const le = norm3(ex, ey, ez);
    // A repeated vertex (zero edge) constrains nothing: m̂ = 0, h = 0.
    let mx = 0, my = 0, mz = 0, h = 0;
    if (le > 0) {
      ex /= le; ey /= le; ez /= le;
      // m = ê × N̂, the edge's outward normal in the plane (counter-clockwise about N).
      mx = ey * uz - ez * uy; my = ez * ux - ex * uz; mz = ex * uy - ey * ux;
      const lm = Math.sqrt(mx * mx + my * my + mz * mz);
      if (lm > 0) { mx /= lm; my /= lm; mz /= lm; } else { mx = 0; my = 0; mz = 0; }
      h = mx * (a[0] - p0x) + my * (a[1] - p0y) + mz * (a[2] - p0z);
    }
    out[k] = mx; out[k + 1] = my; out[k + 2] = mz; out[k + 3] = h;
  }
  return POLYGON_OK;
}

/**
 * Set by {@link rayPolygonKernel} on a hit: whether the ray lay in the polygon's plane (the hit
 * then comes from the in-plane clip, SPEC topic 22's "intersect the ray with each edge").
 */
export const polygonKernelState = { inPlane: false };

/**
 * The ray `P0 + t v` against a prepared polygon: the hit's t, or a miss code (scalar.ts).
 * `clip`: intersect a ray lying in the plane with the edges (else return MISS_IN_PLANE).
 */
export function rayPolygonKernel(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, clip: boolean,
): number {
  const vv = vx * vx + vy * vy + vz * vz;
  const lv = vv > 1e-290 && vv < 1e290 ? Math.sqrt(vv) : norm3(vx, vy, vz);
  if (!(lv > 0)) return MISS_ZERO_DIRECTION;
  // W = P0 − p₀: the ray origin relative to the polygon.
  const wx = ox - prep[1], wy = oy - prep[2], wz = oz - prep[3];
  const nx = prep[4], ny = prep[5], nz = prep[6];
  const dn = nx * vx + ny * vy + nz * vz; // N̂ • v
  const gap = -(nx * wx + ny * wy + nz * wz); // signed distance from P0 to the plane, along N̂
  const tol = prep[7];
  const n = prep[0];
  let t: number;
  polygonKernelState.inPlane = false;
  if (!(Math.abs(dn) > RELATIVE_TOLERANCE * lv)) {
    // Parallel to the plane (the cosine N̂ • v̂ is negligible). In the plane when P0's distance
    // is within the polygon's tolerance plus the rounding of that distance (≈ ε |W|).
    if (!(Math.abs(gap) <= tol + ROUNDING_TOLERANCE * (Math.abs(wx) + Math.abs(wy) + Math.abs(wz)))) return MISS_PARALLEL;
    if (!clip) return MISS_IN_PLANE;
    t = clipInPlane(prep, n, wx, wy, wz, vx, vy, vz, lv, tol);
    if (t < 0) return t;
    polygonKernelState.inPlane = true;
  } else {
    // `+ 0`: P0 on the plane gives gap = ±0 and t = −0 for one sign of N • v; a hit reports 0.
    t = gap / dn + 0;
    if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
    if (t < 0) return MISS_BEHIND;
    if (!insidePolygon(prep, n, wx + t * vx, wy + t * vy, wz + t * vz, tol)) return MISS_OUTSIDE;
  }
  if (!isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t)) return MISS_POINT_OVERFLOW;
  return t;
}

/** True when q (relative to p₀) passes every edge's half-plane test within tol (SPEC topic 15). */
function insidePolygon(prep: Float64Array, n: number, qx: number, qy: number, qz: number, tol: number): boolean {
  for (let i = 0, k = HEADER; i < n; i++, k += EDGE) {
    // `> tol` is false for NaN (an overflowed point): the point test after the kernel reports it.
    if (prep[k] * qx + prep[k + 1] * qy + prep[k + 2] * qz - prep[k + 3] > tol) return false;
  }
  return true;
}

/**
 * A ray in the polygon's plane (SPEC topic 22 with topic 23): the interval of t inside every
 * edge's half-plane (a Cyrus–Beck clip), its first point `max(entry, 0)` (0 when P0 is inside).
 * Where entry and exit cross by rounding (a ray grazing a corner, or P0 on an edge going out),
 * the candidate point itself is tested with the polygon's tolerance.
 */
function clipInPlane(
  prep: Float64Array, n: number, wx: number, wy: number, wz: number, vx: number, vy: number, vz: number, lv: number, tol: number,
): number {
  let enter = -Infinity, exit = Infinity;
  for (let i = 0, k = HEADER; i < n; i++, k += EDGE) {
    const mx = prep[k], my = prep[k + 1], mz = prep[k + 2];
    const dist = mx * wx + my * wy + mz * wz - prep[k + 3]; // > 0: P0 outside edge i
    const den = mx * vx + my * vy + mz * vz; // > 0: the ray heads out through edge i
    if (!(Math.abs(den) > RELATIVE_TOLERANCE * lv)) {
      // Parallel to edge i (or a zero edge): outside it means outside the polygon.
      if (dist > tol) return MISS_IN_PLANE_OUTSIDE;
      continue;
    }
    const ti = -dist / den;
    if (den < 0) {
      if (ti > enter) enter = ti;
    } else if (ti < exit) exit = ti;
  }
  const t = (enter > 0 ? enter : 0) + 0;
  if (enter <= exit && t <= exit) return t;
  return insidePolygon(prep, n, wx + t * vx, wy + t * vy, wz + t * vz, tol) ? t : MISS_IN_PLANE_OUTSIDE;
}
