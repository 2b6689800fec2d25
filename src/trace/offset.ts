/**
 * Secondary ray origins off the surface: Wächter & Binder, "A Fast and Robust Method for
 * Avoiding Self-Intersection" (Ray Tracing Gems, ch. 6), for float64.
 *
 * A hit point P = P0 + t v is rounded, so it lies a little above or below the surface; a shadow
 * or reflection ray started exactly there can hit its own surface at a t of a few ulps (shadow
 * acne). The fix moves P along the normal N, on the side the new ray leaves to:
 * - by a number of ulps of each coordinate (`INT_SCALE · n` ulps, the coordinate's bit pattern
 *   stepped as an integer): scale-relative, since the rounding of P is relative to its size;
 * - near the origin, where ulps become arbitrarily small while the rounding of P does not
 *   (it is relative to the ray's origin and length, not to P), by the absolute `FLOAT_SCALE · n`.
 *
 * The constants, for float64 (the paper's are for float32: 256 ulps, 1/65536, 1/32):
 * - INT_SCALE = 2^12 ulps. Our hit points carry an error of a few ulps of max(|P0|, |t v|),
 *   times 1 / cos of the incidence for planes and polygons (t = gap / (N • v)); 4096 ulps cover
 *   that for rays starting at the scene's scale down to grazing angles of cos ≈ 1/500, and are
 *   still only ≈ 9e-13 of the coordinate (invisible: 1e-11 at 10 units).
 * - ORIGIN = 2^-5: below it (|coordinate| < 1/32) the ulp step is at most 4096 ulps of 1/32
 *   ≈ 2.8e-14 — too small against the ~1e-14 absolute error of a point hit from ~10 units away.
 * - FLOAT_SCALE = 2^-40 ≈ 9.1e-13: the absolute step there, 32 times the ulp step at ORIGIN (the
 *   paper's ratio is 16) and some 20 times that absolute error.
 */

const INT_SCALE = 4096;
const ORIGIN = 1 / 32;
const FLOAT_SCALE = 2 ** -40;

// One double viewed as two 32-bit halves (little- or big-endian: found once).
const F64 = new Float64Array(1);
const U32 = new Uint32Array(F64.buffer);
F64[0] = 1; // 0x3ff00000_00000000: the high word is the non-zero one
const LO = U32[0] === 0 ? 0 : 1;
const HI = 1 - LO;

/** x with its bit pattern stepped by the integer k (|k| < 2^31): |x| grows for k > 0 (x ≠ 0). */
export function stepUlps(x: number, k: number): number {
  F64[0] = x;
  const lo = U32[LO] + k;
  if (lo >= 4294967296) { U32[LO] = lo - 4294967296; U32[HI] += 1; }
  else if (lo < 0) { U32[LO] = lo + 4294967296; U32[HI] -= 1; }
  else U32[LO] = lo;
  return F64[0];
}

/** One coordinate p moved along the normal's component n (|n| ≤ 1), as Wächter & Binder do. */
function offsetCoordinate(p: number, n: number): number {
  if (Math.abs(p) < ORIGIN) return p + FLOAT_SCALE * n;
  const k = Math.trunc(INT_SCALE * n);
  return stepUlps(p, p < 0 ? -k : k);
}

/**
 * The origin of a ray leaving the surface at P on the side of the unit normal N (`g[a …]` = P,
 * `g[a + 3 …]` = N): P moved off the surface along N (see the module comment). Into `out[at …]`.
 */
export function offsetOrigin(g: Float64Array, a: number, out: Float64Array, at: number): void {
  out[at] = offsetCoordinate(g[a], g[a + 3]);
  out[at + 1] = offsetCoordinate(g[a + 1], g[a + 4]);
  out[at + 2] = offsetCoordinate(g[a + 2], g[a + 5]);
}
