/**
 * Number and TeX formatting for formula panels and labels: 3 decimals, exact where exact
 * (integers print without decimals, `−0` prints as 0), no rounding noise (see
 * {@link cleanNumber}), and a real minus sign (−, U+2212) in plain text. Shared by every demo
 * and by the shell's readouts, so a number reads the same in the scene, the formula and the table.
 */
import type { Vec } from '../core/types';

/**
 * Rounding noise, relative to the magnitude of the quantities a value came from: about 70 000
 * ulps of that magnitude. Far below anything a 3- or 4-decimal display shows, far above the
 * error of the few dozen operations a demo's numbers go through (6.123e−17 for cos 90°).
 */
export const DISPLAY_NOISE = 2 ** -36;

/**
 * `x` as a person writes it: a value within {@link DISPLAY_NOISE} × `scale` of zero is 0, and a
 * value within a few ulps of a number of 12 significant digits is that number
 * (0.30000000000000004 → 0.3, 0.9999999999999999 → 1). `scale` is the magnitude of the inputs
 * `x` was computed from (default 1, the lab's unit scenes); non-finite values pass through.
 * Display only: readouts and results keep the raw doubles.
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

/** Integers below this are written out in full; larger ones (1.8e308 is an integer too) in powers of ten. */
const EXACT_INTEGERS = 1e15;

/** A number to at most 3 decimals, trailing zeros dropped; integers exact; −0 → "0"; noise cleaned relative to `scale`. */
export function num(x: number, scale = 1): string {
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : x < 0 ? '-\\infty' : '\\text{NaN}';
  x = cleanNumber(x, scale);
  if (Number.isInteger(x) && Math.abs(x) < EXACT_INTEGERS) return String(x + 0);
  if (Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-3 && x !== 0)) {
    const [m, e] = x.toExponential(3).split('e');
    return `${String(Number(m))}\\times10^{${Number(e)}}`;
  }
  const s = x.toFixed(3).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** Plain-text version of {@link num} (for labels and messages, not TeX), with a real minus sign. */
export function numText(x: number, scale = 1): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'NaN' : x > 0 ? '∞' : '−∞';
  x = cleanNumber(x, scale);
  if (Number.isInteger(x) && Math.abs(x) < EXACT_INTEGERS) return minusSign(String(x + 0));
  if (Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-3 && x !== 0)) return minusSign(x.toExponential(3));
  const s = x.toFixed(3).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : minusSign(s);
}

/** A number for substitution into a formula: negative numbers and powers of ten (`2\times10^{7}`) in parentheses, so a following `^2` or product reads right. */
export function term(x: number, scale = 1): string {
  const s = num(x, scale);
  return (x < 0 && s !== '0') || s.includes('\\times') ? `(${s})` : s;
}

/** A vector in the notes' angle brackets: `\langle 2, -1, 2 \rangle`. */
export function vec(v: Vec): string {
  const s = scaleOf(v);
  return `\\langle ${v.map((x) => num(x, s)).join(', ')} \\rangle`;
}

/** A point in parentheses: `(1, 1, 1)`. */
export function pt(v: Vec): string {
  const s = scaleOf(v);
  return `(${v.map((x) => num(x, s)).join(', ')})`;
}

/**
 * Plain-text vector `⟨2, −1, 2⟩` (for labels, messages and descriptions), in the angle brackets
 * of the TeX (a screen reader would read `<` as "less than").
 */
export function vecText(v: Vec): string {
  const s = scaleOf(v);
  return `⟨${v.map((x) => numText(x, s)).join(', ')}⟩`;
}

/** Plain-text point `(1, 1, 1)` (for labels). */
export function ptText(v: Vec): string {
  const s = scaleOf(v);
  return `(${v.map((x) => numText(x, s)).join(', ')})`;
}

/**
 * A square root shown exactly when its argument is an integer that is not a perfect square:
 * `sqrtExact(13)` → `\sqrt{13} \approx 3.606`; `sqrtExact(16)` → `4`.
 */
export function sqrtExact(squared: number): string {
  const root = Math.sqrt(squared);
  if (Number.isInteger(root)) return num(root);
  if (Number.isInteger(squared) && squared > 0 && squared < 1e9) return `\\sqrt{${squared}} \\approx ${num(root)}`;
  return num(root);
}

/**
 * Plain-text version of {@link sqrtExact}: `sqrtText(13)` → `√13 ≈ 3.606`; `sqrtText(16)` → `4`;
 * `sqrtText(13, false)` → `√13` (inside a larger expression).
 */
export function sqrtText(squared: number, approx = true): string {
  const root = Math.sqrt(squared);
  if (Number.isInteger(root)) return numText(root);
  if (Number.isInteger(squared) && squared > 0 && squared < 1e9) return approx ? `√${squared} ≈ ${numText(root)}` : `√${squared}`;
  return numText(root);
}

/** A matrix as a TeX bmatrix. */
export function matrix(m: readonly (readonly number[])[]): string {
  const s = Math.max(1, ...m.map((row) => scaleOf(row)));
  return `\\begin{bmatrix} ${m.map((row) => row.map((x) => num(x, s)).join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}

/** Degrees from radians, formatted: `45^\circ`. */
export function deg(radians: number): string {
  return `${num((radians * 180) / Math.PI)}^\\circ`;
}

/** Reads a tuple from a demo state value (the shell guarantees the shape; this narrows the type). */
export function tuple(v: unknown): readonly number[] {
  return v as readonly number[];
}
