// Ray–convex polygon (SPEC topic 22): the polygon's plane (topic 21), then the half-plane test
// (topic 15); in the plane, the edges (topic 23). Every branch by name, misuse, properties
// (on both objects, consistency with point-in-convex-polygon, in-plane rays against an
// independent clip, |v| independence, extreme inputs), and three's Ray.intersectTriangle.
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  intersectRayPlane, intersectRayPolygon, pointInConvexPolygon, polygonNormal,
  type Polygon, type Ray, type Vec, type Vec3,
} from '../../../src/core';
import {
  RUNS, TOL, addV, at, check, convexCombination, convexPolygon, crossV, direction, dotV, expectClose, expectNear,
  expectSane, extent, extremeVec3, norm, point, powerOfTwo, scaleFactor, scaleV, subV, uniform,
} from './support/arbitraries';

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });
/** The triangle (0,0,0), (4,0,0), (0,4,0) in z = 0, counter-clockwise from +z. */
const TRI: Vec3[] = [[0, 0, 0], [4, 0, 0], [0, 4, 0]];
/** The square [0, 2]² in z = 1, counter-clockwise from +z. */
const SQUARE: Vec3[] = [[0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1]];

describe('intersectRayPolygon: every branch', () => {
  it('hit through the interior (v not of unit length): t, point, inPlane: false', () => {
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -2]), TRI)).toEqual({ kind: 'hit', t: 2.5, point: [1, 1, 0], inPlane: false });
  });
  it('either side may face the ray, and either winding works', () => {
    expect(intersectRayPolygon(ray([1, 1, -5], [0, 0, 1]), TRI)).toMatchObject({ kind: 'hit', t: 5 });
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), [...TRI].reverse())).toMatchObject({ kind: 'hit', t: 5 });
  });
  it('a point on an edge or a vertex counts as inside', () => {
    expect(intersectRayPolygon(ray([2, 0, 5], [0, 0, -1]), TRI)).toMatchObject({ kind: 'hit', point: [2, 0, 0] });
    expect(intersectRayPolygon(ray([4, 0, 5], [0, 0, -1]), TRI)).toMatchObject({ kind: 'hit', point: [4, 0, 0] });
    expect(intersectRayPolygon(ray([2, 2, 5], [0, 0, -1]), TRI)).toMatchObject({ kind: 'hit', point: [2, 2, 0] }); // the hypotenuse
  });
  it('parallel: the ray is parallel to the polygon’s plane and off it', () => {
    expect(intersectRayPolygon(ray([1, 1, 5], [1, 0, 0]), TRI)).toMatchObject({ kind: 'miss', reason: 'parallel' });
  });
  it('outside: the ray meets the plane outside the polygon', () => {
    expect(intersectRayPolygon(ray([3, 3, 5], [0, 0, -1]), TRI)).toMatchObject({ kind: 'miss', reason: 'outside' });
  });
  it('behind-origin: the polygon’s plane is behind P0', () => {
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, 1]), TRI)).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
  });
  it('degenerate polygon: collinear vertices, or fewer than 3', () => {
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), [[0, 0, 0], [1, 1, 0], [2, 2, 0]])).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), [[0, 0, 0], [1, 1, 0]])).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]])).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('zero direction: degenerate', () => {
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, 0]), TRI)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('in-plane hit via the edges: the first crossing, inPlane: true', () => {
    // In z = 1, from (−3, 1, 1) along +x: enters the square through the edge x = 0 at t = 3/2.
    expect(intersectRayPolygon(ray([-3, 1, 1], [2, 0, 0]), SQUARE)).toEqual({ kind: 'hit', t: 1.5, point: [0, 1, 1], inPlane: true });
  });
  it('in-plane with P0 already inside: t = 0, the point is P0', () => {
    expect(intersectRayPolygon(ray([1, 1, 1], [1, 3, 0]), SQUARE)).toEqual({ kind: 'hit', t: 0, point: [1, 1, 1], inPlane: true });
  });
  it('in-plane with P0 on the boundary: t = 0', () => {
    expect(intersectRayPolygon(ray([0, 1, 1], [-1, 0, 0]), SQUARE)).toMatchObject({ kind: 'hit', t: 0, inPlane: true });
  });
  it('in-plane, missing the polygon: outside', () => {
    expect(intersectRayPolygon(ray([-3, 5, 1], [1, 0, 0]), SQUARE)).toMatchObject({ kind: 'miss', reason: 'outside' });
    expect(intersectRayPolygon(ray([-3, 1, 1], [-1, 0, 0]), SQUARE)).toMatchObject({ kind: 'miss', reason: 'outside' }); // pointing away
  });
  it('in-plane through a vertex, and along an edge’s line', () => {
    expect(intersectRayPolygon(ray([-1, -1, 1], [1, 1, 0]), SQUARE)).toMatchObject({ kind: 'hit', t: 1, point: [0, 0, 1], inPlane: true });
    expect(intersectRayPolygon(ray([-3, 0, 1], [1, 0, 0]), SQUARE)).toMatchObject({ kind: 'hit', t: 3, point: [0, 0, 1], inPlane: true });
    expect(intersectRayPolygon(ray([-2, 4, 1], [1, -1, 0]), SQUARE)).toMatchObject({ kind: 'hit', t: 2, point: [0, 2, 1], inPlane: true }); // grazes a corner
  });
  it('reportInPlane: an in-plane ray is reported as in-plane instead of intersected', () => {
    expect(intersectRayPolygon(ray([-3, 1, 1], [2, 0, 0]), SQUARE, { reportInPlane: true })).toMatchObject({ kind: 'miss', reason: 'in-plane' });
    expect(intersectRayPolygon(ray([1, 1, 1], [1, 0, 0]), SQUARE, { reportInPlane: true })).toMatchObject({ kind: 'miss', reason: 'in-plane' });
    // Rays not in the plane are unaffected by the option.
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), SQUARE, { reportInPlane: true })).toMatchObject({ kind: 'hit', t: 4 });
  });
  it('a 2D polygon lies in z = 0', () => {
    const tri2: Polygon<Vec> = [[0, 0], [4, 0], [0, 4]];
    expect(intersectRayPolygon(ray([1, 1, 5], [0, 0, -1]), tri2 as unknown as Vec3[])).toEqual({ kind: 'hit', t: 5, point: [1, 1, 0], inPlane: false });
  });
  it('a polygon far out with a huge normal (N • vertex overflows when unnormalized) is still hit', () => {
    // Vertices ~1e300 with edges 1e100: N = e0 × e1 ≈ 1e200 and N • p0 ≈ 1e500.
    const far: Vec3[] = [[1e300, 0, 0], [1e300, 1e100, 0], [1e300, 0, 1e100]];
    const r = intersectRayPolygon(ray([0, 1e99, 1e99], [1, 0, 0]), far);
    expectSane(r);
    expect(r).toMatchObject({ kind: 'hit', t: 1e300, point: [1e300, 1e99, 1e99] });
  });
});

