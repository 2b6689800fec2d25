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
 * `[n, p₀x, p₀y, p₀z, N̂x, N̂y, N̂z, tol, then per edge i: mx, my, mz, h, tol²ᵢ]` — N̂ the unit
 * normal, `tol = RELATIVE_TOLERANCE · extent` (the extent from p₀, max-norm), `m = e(i) × N̂`
 * edge i's outward normal in the plane (SPEC topics 11 and 15; its length is |e(i)|),
 * `h = m • (pᵢ − p₀)` and `tol²ᵢ = (tol |m|)²`: a point q (relative to p₀) is inside edge i
 * when its distance outside it, `(m • q − h) / |m|`, is at most tol — tested as
 * `m • q − h ≤ 0 or (m • q − h)² ≤ tol²ᵢ`, with no square root per ray.
 * @internal
 */
import type { Vec3 } from '../types';
import { RELATIVE_TOLERANCE, ROUNDING_TOLERANCE } from '../tolerance';
import { polygonNormalUnchecked } from '../polygons';
import { powerOfTwoBelow, rangeScale } from '../intersections/results';
import { accurateFanNormal } from './compensated';
import {
  HIT, MISS_BEHIND, MISS_IN_PLANE, MISS_IN_PLANE_OUTSIDE, MISS_OUTSIDE, MISS_PARALLEL, MISS_POINT_OVERFLOW,
  MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, isFiniteRayPoint, norm3,
} from './scalar';

/** {@link preparePolygon} succeeded. */
export const POLYGON_OK = 0;
/** Fewer than 3 vertices. */
export const POLYGON_TOO_FEW = 1;
/** No area: the vertices lie on one line (relative to the fan sum's terms, as polygonNormal). */
export const POLYGON_COLLINEAR = 2;

const HEADER = 8;
const EDGE = 5;

/** Below this (|N| / Σ|pᵢ − p₀| |pᵢ₊₁ − p₀|)² the plain normal has lost digits: recompute it. */
const THIN2 = 1e-8;
const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/** The length of the Float64Array that {@link preparePolygon} fills for n vertices. */
export function preparedPolygonLength(n: number): number {
  return HEADER + EDGE * n;
}

/**
 * Prepares a polygon of finite 3D vertices into `out` (long enough: {@link preparedPolygonLength}).
 * Returns POLYGON_OK, POLYGON_TOO_FEW or POLYGON_COLLINEAR (then `out` is not usable). One square
 * root for a triangle of ordinary size; allocates only beyond it (extent outside 1e±30 from p₀).
 */
export function preparePolygon(pts: readonly Vec3[], out: Float64Array): number {
  const n = pts.length;
  if (n < 3) return POLYGON_TOO_FEW;
  const p0 = pts[0];
  const p0x = p0[0], p0y = p0[1], p0z = p0[2];
  // The plain fan sum Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀), the square of its non-degenerate scale
  // Σ |pᵢ − p₀| |pᵢ₊₁ − p₀| (as polygonNormal; for a triangle without square roots), and the
  // extent max |pᵢ − p₀| (max-norm).
  let nx = 0, ny = 0, nz = 0, scale = 0;
  let ax = pts[1][0] - p0x, ay = pts[1][1] - p0y, az = pts[1][2] - p0z;
  let aa = ax * ax + ay * ay + az * az;
  let ext = Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az));
  let scale2 = 0;
  for (let i = 2; i < n; i++) {
    const bx = pts[i][0] - p0x, by = pts[i][1] - p0y, bz = pts[i][2] - p0z;
    nx += ay * bz - az * by;
    ny += az * bx - ax * bz;
    nz += ax * by - ay * bx;
    const bb = bx * bx + by * by + bz * bz;
    if (n === 3) scale2 = aa * bb;
    else scale += Math.sqrt(aa * bb);
    ext = Math.max(ext, Math.abs(bx), Math.abs(by), Math.abs(bz));
    ax = bx; ay = by; az = bz; aa = bb;
  }
  if (n > 3) scale2 = scale * scale;
  let k = 1; // 1 / the edges' scale (an exact power of two), in the extreme range
  if (ext > 1e-30 && ext < 1e30) {
    // Ordinary sizes: no product below overflows or underflows.
    let nn = nx * nx + ny * ny + nz * nz;
    if (scale2 === 0 || nn <= TOL2 * scale2) return POLYGON_COLLINEAR;
    if (nn < THIN2 * scale2) {
      accurateFanNormal(pts, out, 4);
      nx = out[4]; ny = out[5]; nz = out[6];
      nn = nx * nx + ny * ny + nz * nz;
    }
    const ln = Math.sqrt(nn);
    nx /= ln; ny /= ln; nz /= ln;
  } else {
    if (ext === 0) return POLYGON_COLLINEAR;
    // Extreme sizes: polygonNormal's rescaled fan sum (allocates; only here), and the edges
    // computed scaled by k to about 1 (m below is then that of the scaled edge, times k).
    const r = polygonNormalUnchecked(pts);
    const ln = norm3(r.normal[0], r.normal[1], r.normal[2]);
    if (r.scale === 0 || ln <= RELATIVE_TOLERANCE * r.scale) return POLYGON_COLLINEAR;
    nx = r.normal[0] / ln; ny = r.normal[1] / ln; nz = r.normal[2] / ln;
    k = 1 / (ext < Infinity ? powerOfTwoBelow(ext) : 2 ** 1000);
  }
  out[0] = n;
  out[1] = p0x; out[2] = p0y; out[3] = p0z;
  out[4] = nx; out[5] = ny; out[6] = nz;
  const tol = RELATIVE_TOLERANCE * (ext < Infinity ? ext : Number.MAX_VALUE);
  out[7] = tol;
  for (let i = 0, j = HEADER; i < n; i++, j += EDGE) {
    const a = pts[i];
    const b = pts[i + 1 === n ? 0 : i + 1];
    // e scaled by k (1 in the ordinary range): each coordinate scaled before the difference.
    const ex = b[0] * k - a[0] * k, ey = b[1] * k - a[1] * k, ez = b[2] * k - a[2] * k;
    // m = e × N̂, the edge's outward normal in the plane (counter-clockwise about N), |m| = |e|.
    // A repeated vertex (zero edge) gives m = 0, h = 0: it constrains nothing.
    const mx = ey * nz - ez * ny, my = ez * nx - ex * nz, mz = ex * ny - ey * nx;
    // Stored times k, so that m • q − h for an unscaled q is the scaled test: h stays about 1.
    out[j] = mx * k; out[j + 1] = my * k; out[j + 2] = mz * k;
    out[j + 3] = mx * (a[0] * k - p0x * k) + my * (a[1] * k - p0y * k) + mz * (a[2] * k - p0z * k);
    out[j + 4] = tol * tol * k * k * (mx * mx + my * my + mz * mz);
  }
  return POLYGON_OK;
}

