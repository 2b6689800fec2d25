// src/core/intersections/plane-plane.ts: the line where two planes meet.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cross, intersectPlanes } from '../../../src/core';
import type { Plane } from '../../../src/core';
import { close, dotOf, expectMisuse, nonZeroVec3, norm, ok, seeded, crossOf, uniform } from '../helpers';

describe('intersectPlanes', () => {
  it('z = 0 and x = 2 meet in the line (2, 0, 0) + t <0, −1, 0>... direction N1 × N2', () => {
    const line = ok(intersectPlanes({ normal: [0, 0, 1], d: 0 }, { normal: [1, 0, 0], d: 2 }));
    expect(line.direction).toEqual(cross([0, 0, 1], [1, 0, 0]));
    expect(line.origin).toEqual([2, 0, 0]);
  });
  it('the origin is the point of the line nearest the world origin', () => {
    const line = ok(intersectPlanes({ normal: [1, 1, 0], d: 2 }, { normal: [0, 0, 2], d: 6 }));
    expect(line.origin[0]).toBeCloseTo(1, 14);
    expect(line.origin[1]).toBeCloseTo(1, 14);
    expect(line.origin[2]).toBeCloseTo(3, 14);
  });
  it('parallel planes: parallel, or coincident when they are the same plane (normals of any length and sign)', () => {
    expect(intersectPlanes({ normal: [0, 0, 1], d: 1 }, { normal: [0, 0, 2], d: 4 })).toMatchObject({ kind: 'degenerate', reason: 'parallel' });
    expect(intersectPlanes({ normal: [0, 0, 1], d: 1 }, { normal: [0, 0, -2], d: -2 })).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
    expect(intersectPlanes({ normal: [1, 0, 0], d: 0 }, { normal: [3, 0, 0], d: 0 })).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
  });
  it('a zero normal is no plane; misuse names the argument', () => {
    expect(intersectPlanes({ normal: [0, 0, 0], d: 1 }, { normal: [0, 0, 1], d: 0 })).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
    expectMisuse(() => intersectPlanes({ normal: [0, 0, 1], d: NaN }, { normal: [0, 0, 1], d: 0 }), 'intersectPlanes', 'first.d');
  });
  it('property: every point of the line lies on both planes', () => {
    fc.assert(fc.property(nonZeroVec3(0.1), uniform(-50, 50), nonZeroVec3(0.1), uniform(-50, 50), uniform(-10, 10), (n1, d1, n2, d2, t) => {
      fc.pre(norm(crossOf(n1, n2)) > 1e-2 * norm(n1) * norm(n2));
      const a: Plane = { normal: n1, d: d1 }, b: Plane = { normal: n2, d: d2 };
      const line = ok(intersectPlanes(a, b));
      const P = line.origin.map((x, i) => x + t * line.direction[i]);
      const size = 1 + norm(P);
      expect(close(dotOf(n1, P) / norm(n1), d1 / norm(n1), 1e-9, size)).toBe(true);
      expect(close(dotOf(n2, P) / norm(n2), d2 / norm(n2), 1e-9, size)).toBe(true);
      expect(Math.abs(dotOf(line.origin, line.direction))).toBeLessThan(1e-8 * size * norm(line.direction));
    }), seeded(8102));
  });
});
