// src/core/sides.ts and src/core/scalars.ts: signs with a tolerance, and the ratio.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ratio, sideOfPlane, signedDistancePointPlane, turnSign } from '../../src/core';
import { expectMisuse, nonZeroVec3, ok, seeded, uniform, vec2, vec3 } from './helpers';

describe('sideOfPlane', () => {
  const plane = { normal: [0, 0, 2] as const, d: 2 };
  it('+1 on the side N points to, −1 on the other, 0 on the plane', () => {
    expect(ok(sideOfPlane([5, 5, 3], plane))).toBe(1);
    expect(ok(sideOfPlane([5, 5, -3], plane))).toBe(-1);
    expect(ok(sideOfPlane([5, 5, 1], plane))).toBe(0);
  });
  it('a zero normal is no plane', () => {
    expect(sideOfPlane([0, 0, 0], { normal: [0, 0, 0], d: 0 })).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('property: the sign of the signed distance, away from the plane', () => {
    fc.assert(fc.property(vec3, nonZeroVec3(0.1), uniform(-50, 50), (p, n, d) => {
      const s = ok(signedDistancePointPlane(p, { normal: n, d }));
      fc.pre(Math.abs(s) > 1e-6);
      expect(ok(sideOfPlane(p, { normal: n, d }))).toBe(Math.sign(s));
    }), seeded(8104));
  });
});

describe('turnSign', () => {
  it('counter-clockwise +1, clockwise −1, parallel or zero 0 (3D vectors: seen from +z)', () => {
    expect(turnSign([1, 0], [0, 1])).toBe(1);
    expect(turnSign([1, 0], [0, -1])).toBe(-1);
    expect(turnSign([1, 1], [-2, -2])).toBe(0);
    expect(turnSign([0, 0], [1, 2])).toBe(0);
    expect(turnSign([1, 0, 5], [0, 1, -3])).toBe(1);
  });
  it('misuse names the argument', () => {
    expectMisuse(() => turnSign([1, 0], [0, NaN]), 'turnSign', 'v');
  });
  it('property: swapping the vectors flips the sign', () => {
    fc.assert(fc.property(vec2, vec2, (u, v) => {
      expect(turnSign(u, v)).toBe(-turnSign(v, u) + 0);
    }), seeded(8105));
  });
});

describe('ratio', () => {
  it('a / b, and zero-divisor for b = 0 or an overflowing quotient', () => {
    expect(ok(ratio(6, 4))).toBe(1.5);
    expect(ratio(1, 0)).toMatchObject({ kind: 'degenerate', reason: 'zero-divisor' });
    expect(ratio(1e300, 1e-300)).toMatchObject({ kind: 'degenerate', reason: 'zero-divisor' });
    expect(Object.is(ok(ratio(-0, 3)), 0)).toBe(true);
  });
  it('misuse names the argument', () => {
    expectMisuse(() => ratio(1, Infinity), 'ratio', 'b');
  });
});
