// src/core/intersections/line-shapes.ts: whole lines against a plane, a sphere and a polygon.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { intersectLinePlane, intersectLinePolygon, intersectLineSphere, intersectRayPlane, intersectRaySphere } from '../../../src/core';
import type { Line, Vec3 } from '../../../src/core';
import { expectMisuse, nonZeroVec3, seeded, uniform, vec3 } from '../helpers';

const L = (origin: Vec3, direction: Vec3): Line<Vec3> => ({ origin, direction });
const SQUARE: Vec3[] = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]];

describe('intersectLinePlane', () => {
  it('ahead of P0: the ray hit', () => {
    const line = L([0, 0, 5], [0, 0, -2]);
    expect(intersectLinePlane(line, { normal: [0, 0, 1], d: 1 })).toEqual(intersectRayPlane(line, { normal: [0, 0, 1], d: 1 }));
  });
  it('behind P0: a negative t', () => {
    expect(intersectLinePlane(L([0, 0, 5], [0, 0, 2]), { normal: [0, 0, 1], d: 1 })).toEqual({ kind: 'hit', t: -2, point: [0, 0, 1] });
  });
  it('parallel and in-plane lines miss', () => {
    expect(intersectLinePlane(L([0, 0, 5], [1, 0, 0]), { normal: [0, 0, 1], d: 1 })).toMatchObject({ kind: 'miss', reason: 'parallel' });
    expect(intersectLinePlane(L([0, 0, 1], [1, 0, 0]), { normal: [0, 0, 1], d: 1 })).toMatchObject({ kind: 'miss', reason: 'in-plane' });
  });
  it('misuse names the function', () => {
    expectMisuse(() => intersectLinePlane(L([0, 0, NaN], [1, 0, 0]), { normal: [0, 0, 1], d: 1 }), 'intersectLinePlane', 'ray.origin');
  });
});

describe('intersectLineSphere', () => {
  const sphere = { center: [0, 0, 0] as Vec3, radius: 1 };
  it('from outside, ahead: the near root first', () => {
    expect(intersectLineSphere(L([-3, 0, 0], [1, 0, 0]), sphere)).toMatchObject({ kind: 'hit', t: 2, point: [-1, 0, 0], other: { t: 4, point: [1, 0, 0] } });
  });
  it('from inside: the negative root first', () => {
    expect(intersectLineSphere(L([0, 0, 0], [1, 0, 0]), sphere)).toMatchObject({ kind: 'hit', t: -1, point: [-1, 0, 0], other: { t: 1 } });
  });
  it('behind P0: both roots negative', () => {
    expect(intersectLineSphere(L([3, 0, 0], [1, 0, 0]), sphere)).toMatchObject({ kind: 'hit', t: -4, point: [-1, 0, 0], other: { t: -2, point: [1, 0, 0] } });
  });
  it('a line outside misses', () => {
    expect(intersectLineSphere(L([3, 5, 0], [1, 0, 0]), sphere)).toMatchObject({ kind: 'miss', reason: 'no-real-roots' });
  });
  it('property: t ≤ other.t, both points on the sphere; ahead of P0 it is the ray hit', () => {
    fc.assert(fc.property(vec3, nonZeroVec3(0.1), vec3, uniform(0.5, 50), (P0, v, C, r) => {
      const res = intersectLineSphere(L(P0, v), { center: C, radius: r });
      const ray = intersectRaySphere(L(P0, v), { center: C, radius: r });
      if (res.kind !== 'hit') {
        expect(ray.kind).toBe('miss');
        return;
      }
      expect(res.t).toBeLessThanOrEqual(res.other.t);
      for (const p of [res.point, res.other.point]) expect(Math.abs(Math.hypot(p[0] - C[0], p[1] - C[1], p[2] - C[2]) - r)).toBeLessThan(1e-7 * (1 + r + Math.hypot(...P0)));
      if (res.t >= 0) expect(ray).toMatchObject({ kind: 'hit', t: res.t });
    }), seeded(8103));
  });
});

describe('intersectLinePolygon', () => {
  it('ahead and behind P0', () => {
    expect(intersectLinePolygon(L([0.5, 0, 2], [0, 0, -1]), SQUARE)).toMatchObject({ kind: 'hit', t: 2, point: [0.5, 0, 0] });
    expect(intersectLinePolygon(L([0.5, 0, 2], [0, 0, 1]), SQUARE)).toMatchObject({ kind: 'hit', t: -2, point: [0.5, 0, 0] });
  });
  it('outside (either way) and in the plane miss', () => {
    expect(intersectLinePolygon(L([5, 0, 2], [0, 0, -1]), SQUARE)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expect(intersectLinePolygon(L([5, 0, 2], [0, 0, 1]), SQUARE)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expect(intersectLinePolygon(L([-5, 0, 0], [1, 0, 0]), SQUARE)).toMatchObject({ kind: 'miss', reason: 'in-plane' });
  });
});
