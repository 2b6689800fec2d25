/**
 * TeX (KaTeX syntax) for the op table's formulas: numbers to at most 3 decimals (integers
 * exact, −0 as 0, rounding noise dropped), vectors in the notes' angle brackets, points in
 * parentheses, and object ids as math symbols ("P0" → P_{0}). The lab's demos format numbers
 * the same way (src/demos/format.ts, which this room may not import).
 */
import type { Line, Plane, Sphere, Vec3 } from '../core/types';

const EXACT_INTEGERS = 1e15;

/** `x` as a person writes it: 12 significant digits when that is within a few ulps, −0 → 0. */
function clean(x: number): number {
  const round = Number(x.toPrecision(12));
  return Math.abs(round - x) <= 8 * Number.EPSILON * Math.max(Math.abs(x), 1) ? round + 0 : x + 0;
}

/** A number: at most 3 decimals, trailing zeros dropped; powers of ten for the very large or small. */
export function texNum(x: number): string {
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : x < 0 ? '-\\infty' : '\\text{NaN}';
  x = clean(x);
  if (Number.isInteger(x) && Math.abs(x) < EXACT_INTEGERS) return String(x);
  if (Math.abs(x) >= 1e6 || Math.abs(x) < 1e-3) {
    const [m, e] = x.toExponential(3).split('e');
    return `${String(Number(m))}\\times10^{${Number(e)}}`;
  }
  const s = x.toFixed(3).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** A number inside a formula: negatives and powers of ten in parentheses. */
export function texTerm(x: number): string {
  const s = texNum(x);
  return (s.startsWith('-') || s.includes('\\times')) ? `(${s})` : s;
}

/** A vector: `\langle 2, -1, 2 \rangle`. */
export function texVec(v: Vec3): string {
  return `\\langle ${v.map(texNum).join(', ')} \\rangle`;
}

/** A point: `(2, -1, 2)`. */
export function texPoint(p: Vec3): string {
  return `(${p.map(texNum).join(', ')})`;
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
  return vs.map(texPoint).join(' \\to ');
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
