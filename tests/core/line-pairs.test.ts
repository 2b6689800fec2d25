// src/core/line-pairs.ts: the closest points of two lines and their distance.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { closestPointsOfLines, distanceLineLine, distancePointLine, intersectLines } from '../../src/core';
import type { Line, Vec3 } from '../../src/core';
import { close, crossOf, dotOf, expectCloseVec, expectMisuse, nonZeroVec3, norm, ok, seeded, subOf, vec3 } from './helpers';

const L = (origin: Vec3, direction: Vec3): Line<Vec3> => ({ origin, direction });

describe('closestPointsOfLines', () => {
  it('the x axis and the line x = 1 at height 2 along y: (1, 0, 0) and (1, 0, 2), distance 2', () => {
    const c = ok(closestPointsOfLines(L([0, 0, 0], [1, 0, 0]), L([1, 5, 2], [0, 2, 0])));
    expect(c).toEqual({ p: [1, 0, 0], q: [1, 0, 2], t: 1, s: -2.5, distance: 2 });
  });
  it('lines that meet: p = q, the crossing point of intersectLines', () => {
    const a = L([0, 0, 0], [1, 1, 0]), b = L([2, 0, 0], [0, 1, 0]);
    const c = ok(closestPointsOfLines(a, b));
    expectCloseVec(c.p, [2, 2, 0]);
    expectCloseVec(c.q, [2, 2, 0]);
    expect(c.distance).toBe(0);
    const hit = intersectLines(a, b);
    expect(hit.kind === 'hit' && hit.t).toBeCloseTo(c.t, 12);
  });
  it('parallel lines and zero directions are degenerate', () => {
    expect(closestPointsOfLines(L([0, 0, 0], [1, 0, 0]), L([0, 1, 0], [-3, 0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'parallel' });
    expect(closestPointsOfLines(L([0, 0, 0], [0, 0, 0]), L([0, 1, 0], [1, 0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('misuse names the argument', () => {
    expectMisuse(() => closestPointsOfLines(L([0, 0, NaN], [1, 0, 0]), L([0, 0, 0], [0, 1, 0])), 'closestPointsOfLines', 'first.origin');
    expectMisuse(() => closestPointsOfLines(L([0, 0, 0], [1, 0, 0]), { origin: [0, 0, 0] } as unknown as Line<Vec3>), 'closestPointsOfLines', 'second.direction');
  });
  it('misuse of distanceLineLine names distanceLineLine (not the closestPointsOfLines it is computed with)', () => {
    expectMisuse(() => distanceLineLine(L([0, 0, 0], [1, 0] as unknown as Vec3), L([0, 0, 0], [0, 1, 0])), 'distanceLineLine', 'first.direction');
    expectMisuse(() => distanceLineLine(L([0, 0, 0], [1, 0, 0]), null as unknown as Line<Vec3>), 'distanceLineLine', 'second');
  });
  it('property: the segment pq is perpendicular to both directions, and |q − p| = |w • N| / |N|', () => {
    fc.assert(fc.property(vec3, nonZeroVec3(0.1), vec3, nonZeroVec3(0.1), (P0, v0, P1, v1) => {
      const N = crossOf(v0, v1);
      fc.pre(norm(N) > 1e-2 * norm(v0) * norm(v1));
      const c = ok(closestPointsOfLines(L(P0, v0), L(P1, v1)));
      const pq = subOf(c.q, c.p);
      const size = 1 + norm(P0) + norm(P1);
      expect(Math.abs(dotOf(pq, v0)) / norm(v0)).toBeLessThan(1e-9 * size * 1e2);
      expect(Math.abs(dotOf(pq, v1)) / norm(v1)).toBeLessThan(1e-9 * size * 1e2);
      expect(close(norm(pq), c.distance, 1e-8, size)).toBe(true);
      expect(close(c.distance, Math.abs(dotOf(subOf(P1, P0), N)) / norm(N), 1e-8, size)).toBe(true);
    }), seeded(8101));
  });
});

describe('distanceLineLine', () => {
  it('skew lines: |w • N| / |N|', () => {
    expect(ok(distanceLineLine(L([0, 0, 0], [1, 0, 0]), L([0, 0, 3], [0, 1, 0])))).toBe(3);
  });
  it('parallel lines: the distance from a point of one to the other', () => {
    const a = L([0, 0, 0], [1, 1, 0]), b = L([0, 0, 2], [2, 2, 0]);
    expect(ok(distanceLineLine(a, b))).toBe(ok(distancePointLine(b.origin, a)));
    expect(ok(distanceLineLine(a, b))).toBe(2);
  });
  it('a zero direction is no line', () => {
    expect(distanceLineLine(L([0, 0, 0], [1, 0, 0]), L([0, 0, 3], [0, 0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
});