describe('the three defects the exact-arithmetic audit found (minimal cases)', () => {
  it('far from the origin, a clear miss is not a hit: the unit triangle 1e12 away, the ray 1.41 outside it', () => {
    const tri: Vec3[] = [[1e12, 0, 0], [1e12 + 1, 0, 0], [1e12, 1, 0]];
    expect(intersectRayPolygon(ray([1000000000001.5, 1.5, 1], [0, 0, -1]), tri)).toMatchObject({ kind: 'miss', reason: 'outside' });
    // The same case at the origin (it always was a miss).
    expect(intersectRayPolygon(ray([1.5, 1.5, 1], [0, 0, -1]), [[0, 0, 0], [1, 0, 0], [0, 1, 0]])).toMatchObject({ kind: 'miss', reason: 'outside' });
    // …and a point inside it 1e12 away is still a hit.
    expect(intersectRayPolygon(ray([1000000000000.25, 0.25, 1], [0, 0, -1]), tri)).toMatchObject({ kind: 'hit', t: 1, point: [1000000000000.25, 0.25, 0] });
  });
  it('a sliver (aspect 7e-10, not degenerate) is hit by a ray through its centroid, at t ≈ 1', () => {
    const sliver: Vec3[] = [[1, 2, 3], [4, 6, 8], [2.500000004, 3.999999997, 5.5]];
    expect(polygonNormal(sliver).kind).toBe('ok');
    const r = intersectRayPolygon(ray([10, 0, 0], [-7.499999998666667, 3.999999999, 5.5]), sliver);
    expect(r).toMatchObject({ kind: 'hit', inPlane: false });
    expectClose((r as { t: number }).t, 1, 1, 1e-9, 't at the centroid');
  });
  it('a ray lying in the plane 1e-12 outside a triangle 1e-6 across is a miss; 1e-13 inside, a hit', () => {
    const small: Vec3[] = [[0, 0, 0], [1e-6, 0, 0], [0, 1e-6, 0]];
    expect(intersectRayPolygon(ray([10, -1e-12, 0], [-1, 0, 0]), small)).toMatchObject({ kind: 'miss', reason: 'outside' });
    const inside = intersectRayPolygon(ray([10, 1e-13, 0], [-1, 0, 0]), small);
    expect(inside).toMatchObject({ kind: 'hit', inPlane: true });
    expectClose((inside as { t: number }).t, 10 - (1e-6 - 1e-13), 10, 1e-15, 'enters through the hypotenuse');
  });
});

