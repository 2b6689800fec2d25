// Generators for the exact-reference suites. Not a test file itself.
import fc from 'fast-check';
import type { Vec3 } from '../../../src/core';

export { seeded } from '../helpers';

/** Any finite double, subnormals, ±0 and huge values included. */
export const anyDouble: fc.Arbitrary<number> = fc.double({ noNaN: true, noDefaultInfinity: true });

/** A double of ordinary size, |x| in [1e-3, 1e3] or 0, with all 53 bits random. */
export const ordinary: fc.Arbitrary<number> = fc.oneof(
  { weight: 9, arbitrary: fc.double({ min: -1000, max: 1000, noNaN: true }).filter((x) => x === 0 || Math.abs(x) > 1e-3) },
  { weight: 1, arbitrary: fc.integer({ min: -10, max: 10 }) },
);

/** A small integer (exact in every product the tests form). */
export const small: fc.Arbitrary<number> = fc.integer({ min: -20, max: 20 });

/** A 3D point of ordinary doubles, or of small integers. */
export function point3(coordinate: fc.Arbitrary<number> = ordinary): fc.Arbitrary<Vec3> {
  return fc.tuple(coordinate, coordinate, coordinate);
}

/** A 2D point. */
export function point2(coordinate: fc.Arbitrary<number> = ordinary): fc.Arbitrary<readonly [number, number]> {
  return fc.tuple(coordinate, coordinate);
}

/** A uniform double in [min, max] with 30 random bits (no bias toward 0 or integers). */
export function uniform(min: number, max: number): fc.Arbitrary<number> {
  return fc.noBias(fc.integer({ min: 0, max: 2 ** 30 })).map((i) => min + ((max - min) * i) / 2 ** 30);
}

/** A tiny deterministic generator (LCG) for loops that are not properties. */
export function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/**
 * Ulps of the core against the exact reference on random scenes: `scene(u)` draws one scene from
 * the uniform source u ∈ [0, 1) and returns its ulps (one or more), or null to skip it, until
 * `count` are collected. Returns the share within 1 and within 4 ulps, and the largest.
 */
export function agreement(seed: number, count: number, scene: (u: () => number) => number[] | null): { within1: number; within4: number; max: number } {
  const u = lcg(seed);
  const ulps: number[] = [];
  while (ulps.length < count) ulps.push(...(scene(u) ?? []));
  const share = (limit: number) => ulps.filter((x) => x <= limit).length / ulps.length;
  return { within1: share(1), within4: share(4), max: Math.max(...ulps) };
}
