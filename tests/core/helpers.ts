// Shared test helpers for the core suites: seeded fast-check settings, arbitraries for
// ordinary and extreme inputs, misuse assertions, tolerant comparisons, random rotations.
// Not a test file itself (no `.test.ts`), so vitest only runs it through the suites.
import fc from 'fast-check';
import { expect } from 'vitest';
import type { Vec, Vec3, Matrix } from '../../src/core';

/** Every property runs this many times (the brief: at least 1,000, and no more, to stay fast). */
export const RUNS = 1000;

/** fast-check parameters: a fixed seed per property, so every run of the suite is the same. */
export function seeded(seed: number): { seed: number; numRuns: number } {
  return { seed, numRuns: RUNS };
}

// ---------------------------------------------------------------------------------------------
// Results

/** The value of an `ok` result; fails the test (with the reason) on anything else. */
export function ok<T>(r: { readonly kind: string; readonly value?: T; readonly reason?: string; readonly message?: string }): T {
  if (r.kind !== 'ok') throw new Error(`expected kind 'ok', got '${r.kind}' (${r.reason ?? ''}: ${r.message ?? ''})`);
  return r.value as T;
}

// ---------------------------------------------------------------------------------------------
// Misuse

function escapeRegExp(s: string): string {
  return s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

/**
 * `thunk` throws a TypeError (or RangeError) whose message starts with `fn: arg` — the function
 * and the argument — followed by a space or an index (`fn: arg[2] must be …`).
 */
export function expectMisuse(thunk: () => unknown, fn: string, arg: string): void {
  let error: unknown = null;
  try {
    thunk();
  } catch (e) {
    error = e;
  }
  expect(error, `${fn} should throw for misuse of ${arg}`).toBeInstanceOf(Error);
  expect((error as Error).message).toMatch(new RegExp(`^${escapeRegExp(fn)}: ${escapeRegExp(arg)}[ \\[]`));
}

/** The bad values every numeric input is tried with. */
export const NON_FINITE = [NaN, Infinity, -Infinity] as const;

// ---------------------------------------------------------------------------------------------
// Numbers

/** |a − b| ≤ tol · scale (scale defaults to max(1, |a|, |b|)). */
export function close(a: number, b: number, tol = 1e-9, scale = Math.max(1, Math.abs(a), Math.abs(b))): boolean {
  return Math.abs(a - b) <= tol * scale;
}

/** Component-wise {@link close} with one common scale (default: the larger max-norm, at least 1). */
export function closeVec(a: Vec, b: Vec, tol = 1e-9, scale?: number): boolean {
  if (a.length !== b.length) return false;
  const s = scale ?? Math.max(1, ...a.map(Math.abs), ...b.map(Math.abs));
  return a.every((x, i) => Math.abs(x - b[i]) <= tol * s);
}

export function expectCloseVec(a: Vec, b: Vec, tol = 1e-9, scale?: number): void {
  if (!closeVec(a, b, tol, scale)) expect(a).toEqual(b); // fails with a readable diff
}

export const norm = (v: Vec): number => Math.hypot(...v);
export const dotOf = (a: Vec, b: Vec): number => a.reduce((s, x, i) => s + x * b[i], 0);
export const crossOf = (a: Vec, b: Vec): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const addOf = (a: Vec, b: Vec): number[] => a.map((x, i) => x + b[i]);
export const subOf = (a: Vec, b: Vec): number[] => a.map((x, i) => x - b[i]);
export const scaleOf = (a: Vec, k: number): number[] => a.map((x) => x * k);

/** Every number anywhere inside `value` (arrays and plain objects, recursively), with its path. */
export function numbersIn(value: unknown, path = '$'): { path: string; x: number }[] {
  if (typeof value === 'number') return [{ path, x: value }];
  if (Array.isArray(value)) return value.flatMap((v, i) => numbersIn(v, `${path}[${i}]`));
  if (value && typeof value === 'object') return Object.entries(value).flatMap(([k, v]) => numbersIn(v, `${path}.${k}`));
  return [];
}

/** No NaN anywhere in the result. */
export function expectNoNaN(label: string, value: unknown): void {
  const bad = numbersIn(value).filter((n) => Number.isNaN(n.x));
  if (bad.length > 0) throw new Error(`${label}: NaN at ${bad.map((b) => b.path).join(', ')} in ${JSON.stringify(value)}`);
}

/** Every number in the result finite (for results whose true value is always representable). */
export function expectAllFinite(label: string, value: unknown): void {
  const bad = numbersIn(value).filter((n) => !Number.isFinite(n.x));
  if (bad.length > 0) throw new Error(`${label}: non-finite at ${bad.map((b) => b.path).join(', ')} in ${JSON.stringify(value)}`);
}

/** log10 of |x| (−Infinity for 0), for "is the true value representable" bounds. */
export const log10Abs = (x: number): number => Math.log10(Math.abs(x));
/** log10 of the Euclidean length, without overflow. */
export function log10Norm(v: Vec): number {
  const m = Math.max(...v.map(Math.abs));
  if (m === 0) return -Infinity;
  return Math.log10(m) + 0.5 * Math.log10(v.reduce((s, x) => s + (x / m) ** 2, 0));
}
/** Comfortably representable: a bound whose log10 is below this is certainly finite. */
export const SAFE_LOG10 = 300;

// ---------------------------------------------------------------------------------------------
// Arbitraries

/**
 * A real number uniformly distributed in [min, max]. (fc.double samples doubles by their bit
 * pattern, so fc.double({ min: -3, max: 3 }) is mostly values like 1e-250: right for extreme
 * values, wrong for "ordinary ranges".)
 */
export function uniform(min: number, max: number): fc.Arbitrary<number> {
  const K = 2 ** 30;
  return fc.integer({ min: 0, max: K }).map((k) => min + ((max - min) * k) / K);
}

/**
 * An ordinary coordinate: uniform in [−100, 100] (values below 1e-3 in size snapped to 0, so
 * that relative tolerances mean something), or a small integer (exact arithmetic, zeros).
 */
export const ordinary: fc.Arbitrary<number> = fc.oneof(
  { weight: 4, arbitrary: uniform(-100, 100).map((x) => (Math.abs(x) < 1e-3 ? 0 : x)) },
  { weight: 1, arbitrary: fc.integer({ min: -10, max: 10 }) },
);
export const vec2: fc.Arbitrary<[number, number]> = fc.tuple(ordinary, ordinary);
export const vec3: fc.Arbitrary<[number, number, number]> = fc.tuple(ordinary, ordinary, ordinary);
export const vecN = (n: number): fc.Arbitrary<number[]> => fc.array(ordinary, { minLength: n, maxLength: n });
/** A vector in 2…6 dimensions with a second of the same dimension. */
export const vecPairAnyDim: fc.Arbitrary<[number[], number[]]> = fc
  .integer({ min: 2, max: 6 })
  .chain((n) => fc.tuple(vecN(n), vecN(n)));

/** A vector at least `min` long. */
export const nonZeroVec3 = (min = 1e-2): fc.Arbitrary<[number, number, number]> => vec3.filter((v) => norm(v) >= min);

/** An integer matrix n × n with entries in [−10, 10]. */
export const intMatrix = (n: number): fc.Arbitrary<number[][]> =>
  fc.array(fc.array(fc.integer({ min: -10, max: 10 }), { minLength: n, maxLength: n }), { minLength: n, maxLength: n });
/** A real matrix n × n with ordinary entries. */
export const realMatrix = (n: number): fc.Arbitrary<number[][]> =>
  fc.array(vecN(n), { minLength: n, maxLength: n });

/**
 * An extreme coordinate: ±(1e-300 … 1e300) (fast-check samples doubles by their bit pattern,
 * so every decade is about equally likely), 0, −0, or a small integer (for mixed magnitudes).
 */
export const extreme: fc.Arbitrary<number> = fc.oneof(
  { weight: 6, arbitrary: fc.tuple(fc.boolean(), fc.double({ min: 1e-300, max: 1e300, noNaN: true })).map(([neg, m]) => (neg ? -m : m)) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0) },
  { weight: 1, arbitrary: fc.integer({ min: -5, max: 5 }) },
);
export const extremeVec3: fc.Arbitrary<[number, number, number]> = fc.oneof(
  fc.tuple(extreme, extreme, extreme),
  // A whole vector at one extreme scale: an ordinary direction times 10^e.
  fc.tuple(vec3, fc.integer({ min: -300, max: 300 })).map(([v, e]) => v.map((x) => x * 10 ** e) as [number, number, number]),
);
export const extremeVec2: fc.Arbitrary<[number, number]> = fc.tuple(extreme, extreme);
export const extremeVecN = (n: number): fc.Arbitrary<number[]> => fc.array(extreme, { minLength: n, maxLength: n });
/** A power of ten spanning most of the double range. */
export const powerOfTen: fc.Arbitrary<number> = fc.integer({ min: -280, max: 280 }).map((e) => 10 ** e);

