// The batch intersections (src/core/batch): every ray's t equals the per-call function's t —
// the same double (Object.is) — or both miss (Infinity / kind 'miss'), on random and hard inputs:
// far spheres, grazing rays, origins inside and on the surface, rays at polygon edges and
// vertices and in the polygon's plane, rays through polyhedron edges and vertices. Plus the
// shapes' checks (once per call, naming the function and the argument).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createRayBatch, intersectRayEllipsoid, intersectRayPlane, intersectRayPolygon, intersectRayPolyhedron, intersectRaySphere,
  intersectRaysEllipsoid, intersectRaysPlane, intersectRaysPolygon, intersectRaysPolyhedron, intersectRaysSphere, rayBatchOf,
  type Ray, type Vec3,
} from '../../../src/core';
import {
  CUBE, addV, centroid, convexCombination, convexPolygon, convexPolyhedron, direction, norm, point, scaleV, subV, uniform,
} from '../intersections/support/arbitraries';

/** Fewer runs than the single-ray suites: every run is a batch of up to 24 rays. */
const RUNS = { seed: 0x0ba7c4, numRuns: 300 } as const;

type PerCall = (ray: Ray) => { kind: string; t?: number };

/** Expects the batch's t of every ray to be the per-call t (Object.is), or Infinity for its miss. */
function expectSameAsPerCall(rays: readonly Ray[], batch: (b: ReturnType<typeof rayBatchOf>, tOut: Float64Array) => number, perCall: PerCall): number {
  const b = rayBatchOf(rays);
  const tOut = new Float64Array(rays.length).fill(NaN);
  const hits = batch(b, tOut);
  let expectedHits = 0;
  rays.forEach((r, i) => {
    const res = perCall(r);
    const want = res.kind === 'hit' ? res.t! : Infinity;
    if (res.kind === 'hit') expectedHits++;
    if (!Object.is(tOut[i], want)) {
      expect.fail(`ray ${i} ${JSON.stringify(r)}: batch t = ${tOut[i]}, per-call ${res.kind === 'hit' ? `t = ${want}` : JSON.stringify(res)}`);
    }
  });
  expect(hits).toBe(expectedHits);
  return hits;
}

const rayTo = (origin: Vec3, target: Vec3, k = 1): Ray => ({ origin, direction: scaleV(subV(target, origin), k) });
const randomRay = fc.record({ origin: point(10), direction: direction() });

/** A unit vector ⟂ v (any one). */
function perpendicular(v: Vec3): Vec3 {
  const w: Vec3 = Math.abs(v[0]) < 0.9 ? [0, -v[2], v[1]] : [-v[2], 0, v[0]];
  return scaleV(w, 1 / norm(w));
}