describe('misuse throws, naming the argument', () => {
  const good = ray([1, 1, 5], [0, 0, -1]);
  const call = (r: unknown, p: unknown) => () => intersectRayPolygon(r as Ray, p as Vec3[]);
  it('wrong tuple length', () => {
    expect(call(good, [[0, 0, 0], [4, 0], [0, 4, 0]])).toThrow(/intersectRayPolygon: polygon\[1\] must have 3 components/);
    expect(call(good, [[0, 0, 0, 0], [4, 0, 0, 0], [0, 4, 0, 0]])).toThrow(/intersectRayPolygon: polygon\[0\] must be a 2D or 3D point/);
    expect(call({ origin: [1, 1], direction: [0, 0, -1] }, TRI)).toThrow(/intersectRayPolygon: ray\.origin must have 3 components/);
  });
  it('NaN', () => {
    expect(call(good, [[0, 0, 0], [4, NaN, 0], [0, 4, 0]])).toThrow(/intersectRayPolygon: polygon\[1\]\[1\] must be a finite number, got NaN/);
  });
  it('±Infinity', () => {
    expect(call(good, [[0, 0, 0], [4, 0, 0], [0, 4, -Infinity]])).toThrow(/polygon\[2\]\[2\] must be a finite number, got -Infinity/);
    expect(call({ origin: [1, 1, 5], direction: [0, Infinity, -1] }, TRI)).toThrow(/ray\.direction\[1\] must be a finite number, got Infinity/);
  });
  it('not an array / empty', () => {
    expect(call(good, 'triangle')).toThrow(/intersectRayPolygon: polygon must be an array of vertices/);
    expect(call(good, [])).toThrow(/intersectRayPolygon: polygon has no vertices/);
  });
});

// ---------------------------------------------------------------------------------------------

/** The polygon's unit normal and the in-plane outward edge normals, computed independently. */
function frame(poly: readonly Vec3[]) {
  const n0 = crossV(subV(poly[1], poly[0]), subV(poly[2], poly[1]));
  const n = scaleV(n0, 1 / norm(n0));
  const edges = poly.map((p, i) => {
    const q = poly[(i + 1) % poly.length];
    const out = crossV(subV(q, p), n);
    return { p, out: scaleV(out, 1 / norm(out)) };
  });
  return { n, edges };
}

/** Signed distance of p from the polygon's region in its plane (≤ 0 inside), independent of the core. */
function outsideBy(p: Vec3, poly: readonly Vec3[]): number {
  return Math.max(...frame(poly).edges.map((e) => dotV(e.out, subV(p, e.p))));
}

const polyCaseOf = (polygons: fc.Arbitrary<Vec3[]>) => fc
  .record({ poly: polygons, origin: point(10), weights: fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }), dir: direction(), jitter: uniform(0, 2), aimed: fc.boolean() })
  .map(({ poly, origin, weights, dir, jitter, aimed }) => {
    // Aim at a point inside the polygon pushed out by up to `jitter` (so both hits and misses).
    const inside = convexCombination(poly, weights);
    const target = addV(inside, scaleV(dir, jitter / norm(dir)));
    const towards = subV(target, origin);
    const d = aimed && norm(towards) > 1e-3 ? scaleV(towards, norm(dir) / norm(towards)) : dir;
    return { poly, ray: ray(origin, d) };
  });
const polyCase = polyCaseOf(convexPolygon);
const triangleCase = polyCaseOf(convexPolygon.map((p) => p.slice(0, 3)));