/** The length of a polygon kernel's `out`: `[t, 1 when in the plane else 0]`. */
export const POLYGON_OUT_LENGTH = 2;

/**
 * The ray `P0 + t v` against a prepared polygon: HIT with `out[0]` = t and `out[1]` = 1 when
 * the ray lay in the polygon's plane (the hit then comes from the in-plane clip, SPEC topic
 * 22's "intersect the ray with each edge"), or a miss code (scalar.ts). `clip`: intersect a ray
 * lying in the plane with the edges (else return MISS_IN_PLANE). The ordinary case — no square
 * root, one division — is small enough for V8 to inline; the rest is {@link rayPolygonGeneral}.
 */
export function rayPolygon(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, clip: boolean, out: Float64Array,
): number {
  // W = P0 − p₀: the ray origin relative to the polygon; t = gap / dn, gap = N̂ • (p₀ − P0),
  // dn = N̂ • v — divided only for a hit: every test below is on gap and dn.
  const wx = ox - prep[1], wy = oy - prep[2], wz = oz - prep[3];
  const nx = prep[4], ny = prep[5], nz = prep[6];
  const vv = vx * vx + vy * vy + vz * vz;
  const dn = nx * vx + ny * vy + nz * vz;
  const gap = -(nx * wx + ny * wy + nz * wz);
  // Ordinary: not parallel (the cosine N̂ • v̂ above the tolerance; |v|² overflowing makes it
  // fail), |v|² not underflowing, |t| < 1e200. A hit's point is then on the polygon, so finite.
  if (!(dn * dn > TOL2 * vv && vv > 1e-280 && Math.abs(gap) < 1e200 * Math.abs(dn))) return rayPolygonGeneral(prep, ox, oy, oz, vx, vy, vz, clip, out);
  if (gap * dn < 0) return MISS_BEHIND;
  for (let j = HEADER, end = HEADER + EDGE * prep[0]; j < end; j += EDGE) {
    // The plane point q = W + t v is outside edge i when s = m • q − h > 0 and s² > tol²ᵢ;
    // here in terms of s · dn = (m • W − h) dn + gap (m • v).
    const mx = prep[j], my = prep[j + 1], mz = prep[j + 2];
    const sd = (mx * wx + my * wy + mz * wz - prep[j + 3]) * dn + gap * (mx * vx + my * vy + mz * vz);
    if (sd * dn > 0 && sd * sd > prep[j + 4] * dn * dn) return MISS_OUTSIDE;
  }
  // `+ 0`: P0 on the plane gives t = −0 for one sign of N • v; a hit reports 0.
  out[0] = gap / dn + 0;
  out[1] = 0;
  return HIT;
}

/**
 * {@link rayPolygon} in the other cases: the zero or a non-finite direction; a direction outside
 * 1e±75 (exactly rescaled, t scaled back); a ray parallel to the plane (in it, or not); a plane
 * point 1e200 away (the plane in unit steps).
 */
