// src/core/tolerance.ts: the one tolerance module. |x| ≤ RELATIVE_TOLERANCE · |scale| is zero;
// value ≤ limit up to the same relative slack.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { RELATIVE_TOLERANCE, isNegligible, isAtMost } from '../../src/core';
import { seeded, extreme, uniform } from './helpers';

describe('RELATIVE_TOLERANCE', () => {
  it('absorbs the rounding of a few operations, and nothing a reader could see', () => {
    // Rounding at scale 1: thousands of ulps of slack.
    expect(RELATIVE_TOLERANCE / Number.EPSILON).toBeGreaterThan(4000);
    expect(isNegligible(0.1 + 0.2 - 0.3, 1)).toBe(true);
    expect(isNegligible(Math.cos(Math.PI / 2), 1)).toBe(true);
    expect(isNegligible(1 - 3 * (1 / 3), 1)).toBe(true);
    // A millionth of the smallest step the lab displays (1e-3) is still not zero.
    expect(isNegligible(1e-9, 1)).toBe(false);
    // The same rounding at scale 1e8 (a scene far away) is absorbed relative to that scale.
    expect(isNegligible(1e8 * (0.1 + 0.2) - 1e8 * 0.3, 1e8)).toBe(true);
  });
});

describe('isNegligible', () => {
  it('zero is negligible at every scale, including scale 0', () => {
    expect(isNegligible(0, 1)).toBe(true);
    expect(isNegligible(0, 0)).toBe(true);
    expect(isNegligible(-0, 0)).toBe(true);
  });
  it('at scale 0 only an exact zero counts', () => {
    expect(isNegligible(Number.MIN_VALUE, 0)).toBe(false);
    expect(isNegligible(1e-300, 0)).toBe(false);
  });
  it('the boundary counts: |x| = tol · scale is negligible, just above is not', () => {
    expect(isNegligible(1e-12, 1)).toBe(true);
    expect(isNegligible(1.0001e-12, 1)).toBe(false);
    expect(isNegligible(1e-2, 1e10)).toBe(true);
    expect(isNegligible(1.0001e-2, 1e10)).toBe(false);
  });
  it('the signs of value and scale do not matter', () => {
    expect(isNegligible(-1e-13, 1)).toBe(true);
    expect(isNegligible(1e-13, -1)).toBe(true);
    expect(isNegligible(-1e-11, -1)).toBe(false);
  });
  it('NaN is never negligible', () => {
    expect(isNegligible(NaN, 1)).toBe(false);
  });
});

describe('isAtMost', () => {
  it('below and equal to the limit pass', () => {
    expect(isAtMost(0.5, 1, 1)).toBe(true);
    expect(isAtMost(1, 1, 1)).toBe(true);
    expect(isAtMost(-1e300, 1, 1)).toBe(true);
  });
  it('above the limit by at most tol · |scale| passes, by more fails', () => {
    expect(isAtMost(1 + 1e-13, 1, 1)).toBe(true);
    expect(isAtMost(1 + 1e-11, 1, 1)).toBe(false);
    expect(isAtMost(1e6 + 1e-7, 1e6, 1e6)).toBe(true);
    expect(isAtMost(1e6 + 1e-5, 1e6, 1e6)).toBe(false);
  });
  it('at scale 0 it is the plain ≤', () => {
    expect(isAtMost(1, 1, 0)).toBe(true);
    expect(isAtMost(1 + Number.EPSILON, 1, 0)).toBe(false);
  });
  it('a negative scale acts like its absolute value', () => {
    expect(isAtMost(1 + 1e-13, 1, -1)).toBe(true);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('isNegligible is scale-invariant: scaling value and scale by a power of two changes nothing', () => {
    fc.assert(
      fc.property(uniform(-2e-12, 2e-12), fc.integer({ min: -900, max: 900 }), (x, e) => {
        const k = 2 ** e;
        expect(isNegligible(x * k, k)).toBe(isNegligible(x, 1));
      }),
      seeded(10001),
    );
  });
  it('isNegligible(x, s) is |x| ≤ 1e-12 |s|, and isAtMost(v, l, s) is isNegligible-like slack on v − l', () => {
    fc.assert(
      fc.property(extreme, extreme, extreme, (x, s, l) => {
        expect(isNegligible(x, s)).toBe(Math.abs(x) <= 1e-12 * Math.abs(s));
        expect(isAtMost(x, l, s)).toBe(x - l <= 1e-12 * Math.abs(s));
        // isAtMost never rejects what is plainly ≤, and the slack is one-sided
        if (x <= l) expect(isAtMost(x, l, s)).toBe(true);
        if (x > l && isAtMost(x, l, s)) expect(isNegligible(x - l, s)).toBe(true);
      }),
      seeded(10002),
    );
  });
});
