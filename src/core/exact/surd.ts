/**
 * Square roots in the exact reference: a {@link Surd} is `p + q √r` with rationals p, q, r
 * (r ≥ 0), which is every value the lens needs beyond the rationals — a root of the ray–sphere
 * quadratic `(b ± √Δ) / a`, a distance `√(…) − r` or `(N • p − D) / |N|`.
 *
 * - Signs and comparisons with a rational are decided exactly ({@link surdSign}, {@link surdCompare}):
 *   by the signs of p and q, and when they differ by comparing p² with q² r.
 * - Values are enclosed to a stated relative precision ({@link surdEnclosure}, default 256 bits ≥ the
 *   200 the lens promises): √r from an integer square root, then `p + q √r` added when the two
 *   have the same sign, and in the conjugate form `(p² − q² r) / (p − q √r)` when they do not —
 *   so there is no cancellation even here.
 * - Rounding to a float is correct ({@link surdRound}): the enclosure is refined until both of its
 *   ends round to the same float. That always ends: an irrational value is no float and no
 *   rounding midpoint, and a rational one (√r rational) is computed exactly.
 */
import { FLOAT64, qRound, type FloatFormat } from './float';
import {
  bitLength, qAdd, qCompare, qDiv, qFromDouble, qIsZero, qMul, qNeg, qSign, qSub, Q_ZERO, type Rational,
} from './rational';

/** The real number `p + q √r`, r ≥ 0. */
export interface Surd {
  readonly p: Rational;
  readonly q: Rational;
  readonly r: Rational;
}

/** An enclosure `lo ≤ x ≤ hi` of a real x; `exact` when lo = hi = x. */
export interface Enclosure {
  readonly lo: Rational;
  readonly hi: Rational;
  readonly exact: boolean;
}

/** The default relative precision of enclosures, in bits (the lens promises ≥ 200). */
export const SURD_PRECISION_BITS = 256;

/** A rational as a surd (q = 0). */
export function surdOf(x: Rational): Surd {
  return { p: x, q: Q_ZERO, r: Q_ZERO };
}

/** `√x` for a rational x ≥ 0 as a surd. Throws a RangeError for x < 0. */
export function surdSqrt(x: Rational): Surd {
  if (qSign(x) < 0) throw new RangeError('surdSqrt: x must be ≥ 0');
  return { p: Q_ZERO, q: { n: 1n, d: 1n, e: 0 }, r: x };
}

