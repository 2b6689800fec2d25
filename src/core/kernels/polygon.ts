/**
 * The ray–convex polygon kernel (SPEC topic 22), shared by intersectRayPolygon and
 * intersectRaysPolygon. The polygon is prepared once ({@link preparePolygon}: its plane and its
 * edges' unit outward normals, relative to its first vertex p₀), then each ray is tested
 * against the prepared data ({@link polygonRay}).
 *
 * Why it is built this way:
 * - Everything is relative to p₀, and every tolerance is relative to the polygon's own size
 *   (its extent from p₀), not to the coordinates' magnitude: a unit triangle 1e12 from the
 *   origin is tested like one at the origin.
 * - The plane comes from a normal computed to full precision even for a sliver: when the plain
 *   fan sum cancels (|N| below 1e-4 of its terms), N is recomputed with compensated products
 *   (compensated.ts). A rounded normal tilts a sliver's plane by about ε / aspect about any
 *   axis, which moves the hit of a ray aimed at the centroid off the sliver.
 * - No decision squares a length: each edge test compares a signed distance with the tolerance
 *   itself, and the edge normals have unit length. (Squared tests — `s² ≤ (tol |m|)²` with
 *   |m| = |e| — overflowed for polygons or directions beyond about 1e±75 and accepted points
 *   far outside.) Beyond the ordinary range (a polygon outside 1e±30 across, |v| outside 1e±50,
 *   an origin 1e150 away) the inputs are scaled by exact powers of two first, so that every
 *   decision is the ordinary one on scaled numbers: the same hit or miss at every scale, and
 *   t scaled exactly.
 *
 * Layout of a prepared polygon (a Float64Array of {@link preparedPolygonLength}(n)):
 * `[n, p₀x, p₀y, p₀z, N̂x, N̂y, N̂z, tol, W², k, then per edge i: m̂x, m̂y, m̂z, h]` — k an exact
 * power of two (1 for a polygon 1e-30 … 1e30 across, else about 1 / its extent) by which the
 * polygon's lengths below are scaled, W² the bound on |P0 − p₀|² of the ordinary path (1e300
 * when k = 1, else 0: a scaled polygon never takes it), N̂ the unit normal, `tol = RELATIVE_TOLERANCE · extent · k` (the
 * extent from p₀, max-norm), `m̂` edge i's unit outward normal in the plane (e(i) × N̂ normalized,
 * SPEC topics 11 and 15; 0 for a repeated vertex) and `h = m̂ • (pᵢ − p₀) k`: a point q (relative
 * to p₀, times k) is inside edge i when its distance outside it, `m̂ • q − h`, is at most tol.
 * @internal
 */
import type { Vec3 } from '../types';
import { RELATIVE_TOLERANCE, ROUNDING_TOLERANCE } from '../tolerance';
import { exponentOf, powerOfTwoBelow, scaleByPowerOfTwo } from '../scale';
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
const POLYGON_COLLINEAR = 2;

const HEADER = 10;
const EDGE = 4;

/** Below this (|N| / Σ|pᵢ − p₀| |pᵢ₊₁ − p₀|)² the plain normal has lost digits: recompute it. */
const THIN2 = 1e-8;
const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/** The length of the Float64Array that {@link preparePolygon} fills for n vertices. */
export function preparedPolygonLength(n: number): number {
  return HEADER + EDGE * n;
}

/**
 * Prepares a polygon of finite 3D vertices into `out` (long enough: {@link preparedPolygonLength}).
 * Returns POLYGON_OK, POLYGON_TOO_FEW or POLYGON_COLLINEAR (then `out` is not usable). Allocates
 * nothing; a second pass over the vertices only for a polygon outside 1e±30 across.
 */
