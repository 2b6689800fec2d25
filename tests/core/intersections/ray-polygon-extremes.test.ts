// Ray–convex polygon at the edges of the floating-point range: polygons and rays 10^±100 …
// 10^±308 (and subnormal), directions of any magnitude, origins astronomically far. The cases an
// exact-arithmetic audit found (clear misses reported as hits once the edge test's squares
// overflowed) by name; the same hit or miss, and t scaled exactly, at every power-of-two scale;
// the core against the exact BigInt reference (src/core/exact) at random extreme scales; the
// batch kernel equal to the per-call function throughout.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectRayPolygon, intersectRaysPolygon, rayBatchOf, type Ray, type RayPolygonResult, type Vec3 } from '../../../src/core';
import { exactFanNormal, exactRayPolygon, qCompare, qDiv, qDot, qMul, qToDouble, qVec3, qVSub, type Rational } from '../../../src/core/exact';
import { addV, convexCombination, convexPolygon, expectSane, point, scaleV, subV, uniform } from './support/arbitraries';

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });
const scaled = (poly: readonly Vec3[], s: number): Vec3[] => poly.map((p) => scaleV(p, s));
const kindOf = (r: RayPolygonResult): string => (r.kind === 'hit' ? 'hit' : r.reason);
const RUNS = { seed: 0x0e_d6e5, numRuns: 1000 } as const;

/**
 * The exact answer for the given doubles: the reference's kind (a hit, or the miss reason), its t
 * correctly rounded, and three scale-free measures of how clear it is — `outside`, how far the
 * plane point lies outside the polygon (the largest `side(i) / (|n(i)| L)` over the edges: > 0
 * outside, ≤ 0 inside, L the longest edge; 0.02 is 2 % of the polygon's size; null without a
 * plane point off the ray's start), `cos`, the cosine between v and the normal, and `reach`,
 * |t v| / L, how far along the ray the plane is.
 */
function exact(r: Ray, poly: readonly Vec3[]): { kind: string; t: number | null; outside: number | null; cos: number; reach: number } {
  const e = exactRayPolygon(r, poly);
  const kind = e.kind === 'hit' ? 'hit' : e.reason;
  const t = e.kind === 'hit' ? qToDouble(e.t) : null;
  const q = poly.map((p) => qVec3(p));
  let longest: Rational = qDot(qVSub(q[1], q[0]), qVSub(q[1], q[0]));
  for (let i = 0; i < q.length; i++) {
    const ed = qVSub(q[(i + 1) % q.length], q[i]);
    if (qCompare(qDot(ed, ed), longest) > 0) longest = qDot(ed, ed);
  }
  const ratio = (num: Rational, den: Rational) => Math.sqrt(qToDouble(qDiv(num, den)));
  const N = exactFanNormal(q), v = qVec3(r.direction);
  const cos = ratio(qMul(qDot(N, v), qDot(N, v)), qMul(qDot(N, N), qDot(v, v)));
  const crossing = e.plane !== null && 't' in e.plane ? e.plane.t : null;
  const reach = crossing === null ? 0 : ratio(qMul(qMul(crossing, crossing), qDot(v, v)), longest);
  if (e.tests === null || e.tests.kind === 'degenerate' || (e.kind === 'hit' && e.inPlane)) return { kind, t, outside: null, cos, reach };
  let outside = -Infinity;
  // side² / (|n|² L²) as an exact rational, rounded once, with the side's sign.
  for (const test of e.tests.tests) outside = Math.max(outside, test.sign * ratio(qMul(test.side, test.side), qMul(qDot(test.normal, test.normal), longest)));
  return { kind, t, outside, cos, reach };
}

/** Expects the core to agree with the exact reference: the same kind; t within 1e-12 of the exact t. */
function expectExact(r: Ray, poly: readonly Vec3[]): RayPolygonResult {
  const res = intersectRayPolygon(r, poly);
  const want = exact(r, poly);
  expectSane(res);
  if (want.kind === 'hit' && !(Math.abs(want.t!) < Infinity)) {
    expect(res, 'a t that overflows').toMatchObject({ kind: 'miss', reason: 'degenerate' });
    return res;
  }
  expect(kindOf(res), `exactly ${want.kind} (outside by ${want.outside})`).toBe(want.kind);
  if (res.kind === 'hit') expect(Math.abs(res.t - want.t!)).toBeLessThanOrEqual(1e-12 * want.t! + 2 ** -1074);
  return res;
}

