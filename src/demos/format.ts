/**
 * Number and TeX formatting for formula panels and labels: 3 decimals, exact where exact
 * (integers print without decimals, `−0` prints as 0). Shared by every demo.
 */
import type { Vec } from '../core/types';

/** A number to at most 3 decimals, trailing zeros dropped; integers exact; −0 → "0". */
export function num(x: number): string {
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : x < 0 ? '-\\infty' : '\\text{NaN}';
  if (Number.isInteger(x)) return String(x + 0);
  if (Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-3 && x !== 0)) {
    const [m, e] = x.toExponential(3).split('e');
    return `${String(Number(m))}\\times10^{${Number(e)}}`;
  }
  const s = x.toFixed(3).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** Plain-text version of {@link num} (for labels and messages, not TeX). */
export function numText(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  if (Number.isInteger(x)) return String(x + 0);
  if (Math.abs(x) >= 1e6 || (Math.abs(x) < 1e-3 && x !== 0)) return x.toExponential(3);
  const s = x.toFixed(3).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** A number for substitution into a formula: negative numbers in parentheses. */
export function term(x: number): string {
  const s = num(x);
  return x < 0 && s !== '0' ? `(${s})` : s;
}

/** A vector in the notes' angle brackets: `\langle 2, -1, 2 \rangle`. */
export function vec(v: Vec): string {
  return `\\langle ${v.map(num).join(', ')} \\rangle`;
}

/** A point in parentheses: `(1, 1, 1)`. */
export function pt(v: Vec): string {
  return `(${v.map(num).join(', ')})`;
}

/** Plain-text vector `<2, -1, 2>` (for labels). */
export function vecText(v: Vec): string {
  return `<${v.map(numText).join(', ')}>`;
}

/** Plain-text point `(1, 1, 1)` (for labels). */
export function ptText(v: Vec): string {
  return `(${v.map(numText).join(', ')})`;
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

/** A matrix as a TeX bmatrix. */
export function matrix(m: readonly (readonly number[])[]): string {
  return `\\begin{bmatrix} ${m.map((row) => row.map(num).join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}

/** Degrees from radians, formatted: `45^\circ`. */
export function deg(radians: number): string {
  return `${num((radians * 180) / Math.PI)}^\\circ`;
}

/** Reads a tuple from a demo state value (the shell guarantees the shape; this narrows the type). */
export function tuple(v: unknown): readonly number[] {
  return v as readonly number[];
}
