/**
 * Small helpers shared by the "operations" demos (handedness … matrix-transform): reading
 * tuples from the state, TeX bits for substitutions, and display-only snapping of round-off
 * (so a 90° rotation shows 0, not 6.123 × 10⁻¹⁷). No geometry is computed here.
 */
import { isNegligible, length } from '../../core';
import type { Matrix, Vec, Vec3 } from '../../core';
import type { DemoState } from '../types';
import { num, term } from '../format';

/** The state value `name` as a tuple. */
export function vecOf(state: DemoState, name: string): Vec {
  return state[name] as readonly number[];
}

/** The state value `name` as a 3-tuple (3D demos). */
export function vec3Of(state: DemoState, name: string): Vec3 {
  return state[name] as unknown as Vec3;
}

/** The state value `name` as a number. */
export function numOf(state: DemoState, name: string): number {
  return state[name] as number;
}

/** True for the zero vector (every component exactly 0): nothing to draw as an arrow. */
export function isZero(v: Vec): boolean {
  return length(v) === 0;
}

/** Display only: `x`, or 0 when it is round-off relative to `scale`. */
export function snap(x: number, scale: number): number {
  return isNegligible(x, scale) ? 0 : x;
}

/** Display only: every component snapped relative to the vector's largest component. */
export function snapVec(v: Vec, scale = Math.max(1, ...v.map(Math.abs))): number[] {
  return v.map((x) => snap(x, scale));
}

/** Display only: every entry snapped relative to the matrix's largest entry (at least 1). */
export function snapMatrix(m: Matrix): number[][] {
  const scale = Math.max(1, ...m.flatMap((row) => row.map(Math.abs)));
  return m.map((row) => row.map((x) => snap(x, scale)));
}

/** TeX for `sqrt(squared)`: `\sqrt{13}` when the argument is an integer that is not a perfect square, else the number. */
export function sqrtTex(squared: number): string {
  const root = Math.sqrt(squared);
  if (Number.isInteger(root)) return num(root);
  if (Number.isInteger(squared) && squared > 0 && squared < 1e9) return `\\sqrt{${squared}}`;
  return num(root);
}

/** `1 \cdot 4 + 2 \cdot 5 + 3 \cdot 6`: the substituted sum of coordinate products. */
export function productSum(a: Vec, b: Vec): string {
  return a.map((x, i) => `${term(x)} \\cdot ${term(b[i])}`).join(' + ');
}

/** `2^2 + 3^2`: the substituted sum of squares. */
export function squareSum(v: Vec): string {
  return v.map((x) => `${term(x)}^2`).join(' + ');
}

/** A matrix flattened row by row (for readouts). */
export function flatten(m: Matrix): number[] {
  return m.flatMap((row) => [...row]);
}

/** Plain-text escape for a TeX `\text{…}`. */
export function text(s: string): string {
  return `\\text{${s}}`;
}

/** Display only: `num(x)` with round-off relative to `scale` shown as 0. */
export function num0(x: number, scale: number): string {
  return num(snap(x, scale));
}
