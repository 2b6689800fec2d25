/**
 * TeX (KaTeX syntax) for the op table's formulas: numbers by the lab's one display rule
 * (src/core/display.ts: at most 3 decimals, integers exact, rounding noise relative to the
 * inputs' magnitude dropped, never −0), vectors in the notes' angle brackets, points in
 * parentheses, and object ids as math symbols ("P0" → P_{0}). The demos' formula panels
 * (src/demos/format.ts) build on the same rule, so a number reads the same in both.
 */
import { decimalParts, scaleOf } from '../core/display';
import type { Line, Plane, Sphere, Vec3 } from '../core/types';

/**
 * A number by the display rule, in TeX: `1.414`, `-2`, `3.5\times10^{-7}`, `\infty`. `scale` is
 * the magnitude of the quantities `x` came from (default 1): noise below it reads 0.
 */
export function texNum(x: number, scale = 1): string {
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : x < 0 ? '-\\infty' : '\\text{NaN}';
  const { digits, exponent } = decimalParts(x, scale);
  return exponent === null ? digits : `${digits}\\times10^{${exponent}}`;
}

/** A number inside a formula: negatives and powers of ten in parentheses. */
export function texTerm(x: number, scale = 1): string {
  const s = texNum(x, scale);
  return (s.startsWith('-') || s.includes('\\times')) ? `(${s})` : s;
}

/** A vector: `\langle 2, -1, 2 \rangle` (noise read relative to its largest component). */
export function texVec(v: Vec3): string {
  const s = scaleOf(v);
  return `\\langle ${v.map((x) => texNum(x, s)).join(', ')} \\rangle`;
}

/** A point: `(2, -1, 2)` (noise read relative to its largest coordinate). */
export function texPoint(p: Vec3): string {
  const s = scaleOf(p);
  return `(${p.map((x) => texNum(x, s)).join(', ')})`;
}

/** Rows as a bmatrix (noise read relative to the largest entry). */
export function texMatrix(rows: readonly (readonly number[])[]): string {
  const s = Math.max(1, ...rows.map((row) => scaleOf(row)));
  return `\\begin{bmatrix} ${rows.map((row) => row.map((x) => texNum(x, s)).join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}

/** A line, ray or segment: `(1, 0, 0) + t\,\langle 0, 1, 0 \rangle`. */
export function texLine(l: Line<Vec3>): string {
  return `${texPoint(l.origin)} + t\\,${texVec(l.direction)}`;
}

/** A plane: `\langle 1, 2, 2 \rangle \bullet P = 1`. */
export function texPlane(p: Plane): string {
  return `${texVec(p.normal)} \\bullet P = ${texNum(p.d)}`;
}

/** A sphere: `|P - (1, 0, 0)| = 5`. */
export function texSphere(s: Sphere): string {
  return `|P - ${texPoint(s.center)}| = ${texNum(s.radius)}`;
}

/** A polygon: its vertices in order. */
export function texPolygon(vs: readonly Vec3[]): string {
  return vs.map((v) => texPoint(v)).join(' \\to ');
}

const GREEK: Readonly<Record<string, string>> = {
  α: '\\alpha', β: '\\beta', γ: '\\gamma', δ: '\\delta', ε: '\\varepsilon', θ: '\\theta', λ: '\\lambda', μ: '\\mu',
  π: '\\pi', ρ: '\\rho', σ: '\\sigma', τ: '\\tau', φ: '\\varphi', ω: '\\omega', Δ: '\\Delta',
};

/**
 * An id as a math symbol: one letter as is, a letter and digits or `_x` as a subscript
 * (P0 → P_{0}, N_2 → N_{2}), a Greek letter and a short tag too (θL → θ_{L}), primes as primes,
 * anything longer upright (\mathrm{foot}). Greek letters always stay in math mode: KaTeX has no
 * text-mode metrics for them (it warns and guesses), while it has them for Latin, Cyrillic and
 * CJK text. Ids are plain text (limits.ts), so only letters, digits, `_` and primes reach TeX.
 */
export function texName(id: string): string {
  const letter = (c: string) => GREEK[c] ?? (/^[A-Za-z0-9]$/.test(c) || isGreek(c) ? c : `\\text{${c}}`);
  const m = /^(\p{L})(?:(\p{N}+)|_(\p{L}|\p{N}+))?(['′]*)$/u.exec(id) ?? /^(\p{Script=Greek})()([A-Za-z0-9]{1,3})(['′]*)$/u.exec(id);
  if (m) {
    const sub = m[2] || m[3];
    return `${letter(m[1])}${sub ? `_{${[...sub].map(letter).join('')}}` : ''}${"'".repeat(m[4].length)}`;
  }
  const safe = id.replace(/_/g, '\\_').replace(/′/g, "'");
  if (/^[A-Za-z0-9\\_']+$/.test(safe)) return `\\mathrm{${safe}}`;
  return safe.split(/(\p{Script=Greek})/u).filter((part) => part !== '').map((part) => (isGreek(part) ? letter(part) : `\\text{${part}}`)).join('');
}

function isGreek(c: string): boolean {
  return /^\p{Script=Greek}$/u.test(c);
}
