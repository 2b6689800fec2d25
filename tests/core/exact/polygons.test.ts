import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectRayPolygon, pointInConvexPolygon, type Vec2, type Vec3 } from '../../../src/core';
import {
  exactHalfSpaceSigns, exactRayPolygon, orient2dSign, qCompare, qMulPow2, qSign, qToDouble, stepFloat, ulpsBetween, type ExactContainment,
} from '../../../src/core/exact';
import { expectMisuse } from '../helpers';
import { point2, seeded, uniform } from './support';

const PENTAGON: Vec2[] = [[2, -2], [3, 1], [0, 3], [-3, 1], [-2, -2]]; // the point-in-polygon demo's default

function tests(c: ExactContainment) {
  if (c.kind === 'degenerate') throw new Error(c.message);
  return c;
}

describe('exactHalfSpaceSigns (SPEC topic 15)', () => {
  it('the demo default: (0.5, 0.5) is inside the pentagon; N = <0, 0, 2 · area>', () => {
    const c = tests(exactHalfSpaceSigns([0.5, 0.5], PENTAGON));
    expect(c.kind).toBe('inside');
    expect(c.normal.map(qToDouble)).toEqual([0, 0, 42]); // twice the area, 21
    expect(c.tests.map((t) => t.sign)).toEqual([-1, -1, -1, -1, -1]);
  });
  it("the demo's preset: (3, −1) is outside edge 0 only; its side n(0) • (p − P0) = 84 exactly", () => {
    const c = tests(exactHalfSpaceSigns([3, -1], PENTAGON));
    expect(c.kind).toBe('outside');
    expect(c.tests.map((t) => t.passes)).toEqual([false, true, true, true, true]);
    // n(0) = e(0) × N = <1, 3, 0> × <0, 0, 42> = <126, −42, 0>; p − P0 = <1, 1>: side 84.
    expect(c.tests[0].normal.map(qToDouble)).toEqual([126, -42, 0]);
    expect(qToDouble(c.tests[0].side)).toBe(84);
  });
  it('a point exactly on an edge is inside, on the boundary; one ulp off it is outside', () => {
    const onEdge = tests(exactHalfSpaceSigns([0, -2], PENTAGON)); // on edge 4, P4 → P0 (y = −2)
    expect(onEdge.kind).toBe('inside');
    expect(onEdge.onBoundary).toBe(true);
    const below = tests(exactHalfSpaceSigns([0, stepFloat(-2, -1)], PENTAGON)); // −2 − 2^-51
    expect(below.kind).toBe('outside');
    expect(pointInConvexPolygon([0, stepFloat(-2, -1)], PENTAGON).kind).toBe('inside'); // the core's tolerance counts it in
  });
  it('the side sign is −sign(N_z) · orient2d(P(i), P(i+1), p), for either orientation', () => {
    const tri = fc.tuple(point2(), point2(), point2(), point2()).filter(([a, b, c]) => orient2dSign(a, b, c) !== 0);
    fc.assert(fc.property(tri, ([a, b, c, p]) => {
      const r = tests(exactHalfSpaceSigns(p, [a, b, c]));
      const nz = qSign(r.normal[2]);
      r.tests.forEach((t, i) => expect(t.sign).toBe(-nz * orient2dSign([a, b, c][i], [a, b, c][(i + 1) % 3], p) || 0));
    }), seeded(601));
  });
  it('agrees with the core away from the edges (beyond its 1e-12 tolerance)', () => {
    fc.assert(fc.property(fc.tuple(uniform(-4, 4), uniform(-3, 4)), (p) => {
      const e = tests(exactHalfSpaceSigns(p, PENTAGON));
      const k = pointInConvexPolygon(p, PENTAGON);
      const near = e.tests.some((t) => Math.abs(qToDouble(t.side)) < 1e-9);
      if (!near) expect(k.kind).toBe(e.kind);
    }), seeded(602));
  });
  it('degenerate polygons: too few vertices, collinear (N = 0 exactly)', () => {
    expect(exactHalfSpaceSigns([0, 0], [[0, 0], [1, 1]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
    expect(exactHalfSpaceSigns([0, 0], [[0, 0], [1, 1], [3, 3]])).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
    expectMisuse(() => exactHalfSpaceSigns([0, 0, 0], PENTAGON), 'exactHalfSpaceSigns', 'p');
  });
});

describe('exactRayPolygon (SPEC topic 22)', () => {
  const square: Vec3[] = [[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]];
  it('a ray down onto the square hits at t = 2.5, inside', () => {
    const r = exactRayPolygon({ origin: [0.5, 0.5, 5], direction: [0, 0, -2] }, square);
    expect(r.kind).toBe('hit');
    expect(r.kind === 'hit' && qToDouble(r.t)).toBe(2.5);
  });
  it('the ray-polygon demo default agrees with the core', () => {
    // p2 = p0 + 1.2 (p1 − p0) + 1 (p3 − p0), as the demo builds it.
    const p0: Vec3 = [-2, -2, 0], p1: Vec3 = [2, -2, 0.5], p3: Vec3 = [-2, 2, 0.5];
    const p2: Vec3 = [p0[0] + 1.2 * (p1[0] - p0[0]) + (p3[0] - p0[0]), p0[1] + 1.2 * (p1[1] - p0[1]) + (p3[1] - p0[1]), p0[2] + 1.2 * (p1[2] - p0[2]) + (p3[2] - p0[2])];
    const ray = { origin: [0.5, 0.5, 5] as Vec3, direction: [-0.25, 0.25, -2] as Vec3 };
    const e = exactRayPolygon(ray, [p0, p1, p2, p3]);
    const k = intersectRayPolygon(ray, [p0, p1, p2, p3]);
    expect(e.kind).toBe('hit');
    expect(k.kind === 'hit' && e.kind === 'hit' && ulpsBetween(k.t, e.t)).toBeLessThanOrEqual(2);
  });
  it('outside, behind the origin, parallel', () => {
    expect(exactRayPolygon({ origin: [3, 0, 5], direction: [0, 0, -1] }, square)).toMatchObject({ reason: 'outside' });
    expect(exactRayPolygon({ origin: [0, 0, 5], direction: [0, 0, 1] }, square)).toMatchObject({ reason: 'behind-origin' });
    expect(exactRayPolygon({ origin: [0, 0, 5], direction: [1, 0, 0] }, square)).toMatchObject({ reason: 'parallel' });
  });
  it('a ray in the plane crosses the edges: first at x = −2 (t = 1.5); from inside at t = 0', () => {
    const r = exactRayPolygon({ origin: [-5, 0.5, 0], direction: [2, 0.5, 0] }, square);
    expect(r.kind === 'hit' && [qToDouble(r.t), r.inPlane]).toEqual([1.5, true]);
    const inside = exactRayPolygon({ origin: [0, 0, 0], direction: [1, 0, 0] }, square);
    expect(inside.kind === 'hit' && qSign(inside.t)).toBe(0);
    expect(exactRayPolygon({ origin: [-5, 3, 0], direction: [1, 0, 0] }, square)).toMatchObject({ reason: 'outside' });
    expect(exactRayPolygon({ origin: [-5, 0.5, 0], direction: [2, 0.5, 0] }, square, { reportInPlane: true })).toMatchObject({ reason: 'in-plane' });
  });
  it('degenerate: fewer than 3 vertices or no area', () => {
    expect(exactRayPolygon({ origin: [0, 0, 5], direction: [0, 0, -1] }, [[0, 0, 0], [1, 0, 0]])).toMatchObject({ reason: 'degenerate' });
    expect(exactRayPolygon({ origin: [0, 0, 5], direction: [0, 0, -1] }, [[0, 0, 0], [1, 0, 0], [2, 0, 0]])).toMatchObject({ reason: 'degenerate' });
  });
  it('holds at every magnitude (the audit’s reference): scaled by 2^±1000, or down to subnormals, the same kind and t exactly', () => {
    // Dyadic coordinates of few bits, so that even 2^-1060 times them is a double (a subnormal) exactly.
    const tri: Vec3[] = [[0.25, 0.125, 0.375], [1.75, 0.5, -0.25], [0.5, 1.875, 0.625]];
    const rays = [{ origin: [3, -2, 5] as Vec3, direction: [-2.2, 2.8, -4.9] as Vec3 }, { origin: [3, -2, 5] as Vec3, direction: [-0.9, 4.2, -4.8] as Vec3 }];
    const at1 = rays.map((r) => exactRayPolygon(r, tri));
    expect(at1.map((r) => r.kind === 'hit' ? 'hit' : r.reason)).toEqual(['hit', 'outside']);
    for (const k of [-1000, -1060, 1000]) {
      const s = 2 ** k;
      rays.forEach((r, i) => {
        // Positions scaled by s, the direction not: t scales by s (exactly: these are rationals).
        const times = (p: Vec3): Vec3 => [p[0] * s, p[1] * s, p[2] * s];
        const e = exactRayPolygon({ origin: times(r.origin), direction: r.direction }, tri.map(times));
        const want = at1[i];
        expect(e.kind === 'hit' ? 'hit' : e.reason, `2^${k}`).toBe(want.kind === 'hit' ? 'hit' : want.reason);
        if (e.kind === 'hit' && want.kind === 'hit') expect(qCompare(e.t, qMulPow2(want.t, k))).toBe(0);
      });
    }
  });
});
