import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectRayPlane, type Vec3 } from '../../../src/core';
import {
  exactPlaneDistance, exactPlaneThrough, exactRayPlane, qDot, qSign, qSub, qToDouble, qVec3, surdSign, surdToDouble, ulpsBetween,
} from '../../../src/core/exact';
import { expectMisuse } from '../helpers';
import { agreement, point3, seeded } from './support';

describe('exactRayPlane: hand-checked cases', () => {
  it('the ray-plane demo default: P0 (−2, −1, 4), v <1, 0.5, −1>, plane through (0, 0, 1) with N <1, 0, 2> → t = 4', () => {
    const r = exactRayPlane({ origin: [-2, -1, 4], direction: [1, 0.5, -1] }, exactPlaneThrough([0, 0, 1], [1, 0, 2]));
    expect(r.kind).toBe('hit');
    if (r.kind !== 'hit') return;
    expect(qToDouble(r.t)).toBe(4); // D = N • Q = 2, N • P0 = 6, N • v = −1
    expect(r.point.map(qToDouble)).toEqual([2, 1, 0]);
  });
  it('its preset: the plane behind the origin, t = −4 exactly', () => {
    const r = exactRayPlane({ origin: [-2, -1, 4], direction: [-1, -0.5, 1] }, exactPlaneThrough([0, 0, 1], [1, 0, 2]));
    expect(r.kind === 'miss' && r.reason).toBe('behind-origin');
    expect('t' in r && qToDouble(r.t)).toBe(-4);
  });
  it('t = 1/3 is exact (a rational, not a double)', () => {
    const r = exactRayPlane({ origin: [0, 0, 0], direction: [0, 0, 3] }, { normal: [0, 0, 1], d: 1 });
    expect(r.kind === 'hit' && qToDouble(r.t)).toBe(1 / 3);
    expect(r.kind === 'hit' && qSign(qSub(qDot(qVec3([0, 0, 1]), r.point), qVec3([1, 0, 0])[0]))).toBe(0);
  });
  it('parallel and in-plane are decided exactly, with no tolerance', () => {
    const plane = { normal: [0, 0, 1] as Vec3, d: 1 };
    expect(exactRayPlane({ origin: [0, 0, 0], direction: [1, 0, 0] }, plane).kind === 'miss').toBe(true);
    expect(exactRayPlane({ origin: [0, 0, 0], direction: [1, 0, 0] }, plane)).toMatchObject({ reason: 'parallel' });
    expect(exactRayPlane({ origin: [5, 0, 1], direction: [1, 2, 0] }, plane)).toMatchObject({ reason: 'in-plane' });
    // A tilt of 2^-60 is no parallel ray: it meets the plane at t = 2^60 exactly (the core calls it parallel).
    const tilted = exactRayPlane({ origin: [0, 0, 0], direction: [1, 0, 2 ** -60] }, plane);
    expect(tilted.kind === 'hit' && qToDouble(tilted.t)).toBe(2 ** 60);
    expect(intersectRayPlane({ origin: [0, 0, 0], direction: [1, 0, 2 ** -60] }, plane)).toMatchObject({ reason: 'parallel' });
  });
  it('P0 on the plane hits at t = 0', () => {
    const r = exactRayPlane({ origin: [3, 4, 1], direction: [0, 1, -1] }, { normal: [0, 0, 1], d: 1 });
    expect(r.kind === 'hit' && qSign(r.t)).toBe(0);
  });
  it('a zero normal or direction is degenerate; NaN is misuse', () => {
    expect(exactRayPlane({ origin: [0, 0, 0], direction: [0, 0, 0] }, { normal: [0, 0, 1], d: 1 })).toMatchObject({ reason: 'degenerate' });
    expect(exactRayPlane({ origin: [0, 0, 0], direction: [0, 0, 1] }, { normal: [0, 0, 0], d: 1 })).toMatchObject({ reason: 'degenerate' });
    expectMisuse(() => exactRayPlane({ origin: [0, 0, 0], direction: [0, 0, 1] }, { normal: [0, 0, 1], d: NaN }), 'exactPlane', 'plane.d');
  });
  it('signed distance from the plane: (N • p − D) / |N|', () => {
    expect(surdToDouble(exactPlaneDistance([0, 0, 5], { normal: [0, 0, 2], d: 2 }))).toBe(4);
    expect(surdToDouble(exactPlaneDistance([1, 0, 0], { normal: [1, 1, 0], d: 0 }))).toBe(Math.SQRT1_2);
    expect(surdSign(exactPlaneDistance([0, 0, 1], { normal: [0, 0, 3], d: 3 }))).toBe(0);
  });
});

describe('exactRayPlane: properties', () => {
  const scene = fc.record({ o: point3(), v: point3(), q: point3(), n: point3() });
  it('the exact point lies on the plane exactly: N • (P0 + t v) = N • Q', () => {
    fc.assert(fc.property(scene, ({ o, v, q, n }) => {
      const plane = exactPlaneThrough(q, n);
      const r = exactRayPlane({ origin: o, direction: v }, plane);
      if (!('point' in r)) return;
      expect(qSign(qSub(qDot(plane.normal, r.point), plane.d))).toBe(0);
      expect(surdSign(exactPlaneDistance(r.point, plane))).toBe(0);
    }), seeded(501));
  });
  it('t changes sign with v (reversing the ray mirrors the parameter)', () => {
    fc.assert(fc.property(scene, ({ o, v, q, n }) => {
      const plane = exactPlaneThrough(q, n);
      const a = exactRayPlane({ origin: o, direction: v }, plane);
      const b = exactRayPlane({ origin: o, direction: [-v[0], -v[1], -v[2]] }, plane);
      if (!('t' in a) || !('t' in b)) return;
      expect(qToDouble(a.t)).toBe(-qToDouble(b.t) + 0);
    }), seeded(502));
  });
});

describe('exactRayPlane against the core on well-conditioned scenes', () => {
  it('the core is within 1 ulp in 75% of hits, 4 ulps in 95%, never beyond 16 (it rounds ~15 times)', () => {
    const a = agreement(11, 400, (rand) => {
      const u = () => (rand() * 2 - 1) * 10;
      const o: Vec3 = [u(), u(), u()], v: Vec3 = [u(), u(), u()], n: Vec3 = [u(), u(), u()];
      const d = u();
      const np0 = n[0] * o[0] + n[1] * o[1] + n[2] * o[2];
      const nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
      // No cancellation in D − N • P0, and a clear angle between the ray and the plane.
      if (Math.abs(d - np0) < 0.5 * (Math.abs(d) + Math.abs(np0)) || Math.abs(nv) < 0.3 * Math.hypot(...n) * Math.hypot(...v)) return null;
      const k = intersectRayPlane({ origin: o, direction: v }, { normal: n, d });
      const e = exactRayPlane({ origin: o, direction: v }, { normal: n, d });
      return k.kind === 'hit' && e.kind === 'hit' ? [ulpsBetween(k.t, e.t)] : null;
    });
    expect(a.within1).toBeGreaterThan(0.75);
    expect(a.within4).toBeGreaterThan(0.95);
    expect(a.max).toBeLessThanOrEqual(16);
  });
});
