import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { signedParallelepipedVolume, signedParallelogramArea, type Vec3 } from '../../../src/core';
import {
  det2Exact, det3Exact, orient2dExact, orient2dSign, orient3dExact, orient3dSign, qNeg, qSign, qToDouble, stepFloat,
} from '../../../src/core/exact';
import { anyDouble, ordinary, point2, point3, seeded, small } from './support';

describe('2D orientation, exactly', () => {
  it('hand-checked: (0,0), (1,0), (0,1) turn counter-clockwise with det 1', () => {
    expect(qToDouble(orient2dExact([0, 0], [1, 0], [0, 1]))).toBe(1);
    expect(orient2dSign([0, 0], [1, 0], [0, 1])).toBe(1);
    expect(orient2dSign([0, 0], [0, 1], [1, 0])).toBe(-1);
    expect(orient2dSign([0, 0], [1, 1], [2, 2])).toBe(0);
  });
  it('det [u; v] = u1 v2 − u2 v1: det [<2, 1>; <1, 3>] = 5', () => {
    expect(qToDouble(det2Exact([2, 1], [1, 3]))).toBe(5);
  });
  it('0.1, 0.2, 0.3 on y = x are not collinear as doubles; the sign says which side', () => {
    // 0.1 + 0.2 ≠ 0.3 in binary: the points (0.1, 0.1), (0.2, 0.2), (0.3, 0.3) do lie on y = x,
    // but (0.1 + 0.2, 0.3) does not.
    expect(orient2dSign([0.1, 0.1], [0.2, 0.2], [0.3, 0.3])).toBe(0);
    expect(orient2dSign([0, 0], [1, 1], [0.1 + 0.2, 0.3])).toBe(-1); // 0.30000000000000004 > 0.3: right of y = x
  });
  it('the naive float formula gets a near-collinear case wrong; the exact sign does not (Kettner et al.)', () => {
    const p: readonly [number, number] = [0.5 + 2 ** -52, 0.5]; // just right of y = x … exactly below it
    const naive = (12 - p[0]) * (24 - p[1]) - (12 - p[1]) * (24 - p[0]);
    expect(orient2dSign(p, [12, 12], [24, 24])).toBe(-1);
    expect(Math.sign(naive)).not.toBe(-1); // rounding hides the tiny negative determinant
  });
  it('swapping two points flips the sign (antisymmetry), for any doubles', () => {
    fc.assert(fc.property(point2(anyDouble), point2(anyDouble), point2(anyDouble), (a, b, c) => {
      const s = orient2dSign(a, b, c);
      expect(orient2dSign(b, a, c)).toBe(-s || 0);
      expect(orient2dSign(a, c, b)).toBe(-s || 0);
      expect(orient2dSign(b, c, a)).toBe(s); // a cyclic shift keeps it
    }), seeded(301));
  });
  it('the filtered sign equals the sign of the exact value (near-collinear points included)', () => {
    const nearLine = fc.tuple(ordinary, fc.integer({ min: -4, max: 4 }), fc.integer({ min: -4, max: 4 })).map(([x, i, j]) => {
      const y = x * 0.75 + 1; // near the line through (0, 1) with slope 3/4
      return [[0, 1], [4, 4], [stepFloat(x, i), stepFloat(y, j)]] as const;
    });
    fc.assert(fc.property(nearLine, ([a, b, c]) => {
      expect(orient2dSign(a, b, c)).toBe(qSign(orient2dExact(a, b, c)));
    }), seeded(302));
  });
  it('agrees with the core on small integers (its determinant is exact there)', () => {
    fc.assert(fc.property(point2(small), point2(small), (u, v) => {
      expect(qToDouble(det2Exact(u, v))).toBe(signedParallelogramArea(u, v) + 0);
    }), seeded(303));
  });
  it('misuse: a 3D point or NaN throws, naming the argument', () => {
    expect(() => orient2dExact([0, 0, 0], [1, 0], [0, 1])).toThrow(/orient2dExact: a/);
    expect(() => orient2dSign([0, 0], [NaN, 0], [0, 1])).toThrow(/orient2dExact: b/);
  });
});

describe('3D orientation, exactly', () => {
  it('hand-checked: the axes are right-handed, det 1; a mirror flips it', () => {
    expect(qToDouble(det3Exact([1, 0, 0], [0, 1, 0], [0, 0, 1]))).toBe(1);
    expect(qToDouble(det3Exact([1, 0, 0], [0, 0, 1], [0, 1, 0]))).toBe(-1);
    expect(orient3dSign([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1])).toBe(1);
    expect(orient3dSign([0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 7, 0])).toBe(0);
  });
  it('swapping two points flips the sign; the value is the negative', () => {
    fc.assert(fc.property(point3(), point3(), point3(), point3(), (a, b, c, d) => {
      const v = orient3dExact(a, b, c, d);
      expect(qSign(orient3dExact(b, a, c, d))).toBe(-qSign(v) || 0);
      expect(qToDouble(orient3dExact(a, b, d, c))).toBe(qToDouble(qNeg(v)) + 0);
    }), seeded(304));
  });
  it('agrees with the core on small integers', () => {
    fc.assert(fc.property(point3(small), point3(small), point3(small), (u: Vec3, v: Vec3, w: Vec3) => {
      expect(qToDouble(det3Exact(u, v, w))).toBe(signedParallelepipedVolume(u, v, w) + 0);
    }), seeded(305));
  });
});