describe('intersectRaysSphere = intersectRaySphere, ray by ray', () => {
  const sphere = fc.record({ center: point(5), radius: uniform(0.1, 3) });
  // Rays from outside aimed near the centre, grazing (line at distance r(1 ± 1e-9)), from inside, from the surface.
  const hardRay = (s: { center: Vec3; radius: number }) => fc.oneof(
    randomRay,
    fc.tuple(point(10), point(1)).map(([o, j]) => rayTo(o, addV(s.center, scaleV(j, s.radius)))),
    fc.tuple(point(10), uniform(-1e-9, 1e-9)).map(([o, e]) => {
      const to = subV(s.center, o);
      const side = perpendicular(scaleV(to, 1 / norm(to)));
      return rayTo(o, addV(s.center, scaleV(side, s.radius * (1 + e))));
    }),
    fc.tuple(point(0.5), direction()).map(([j, d]) => ({ origin: addV(s.center, scaleV(j, s.radius)), direction: d })),
    fc.tuple(point(1), direction()).filter(([j]) => norm(j) > 0.1).map(([j, d]) => ({ origin: addV(s.center, scaleV(j, s.radius / norm(j))), direction: d })),
  );
  it('random and hard rays (aimed, grazing, inside, on the surface)', () => {
    let hits = 0;
    fc.assert(fc.property(sphere.chain((s) => fc.tuple(fc.constant(s), fc.array(hardRay(s), { minLength: 1, maxLength: 24 }))), ([s, rays]) => {
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysSphere(b, s, t), (r) => intersectRaySphere(r, s));
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
  it('far spheres: a unit sphere 1e7 … 1e12 away, rays aimed near it', () => {
    let hits = 0;
    fc.assert(fc.property(uniform(7, 12), point(1).filter((v) => norm(v) > 0.1), fc.array(point(1.2), { minLength: 1, maxLength: 24 }), (e, dir, aims) => {
      const center = scaleV(dir, 10 ** e / norm(dir));
      const rays = aims.map((a) => rayTo([0, 0, 0], addV(center, a)));
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysSphere(b, { center, radius: 1 }, t), (r) => intersectRaySphere(r, { center, radius: 1 }));
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
});

describe('intersectRaysEllipsoid = intersectRayEllipsoid, ray by ray', () => {
  const ellipsoid = fc.record({ center: point(5), radii: fc.tuple(uniform(0.1, 3), uniform(0.1, 3), uniform(0.1, 3)) });
  it('random rays, rays aimed inside, from inside, and grazing in the scaled space', () => {
    let hits = 0;
    fc.assert(fc.property(ellipsoid, fc.array(fc.tuple(randomRay, point(1.01), fc.nat(2)), { minLength: 1, maxLength: 24 }), (el, cases) => {
      const rays = cases.map(([r, j, kind]): Ray => {
        const inside = addV(el.center, [j[0] * el.radii[0], j[1] * el.radii[1], j[2] * el.radii[2]]);
        if (kind === 0) return r;
        if (kind === 1) return rayTo(r.origin, inside);
        return { origin: inside, direction: r.direction };
      });
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysEllipsoid(b, el, t), (r) => intersectRayEllipsoid(r, el));
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
});

describe('intersectRaysPlane = intersectRayPlane, ray by ray', () => {
  const plane = fc.record({ normal: direction(), d: uniform(-10, 10) });
  it('random rays, nearly parallel ones, and origins on the plane', () => {
    let hits = 0;
    fc.assert(fc.property(plane, fc.array(fc.tuple(randomRay, uniform(-1e-11, 1e-11), fc.nat(2)), { minLength: 1, maxLength: 24 }), (p, cases) => {
      const n = p.normal;
      const rays = cases.map(([r, tilt, kind]): Ray => {
        if (kind === 0) return r;
        // Remove v's component along N, then tilt by a hair: parallel within or just beyond the tolerance.
        const along = (r.direction[0] * n[0] + r.direction[1] * n[1] + r.direction[2] * n[2]) / (norm(n) ** 2);
        const flat = addV(subV(r.direction, scaleV(n, along)), scaleV(n, tilt * norm(r.direction) / norm(n)));
        if (kind === 1) return { origin: r.origin, direction: flat };
        // The origin moved onto the plane.
        const off = (r.origin[0] * n[0] + r.origin[1] * n[1] + r.origin[2] * n[2] - p.d) / (norm(n) ** 2);
        return { origin: subV(r.origin, scaleV(n, off)), direction: r.direction };
      });
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysPlane(b, p, t), (r) => intersectRayPlane(r, p));
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
});

describe('intersectRaysPolygon = intersectRayPolygon, ray by ray', () => {
  it('rays aimed inside, at edge points and at vertices, rays in the plane, random rays', () => {
    let hits = 0;
    const cases = fc.array(fc.tuple(point(10), fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }), fc.nat(7), uniform(0, 1), fc.nat(4), direction()), { minLength: 1, maxLength: 24 });
    fc.assert(fc.property(convexPolygon, cases, (poly, list) => {
      const rays = list.map(([o, w, i, f, kind, d]): Ray => {
        const a = poly[i % poly.length], b = poly[(i + 1) % poly.length];
        if (kind === 0) return rayTo(o, convexCombination(poly, w));
        if (kind === 1) return rayTo(o, addV(a, scaleV(subV(b, a), f))); // an edge point (rounded)
        if (kind === 2) return rayTo(o, a); // a vertex
        if (kind === 3) return { origin: addV(a, scaleV(subV(b, a), 3 * f - 1)), direction: subV(poly[(i + 2) % poly.length], a) }; // in the plane
        return { origin: o, direction: d };
      });
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysPolygon(b, poly, t), (r) => intersectRayPolygon(r, poly));
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
  it('a 2D polygon (z = 0) and a degenerate polygon', () => {
    const rays: Ray[] = [{ origin: [1, 1, 5], direction: [0, 0, -1] }, { origin: [5, 5, 5], direction: [0, 0, -1] }];
    const tri2 = [[0, 0], [4, 0], [0, 4]] as unknown as Vec3[];
    expect(expectSameAsPerCall(rays, (b, t) => intersectRaysPolygon(b, tri2, t), (r) => intersectRayPolygon(r, tri2))).toBe(1);
    const line: Vec3[] = [[0, 0, 0], [1, 1, 0], [2, 2, 0]];
    expect(expectSameAsPerCall(rays, (b, t) => intersectRaysPolygon(b, line, t), (r) => intersectRayPolygon(r, line))).toBe(0);
  });
});

describe('intersectRaysPolyhedron = intersectRayPolyhedron, ray by ray (and the face hit)', () => {
  it('rays aimed inside, at vertices and edge points, from inside, random rays', () => {
    let hits = 0;
    const cases = fc.array(fc.tuple(point(10), fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }), fc.nat(11), uniform(0, 1), fc.nat(4), direction()), { minLength: 1, maxLength: 24 });
    fc.assert(fc.property(convexPolyhedron, cases, (poly, list) => {
      const vs = poly.vertices;
      const rays = list.map(([o, w, i, f, kind, d]): Ray => {
        const a = vs[i % vs.length], b = vs[(i + 1) % vs.length];
        if (kind === 0) return rayTo(o, convexCombination(vs, w));
        if (kind === 1) return rayTo(o, a);
        if (kind === 2) return rayTo(o, addV(a, scaleV(subV(b, a), f)));
        if (kind === 3) return { origin: convexCombination(vs, w), direction: d };
        return { origin: o, direction: d };
      });
      const faces = new Int32Array(rays.length);
      hits += expectSameAsPerCall(rays, (b, t) => intersectRaysPolyhedron(b, poly, t, faces), (r) => intersectRayPolyhedron(r, poly));
      rays.forEach((r, i) => {
        const res = intersectRayPolyhedron(r, poly);
        expect(faces[i]).toBe(res.kind === 'hit' ? res.face : -1);
      });
    }), RUNS);
    expect(hits).toBeGreaterThan(300);
  });
  it('axis-aligned rays through the cube’s faces, edges and vertices (exact arithmetic), and from its centre', () => {
    const rays: Ray[] = [
      { origin: [-1, 0.5, 0.5], direction: [2, 0, 0] }, { origin: [-1, -1, 0.5], direction: [1, 1, 0] },
      { origin: [-1, 1, 0.5], direction: [1, -1, 0] }, { origin: [-1, -1, -1], direction: [1, 1, 1] },
      { origin: [-1, 0.5, 1], direction: [1, 0, 0] }, { origin: centroid(CUBE.vertices), direction: [0, 0, 1] },
      { origin: [3, 0.5, 0.5], direction: [1, 0, 0] }, { origin: [-1, 2, 0.5], direction: [1, 0, 0] },
    ];
    expect(expectSameAsPerCall(rays, (b, t) => intersectRaysPolyhedron(b, CUBE, t), (r) => intersectRayPolyhedron(r, CUBE))).toBe(6);
  });
});

describe('the batch checks its arguments once, naming the function and the argument', () => {
  const rays = createRayBatch(2);
  const t = new Float64Array(2);
  it('the batch and tOut', () => {
    expect(() => intersectRaysSphere(null as never, { center: [0, 0, 0], radius: 1 }, t)).toThrow(/intersectRaysSphere: rays must be a RayBatch/);
    expect(() => intersectRaysSphere({ count: 3, origins: new Float64Array(6), directions: new Float64Array(9) }, { center: [0, 0, 0], radius: 1 }, new Float64Array(3)))
      .toThrow(/intersectRaysSphere: rays\.origins must be a Float64Array of at least 3 · count = 9/);
    expect(() => intersectRaysPlane({ count: 1.5, origins: new Float64Array(6), directions: new Float64Array(6) }, { normal: [0, 0, 1], d: 0 }, t))
      .toThrow(/intersectRaysPlane: rays\.count must be an integer/);
    expect(() => intersectRaysPolygon(rays, [[0, 0, 0], [1, 0, 0], [0, 1, 0]], new Float64Array(1))).toThrow(/intersectRaysPolygon: tOut must be a Float64Array of at least count = 2/);
    expect(() => intersectRaysPolyhedron(rays, CUBE, t, new Int32Array(1))).toThrow(/intersectRaysPolyhedron: faceOut must be an Int32Array/);
    expect(() => createRayBatch(-1)).toThrow(/createRayBatch: count must be an integer ≥ 0/);
    expect(() => rayBatchOf([{ origin: [0, 0, 0], direction: [1, NaN, 0] }])).toThrow(/rayBatchOf: rays\[0\]\.direction\[1\] must be a finite number/);
  });
  it('the shape, with the per-call checks under the batch function’s name', () => {
    expect(() => intersectRaysSphere(rays, { center: [0, 0, 0], radius: -1 }, t)).toThrow(/intersectRaysSphere: sphere\.radius must be ≥ 0/);
    expect(() => intersectRaysEllipsoid(rays, { center: [0, NaN, 0], radii: [1, 1, 1] }, t)).toThrow(/intersectRaysEllipsoid: ellipsoid\.center\[1\] must be a finite number/);
    expect(() => intersectRaysPlane(rays, { normal: [0, 0], d: 1 } as never, t)).toThrow(/intersectRaysPlane: plane\.normal must have 3 components/);
    expect(() => intersectRaysPolygon(rays, [[0, 0, 0], [1, Infinity, 0], [0, 1, 0]], t)).toThrow(/intersectRaysPolygon: polygon\[1\]\[1\] must be a finite number/);
    expect(() => intersectRaysPolyhedron(rays, { vertices: CUBE.vertices, faces: [[0, 1, 9]] }, t)).toThrow(/intersectRaysPolyhedron: polyhedron\.faces\[0\]\[2\] = 9 is not a vertex index/);
  });
  it('rays with a non-finite component miss (the batch does not check each ray); zero directions miss', () => {
    const b = createRayBatch(3);
    b.origins.set([0.25, 0.25, -5, 0.25, 0.25, -5, 0.25, 0.25, -5]);
    b.directions.set([0, NaN, 1, 0, 0, 0, 0, 0, 1]);
    const tt = new Float64Array(3);
    for (const run of [
      () => intersectRaysSphere(b, { center: [0, 0, 0], radius: 1 }, tt),
      () => intersectRaysEllipsoid(b, { center: [0, 0, 0], radii: [1, 2, 1] }, tt),
      () => intersectRaysPlane(b, { normal: [0, 0, 1], d: 0 }, tt),
      () => intersectRaysPolygon(b, [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], tt),
      () => intersectRaysPolyhedron(b, CUBE, tt),
    ]) {
      tt.fill(NaN);
      expect(run()).toBe(1);
      expect([tt[0], tt[1]]).toEqual([Infinity, Infinity]);
      expect(tt[2]).toBeGreaterThan(0);
    }
  });
});
