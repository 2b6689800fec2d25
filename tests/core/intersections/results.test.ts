// The shared helpers of the intersections (src/core/intersections/results.ts): the result shapes'
// builders, P0 + t v, and the exact power-of-two scaling every stable form relies on.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { isFinitePoint, miss, powerOfTwoBelow, rayPoint } from '../../../src/core/intersections/results';
import { RUNS } from './support/arbitraries';

const isPowerOfTwo = (p: number) => p > 0 && 2 ** Math.round(Math.log2(p)) === p;

describe('powerOfTwoBelow', () => {
  it('is a power of two within a factor two of x across the normal range (so x / p is in [0.5, 2))', () => {
    fc.assert(
      fc.property(fc.double({ min: 2 ** -1000, max: 2 ** 1000, noNaN: true }), (x) => {
        const p = powerOfTwoBelow(x);
        expect(isPowerOfTwo(p)).toBe(true);
        expect(x / p).toBeGreaterThanOrEqual(0.5);
        expect(x / p).toBeLessThan(2);
      }),
      RUNS,
    );
  });
  it('exact powers of two map to themselves', () => {
    for (const k of [-1000, -52, -1, 0, 1, 52, 1000]) expect(powerOfTwoBelow(2 ** k)).toBe(2 ** k);
  });
  it('its reciprocal is finite and normal for every positive finite x, subnormals included (clamped to 2^±1000)', () => {
    fc.assert(
      fc.property(fc.double({ min: Number.MIN_VALUE, max: Number.MAX_VALUE, noNaN: true }), (x) => {
        const k = 1 / powerOfTwoBelow(x);
        expect(Number.isFinite(k)).toBe(true);
        expect(k).toBeGreaterThanOrEqual(2 ** -1000);
        // Scaling by it never overflows and keeps x well away from underflow when squared.
        expect(Number.isFinite((x * k) ** 2)).toBe(true);
        expect(x * k).toBeGreaterThanOrEqual(2 ** -75);
      }),
      RUNS,
    );
    expect(1 / powerOfTwoBelow(Number.MIN_VALUE)).toBe(2 ** 1000);
    expect(1 / powerOfTwoBelow(Number.MAX_VALUE)).toBe(2 ** -1000);
  });
});

describe('rayPoint, isFinitePoint, miss', () => {
  it('rayPoint is P0 + t v, coordinate by coordinate', () => {
    expect(rayPoint({ origin: [1, 2, 3], direction: [2, -1, 0.5] }, 2)).toEqual([5, 0, 4]);
  });
  it('isFinitePoint rejects ±Infinity and NaN in any coordinate', () => {
    expect(isFinitePoint([1, 2, 3])).toBe(true);
    expect(isFinitePoint([1, Infinity, 3])).toBe(false);
    expect(isFinitePoint([1, 2, -Infinity])).toBe(false);
    expect(isFinitePoint([NaN, 2, 3])).toBe(false);
  });
  it('miss builds { kind: "miss", reason, message }', () => {
    expect(miss('parallel', 'why')).toEqual({ kind: 'miss', reason: 'parallel', message: 'why' });
  });
});
