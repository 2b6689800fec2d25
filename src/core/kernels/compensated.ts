/**
 * Compensated (twice-the-working-precision) sums of products, for the few places where a plain
 * cross product loses the digits that matter: the normal of a sliver polygon, whose edges are
 * nearly parallel, so `a_y b_z − a_z b_y` cancels to a small fraction of its terms.
 *
 * Ogita, Rump & Oishi, "Accurate Sum and Dot Product" (SIAM J. Sci. Comput. 26, 2005), Dot2:
 * each product is split into its rounded value and its exact rounding error (Dekker's
 * TwoProduct, with Veltkamp's splitting), the rounded values are summed with Knuth's TwoSum
 * and every error is carried along; the result is as accurate as if computed in ~106-bit
 * arithmetic and rounded once (plus ε² of the terms). Inputs must stay below ~1e290 in
 * magnitude (the split multiplies by 2^27 + 1).
 * @internal
 */

/** Veltkamp's splitting constant 2^27 + 1: `a` splits into two halves of 26 bits. */
const SPLITTER = 134217729;

/** The exact rounding error of the product `p = fl(a · b)`: `a · b − p` (Dekker's TwoProduct). */
function productError(a: number, b: number, p: number): number {
  const ca = SPLITTER * a;
  const ah = ca - (ca - a);
  const al = a - ah;
  const cb = SPLITTER * b;
  const bh = cb - (cb - b);
  const bl = b - bh;
  return al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

/**
 * A running compensated sum: `hi` holds the rounded sum, `lo` the accumulated errors; the value
 * is `hi + lo`. Plain numbers in an object so that the loops below do not allocate per term.
 */
interface Accumulator {
  hi: number;
  lo: number;
}

/** Adds `a · b` to the accumulator, keeping the rounding errors of the product and of the sum. */
function addProduct(acc: Accumulator, a: number, b: number): void {
  const p = a * b;
  const pe = productError(a, b, p);
  const s = acc.hi + p;
  // Knuth's TwoSum: the exact error of s = fl(hi + p), with no assumption on which is larger.
  const bv = s - acc.hi;
  const se = (acc.hi - (s - bv)) + (p - bv);
  acc.hi = s;
  acc.lo += pe + se;
}

const X: Accumulator = { hi: 0, lo: 0 };
const Y: Accumulator = { hi: 0, lo: 0 };
const Z: Accumulator = { hi: 0, lo: 0 };

/**
 * The fan-sum normal `Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀)` of a polygon, each component a compensated sum
 * of its 2(n − 2) products (the differences `pᵢ − p₀` are rounded once, as in the plain sum:
 * that only moves the vertices by an ulp, which tilts a sliver's plane about its long side — a
 * harmless tilt — whereas the rounding of the products tilts it about any axis). The vertices
 * are scaled by `k` (an exact power of two, 1 by default) before the differences, so that they
 * stay in the range above. Writes the normal (of the scaled vertices) into `out[at … at + 2]`.
 * @internal
 */
export function accurateFanNormal(pts: readonly (readonly number[])[], out: Float64Array, at: number, k = 1): void {
  const p0 = pts[0];
  X.hi = 0; X.lo = 0; Y.hi = 0; Y.lo = 0; Z.hi = 0; Z.lo = 0;
  let ax = pts[1][0] * k - p0[0] * k, ay = pts[1][1] * k - p0[1] * k, az = pts[1][2] * k - p0[2] * k;
  for (let i = 2; i < pts.length; i++) {
    const bx = pts[i][0] * k - p0[0] * k, by = pts[i][1] * k - p0[1] * k, bz = pts[i][2] * k - p0[2] * k;
    addProduct(X, ay, bz); addProduct(X, -az, by);
    addProduct(Y, az, bx); addProduct(Y, -ax, bz);
    addProduct(Z, ax, by); addProduct(Z, -ay, bx);
    ax = bx; ay = by; az = bz;
  }
  out[at] = X.hi + X.lo;
  out[at + 1] = Y.hi + Y.lo;
  out[at + 2] = Z.hi + Z.lo;
}