/** ⌊√n⌋ for a bigint n ≥ 0 (Newton's method from a double-precision first guess). */
export function isqrt(n: bigint): bigint {
  if (n < 0n) throw new RangeError('isqrt: n must be ≥ 0');
  if (n < 281474976710656n) return BigInt(Math.floor(Math.sqrt(Number(n)))); // n < 2^48: the double root cannot round up to the next integer
  const drop = Math.max(0, (bitLength(n) - 104) & ~1); // an even number of low bits left out of the guess
  // The guess errs by less than 1 on √(n >> drop); + 2 puts it above √n for sure.
  let x = (BigInt(Math.ceil(Math.sqrt(Number(n >> BigInt(drop))))) + 2n) << BigInt(drop / 2);
  // x ≥ √n now; Newton's iterates then fall monotonically to ⌊√n⌋.
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

/**
 * √x for a rational x ≥ 0, enclosed to relative precision 2^-bits, or exactly when x is the
 * square of a rational.
 */
export function sqrtEnclosure(x: Rational, bits = SURD_PRECISION_BITS): Enclosure {
  const s = qSign(x);
  if (s < 0) throw new RangeError('sqrtEnclosure: x must be ≥ 0');
  if (s === 0) return { lo: Q_ZERO, hi: Q_ZERO, exact: true };
  // √(n / d · 2^e) = √(n d) / d · 2^(e / 2), with e made even.
  let m = x.n * x.d;
  let e = x.e;
  if ((e & 1) !== 0) {
    m <<= 1n;
    e -= 1;
  }
  // Scale by 4^k so the integer root has ≥ bits + 1 bits: its rounding is then 2^-bits relative.
  const k = Math.max(0, Math.ceil((2 * bits + 2 - bitLength(m)) / 2));
  const scaled = m << BigInt(2 * k);
  const root = isqrt(scaled);
  const lo: Rational = { n: root, d: x.d, e: e / 2 - k };
  if (root * root === scaled) return { lo, hi: lo, exact: true };
  return { lo, hi: { n: root + 1n, d: x.d, e: e / 2 - k }, exact: false };
}

/** The sign of `p + q √r`, exactly. */
export function surdSign(x: Surd): -1 | 0 | 1 {
  const sp = qSign(x.p);
  const sq = qIsZero(x.r) ? 0 : qSign(x.q);
  if (sq === 0) return sp;
  if (sp === 0 || sp === sq) return sq;
  // Opposite signs: |p| against |q| √r, i.e. p² against q² r.
  const c = qCompare(qMul(x.p, x.p), qMul(qMul(x.q, x.q), x.r));
  return c === 0 ? 0 : c > 0 ? sp : sq;
}

/** The sign of x − y for a surd x and a rational (or double) y, exactly. */
export function surdCompare(x: Surd, y: Rational | number): -1 | 0 | 1 {
  const yq = typeof y === 'number' ? qFromDouble(y) : y;
  return surdSign({ p: qSub(x.p, yq), q: x.q, r: x.r });
}

/** −x. */
export function surdNeg(x: Surd): Surd {
  return { p: qNeg(x.p), q: qNeg(x.q), r: x.r };
}

/** x · k for a rational k. */
export function surdScale(x: Surd, k: Rational): Surd {
  return { p: qMul(x.p, k), q: qMul(x.q, k), r: x.r };
}

/** x + k for a rational k. */
export function surdAddRational(x: Surd, k: Rational): Surd {
  return { p: qAdd(x.p, k), q: x.q, r: x.r };
}

/**
 * An enclosure of `p + q √r` of relative width about 2^-bits (exact when √r is rational or q = 0).
 * Stable: same-sign parts are added; opposite ones go through the conjugate
 * `(p² − q² r) / (p − q √r)`, whose denominator adds same-sign parts.
 */
export function surdEnclosure(x: Surd, bits = SURD_PRECISION_BITS): Enclosure {
  if (qIsZero(x.q) || qIsZero(x.r)) return { lo: x.p, hi: x.p, exact: true };
  const root = sqrtEnclosure(x.r, bits + 2);
  const a = qMul(x.q, root.lo);
  const b = qMul(x.q, root.hi);
  const [qlo, qhi] = qSign(x.q) > 0 ? [a, b] : [b, a]; // q √r lies in [qlo, qhi]
  const sp = qSign(x.p);
  if (sp === 0 || sp === qSign(x.q)) return { lo: qAdd(x.p, qlo), hi: qAdd(x.p, qhi), exact: root.exact };
  const num = qSub(qMul(x.p, x.p), qMul(qMul(x.q, x.q), x.r));
  if (qIsZero(num)) return { lo: Q_ZERO, hi: Q_ZERO, exact: true };
  // p − q √r lies in [p − qhi, p − qlo], all of p's sign (never 0).
  const d1 = qDiv(num, qSub(x.p, qhi));
  const d2 = qDiv(num, qSub(x.p, qlo));
  const [lo, hi] = qCompare(d1, d2) <= 0 ? [d1, d2] : [d2, d1];
  return { lo, hi, exact: root.exact };
}

/** The most bits {@link surdRound} refines to before taking the enclosure's lower end (never reached in practice). */
const MAX_BITS = 1 << 14;

/**
 * `p + q √r` correctly rounded to `format` (nearest, ties to even): the enclosure is refined
 * until both ends round alike (see the module comment).
 */
export function surdRound(x: Surd, format: FloatFormat = FLOAT64): number {
  for (let bits = format.precision + 40; ; bits *= 2) {
    const { lo, hi, exact } = surdEnclosure(x, bits);
    const a = qRound(lo, format);
    if (exact) return a;
    if (a === qRound(hi, format) || bits >= MAX_BITS) return a;
  }
}

/** `p + q √r` correctly rounded to a double. */
export function surdToDouble(x: Surd): number {
  return surdRound(x, FLOAT64);
}
