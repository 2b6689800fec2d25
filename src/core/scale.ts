/**
 * Exact scaling by powers of two, which keeps the squares and products of huge or tiny inputs
 * inside the floating-point range without adding rounding (it commutes with rounding).
 * @internal
 */

/**
 * @internal The largest power of two not above `x` (x > 0) — or, when Math.log2 rounds up just
 * below a power of two, that power (so `x / p` lies in [0.5, 2)): scaling by it is exact, so it
 * keeps squares of huge or tiny inputs inside the floating-point range without adding rounding.
 * The exponent is clamped to [−1000, 1000] so that `1 / powerOfTwoBelow(x)` is always a finite,
 * normal number (unclamped, for x < 2^-1023, e.g. a subnormal `C − P0`, the reciprocal would
 * overflow to Infinity and the scaled inputs become NaN). Below 2^-1000, `x / powerOfTwoBelow(x)` is < 1 but
 * still ≥ 2^-74, far from underflow when squared.
 */
export function powerOfTwoBelow(x: number): number {
  return 2 ** Math.min(1000, Math.max(-1000, Math.floor(Math.log2(x))));
}

/**
 * @internal `1 / powerOfTwoBelow(x)`, the exact factor that brings x near 1 — or 1 when x already
 * lies within 2^±100 of 1: there the squares and products the callers form cannot leave the
 * floating-point range, and scaling by an exact power of two would change none of their results
 * (it commutes with rounding). Skipping it saves Math.log2, the slowest step of a ray–sphere test.
 * 0 gives 1.
 */
export function rangeScale(x: number): number {
  return (x > 2 ** -100 && x < 2 ** 100) || x === 0 ? 1 : 1 / powerOfTwoBelow(x);
}

/** @internal ⌊log₂ x⌋ for x > 0, clamped to [−1000, 1000] (so that 2^−e is a finite normal number). */
export function exponentOf(x: number): number {
  return Math.round(Math.log2(powerOfTwoBelow(x)));
}

/**
 * @internal x · 2^e for any integer e: exact unless the result is subnormal, in steps of at most 2^±1000
 * (so that no step overflows before the last; a result below the normal range may round twice).
 */
export function scaleByPowerOfTwo(x: number, e: number): number {
  while (e > 1000) { x *= 2 ** 1000; e -= 1000; }
  while (e < -1000) { x *= 2 ** -1000; e += 1000; }
  return x * 2 ** e;
}