export function preparePolygon(pts: readonly Vec3[], out: Float64Array): number {
  const n = pts.length;
  if (n < 3) return POLYGON_TOO_FEW;
  let k = 1;
  let scale2 = fanSum(pts, k, out);
  let ext = out[7];
  if (!(ext > 1e-30 && ext < 1e30)) {
    if (ext === 0) return POLYGON_COLLINEAR;
    // Scaled by an exact power of two, the vertices' differences are those of the ordinary
    // range times k: the same roundings, hence the same decisions, at any size. (Differences
    // that overflowed are taken of vertices scaled down first.)
    k = ext < Infinity ? 1 / powerOfTwoBelow(ext) : 2 ** -1000;
    scale2 = fanSum(pts, k, out);
    ext = out[7];
  }
  let nx = out[4], ny = out[5], nz = out[6];
  let nn = nx * nx + ny * ny + nz * nz;
  if (scale2 === 0 || nn <= TOL2 * scale2) return POLYGON_COLLINEAR;
  if (nn < THIN2 * scale2) {
    accurateFanNormal(pts, out, 4, k);
    nx = out[4]; ny = out[5]; nz = out[6];
    nn = nx * nx + ny * ny + nz * nz;
  }
  const ln = Math.sqrt(nn);
  nx /= ln; ny /= ln; nz /= ln;
  const p0 = pts[0];
  const p0x = p0[0], p0y = p0[1], p0z = p0[2];
  out[0] = n;
  out[1] = p0x; out[2] = p0y; out[3] = p0z;
  out[4] = nx; out[5] = ny; out[6] = nz;
  out[7] = RELATIVE_TOLERANCE * ext;
  out[8] = k === 1 ? 1e300 : 0;
  out[9] = k;
  for (let i = 0, j = HEADER; i < n; i++, j += EDGE) {
    const a = pts[i];
    const b = pts[i + 1 === n ? 0 : i + 1];
    // e(i) × N̂, the edge's outward normal in the plane (counter-clockwise about N), then its
    // direction: a repeated vertex (zero edge) gives m̂ = 0, h = 0, which constrains nothing.
    const ex = b[0] * k - a[0] * k, ey = b[1] * k - a[1] * k, ez = b[2] * k - a[2] * k;
    const mx = ey * nz - ez * ny, my = ez * nx - ex * nz, mz = ex * ny - ey * nx;
    const lm = norm3(mx, my, mz);
    const ux = lm === 0 ? 0 : mx / lm, uy = lm === 0 ? 0 : my / lm, uz = lm === 0 ? 0 : mz / lm;
    out[j] = ux; out[j + 1] = uy; out[j + 2] = uz;
    out[j + 3] = ux * (a[0] * k - p0x * k) + uy * (a[1] * k - p0y * k) + uz * (a[2] * k - p0z * k);
  }
  return POLYGON_OK;
}

/**
 * The fan sum Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀) of the vertices scaled by k into `out[4 … 6]`, their
 * extent max |pᵢ − p₀| k (max-norm) into `out[7]`; returns the square of the sum's
 * non-degenerate scale Σ |pᵢ − p₀| |pᵢ₊₁ − p₀| k² (as polygonNormal; for a triangle without
 * square roots).
 */
function fanSum(pts: readonly Vec3[], k: number, out: Float64Array): number {
  const n = pts.length;
  const p0 = pts[0];
  const p0x = p0[0] * k, p0y = p0[1] * k, p0z = p0[2] * k;
  let nx = 0, ny = 0, nz = 0, scale = 0, scale2 = 0;
  let ax = pts[1][0] * k - p0x, ay = pts[1][1] * k - p0y, az = pts[1][2] * k - p0z;
  let aa = ax * ax + ay * ay + az * az;
  let ext = Math.max(Math.abs(ax), Math.abs(ay), Math.abs(az));
  for (let i = 2; i < n; i++) {
    const bx = pts[i][0] * k - p0x, by = pts[i][1] * k - p0y, bz = pts[i][2] * k - p0z;
    nx += ay * bz - az * by;
    ny += az * bx - ax * bz;
    nz += ax * by - ay * bx;
    const bb = bx * bx + by * by + bz * bz;
    if (n === 3) scale2 = aa * bb;
    else scale += Math.sqrt(aa * bb);
    ext = Math.max(ext, Math.abs(bx), Math.abs(by), Math.abs(bz));
    ax = bx; ay = by; az = bz; aa = bb;
  }
  out[4] = nx; out[5] = ny; out[6] = nz; out[7] = ext;
  return n > 3 ? scale * scale : scale2;
}