const scaleOf = (r: Ray, poly: readonly Vec3[], t = 0) => norm(r.origin) + extent(poly) + Math.abs(t) * norm(r.direction);
const cosine = (r: Ray, poly: readonly Vec3[]) => Math.abs(dotV(frame(poly).n, r.direction)) / norm(r.direction);

describe('properties (seeded, 1,000 runs each)', () => {
  it('hits lie on the ray at t, on the polygon’s plane, and inside the polygon', () => {
    let hits = 0;
    fc.assert(
      fc.property(polyCase, ({ poly, ray: r }) => {
        const res = intersectRayPolygon(r, poly);
        if (res.kind !== 'hit') return;
        hits++;
        const scale = scaleOf(r, poly, res.t);
        expect(res.t).toBeGreaterThanOrEqual(0);
        expectNear(res.point, at(r, res.t), scale, 1e-15, 'the point is P0 + t v');
        const { n } = frame(poly);
        expectClose(dotV(n, subV(res.point, poly[0])), 0, scale, TOL, 'on the plane');
        check(outsideBy(res.point, poly) <= TOL * scale, `the point is outside the polygon by ${outsideBy(res.point, poly)}`);
        expect(pointInConvexPolygon(res.point, poly).kind).toBe('inside');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(250);
  });

  it('consistency with point-in-convex-polygon: ray–polygon = ray–plane + the containment test', () => {
    fc.assert(
      fc.property(polyCase, ({ poly, ray: r }) => {
        const n = polygonNormal(poly);
        if (n.kind !== 'ok') throw new Error('the generator makes proper polygons');
        const onPlane = intersectRayPlane(r, { normal: n.value, d: dotV(n.value, poly[0]) });
        const res = intersectRayPolygon(r, poly);
        if (onPlane.kind === 'hit') {
          const inside = pointInConvexPolygon(onPlane.point, poly).kind === 'inside';
          if (inside) {
            expect(res).toMatchObject({ kind: 'hit', inPlane: false });
            expectClose((res as { t: number }).t * norm(r.direction), onPlane.t * norm(r.direction), scaleOf(r, poly), TOL, 't');
          } else {
            expect(res).toMatchObject({ kind: 'miss', reason: 'outside' });
          }
        } else if (onPlane.reason === 'behind-origin' || onPlane.reason === 'parallel') {
          expect(res).toMatchObject({ kind: 'miss', reason: onPlane.reason });
        }
      }),
      RUNS,
    );
  });

  it('a ray aimed at a point inside the polygon hits it there; aimed past an edge, it misses (outside)', () => {
    fc.assert(
      fc.property(convexPolygon, point(10), fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }), fc.nat(7), uniform(0.01, 2), scaleFactor,
        (poly, origin, weights, edgeIndex, push, k) => {
          fc.pre(cosine(ray(origin, subV(poly[0], origin)), poly) > 1e-3);
          const inside = convexCombination(poly, weights);
          const toInside = ray(origin, scaleV(subV(inside, origin), k));
          fc.pre(cosine(toInside, poly) > 1e-3);
          const res = intersectRayPolygon(toInside, poly);
          expect(res.kind).toBe('hit');
          expectNear((res as { point: Vec3 }).point, inside, scaleOf(toInside, poly), TOL, 'the aimed-at point');
          expectClose((res as { t: number }).t, 1 / k, 1 / k, TOL, 't = 1/k');
          // A point just outside edge i (pushed along its outward normal from the edge's midpoint).
          const e = frame(poly).edges[edgeIndex % poly.length];
          const mid = scaleV(addV(e.p, poly[(edgeIndex % poly.length + 1) % poly.length]), 0.5);
          const outsidePoint = addV(mid, scaleV(e.out, push));
          const toOutside = ray(origin, subV(outsidePoint, origin));
          fc.pre(cosine(toOutside, poly) > 1e-3);
          expect(intersectRayPolygon(toOutside, poly)).toMatchObject({ kind: 'miss', reason: 'outside' });
        }),
      RUNS,
    );
  });

  it('in-plane rays: the result equals an independent 2D clip (Cyrus–Beck) of the ray against the edges', () => {
    fc.assert(
      fc.property(convexPolygon, uniform(-8, 8), uniform(-8, 8), uniform(-1, 1), uniform(-1, 1), (poly, a, b, da, db) => {
        fc.pre(Math.hypot(da, db) > 0.05);
        // Origin and direction in the polygon's plane, from two of its edges.
        const u = subV(poly[1], poly[0]);
        const w = subV(poly[2], poly[1]);
        const origin = addV(poly[0], addV(scaleV(u, a / norm(u)), scaleV(w, b / norm(w))));
        const dir = addV(scaleV(u, da / norm(u)), scaleV(w, db / norm(w)));
        const r = ray(origin, dir);
        const res = intersectRayPolygon(r, poly);
        // Independent clip: entry = max over edges the ray enters, exit = min over edges it leaves.
        let enter = -Infinity, exit = Infinity, parallelOutside = false;
        for (const e of frame(poly).edges) {
          const den = dotV(e.out, dir);
          const dist = dotV(e.out, subV(origin, e.p)); // > 0 outside this edge
          if (Math.abs(den) < 1e-12 * norm(dir)) { if (dist > 0) parallelOutside = true; continue; }
          const t = -dist / den;
          if (den < 0) enter = Math.max(enter, t); else exit = Math.min(exit, t);
        }
        const scale = scaleOf(r, poly);
        const slack = 1e-9 * scale / norm(dir);
        if (parallelOutside || enter > exit + slack || exit < -slack) {
          // Only a grazing touch may be reported as a hit.
          if (res.kind === 'hit') check(outsideBy(res.point, poly) <= 1e-9 * scale, 'a grazing in-plane hit must touch the polygon');
          else expect(res).toMatchObject({ kind: 'miss', reason: 'outside' });
          return;
        }
        if (Math.abs(enter - exit) <= slack) return; // grazing a corner: either answer is right
        expect(res).toMatchObject({ kind: 'hit', inPlane: true });
        expectClose((res as { t: number }).t, Math.max(enter, 0), 1 / norm(dir), 1e-9 * scale, 'in-plane t');
      }),
      RUNS,
    );
  });

  it('t is independent of |v|: scaling v by k > 0 divides t by k; by a power of two, exactly', () => {
    fc.assert(
      fc.property(polyCase, scaleFactor, powerOfTwo, ({ poly, ray: r }, k, p2) => {
        fc.pre(cosine(r, poly) > 1e-6);
        const a = intersectRayPolygon(r, poly);
        const c = intersectRayPolygon(ray(r.origin, scaleV(r.direction, p2)), poly);
        expect(c.kind).toBe(a.kind);
        if (a.kind === 'hit' && c.kind === 'hit') expect(c.t).toBe(a.t / p2);
        if (a.kind !== 'hit') return;
        // A generic k rounds the point differently; away from the boundary the kind is the same.
        const margin = -outsideBy(a.point, poly);
        fc.pre(margin > 1e-9 * scaleOf(r, poly, a.t));
        const b = intersectRayPolygon(ray(r.origin, scaleV(r.direction, k)), poly);
        expect(b.kind).toBe('hit');
        expectClose((b as { t: number }).t * k * norm(r.direction), a.t * norm(r.direction), scaleOf(r, poly, a.t), TOL, 't · k');
      }),
      RUNS,
    );
  });
});

/** A random unit vector (uniform on the sphere, from a Gaussian-free rejection of the cube). */
const unitVector = point(1).filter((v) => norm(v) > 0.1 && norm(v) <= 1).map((v) => scaleV(v, 1 / norm(v)));

describe('properties: translation invariance and slivers (seeded, 1,000 runs each)', () => {
  it('translating a polygon and a ray far away (1e3 … 1e12) never turns a clear miss into a hit, nor a clear hit into a miss', () => {
    let misses = 0;
    fc.assert(
      fc.property(polyCase, uniform(3, 12), unitVector, ({ poly, ray: r }, e, dir) => {
        const { n } = frame(poly);
        fc.pre(cosine(r, poly) > 0.1);
        const tPlane = dotV(n, subV(poly[0], r.origin)) / dotV(n, r.direction);
        fc.pre(tPlane > 0);
        // "Clear": the plane point is at least 1% of the polygon's size away from its boundary
        // (the translation itself rounds every coordinate by up to ulp(1e12) / 2 ≈ 6e-5).
        const size = Math.max(...poly.map((p) => norm(subV(p, poly[0]))));
        const margin = outsideBy(at(r, tPlane), poly);
        fc.pre(Math.abs(margin) > 0.01 * size);
        const shift = scaleV(dir, 10 ** e);
        const far = intersectRayPolygon(ray(addV(r.origin, shift), r.direction), poly.map((p) => addV(p, shift)));
        if (margin > 0) {
          misses++;
          expect(far).toMatchObject({ kind: 'miss', reason: 'outside' });
        } else expect(far).toMatchObject({ kind: 'hit', inPlane: false });
      }),
      RUNS,
    );
    expect(misses).toBeGreaterThan(100);
  });

  it('a ray aimed at the centroid of a thin but non-degenerate triangle (aspect 1e-10 … 1e-4) hits it there', () => {
    fc.assert(
      fc.property(point(5), unitVector, unitVector, uniform(1, 10), uniform(-10, -4), uniform(0.05, 0.95), point(10),
        (a, along, side, length, logAspect, foot, origin) => {
          // Base a → b of the given length; apex c above the foot point, at height aspect · length.
          const across = crossV(along, side);
          fc.pre(norm(across) > 0.1);
          const up = scaleV(crossV(across, along), 1 / norm(crossV(across, along))); // ⟂ along, in the plane
          const b = addV(a, scaleV(along, length));
          const c = addV(addV(a, scaleV(along, foot * length)), scaleV(up, 10 ** logAspect * length));
          const tri: Vec3[] = [a, b, c];
          const centre = scaleV(addV(addV(a, b), c), 1 / 3);
          const r = ray(origin, subV(centre, origin));
          fc.pre(norm(r.direction) > 1 && cosine(r, tri) > 0.05);
          const res = intersectRayPolygon(r, tri);
          if (res.kind !== 'hit') throw new Error(`aspect 1e${logAspect.toFixed(2)}: ${res.reason} (${res.message})`);
          expectNear(res.point, centre, norm(r.direction), 1e-9, 'the centroid');
        }),
      RUNS,
    );
  });
});

describe('differential: three.js Ray.intersectTriangle (backfaceCulling false) on triangles', () => {
  it('agrees with intersectRayPolygon on random ordinary inputs (away from edges and from parallel)', () => {
    const threeRay = new THREE.Ray();
    const [a, b, c] = [new THREE.Vector3(), new THREE.Vector3(), new THREE.Vector3()];
    const target = new THREE.Vector3();
    let hits = 0;
    fc.assert(
      fc.property(triangleCase, ({ poly: tri, ray: r }) => {
        fc.pre(cosine(r, tri) > 1e-6);
        // Skip rays that pass within 1e-9 of an edge: there either answer is right.
        const { n } = frame(tri);
        const tPlane = dotV(n, subV(tri[0], r.origin)) / dotV(n, r.direction);
        fc.pre(Math.abs(outsideBy(at(r, tPlane), tri)) > 1e-9 * scaleOf(r, tri, tPlane));
        threeRay.origin.set(...r.origin);
        threeRay.direction.set(...r.direction);
        a.set(...tri[0]); b.set(...tri[1]); c.set(...tri[2]);
        const theirs = threeRay.intersectTriangle(a, b, c, false, target);
        const ours = intersectRayPolygon(r, tri);
        if (theirs === null) {
          expect(ours.kind).toBe('miss');
          return;
        }
        if (ours.kind !== 'hit') throw new Error(`three hits at ${theirs.toArray()}, we report ${ours.reason}`);
        hits++;
        expectNear(ours.point, theirs.toArray(), scaleOf(r, tri, ours.t) / cosine(r, tri), 1e-12, 'point vs three');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(100);
  });
});

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('every result is a miss/degenerate with a reason or a hit with finite t and point — never NaN', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, fc.array(extremeVec3, { minLength: 3, maxLength: 5 }), fc.boolean(), (o, v, poly, reportInPlane) => {
        expectSane(intersectRayPolygon(ray(o, v), poly, { reportInPlane }));
      }),
      RUNS,
    );
  });
  it('…also for in-plane rays of extreme polygons (origin and direction built from the vertices)', () => {
    fc.assert(
      fc.property(fc.array(extremeVec3, { minLength: 3, maxLength: 4 }), uniform(-2, 2), uniform(-2, 2), (poly, a, b) => {
        const o = addV(poly[0], scaleV(subV(poly[1], poly[0]), a));
        const v = addV(scaleV(subV(poly[1], poly[0]), b), subV(poly[2], poly[0]));
        fc.pre([...o, ...v].every(Number.isFinite)); // differences of ±1e300 may overflow
        expectSane(intersectRayPolygon(ray(o, v), poly));
      }),
      RUNS,
    );
  });
});
