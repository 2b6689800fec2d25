/**
 * Exact rational arithmetic on BigInts, the ground floor of the exact reference.
 *
 * Every finite double is an exact rational: `m · 2^e` with an integer m below 2^53. A
 * {@link Rational} is `n / d · 2^e` (d > 0), so a double converts with no division at all
 * ({@link qFromDouble}: n odd, d = 1), and sums and products of doubles stay in that "dyadic" form
 * (d = 1): the power of two lives in the plain-number exponent e, the BigInt only holds the odd
 * part. Only a division makes d ≠ 1.
 *
 * Performance: nothing is reduced by a gcd on the way (the lens calls these on every state change,
 * the ulp map 65,536 times); {@link qNormalize} reduces on request. Values are compared by sign,
 * never by their representation: `qCompare(a, b) === 0` is equality.
 */

/** The exact value `n / d · 2^e`, with `d > 0`. Zero is `n = 0` (any d, e). */
export interface Rational {
  readonly n: bigint;
  readonly d: bigint;
  readonly e: number;
}

/** 0 as a {@link Rational}. */
export const Q_ZERO: Rational = { n: 0n, d: 1n, e: 0 };
/** 1 as a {@link Rational}. */
export const Q_ONE: Rational = { n: 1n, d: 1n, e: 0 };

const f64 = new Float64Array(1);
const words = new Uint32Array(f64.buffer);
// Typed arrays use the platform's byte order: find which 32-bit word holds the sign and exponent.
const HI = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 1 : 0;
const LO = 1 - HI;

/** The number of trailing zero bits of a non-zero 32-bit integer. */
function trailingZeros32(x: number): number {
  return 31 - Math.clz32(x & -x);
}

/**
 * The exact value of a finite double x as `n · 2^e` with n odd (or 0): no rounding, no division.
 * Throws (naming the argument) for NaN and ±Infinity, which are no rational numbers.
 */
export function qFromDouble(x: number): Rational {
  if (x === 0) return Q_ZERO;
  if (!Number.isFinite(x)) throw new TypeError(`qFromDouble: x must be a finite number, got ${x}`);
  f64[0] = x;
  const hi = words[HI];
  const lo = words[LO];
  const biased = (hi >>> 20) & 0x7ff;
  let top = hi & 0xfffff;
  let e = -1074; // subnormal: m · 2^-1074
  if (biased !== 0) {
    top += 0x100000; // the implicit leading 1 (bit 52)
    e = biased - 1075;
  }
  // Strip the trailing zeros in plain numbers (m < 2^53 is exact), so the BigInt is small.
  let shift: number;
  if (lo !== 0) shift = trailingZeros32(lo);
  else shift = 32 + trailingZeros32(top);
  const m = (top * 4294967296 + lo) / 2 ** shift;
  return { n: BigInt(hi >>> 31 ? -m : m), d: 1n, e: e + shift };
}

/** `n · 2^e` for an integer n (a bigint, or a safe-integer number). */
export function qFromInteger(n: bigint | number, e = 0): Rational {
  if (typeof n === 'number' && !Number.isSafeInteger(n)) throw new TypeError(`qFromInteger: n must be a safe integer, got ${n}`);
  return { n: BigInt(n), d: 1n, e };
}

/** The sign of a: −1, 0 or 1 (exact). */
export function qSign(a: Rational): -1 | 0 | 1 {
  return a.n > 0n ? 1 : a.n < 0n ? -1 : 0;
}

/** True when a = 0 exactly. */
export function qIsZero(a: Rational): boolean {
  return a.n === 0n;
}

/** −a. */
export function qNeg(a: Rational): Rational {
  return a.n === 0n ? a : { n: -a.n, d: a.d, e: a.e };
}

/** |a|. */
export function qAbs(a: Rational): Rational {
  return a.n < 0n ? { n: -a.n, d: a.d, e: a.e } : a;
}

/** a · 2^k (exact, for any integer k). */
export function qMulPow2(a: Rational, k: number): Rational {
  return a.n === 0n ? a : { n: a.n, d: a.d, e: a.e + k };
}

