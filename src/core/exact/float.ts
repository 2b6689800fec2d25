/**
 * Floating-point formats seen from the exact side: rounding an exact value to float64 or float32
 * (correctly: to nearest, ties to even, with subnormals and overflow), the ordinal position of a
 * float among all floats (to count ulps between two of them), and stepping to the adjacent float
 * (nextafter). Pure; the bit views are module scratch space.
 */
import { bitLength, qFloorLog2, type Rational } from './rational';

/** A binary floating-point format: `precision` significand bits, normal exponents minExp … maxExp. */
export interface FloatFormat {
  readonly name: 'float64' | 'float32';
  readonly precision: number;
  readonly minExp: number;
  readonly maxExp: number;
}

/** IEEE 754 binary64, JavaScript's number. */
export const FLOAT64: FloatFormat = { name: 'float64', precision: 53, minExp: -1022, maxExp: 1023 };
/** IEEE 754 binary32, what a GPU shader computes in (`Math.fround`). */
export const FLOAT32: FloatFormat = { name: 'float32', precision: 24, minExp: -126, maxExp: 127 };

/** 2^k as a double for any integer k the formats need (split so no step over- or underflows). */
export function pow2(k: number): number {
  let r = 1;
  while (k > 1000) { r *= 2 ** 1000; k -= 1000; }
  while (k < -1000) { r *= 2 ** -1000; k += 1000; }
  return r * 2 ** k;
}

/**
 * a rounded to the nearest value of `format` (ties to even), as a number: correctly rounded,
 * including subnormal results and overflow to ±Infinity. For FLOAT32 the result is a float32
 * value (`Math.fround` of it is itself).
 */
export function qRound(a: Rational, format: FloatFormat = FLOAT64): number {
  if (a.n === 0n) return 0;
  const neg = a.n < 0n;
  const n = neg ? -a.n : a.n;
  const p = format.precision;
  const k = qFloorLog2(a); // |a| in [2^k, 2^(k+1))
  if (k > format.maxExp) return neg ? -Infinity : Infinity;
  // The unit in the last place of the result: 2^(k − p + 1), or the subnormal spacing.
  const ulpExp = Math.max(k, format.minExp) - (p - 1);
  // |a| / 2^ulpExp = num / den; round that to an integer q (≤ 2^p).
  const sh = a.e - ulpExp;
  const num = sh >= 0 ? n << BigInt(sh) : n;
  const den = sh < 0 ? a.d << BigInt(-sh) : a.d;
  let q = num / den;
  const twice = (num - q * den) * 2n;
  if (twice > den || (twice === den && (q & 1n) === 1n)) q += 1n;
  if (q === 0n) return neg ? -0 : 0;
  if (bitLength(q) + ulpExp > format.maxExp + 1) return neg ? -Infinity : Infinity; // rounded up past the largest float
  const r = Number(q) * pow2(ulpExp); // exact: q has ≤ p bits and the product is representable
  return neg ? -r : r;
}

/** a correctly rounded to float64 (a double). */
export function qToDouble(a: Rational): number {
  return qRound(a, FLOAT64);
}

const f64 = new Float64Array(1);
const i64 = new BigInt64Array(f64.buffer);
const f32 = new Float32Array(1);
const i32 = new Int32Array(f32.buffer);

/**
 * The position of x among the values of `format`, in order: adjacent floats differ by 1, +0 and
 * −0 are both 0, so `|ordinal(x) − ordinal(y)|` counts the ulps between x and y. For FLOAT32, x
 * is rounded to float32 first (`Math.fround`). Throws for NaN.
 */
export function floatOrdinal(x: number, format: FloatFormat = FLOAT64): bigint {
  if (Number.isNaN(x)) throw new TypeError('floatOrdinal: x must not be NaN');
  if (format.name === 'float32') {
    f32[0] = x;
    const b = i32[0];
    return BigInt(b < 0 ? -(b & 0x7fffffff) : b);
  }
  f64[0] = x;
  const b = i64[0];
  return b < 0n ? -(b & 0x7fffffffffffffffn) : b;
}

/** The value of `format` at a given ordinal (the inverse of {@link floatOrdinal}; −0 is never returned). */
export function floatAtOrdinal(ord: bigint, format: FloatFormat = FLOAT64): number {
  if (format.name === 'float32') {
    const m = Number(ord < 0n ? -ord : ord);
    i32[0] = ord < 0n ? m | 0x80000000 : m;
    return f32[0];
  }
  i64[0] = ord < 0n ? -ord | -0x8000000000000000n : ord;
  return f64[0] + 0;
}

/**
 * x moved by `steps` adjacent floats of `format` (nextafter, |steps| times; negative steps go
 * down). Crossing zero passes 0 once (−0 and +0 are one value). Stepping past the largest
 * finite float gives ±Infinity.
 */
export function stepFloat(x: number, steps: number, format: FloatFormat = FLOAT64): number {
  return floatAtOrdinal(floatOrdinal(x, format) + BigInt(steps), format);
}

/** The spacing of `format` at x: the distance from |x| to the next float away from zero (ulp(0) = the smallest subnormal). */
export function ulpOf(x: number, format: FloatFormat = FLOAT64): number {
  const a = Math.abs(format.name === 'float32' ? Math.fround(x) : x);
  return stepFloat(a, 1, format) - a;
}
