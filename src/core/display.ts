/**
 * How a double is written for people: the one display rule of the lab, shared by the formula
 * (TeX), the labels in the scene, the drag label, the values table and the messages, so that a
 * number reads the same wherever it is shown.
 *
 * The rule: at most {@link DISPLAY_DECIMALS} decimals, trailing zeros dropped; integers exact (below
 * 1e15); magnitudes of 1e6 and more, or below 1e−3, in powers of ten with 4 significant digits;
 * rounding noise relative to the inputs' magnitude cleaned away first ({@link cleanNumber}); never
 * "−0". Display only: results and readouts keep the raw doubles.
 *
 * Not part of the core's public API (src/core/index.ts): the math does not format.
 */

/** Decimals shown: 3 (1.414, 58.194°, 0.707). */
export const DISPLAY_DECIMALS = 3;

/**
 * Rounding noise, relative to the magnitude of the quantities a value came from: about 70 000
 * ulps of that magnitude. Far below anything a 3-decimal display shows, far above the error of
 * the few dozen operations a demo's numbers go through (6.123e−17 for cos 90°).
 */
export const DISPLAY_NOISE = 2 ** -36;

/** Integers below this are written out in full; larger ones (1.8e308 is an integer too) in powers of ten. */
const EXACT_INTEGERS = 1e15;

/**
 * `x` as a person writes it: a value within {@link DISPLAY_NOISE} × `scale` of zero is 0, and a
 * value within a few ulps of a number of 12 significant digits is that number
 * (0.30000000000000004 → 0.3, 0.9999999999999999 → 1). `scale` is the magnitude of the inputs
 * `x` was computed from (default 1, the lab's unit scenes); non-finite values pass through.
 */
export function cleanNumber(x: number, scale = 1): number {
  if (!Number.isFinite(x)) return x;
  const s = Number.isFinite(scale) ? Math.abs(scale) : 1;
  if (Math.abs(x) <= DISPLAY_NOISE * s) return 0;
  const round = Number(x.toPrecision(12));
  return Math.abs(round - x) <= 8 * Number.EPSILON * Math.max(Math.abs(x), s) ? round + 0 : x;
}

/** The magnitude of a tuple (its largest |component|, at least `floor`), as a {@link cleanNumber} scale. */
export function scaleOf(v: readonly number[], floor = 1): number {
  let m = floor;
  for (const x of v) if (Number.isFinite(x) && Math.abs(x) > m) m = Math.abs(x);
  return m;
}

/** ASCII hyphen-minus → the typographic minus sign (−), for plain text shown to people. */
export function minusSign(text: string): string {
  return text.replace(/-/g, '\u2212');
}

/** A finite number written by the rule, in ASCII: its mantissa and, for powers of ten, its exponent. */
export interface DecimalParts {
  /** "1.414", "-2", "3.5" (a hyphen-minus; the mantissa when `exponent` is set). */
  readonly digits: string;
  /** The power of ten, or null when the number is written out. */
  readonly exponent: number | null;
}

/** Splits finite `x` into the digits the rule shows (after cleaning noise relative to `scale`). */
export function decimalParts(x: number, scale = 1): DecimalParts {
  x = cleanNumber(x, scale);
  if (Number.isInteger(x) && Math.abs(x) < EXACT_INTEGERS) return { digits: String(x + 0), exponent: null };
  if (Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-3 && x !== 0)) {
    const [m, e] = x.toExponential(DISPLAY_DECIMALS).split('e');
    return { digits: String(Number(m)), exponent: Number(e) };
  }
  const s = x.toFixed(DISPLAY_DECIMALS).replace(/\.?0+$/, '');
  return { digits: s === '-0' ? '0' : s, exponent: null };
}

/** `x` as plain text by the rule, with a real minus sign: "1.414", "−2", "3.5e−7", "∞", "NaN". */
export function numberText(x: number, scale = 1): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'NaN' : x > 0 ? '∞' : '−∞';
  const { digits, exponent } = decimalParts(x, scale);
  return minusSign(exponent === null ? digits : `${digits}e${exponent}`);
}
