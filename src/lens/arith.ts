/**
 * The textbook formulas' arithmetic in a chosen format: float64 (plain doubles) or float32
 * (`Math.fround` on every input and after every operation — exactly what float32 hardware
 * computes, since rounding a double result of +, −, ×, ÷, √ of float32 values to float32 is
 * correctly rounded). One formula, written once, runs in both.
 */
import type { Vec3 } from '../core/types';
import { FLOAT32, FLOAT64, type FloatFormat } from '../core/exact';

/** A format and its rounding. */
export interface Arith {
  readonly format: FloatFormat;
  readonly round: (x: number) => number;
}

/** Doubles: no extra rounding. */
export const F64: Arith = { format: FLOAT64, round: (x) => x };
/** float32, as in a GPU shader. */
export const F32: Arith = { format: FLOAT32, round: Math.fround };

/** The inputs as the format holds them. */
export function load(ar: Arith, v: readonly number[]): Vec3 {
  return [ar.round(v[0]), ar.round(v[1]), ar.round(v[2] ?? 0)];
}

/** a − b. */
export function sub3(ar: Arith, a: Vec3, b: Vec3): Vec3 {
  const r = ar.round;
  return [r(a[0] - b[0]), r(a[1] - b[1]), r(a[2] - b[2])];
}

/** a + k b. */
export function addScaled3(ar: Arith, a: Vec3, b: Vec3, k: number): Vec3 {
  const r = ar.round;
  return [r(a[0] + r(k * b[0])), r(a[1] + r(k * b[1])), r(a[2] + r(k * b[2]))];
}

/** k a. */
export function scale3(ar: Arith, a: Vec3, k: number): Vec3 {
  const r = ar.round;
  return [r(k * a[0]), r(k * a[1]), r(k * a[2])];
}

/** a • b, left to right. */
export function dot3(ar: Arith, a: Vec3, b: Vec3): number {
  const r = ar.round;
  return r(r(r(a[0] * b[0]) + r(a[1] * b[1])) + r(a[2] * b[2]));
}

/** a × b. */
export function cross3(ar: Arith, a: Vec3, b: Vec3): Vec3 {
  const r = ar.round;
  return [r(r(a[1] * b[2]) - r(a[2] * b[1])), r(r(a[2] * b[0]) - r(a[0] * b[2])), r(r(a[0] * b[1]) - r(a[1] * b[0]))];
}

/** The sign of x (−1, 0, 1; NaN counts as 0). */
export function sign(x: number): -1 | 0 | 1 {
  return x > 0 ? 1 : x < 0 ? -1 : 0;
}