/** The length of the polygon kernel's `out`: `[t, 1 when in the plane else 0, code]` of the last ray. */
export const POLYGON_OUT_LENGTH = 3;

/**
 * Rays `first … first + count − 1` (origins in `o`, directions in `d`) against a prepared
 * polygon: t into `tOut[i]` (Infinity for a miss); returns the number of hits. `out` holds the
 * last ray's `[t, 1 when it lay in the polygon's plane (the hit then comes from the in-plane
 * clip, SPEC topic 22's "intersect the ray with each edge"), HIT or miss code]`. `clip`:
 * intersect a ray lying in the plane with the edges (else MISS_IN_PLANE). The loop is inside
 * the kernel, as for the sphere (sphere.ts).
 */
export function polygonRays(
  prep: Float64Array, o: Float64Array, d: Float64Array, first: number, count: number, clip: boolean, tOut: Float64Array, out: Float64Array,
): number {
  let hits = 0;
  for (let i = first, j = 3 * first, end = first + count; i < end; i++, j += 3) {
    const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
    let code = polygonRay(prep, ox, oy, oz, vx, vy, vz, out);
    if (code === POLYGON_COLD) code = polygonRayCold(prep, ox, oy, oz, vx, vy, vz, clip, out);
    out[2] = code;
    if (code === HIT) { tOut[i] = out[0]; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/** Not a result: the ray is not in the ordinary range ({@link polygonRayCold} decides). */
export const POLYGON_COLD = -100;

/**
 * One ray against a prepared polygon in the ordinary case — no square root, one division for a
 * hit: HIT with `out = [t, 0]`, MISS_BEHIND, MISS_OUTSIDE, or POLYGON_COLD (then the caller asks
 * {@link polygonRayCold}). Small enough (under V8's 460 bytes of bytecode) to be inlined into its
 * two callers, the loop above and intersectRayPolygon, which therefore give the same doubles.
 */
export function polygonRay(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array,
): number {
  const nx = prep[4], ny = prep[5], nz = prep[6];
  // W = P0 − p₀: the ray origin relative to the polygon; t = gap / dn, gap = N̂ • (p₀ − P0),
  // dn = N̂ • v — divided only for a hit: every test below is on gap and dn.
  const wx = ox - prep[1], wy = oy - prep[2], wz = oz - prep[3];
  const vv = vx * vx + vy * vy + vz * vz;
  const ww = wx * wx + wy * wy + wz * wz;
  const dn = nx * vx + ny * vy + nz * vz;
  const gap = -(nx * wx + ny * wy + nz * wz);
  // Ordinary: an unscaled polygon (1e-30 … 1e30 across: prep[8], the bound of |W|², is 0 for
  // a scaled one), |v| within 1e±50, |W| below 1e150, not parallel (the cosine N̂ • v̂ above the
  // tolerance). Then no product below overflows, none that matters underflows, and
  // |t| < 1e212 with a finite point. (NaN and ±Infinity fail it.)
  if (!(dn * dn > TOL2 * vv && vv > 1e-100 && vv < 1e100 && ww < prep[8])) return POLYGON_COLD;
  // The signs turned so that N̂ • v > 0: t = g / adn, and t < 0 exactly when g < 0.
  const sign = dn < 0 ? -1 : 1;
  const g = gap * sign, adn = dn * sign;
  if (g < 0) return MISS_BEHIND;
  const lim = prep[7] * adn;
  for (let k = HEADER, end = HEADER + EDGE * prep[0]; k < end; k += EDGE) {
    // The plane point q = W + t v is outside edge i when s = m̂ • q − h > tol; here as
    // s · adn = (m̂ • W − h) adn + g (m̂ • v), with no division.
    const mx = prep[k], my = prep[k + 1], mz = prep[k + 2];
    if ((mx * wx + my * wy + mz * wz - prep[k + 3]) * adn + g * (mx * vx + my * vy + mz * vz) > lim) return MISS_OUTSIDE;
  }
  // `+ 0`: P0 on the plane gives t = −0 for one sign of N • v; a hit reports 0.
  out[0] = g / adn + 0;
  out[1] = 0;
  return HIT;
}

/**
 * One ray against a prepared polygon where {@link polygonRay} gave POLYGON_COLD: HIT with
 * `out = [t, 1 when in the plane else 0]`, or a miss code. The cases: the zero or a non-finite
 * direction; a ray parallel to the plane (in it, or not: `clip` intersects it with the edges,
 * else MISS_IN_PLANE); and any magnitude outside the ordinary range. The direction is
 * scaled to about 1, the origin's offset W by the polygon's k (and further when it lies over
 * 2^100 times the polygon's size away), all by exact powers of two; the test is the ordinary
 * one on the scaled numbers, and t is scaled back.
 */
export function polygonRayCold(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, clip: boolean, out: Float64Array,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  if (!(vx - vx + (vy - vy) + (vz - vz) + (ox - ox) + (oy - oy) + (oz - oz) === 0)) return MISS_OUTSIDE; // non-finite (batch only)
  const k = prep[9];
  const ev = exponentOf(Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz)));
  const kv = 2 ** -ev;
  let ew = exponentOf(k);
  let wx = ox * k - prep[1] * k, wy = oy * k - prep[2] * k, wz = oz * k - prep[3] * k;
  const mw = Math.max(Math.abs(wx), Math.abs(wy), Math.abs(wz));
  let hs = 1; // the factor of the polygon's lengths (h, tol) when W is scaled beyond k
  if (!(mw < 2 ** 100)) {
    // The origin is astronomically far from the polygon (relative to its size): W to about 1,
    // the polygon's lengths by the same factor (they may underflow: the answer is then decided
    // by rounding anyway, ε |W| being many times the polygon's size).
    let es: number;
    if (mw < Infinity) {
      es = -exponentOf(mw);
      const f = 2 ** es;
      wx *= f; wy *= f; wz *= f;
    } else {
      // W k overflowed (a tiny polygon far from a huge origin): W from O and p₀ scaled first.
      es = -exponentOf(Math.max(Math.abs(ox), Math.abs(oy), Math.abs(oz), Math.abs(prep[1]), Math.abs(prep[2]), Math.abs(prep[3]))) - ew;
      const c = 2 ** (ew + es);
      wx = ox * c - prep[1] * c; wy = oy * c - prep[2] * c; wz = oz * c - prep[3] * c;
    }
    hs = scaleByPowerOfTwo(1, es);
    ew += es;
  }
  const code = polygonScaled(prep, wx, wy, wz, vx * kv, vy * kv, vz * kv, hs, clip, out);
  if (code !== HIT) return code;
  // t'' = t · 2^(ew + ev) (W'' = W 2^ew, v'' = v 2^-ev): t back in the caller's units.
  const t = scaleByPowerOfTwo(out[0], -(ew + ev));
  if (!(Math.abs(t) < Infinity)) return MISS_T_OVERFLOW;
  if (!isFiniteRayPoint(ox, oy, oz, vx, vy, vz, t)) return MISS_POINT_OVERFLOW;
  out[0] = t;
  return HIT;
}

/**
 * The ordinary test on scaled numbers (W, v about 1 or less; the polygon's h and tol times
 * `hs`): HIT with the scaled t in `out[0]`, or a miss code.
 */
function polygonScaled(
  prep: Float64Array, wx: number, wy: number, wz: number, vx: number, vy: number, vz: number, hs: number, clip: boolean, out: Float64Array,
): number {
  const nx = prep[4], ny = prep[5], nz = prep[6];
  const vv = vx * vx + vy * vy + vz * vz;
  const dn = nx * vx + ny * vy + nz * vz;
  const gap = -(nx * wx + ny * wy + nz * wz);
  if (!(dn * dn > TOL2 * vv)) return inPlane(prep, wx, wy, wz, vx, vy, vz, vv, gap, hs, clip, out);
  const g = dn < 0 ? -gap : gap, adn = dn < 0 ? -dn : dn;
  if (g < 0) return MISS_BEHIND;
  const lim = prep[7] * hs * adn;
  for (let k = HEADER, end = HEADER + EDGE * prep[0]; k < end; k += EDGE) {
    const mx = prep[k], my = prep[k + 1], mz = prep[k + 2];
    if ((mx * wx + my * wy + mz * wz - prep[k + 3] * hs) * adn + g * (mx * vx + my * vy + mz * vz) > lim) return MISS_OUTSIDE;
  }
  out[0] = g / adn + 0;
  out[1] = 0;
  return HIT;
}

/**
 * True when q (relative to p₀, scaled as in {@link polygonScaled}) passes every edge's
 * half-plane test (SPEC topic 15) within the tolerance: `m̂ • q − h ≤ tol`.
 */
function insidePolygon(prep: Float64Array, qx: number, qy: number, qz: number, hs: number): boolean {
  const tol = prep[7] * hs;
  for (let j = HEADER, end = HEADER + EDGE * prep[0]; j < end; j += EDGE) {
    if (prep[j] * qx + prep[j + 1] * qy + prep[j + 2] * qz - prep[j + 3] * hs > tol) return false;
  }
  return true;
}

/**
 * A ray parallel to the polygon's plane (scaled as in {@link polygonScaled}): in the plane when
 * P0's distance `gap` is within the polygon's tolerance plus the rounding of that distance
 * (≈ ε |W|); then, with `clip`, the interval of t inside every edge's half-plane (a Cyrus–Beck
 * clip, SPEC topic 22 with topic 23) and its first point `max(entry, 0)` (0 when P0 is inside).
 * Where entry and exit cross by rounding (a ray grazing a corner, or P0 on an edge going out)
 * the candidate point itself is tested with the polygon's tolerance.
 */
function inPlane(
  prep: Float64Array, wx: number, wy: number, wz: number, vx: number, vy: number, vz: number, vv: number, gap: number,
  hs: number, clip: boolean, out: Float64Array,
): number {
  const tol = prep[7] * hs;
  if (!(Math.abs(gap) <= tol + ROUNDING_TOLERANCE * (Math.abs(wx) + Math.abs(wy) + Math.abs(wz)))) return MISS_PARALLEL;
  if (!clip) return MISS_IN_PLANE;
  let enter = -Infinity, exit = Infinity;
  for (let j = HEADER, end = HEADER + EDGE * prep[0]; j < end; j += EDGE) {
    const mx = prep[j], my = prep[j + 1], mz = prep[j + 2];
    const dist = mx * wx + my * wy + mz * wz - prep[j + 3] * hs; // > 0: P0 outside edge i
    const den = mx * vx + my * vy + mz * vz; // > 0: the ray heads out through edge i
    if (!(den * den > TOL2 * vv)) {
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
  if (!(enter <= exit && t <= exit) && !insidePolygon(prep, wx + t * vx, wy + t * vy, wz + t * vz, hs)) return MISS_IN_PLANE_OUTSIDE;
  out[0] = t;
  out[1] = 1;
  return HIT;
}