/** The rays through the batch: the same t (the same double) as per call, or Infinity for a miss. */
function expectBatchSame(rays: readonly Ray[], poly: readonly Vec3[]): void {
  const tOut = new Float64Array(rays.length);
  intersectRaysPolygon(rayBatchOf(rays), poly, tOut);
  rays.forEach((r, i) => {
    const res = intersectRayPolygon(r, poly);
    expect(Object.is(tOut[i], res.kind === 'hit' ? res.t : Infinity), `ray ${i}: batch ${tOut[i]}, per call ${JSON.stringify(res)}`).toBe(true);
  });
}

/** A triangle in general position, a point inside it, one 20 % of its size outside an edge, and an origin off its plane. */
const TRI: Vec3[] = [[0.2, 0.1, 0.3], [1.7, 0.4, -0.2], [0.5, 1.9, 0.6]];
const QUAD: Vec3[] = [[0.2, 0.1, 0.3], [1.7, 0.4, -0.2], [1.9, 1.8, 0.1], [0.5, 1.9, 0.6]];
const centroidOf = (poly: readonly Vec3[]): Vec3 => scaleV(poly.reduce((a, p) => addV(a, p), [0, 0, 0] as Vec3), 1 / poly.length);
/** 2 m − c, m the midpoint of edge 1 and c the centroid: as far outside edge 1 as the centroid is inside. */
const outsideOf = (poly: readonly Vec3[]): Vec3 => subV(addV(poly[1], poly[2]), centroidOf(poly));
const ORIGIN: Vec3 = [3, -2, 5];