// ---------------------------------------------------------------------------------------------
// Rotations and other transforms (row-vector convention, like the core: x ↦ x M)

/** A uniformly random rotation matrix (3 × 3, det +1), from a random unit quaternion. */
export const rotation3: fc.Arbitrary<number[][]> = fc
  .tuple(ordinary, ordinary, ordinary, ordinary)
  .filter((q) => norm(q) > 1e-2)
  .map((q) => {
    const n = norm(q);
    const [w, x, y, z] = q.map((c) => c / n);
    // Column-vector rotation matrix, transposed for row vectors.
    const m = [
      [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ];
    return transposeOf(m);
  });

export function transposeOf(m: Matrix): number[][] {
  return m[0].map((_, j) => m.map((r) => r[j]));
}

/** x M for a row vector x and a 3 × 3 M. */
export function rowTimes(x: Vec, m: Matrix): Vec3 {
  return [0, 1, 2].map((j) => x[0] * m[0][j] + x[1] * m[1][j] + x[2] * m[2][j]) as unknown as Vec3;
}

/** det of a 3 × 3 by the rule of Sarrus (independent of the core). */
export function det3Of(m: Matrix): number {
  return (
    m[0][0] * m[1][1] * m[2][2] + m[0][1] * m[1][2] * m[2][0] + m[0][2] * m[1][0] * m[2][1] -
    m[0][2] * m[1][1] * m[2][0] - m[0][0] * m[1][2] * m[2][1] - m[0][1] * m[1][0] * m[2][2]
  );
}

/** Product of the row lengths: Hadamard's bound on |det|. */
export function hadamard(m: Matrix): number {
  return m.reduce((p, r) => p * norm(r), 1);
}

/**
 * A random affine map x ↦ x A + t with det A > 0 (so counter-clockwise-from-outside faces stay
 * so) and A not close to singular (|det A| ≥ 0.05 · Hadamard bound).
 */
export const positiveAffine: fc.Arbitrary<{ A: number[][]; t: Vec3 }> = fc
  .tuple(fc.array(fc.array(uniform(-3, 3), { minLength: 3, maxLength: 3 }), { minLength: 3, maxLength: 3 }), vec3)
  .filter(([A]) => Math.abs(det3Of(A)) >= 0.05 * hadamard(A) && hadamard(A) > 1e-3)
  .map(([A, t]) => {
    const B = A.map((r) => r.slice());
    if (det3Of(B) < 0) B[0] = B[0].map((x) => -x);
    return { A: B, t };
  });
