/**
 * Small glue shared by the Part III "applications" demos (line-ray, plane, outward-normals,
 * viewer-axes, distance-point-line, distance-point-plane, point-in-polygon, point-in-polyhedron,
 * reflection): reading the state, arrows that vanish instead of pointing nowhere, and TeX for
 * linear expressions and plane equations. No geometry is computed here beyond what src/core
 * provides (add, scale, normalize, length…).
 */
import { add, scale, normalize, length } from '../../core';
import type { Vec, Vec2, Vec3 } from '../../core';
import type { ColorName, Drawable } from '../../scene/drawables';
import type { DemoState, FormulaLine, FormulaView } from '../types';
import { num, tuple } from '../format';

/** A 3D point or vector from the state. */
export function v3(state: DemoState, key: string): Vec3 {
  return tuple(state[key]) as unknown as Vec3;
}

/** A 2D point or vector from the state. */
export function v2(state: DemoState, key: string): Vec2 {
  return tuple(state[key]) as unknown as Vec2;
}

/** A scalar from the state. */
export function scalar(state: DemoState, key: string): number {
  return state[key] as number;
}

/** True when every component of v is exactly zero (a vector with no direction). */
export function isZero(v: Vec): boolean {
  return length(v) === 0;
}

interface Style {
  readonly key: string;
  readonly color?: ColorName;
  readonly label?: string;
  readonly dashed?: boolean;
  readonly opacity?: number;
}

/** An arrow for the vector `vector` drawn from `from`, or nothing when the vector is zero. */
export function arrowFrom<V extends Vec>(from: V, vector: V, style: Style): Drawable[] {
  if (isZero(vector)) return [];
  return [{ kind: 'arrow', from, to: add(from, vector), ...style }];
}

/**
 * An arrow along `vector` from `from`, drawn at the display length `len` (the direction is what
 * matters; the true vector is in the readouts). Nothing for a zero vector.
 */
export function unitArrowFrom<V extends Vec>(from: V, vector: V, len: number, style: Style): Drawable[] {
  const u = normalize(vector);
  if (u.kind !== 'ok') return [];
  return [{ kind: 'arrow', from, to: add(from, scale(u.value, len)), ...style }];
}

/** The average of some points (the centroid of a face), via core add and scale. */
export function centroid<V extends Vec>(points: readonly V[]): V {
  let sum = points[0];
  for (let i = 1; i < points.length; i++) sum = add(sum, points[i]);
  return scale(sum, 1 / points.length);
}

/** A formula view in the normal state (an optional note in plain words). */
export function okView(lines: readonly FormulaLine[], message?: string): FormulaView {
  return message ? { lines, tone: 'ok', message } : { lines, tone: 'ok' };
}

/** A formula view for a degenerate state or a miss: the message says what happened and why. */
export function warnView(lines: readonly FormulaLine[], message: string): FormulaView {
  return { lines, tone: 'warn', message };
}

/** `c·x` as a TeX term with its sign, for sums: first term "2x", "-x"; later " + 2x", " - x". */
function signedTerm(c: number, symbol: string, first: boolean): string {
  const mag = Math.abs(c);
  const body = symbol === '' ? num(mag) : mag === 1 ? symbol : `${num(mag)}${symbol}`;
  if (first) return c < 0 ? `-${body}` : body;
  return c < 0 ? ` - ${body}` : ` + ${body}`;
}

/** A linear expression `Σ cᵢ symbolᵢ` in TeX, zero terms dropped ("x - z", "2 + 2t", "1 - t"). */
export function linearTeX(terms: readonly (readonly [number, string])[]): string {
  const kept = terms.filter(([c]) => num(c) !== '0');
  if (kept.length === 0) return '0';
  return kept.map(([c, s], i) => signedTerm(c, s, i === 0)).join('');
}

function gcd(a: number, b: number): number {
  let x = Math.abs(a);
  let y = Math.abs(b);
  while (y > 0) [x, y] = [y, x % y];
  return x;
}

/**
 * The plane `N • P = D` rescaled to read simply: divided by the common factor of its coefficients
 * when they are all integers, and with the first non-zero of A, B, C made positive. The same
 * plane (the scaling goes through core `scale`). Returns `[A, B, C, D]`.
 */
export function tidyPlane(normal: Vec3, d: number): readonly [number, number, number, number] {
  const all = [...normal, d];
  let k = 1;
  if (all.every((x) => Number.isInteger(x) && Math.abs(x) < 2 ** 31)) {
    const g = all.reduce((acc, x) => gcd(acc, x), 0);
    if (g > 1) k = 1 / g;
  }
  const lead = normal.find((x) => x !== 0) ?? 1;
  if (lead < 0) k = -k;
  const n = scale(normal, k);
  return [n[0] + 0, n[1] + 0, n[2] + 0, d * k + 0];
}

/** `Ax + By + Cz = D` in TeX ("x - z = 0"). */
export function planeEquationTeX(normal: Vec3, d: number): string {
  return `${linearTeX([[normal[0], 'x'], [normal[1], 'y'], [normal[2], 'z']])} = ${num(d)}`;
}

/** Plain-text version of {@link planeEquationTeX}, for labels and descriptions ("x − z = 0", real minus signs). */
export function planeEquationText(normal: Vec3, d: number): string {
  const tex = planeEquationTeX(normal, d);
  return tex.replace(/\\times10\^\{(-?\d+)\}/g, 'e$1').replace(/-/g, '−');
}

/** A TeX array (a small table) with a header row. */
export function texTable(align: string, header: readonly string[], rows: readonly (readonly string[])[]): string {
  const body = rows.map((r) => r.join(' & ')).join(' \\\\ ');
  return `\\begin{array}{${align}} ${header.join(' & ')} \\\\ \\hline ${body} \\end{array}`;
}

/**
 * `sqrt(squared)` for use inside a larger TeX expression (a fraction): an integer when it is a
 * perfect square, `\sqrt{n}` for other integers, else the number to 3 decimals.
 */
export function sqrtTeX(squared: number): string {
  const root = Math.sqrt(squared);
  if (Number.isInteger(root)) return num(root);
  if (Number.isInteger(squared) && squared > 0 && squared < 1e9) return `\\sqrt{${squared}}`;
  return num(root);
}