describe('the audit’s false hits at extreme magnitudes (named cases)', () => {
  it('the filed case: |v| ≈ 6e121 from 3e22 meets the plane outside the triangle — a miss, as exactly', () => {
    const r = ray([-3.3705687238895674e+22, 2.5939690250461577e+22, 2.9758568779187768e+22],
      [-7.923567477863215e+120, -5.3034608544428695e+121, -2.297964414776098e+121]);
    const poly: Vec3[] = [[-3.575027519206457e+22, 4.573045098108339e+22, -1.940893394439859e+22],
      [-2.3958819275128514e+22, 4.6299624118501455e+22, -4.51939909015209e+22], [-4.959693324858803e+22, -5.55821801766782e+22, 3.7196150695063275e+21]];
    expect(intersectRayPolygon(r, poly)).toMatchObject({ kind: 'miss', reason: 'outside' });
    const want = exact(r, poly);
    expect(want.kind).toBe('outside');
    expect(want.outside).toBeGreaterThan(0.01); // a clear miss, not a graze
    expectBatchSame([r], poly);
  });

  for (const [name, poly] of [['a triangle', TRI], ['a quad', QUAD]] as const) {
    it(`${name} scaled by 10^±100 … 10^±300 with its rays: the clear miss stays a miss, the hit a hit at the exact t`, () => {
      const rays: Ray[] = [];
      for (const e of [-300, -200, -100, 100, 200, 300]) {
        const s = 10 ** e;
        const p = scaled(poly, s);
        for (const [target, want] of [[centroidOf(poly), 'hit'], [outsideOf(poly), 'outside']] as const) {
          const r = ray(scaleV(ORIGIN, s), scaleV(subV(target, ORIGIN), s));
          const res = expectExact(r, p);
          expect(kindOf(res), `10^${e}`).toBe(want);
          rays.push(r);
        }
        expectBatchSame(rays.splice(0), p);
      }
    });
  }

  it('directions of magnitude 10^±100, 10^±300: t = 10^∓e, misses stay misses', () => {
    for (const e of [-300, -100, 100, 300]) {
      const rays = [centroidOf(TRI), outsideOf(TRI)].map((target) => ray(ORIGIN, scaleV(subV(target, ORIGIN), 10 ** e)));
      const [hit, miss] = rays.map((r) => expectExact(r, TRI));
      expect(hit, `10^${e}`).toMatchObject({ kind: 'hit' });
      expect(Math.abs((hit as { t: number }).t * 10 ** e - 1)).toBeLessThan(1e-12);
      expect(miss, `10^${e}`).toMatchObject({ kind: 'miss', reason: 'outside' });
      expectBatchSame(rays, TRI);
    }
  });

  it('a triangle and rays of subnormal size (multiples of 2^-1074): the hit at t = 64, the miss outside', () => {
    const u = 2 ** -1074;
    const tiny: Vec3[] = [[0, 0, 0], [64 * u, 0, 0], [0, 64 * u, 0]];
    const down: Vec3 = [0, 0, -u];
    expect(intersectRayPolygon(ray([16 * u, 16 * u, 64 * u], down), tiny)).toMatchObject({ kind: 'hit', t: 64, point: [16 * u, 16 * u, 0] });
    expect(intersectRayPolygon(ray([48 * u, 48 * u, 64 * u], down), tiny)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expectBatchSame([ray([16 * u, 16 * u, 64 * u], down), ray([48 * u, 48 * u, 64 * u], down)], tiny);
  });

  it('a triangle spanning ±1e308 (its edges overflow): the hit at its centre, the miss outside', () => {
    const huge: Vec3[] = [[-1e308, -1e308, 0], [1e308, -1e308, 0], [0, 1e308, 0]];
    const rays = [ray([0, 0, 1e308], [0, 0, -1]), ray([0.9e308, 0.9e308, 1e308], [0, 0, -1]), ray([0, 0, 1e308], [0, 0, -1e-300])];
    expect(intersectRayPolygon(rays[0], huge)).toMatchObject({ kind: 'hit', t: 1e308, point: [0, 0, 0] });
    expect(intersectRayPolygon(rays[1], huge)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expect(intersectRayPolygon(rays[2], huge)).toMatchObject({ kind: 'miss', reason: 'degenerate' }); // t = 1e608 overflows
    for (const r of rays) expectExact(r, huge);
    expectBatchSame(rays, huge);
  });

  it('rays in the plane of a square scaled by 2^±900: the first edge crossing, t invariant (or scaled with the positions)', () => {
    const square: Vec3[] = [[0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1]];
    for (const k of [-900, 900]) {
      const s = 2 ** k;
      const both = intersectRayPolygon(ray(scaleV([-3, 1, 1], s), scaleV([2, 0, 0], s)), scaled(square, s));
      expect(both).toEqual({ kind: 'hit', t: 1.5, point: [0, s, s], inPlane: true });
      const positions = intersectRayPolygon(ray(scaleV([-3, 1, 1], s), [2, 0, 0]), scaled(square, s));
      expect(positions).toMatchObject({ kind: 'hit', t: 1.5 * s, inPlane: true });
      expect(intersectRayPolygon(ray(scaleV([-3, 3, 1], s), [s, 0, 0]), scaled(square, s))).toMatchObject({ kind: 'miss', reason: 'outside' });
      expectBatchSame([ray(scaleV([-3, 1, 1], s), [2, 0, 0]), ray(scaleV([-3, 3, 1], s), [s, 0, 0])], scaled(square, s));
    }
  });

  it('t beyond the range: a t that overflows is a degenerate miss; one that underflows is the exact t rounded (0)', () => {
    const far = scaled(TRI, 1e300);
    const slow = ray(scaleV(ORIGIN, 1e300), scaleV(subV(centroidOf(TRI), ORIGIN), 1e-300));
    expect(intersectRayPolygon(slow, far)).toMatchObject({ kind: 'miss', reason: 'degenerate', message: expect.stringContaining('t overflows') });
    const small = scaled(TRI, 1e-300);
    const fast = ray(scaleV(ORIGIN, 1e-300), scaleV(subV(centroidOf(TRI), ORIGIN), 1e300));
    expect(intersectRayPolygon(fast, small)).toMatchObject({ kind: 'hit', t: 0 });
    expect(exact(fast, small)).toMatchObject({ kind: 'hit', t: 0 });
    const past = ray(scaleV(ORIGIN, 1e-300), scaleV(subV(outsideOf(TRI), ORIGIN), 1e300));
    expect(intersectRayPolygon(past, small)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expectBatchSame([slow, fast, past], small);
  });

  it('an origin astronomically far from the polygon (1e300 from one 1e-300 across, and the reverse): an answer, never NaN', () => {
    const tiny = scaled(TRI, 1e-300);
    const big = scaled(TRI, 1e300);
    const rays = [ray([1e300, -1e300, 1e300], [-1, 1, -1]), ray([-1.7e308, 1.7e308, 1e308], [1, -1, -0.5]), ray([1e-300, 2e-300, 1e-300], [0, 0, 1])];
    for (const poly of [tiny, big]) {
      for (const r of rays) expectSane(intersectRayPolygon(r, poly));
      expectBatchSame(rays, poly);
    }
    // From near the huge triangle's centroid, along its normal: a hit at t ≈ 0.
    expect(intersectRayPolygon(ray(centroidOf(big), [0.1, -0.3, 0.5]), big)).toMatchObject({ kind: 'hit', t: 0 });
  });
});

/** A polygon (3 to 8 vertices; half the runs a triangle), and a ray aimed inside, at a vertex, at an edge, past an edge, in its plane, or anywhere. */
const polygonAndRay = fc
  .record({
    poly: fc.tuple(convexPolygon, fc.boolean()).map(([p, tri]) => (tri ? p.slice(0, 3) : p)),
    origin: point(10),
    weights: fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }),
    push: uniform(0.5, 2),
    aim: fc.constantFrom('inside', 'vertex', 'edge', 'past', 'in-plane', 'random'),
    random: point(1),
  })
  .map(({ poly, origin, weights, push, aim, random }) => {
    const inside = convexCombination(poly, weights);
    const mid = scaleV(addV(poly[0], poly[1]), 0.5);
    const target = aim === 'inside' ? inside : aim === 'vertex' ? poly[1] : aim === 'edge' ? mid : aim === 'past' ? addV(mid, scaleV(subV(mid, inside), push)) : addV(inside, random);
    // In the plane: from a point of it outside the polygon (past an edge) toward a point inside.
    const start = aim === 'in-plane' ? addV(mid, scaleV(subV(mid, inside), push)) : origin;
    return { poly, ray: ray(start, subV(aim === 'in-plane' ? inside : target, start)) };
  });

describe('properties: every scale (fast-check, seeded)', () => {
  it('scaled by 2^k (k in −500 … 500): the same hit or miss, and t exactly — invariant, or scaled with the positions', () => {
    fc.assert(fc.property(polygonAndRay, fc.integer({ min: -500, max: 500 }), ({ poly, ray: r }, k) => {
      const s = 2 ** k;
      const a = intersectRayPolygon(r, poly);
      // Origin, polygon AND direction scaled by s: s P0 + t (s v) = s P, so t itself is invariant.
      const all = intersectRayPolygon(ray(scaleV(r.origin, s), scaleV(r.direction, s)), scaled(poly, s));
      // Positions only (origin and polygon): s P0 + (s t) v = s P, so t scales by s.
      const positions = intersectRayPolygon(ray(scaleV(r.origin, s), r.direction), scaled(poly, s));
      // The direction only: P0 + (t / s)(s v) = P, so t scales by 1 / s.
      const direction = intersectRayPolygon(ray(r.origin, scaleV(r.direction, s)), poly);
      for (const [b, factor, what] of [[all, 1, 'all'], [positions, s, 'positions'], [direction, 1 / s, 'direction']] as const) {
        expect(kindOf(b), `${what} × 2^${k}`).toBe(kindOf(a));
        if (a.kind === 'hit' && b.kind === 'hit') {
          expect(b.t, `${what} × 2^${k}`).toBe(a.t * factor);
          expect(b.inPlane).toBe(a.inPlane);
        }
      }
    }), RUNS);
  });

  it('at random scales 2^−1000 … 2^1000 (positions and direction apart): the exact reference’s answer wherever it is clear', () => {
    let checked = 0;
    fc.assert(fc.property(polygonAndRay, fc.integer({ min: -1000, max: 1000 }), fc.integer({ min: -1000, max: 1000 }), ({ poly, ray: r }, kp, kv) => {
      const p = scaled(poly, 2 ** kp);
      const big = ray(scaleV(r.origin, 2 ** kp), scaleV(r.direction, 2 ** kv));
      fc.pre([...p.flat(), ...big.origin, ...big.direction].every((x) => Number.isFinite(x) && (x === 0 || Math.abs(x) >= 2 ** -1022)));
      const want = exact(big, p);
      // Clear: not within 1e-6 of parallel, the plane more than 1e-9 of the polygon's size from
      // P0, its point more than that from the boundary (elsewhere the tolerance decides).
      fc.pre(want.cos > 1e-6 && want.reach > 1e-9 && (want.outside === null || Math.abs(want.outside) > 1e-9));
      checked++;
      expectExact(big, p);
      expectBatchSame([big], p);
    }), { ...RUNS, numRuns: 600 });
    expect(checked).toBeGreaterThan(300);
  });
});