/** a + b, exactly. Dyadic operands (d = 1) are aligned by a shift: no multiplication. */
export function qAdd(a: Rational, b: Rational): Rational {
  if (a.n === 0n) return b;
  if (b.n === 0n) return a;
  const e = a.e < b.e ? a.e : b.e;
  const an = a.e === e ? a.n : a.n << BigInt(a.e - e);
  const bn = b.e === e ? b.n : b.n << BigInt(b.e - e);
  if (a.d === 1n && b.d === 1n) return { n: an + bn, d: 1n, e };
  if (a.d === b.d) return { n: an + bn, d: a.d, e };
  return { n: an * b.d + bn * a.d, d: a.d * b.d, e };
}

/** a − b, exactly. */
export function qSub(a: Rational, b: Rational): Rational {
  return qAdd(a, qNeg(b));
}

/** a · b, exactly. */
export function qMul(a: Rational, b: Rational): Rational {
  if (a.n === 0n || b.n === 0n) return Q_ZERO;
  return { n: a.n * b.n, d: a.d === 1n ? b.d : b.d === 1n ? a.d : a.d * b.d, e: a.e + b.e };
}

/** a · a. */
export function qSquare(a: Rational): Rational {
  return qMul(a, a);
}

/** a / b, exactly. Throws a RangeError when b = 0. */
export function qDiv(a: Rational, b: Rational): Rational {
  if (b.n === 0n) throw new RangeError('qDiv: division by zero (b = 0)');
  if (a.n === 0n) return Q_ZERO;
  let n = a.n * b.d;
  let d = a.d * b.n;
  if (d < 0n) {
    n = -n;
    d = -d;
  }
  return { n, d, e: a.e - b.e };
}

/** The sign of a − b: −1, 0 or 1 (exact). */
export function qCompare(a: Rational, b: Rational): -1 | 0 | 1 {
  const sa = qSign(a);
  const sb = qSign(b);
  if (sa !== sb) return sa > sb ? 1 : -1; // different signs decide without arithmetic
  return qSign(qSub(a, b));
}

/** The smaller of a and b. */
export function qMin(a: Rational, b: Rational): Rational {
  return qCompare(a, b) <= 0 ? a : b;
}

/** The larger of a and b. */
export function qMax(a: Rational, b: Rational): Rational {
  return qCompare(a, b) >= 0 ? a : b;
}

const BIG = 1n << 1000n;

/**
 * The number of bits of |n| (0 for 0). Performance: from the double nearest n (Number(n) and
 * Math.log2, corrected by one shift where they round), ~6× faster than counting hex digits.
 */
export function bitLength(n: bigint): number {
  if (n < 0n) n = -n;
  if (n === 0n) return 0;
  let shift = 0;
  while (n >= BIG) {
    n >>= 1000n; // keep Number(n) finite
    shift += 1000;
  }
  let b = Math.floor(Math.log2(Number(n))) + 1;
  if (n >> BigInt(b) !== 0n) b++;
  else if (b > 1 && n >> BigInt(b - 1) === 0n) b--;
  return b + shift;
}

function gcd(a: bigint, b: bigint): bigint {
  if (a < 0n) a = -a;
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
}

/**
 * a in lowest terms: n and d coprime, d odd, the powers of two in e (so equal values have equal
 * fields). Costs a gcd: call it for display or keys, not on every operation.
 */
export function qNormalize(a: Rational): Rational {
  if (a.n === 0n) return Q_ZERO;
  let { n, d, e } = a;
  const g = gcd(n, d);
  if (g !== 1n) {
    n /= g;
    d /= g;
  }
  while ((n & 1n) === 0n) { n >>= 1n; e++; }
  while ((d & 1n) === 0n) { d >>= 1n; e--; }
  return { n, d, e };
}

/**
 * ⌊log₂ |a|⌋ exactly (a ≠ 0): |a| lies in [2^k, 2^(k+1)).
 */
export function qFloorLog2(a: Rational): number {
  if (a.n === 0n) throw new RangeError('qFloorLog2: a must not be 0');
  const n = a.n < 0n ? -a.n : a.n;
  const l = bitLength(n) - bitLength(a.d); // |n| / d lies in (2^(l−1), 2^(l+1))
  const atLeast = l >= 0 ? n >= a.d << BigInt(l) : n << BigInt(-l) >= a.d;
  return (atLeast ? l : l - 1) + a.e;
}