function rayPolygonGeneral(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, clip: boolean, out: Float64Array,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  if (!(vx - vx + (vy - vy) + (vz - vz) + (ox - ox) + (oy - oy) + (oz - oz) === 0)) return MISS_OUTSIDE; // non-finite (batch only)
  const vv = vx * vx + vy * vy + vz * vz;
  if (!(vv > 1e-150 && vv < 1e150)) {
    const kv = rangeScale(Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz)));
    const code = rayPolygon(prep, ox, oy, oz, vx * kv, vy * kv, vz * kv, clip, out);
    if (code !== HIT) return code;
    const t = out[0] * kv;
    if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
    out[0] = t;
    return isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t) ? HIT : MISS_POINT_OVERFLOW;
  }
  const wx = ox - prep[1], wy = oy - prep[2], wz = oz - prep[3];
  const nx = prep[4], ny = prep[5], nz = prep[6];
  const lv = Math.sqrt(vv);
  const cos = (nx * vx + ny * vy + nz * vz) / lv; // N̂ • v̂
  const gap = -(nx * wx + ny * wy + nz * wz); // signed distance from P0 to the plane, along N̂
  if (!(Math.abs(cos) > RELATIVE_TOLERANCE)) return inPlane(prep, wx, wy, wz, vx, vy, vz, vv, gap, clip, out);
  return farPlanePoint(prep, ox, oy, oz, vx, vy, vz, gap / cos / lv + 0, out);
}

/** A plane point tested in full: t overflows, is behind P0, is outside, or its point overflows. */
function farPlanePoint(prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, t: number, out: Float64Array): number {
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  if (t < 0) return MISS_BEHIND;
  if (!insidePolygon(prep, ox - prep[1] + t * vx, oy - prep[2] + t * vy, oz - prep[3] + t * vz)) return MISS_OUTSIDE;
  if (!isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t)) return MISS_POINT_OVERFLOW;
  out[0] = t;
  out[1] = 0;
  return HIT;
}

/**
 * True when q (relative to p₀) passes every edge's half-plane test (SPEC topic 15) within the
 * tolerance: `s = m • q − h ≤ 0`, or `s² ≤ tol²ᵢ` (s ≤ tol |m|).
 */
function insidePolygon(prep: Float64Array, qx: number, qy: number, qz: number): boolean {
  for (let j = HEADER, end = HEADER + EDGE * prep[0]; j < end; j += EDGE) {
    const side = prep[j] * qx + prep[j + 1] * qy + prep[j + 2] * qz - prep[j + 3];
    // (NaN — an overflowed point — passes: the callers' point checks report it.)
    if (side > 0 && side * side > prep[j + 4]) return false;
  }
  return true;
}

/**
 * A ray parallel to the polygon's plane: in the plane when P0's distance `gap` is within the
 * polygon's tolerance plus the rounding of that distance (≈ ε |W|); then, with `clip`, the
 * interval of t inside every edge's half-plane (a Cyrus–Beck clip, SPEC topic 22 with topic 23)
 * and its first point `max(entry, 0)` (0 when P0 is inside). Where entry and exit cross by
 * rounding (a ray grazing a corner, or P0 on an edge going out) the candidate point itself is
 * tested with the polygon's tolerance.
 */
function inPlane(
  prep: Float64Array, wx: number, wy: number, wz: number, vx: number, vy: number, vz: number, vv: number, gap: number,
  clip: boolean, out: Float64Array,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  if (!(Math.abs(gap) <= prep[7] + ROUNDING_TOLERANCE * (Math.abs(wx) + Math.abs(wy) + Math.abs(wz)))) return MISS_PARALLEL;
  if (!clip) return MISS_IN_PLANE;
  let enter = -Infinity, exit = Infinity;
  for (let j = HEADER, end = HEADER + EDGE * prep[0]; j < end; j += EDGE) {
    const mx = prep[j], my = prep[j + 1], mz = prep[j + 2];
    const dist = mx * wx + my * wy + mz * wz - prep[j + 3]; // > 0: P0 outside edge i (times |m|)
    const den = mx * vx + my * vy + mz * vz; // > 0: the ray heads out through edge i
    if (!(den * den > TOL2 * vv * (mx * mx + my * my + mz * mz))) {
      // Parallel to edge i (or a zero edge): outside it means outside the polygon.
      if (dist > 0 && dist * dist > prep[j + 4]) return MISS_IN_PLANE_OUTSIDE;
      continue;
    }
    const ti = -dist / den;
    if (den < 0) {
      if (ti > enter) enter = ti;
    } else if (ti < exit) exit = ti;
  }
  const t = (enter > 0 ? enter : 0) + 0;
  if (!(enter <= exit && t <= exit) && !insidePolygon(prep, wx + t * vx, wy + t * vy, wz + t * vz)) return MISS_IN_PLANE_OUTSIDE;
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  out[0] = t;
  out[1] = 1;
  return HIT;
}
