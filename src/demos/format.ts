/**
 * Number and TeX formatting for formula panels and labels, by the lab's one display rule
 * (src/core/display.ts: 3 decimals, exact where exact, no rounding noise, no "−0") and a real
 * minus sign (−, U+2212) in plain text. Shared by every demo; the shell's values table and the
 * scene's drag label follow the same rule, so a number reads the same everywhere.
 */
import { decimalParts, minusSign, numberText, scaleOf } from '../core/display';
import type { Vec } from '../core/types';

export { cleanNumber, DISPLAY_NOISE, minusSign, scaleOf } from '../core/display';

/** A number by the display rule (src/core/display.ts), in TeX: `1.414`, `-2`, `3.5\times10^{-7}`, `\infty`. */
export function num(x: number, scale = 1): string {
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : x < 0 ? '-\\infty' : '\\text{NaN}';
  const { digits, exponent } = decimalParts(x, scale);
  return exponent === null ? digits : `${digits}\\times10^{${exponent}}`;
}

/** Plain-text version of {@link num} (for labels and messages, not TeX), with a real minus sign. */
export function numText(x: number, scale = 1): string {
  return numberText(x, scale);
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
