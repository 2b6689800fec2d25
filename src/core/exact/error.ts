/**
 * Measuring floating-point error against an exact value ({@link ExactReal}: a rational, or a
 * surd `p + q √r`).
 *
 * - {@link ulpsBetween}: how many floats of the format lie between a computed x and the exact
 *   value rounded correctly to that format — 0 when x is the correctly rounded answer (Herbie's
 *   count; a float32 result is counted in float32 ulps).
 * - {@link bitsLost}: `log₂(ulps + 1)`, Herbie's "bits of error": 0 when correctly rounded, 1 for
 *   one ulp off, 53 (float64) / 24 (float32) when nothing is left.
 * - {@link absoluteError} / {@link relativeError}: `|x − X|` and `|x − X| / |X|` as doubles,
 *   computed from the exact difference (so they are right even when x agrees with X to 300 bits).
 */
import { FLOAT64, floatOrdinal, qRound, type FloatFormat } from './float';
import { qAbs, qDiv, qFloorLog2, qFromDouble, qIsZero, qSub, type Rational } from './rational';
import { surdEnclosure, surdRound, type Surd } from './surd';

/** An exact real number of the reference: a rational, or a surd. */
export type ExactReal = Rational | Surd;

/** True when x is a {@link Surd} (not a plain rational). */
export function isSurd(x: ExactReal): x is Surd {
  return (x as Surd).p !== undefined;
}

/** x correctly rounded to `format` (float64 by default). */
export function exactRound(x: ExactReal, format: FloatFormat = FLOAT64): number {
  return isSurd(x) ? surdRound(x, format) : qRound(x, format);
}

/** x − y for a double y, exactly. */
function minusDouble(x: ExactReal, y: number): ExactReal {
  const yq = qFromDouble(y);
  return isSurd(x) ? { p: qSub(x.p, yq), q: x.q, r: x.r } : qSub(x, yq);
}

/**
 * The number of floats of `format` between x and the exact value rounded to that format (see the
 * module comment). x should be a value of the format (a float32 one for FLOAT32; it is rounded
 * with Math.fround otherwise). NaN counts as infinitely far; ±Infinity by its ordinal (one past
 * the largest float).
 */
export function ulpsBetween(x: number, exact: ExactReal, format: FloatFormat = FLOAT64): number {
  return ulpsFromRounded(x, exactRound(exact, format), format);
}

/**
 * {@link ulpsBetween} when the exact value is already rounded to the format (`rounded`), for a
 * caller that measures several results against one exact value (rounding a surd costs a square
 * root to 100+ bits).
 */
export function ulpsFromRounded(x: number, rounded: number, format: FloatFormat = FLOAT64): number {
  if (Number.isNaN(x)) return Infinity;
  const d = floatOrdinal(x, format) - floatOrdinal(rounded, format);
  return Number(d < 0n ? -d : d);
}

/** Herbie's bits of error for a count of ulps: `log₂(ulps + 1)` (0 when correctly rounded). */
export function bitsLost(ulps: number): number {
  return Math.log2(ulps + 1);
}

/** `|x − X|` as a double, correctly rounded (from the exact difference). */
export function absoluteError(x: number, exact: ExactReal): number {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? NaN : Infinity;
  return Math.abs(exactRound(minusDouble(exact, x)));
}

/**
 * `|x − X| / |X|` as a double (0 when both are 0, Infinity when only X is). A surd X is taken
 * from its 256-bit enclosure, which only matters if x agreed with X to more than 250 bits.
 */
export function relativeError(x: number, exact: ExactReal): number {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? NaN : Infinity;
  const X = isSurd(exact) ? surdEnclosure(exact).lo : exact;
  const diff = qAbs(qSub(qFromDouble(x), X));
  if (qIsZero(diff)) return 0;
  if (qIsZero(X)) return Infinity;
  return qRound(qDiv(diff, qAbs(X)));
}

/**
 * x in decimal, `digits` significant digits, truncated toward zero, with "…" when digits were
 * cut (exact values end without it): "9999999.0000000000000000012…", "1.5e-20", "−3".
 * For display: surds use their 256-bit enclosure, so at most about 75 digits are meaningful.
 */
export function exactDecimal(x: ExactReal, digits = 30): string {
  let value: Rational;
  let exact = true;
  if (isSurd(x)) {
    const enc = surdEnclosure(x);
    value = enc.lo;
    exact = enc.exact;
  } else value = x;
  if (qIsZero(value)) return '0';
  const neg = value.n < 0n;
  const a = qAbs(value);
  // A first guess of ⌊log₁₀ |x|⌋ from the binary exponent, corrected below.
  let e10 = Math.floor(qFloorLog2(a) * Math.LOG10E * Math.LN2);
  const scaled = (k: number): bigint => {
    // ⌊|x| · 10^k⌋
    let num = a.n, den = a.d;
    if (a.e >= 0) num <<= BigInt(a.e); else den <<= BigInt(-a.e);
    if (k >= 0) num *= 10n ** BigInt(k); else den *= 10n ** BigInt(-k);
    return num / den;
  };
  let m = scaled(digits - 1 - e10);
  while (m >= 10n ** BigInt(digits)) { e10++; m = scaled(digits - 1 - e10); }
  while (m < 10n ** BigInt(digits - 1)) { e10--; m = scaled(digits - 1 - e10); }
  // Was anything cut? Compare m · 10^-(digits−1−e10) with |x| exactly.
  const back: Rational = digits - 1 - e10 >= 0
    ? { n: m, d: 10n ** BigInt(digits - 1 - e10), e: 0 }
    : { n: m * 10n ** BigInt(e10 - digits + 1), d: 1n, e: 0 };
  if (!qIsZero(qSub(a, back))) exact = false;
  let s = exact ? m.toString().replace(/0+$/, '') || '0' : m.toString(); // cut values keep their digits
  const sign = neg ? '−' : '';
  const tail = exact ? '' : '…';
  if (e10 >= -7 && e10 < 21) {
    if (e10 >= 0) {
      s = s.length <= e10 + 1 ? s + '0'.repeat(e10 + 1 - s.length) : `${s.slice(0, e10 + 1)}.${s.slice(e10 + 1)}`;
    } else s = `0.${'0'.repeat(-e10 - 1)}${s}`;
    return sign + s + tail;
  }
  const mant = s.length > 1 ? `${s[0]}.${s.slice(1)}` : s;
  return `${sign}${mant}${tail}e${e10 < 0 ? '−' : '+'}${Math.abs(e10)}`;
}
