import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectLines, type Vec3 } from '../../../src/core';
import {
  exactClosestPoints, qDot, qSign, qToDouble, qVec3, qVSub, surdSign, surdToDouble, ulpsBetween, type ExactLinesResult,
} from '../../../src/core/exact';
import { expectMisuse } from '../helpers';
import { agreement, point3, seeded } from './support';

function closest(r: ExactLinesResult) {
  if (!('t' in r)) throw new Error(`expected closest points, got ${r.kind}`);
  return r;
}

describe('exactClosestPoints (SPEC topic 23): hand-checked cases', () => {
  it('the x and y axes shifted: P0 (−1, 0, 0) + t <1, 0, 0>, P1 (0, −2, 0) + s <0, 2, 0> meet at t = 1, s = 1', () => {
    const r = closest(exactClosestPoints({ origin: [-1, 0, 0], direction: [1, 0, 0] }, { origin: [0, -2, 0], direction: [0, 2, 0] }));
    expect(r.kind).toBe('hit');
    expect([qToDouble(r.t), qToDouble(r.s)]).toEqual([1, 1]);
    expect(surdSign(r.distance)).toBe(0);
  });
  it("the demo's preset: skew lines 1.5 apart, with their closest points", () => {
    const r = closest(exactClosestPoints({ origin: [-3, -1, 0], direction: [2, 1, 0] }, { origin: [2, -2, 1.5], direction: [-1, 2, 0] }));
    expect(r.kind).toBe('skew');
    expect(surdToDouble(r.distance)).toBe(1.5);
    expect(r.point1.map(qToDouble)[2] - r.point0.map(qToDouble)[2]).toBe(1.5);
  });
  it('parallel, coincident, degenerate; 2D lines', () => {
    expect(exactClosestPoints({ origin: [0, 0], direction: [1, 1] }, { origin: [0, 1], direction: [2, 2] })).toMatchObject({ kind: 'parallel' });
    const apart = exactClosestPoints({ origin: [0, 0], direction: [1, 0] }, { origin: [0, 3], direction: [2, 0] });
    expect(apart.kind === 'parallel' && surdToDouble(apart.distance)).toBe(3);
    expect(exactClosestPoints({ origin: [0, 0], direction: [1, 1] }, { origin: [3, 3], direction: [-2, -2] })).toMatchObject({ kind: 'coincident' });
    expect(exactClosestPoints({ origin: [0, 0], direction: [0, 0] }, { origin: [3, 3], direction: [1, 0] })).toMatchObject({ kind: 'degenerate' });
    const r = closest(exactClosestPoints({ origin: [0, 0], direction: [1, 0] }, { origin: [1 / 3, 5], direction: [0, -1] }));
    expect([qToDouble(r.t), qToDouble(r.s)]).toEqual([1 / 3, 5]);
  });
  it('rays: a crossing at t < 0 on the first ray is behind its origin', () => {
    const r = exactClosestPoints({ origin: [1, 0], direction: [1, 0] }, { origin: [0, -1], direction: [0, 1] }, { firstIsRay: true });
    expect(r).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
    expect(qToDouble(closest(r).t)).toBe(-1);
  });
  it('misuse names the argument', () => {
    expectMisuse(() => exactClosestPoints({ origin: [0, 0], direction: [1, NaN] }, { origin: [0, 0], direction: [1, 0] }), 'exactClosestPoints', 'first.direction');
  });
});

describe('exactClosestPoints: properties', () => {
  const lines = fc.record({ p0: point3(), v0: point3(), p1: point3(), v1: point3() });
  it('the closest points differ by a vector exactly perpendicular to both directions', () => {
    fc.assert(fc.property(lines, ({ p0, v0, p1, v1 }) => {
      const r = exactClosestPoints({ origin: p0, direction: v0 }, { origin: p1, direction: v1 });
      if (!('t' in r)) return;
      const d = qVSub(r.point1, r.point0);
      expect(qSign(qDot(d, qVec3(v0)))).toBe(0);
      expect(qSign(qDot(d, qVec3(v1)))).toBe(0);
    }), seeded(701));
  });
  it('swapping the lines swaps t and s', () => {
    fc.assert(fc.property(lines, ({ p0, v0, p1, v1 }) => {
      const a = exactClosestPoints({ origin: p0, direction: v0 }, { origin: p1, direction: v1 });
      const b = exactClosestPoints({ origin: p1, direction: v1 }, { origin: p0, direction: v0 });
      if (!('t' in a) || !('t' in b)) return;
      expect([qToDouble(a.t), qToDouble(a.s)]).toEqual([qToDouble(b.s), qToDouble(b.t)]);
    }), seeded(702));
  });
});

describe('exactClosestPoints against the core on well-conditioned 2D crossings', () => {
  it('t and s within 1 ulp in 75% of crossings, 4 ulps in 90%', () => {
    const a = agreement(13, 800, (rand) => {
      const u = () => (rand() * 2 - 1) * 10;
      const l0 = { origin: [u(), u(), 0] as Vec3, direction: [u(), u(), 0] as Vec3 };
      const l1 = { origin: [u(), u(), 0] as Vec3, direction: [u(), u(), 0] as Vec3 };
      const cross = l0.direction[0] * l1.direction[1] - l0.direction[1] * l1.direction[0];
      if (Math.abs(cross) < 0.3 * Math.hypot(...l0.direction) * Math.hypot(...l1.direction)) return null;
      const k = intersectLines(l0, l1);
      const e = exactClosestPoints(l0, l1);
      if (k.kind !== 'hit' || e.kind !== 'hit') return null;
      // Well-conditioned parameters only: a crossing near an origin has a tiny t (or s) that no
      // formula gets to a few ulps of itself.
      return [...(Math.abs(k.t) > 0.5 ? [ulpsBetween(k.t, e.t)] : []), ...(Math.abs(k.s) > 0.5 ? [ulpsBetween(k.s, e.s)] : [])];
    });
    expect(a.within1).toBeGreaterThan(0.75);
    expect(a.within4).toBeGreaterThan(0.9);
  });
});
