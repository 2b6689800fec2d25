// Ray–convex polyhedron (SPEC topic 24). Every branch by name, misuse, and properties: the result
// equals the notes' brute force (every face plane with intersectRayPlane, keep the points inside
// by pointInConvexPolyhedron, the smallest t ≥ 0) on random convex polyhedra; hits lie on the
// ray and on the surface; |v| independence; extreme inputs.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  faceOutwardNormal, intersectRayPlane, intersectRayPolyhedron, intersectRaysPolyhedron, planeFromPointNormal, pointInConvexPolyhedron,
  rayBatchOf, type Polyhedron, type Ray, type Vec3,
} from '../../../src/core';
import {
  CUBE, OCTAHEDRON, RUNS, SHAPES, TETRAHEDRON, TOL, addV, affine, at, centroid, check, convexCombination,
  convexPolyhedron, det9, direction, dotV, expectClose, expectNear, expectSane, extent, extremeNumber, extremeVec3,
  norm, point, powerOfTwo, scaleFactor, scaleV, subV, uniform,
} from './support/arbitraries';

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });

function hitOf(r: ReturnType<typeof intersectRayPolyhedron>) {
  if (r.kind !== 'hit') throw new Error(`expected a hit, got ${r.reason}: ${r.message}`);
  return r;
}

describe('intersectRayPolyhedron: every branch', () => {
  it('hit from outside: the entry point, the face, inside: false, the interval', () => {
    const r = hitOf(intersectRayPolyhedron(ray([-1, 0.5, 0.5], [2, 0, 0]), CUBE));
    expect(r).toMatchObject({ t: 0.5, point: [0, 0.5, 0.5], face: 4, inside: false, interval: [0.5, 1] });
    // Front faces (N • v < 0) are the candidates for the first hit.
    expect(r.faces.filter((f) => f.front).map((f) => f.face)).toEqual([4]);
    expect(r.faces.find((f) => f.face === 5)).toMatchObject({ front: false, t: 1 });
    expect(r.faces.find((f) => f.face === 0)).toEqual({ face: 0, front: false }); // parallel: no t
  });
  it('outside: the ray passes the polyhedron by (a parallel face is missed)', () => {
    expect(intersectRayPolyhedron(ray([-1, 2, 0.5], [1, 0, 0]), CUBE)).toMatchObject({ kind: 'miss', reason: 'outside' });
  });
  it('outside: the entry comes after the exit (no face is parallel)', () => {
    const r = intersectRayPolyhedron(ray([-1, 2, 0.5], [1, 0.1, 0.05]), CUBE);
    expect(r).toMatchObject({ kind: 'miss', reason: 'outside' });
    expect((r as { faces: readonly unknown[] }).faces).toHaveLength(6);
  });
  it('behind-origin: the polyhedron is behind P0', () => {
    expect(intersectRayPolyhedron(ray([3, 0.5, 0.5], [1, 0, 0]), CUBE)).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
  });
  it('inside start: the exit point, inside: true', () => {
    expect(intersectRayPolyhedron(ray([0.5, 0.5, 0.5], [0, 0, 2]), CUBE)).toMatchObject({ kind: 'hit', t: 0.25, point: [0.5, 0.5, 1], face: 1, inside: true, interval: [-0.25, 0.25] });
  });
  it('on the boundary going in: t = 0; going out: t = 0 (the exit), never −0', () => {
    const inward = hitOf(intersectRayPolyhedron(ray([0, 0.5, 0.5], [1, 0, 0]), CUBE));
    expect(Object.is(inward.t, 0)).toBe(true);
    expect(inward.inside).toBe(false);
    const outward = hitOf(intersectRayPolyhedron(ray([1, 0.5, 0.5], [1, 0, 0]), CUBE));
    expect(Object.is(outward.t, 0)).toBe(true);
    expect(outward.point).toEqual([1, 0.5, 0.5]);
  });
  it('a ray through an edge enters there', () => {
    expect(intersectRayPolyhedron(ray([-1, -1, 0.5], [1, 1, 0]), CUBE)).toMatchObject({ kind: 'hit', t: 1, point: [0, 0, 0.5], inside: false, interval: [1, 2] });
  });
  it('a ray grazing an edge touches it: a hit with an empty-length interval', () => {
    expect(intersectRayPolyhedron(ray([-1, 1, 0.5], [1, -1, 0]), CUBE)).toMatchObject({ kind: 'hit', t: 1, point: [0, 0, 0.5], interval: [1, 1] });
  });
  it('a ray through a vertex enters there; one grazing a vertex touches it', () => {
    // v̂ = <1, 1, 1> / sqrt(3) is rounded, so t and the point are right to an ulp or so.
    const through = hitOf(intersectRayPolyhedron(ray([-1, -1, -1], [1, 1, 1]), CUBE));
    expect(through.t).toBeCloseTo(1, 15);
    expect(through.interval[1]).toBeCloseTo(2, 15);
    expectNear(through.point, [0, 0, 0], 1, 1e-15);
    const grazing = hitOf(intersectRayPolyhedron(ray([-1, 1, 1], [1, -1, -1]), CUBE));
    expect(grazing.t).toBeCloseTo(1, 15);
    expect(grazing.interval[1] - grazing.interval[0]).toBeCloseTo(0, 15);
    expectNear(grazing.point, [0, 0, 0], 1, 1e-15);
    expect(intersectRayPolyhedron(ray([5, 0, 0], [-1, 0, 0]), OCTAHEDRON)).toMatchObject({ kind: 'hit', t: 4, point: [1, 0, 0] });
  });
  it('a ray sliding along a face (in its plane) hits where it reaches the polyhedron', () => {
    expect(intersectRayPolyhedron(ray([-1, 0.5, 1], [1, 0, 0]), CUBE)).toMatchObject({ kind: 'hit', t: 1, point: [0, 0.5, 1] });
  });
  it('the tetrahedron: through the slanted face from outside', () => {
    const r = hitOf(intersectRayPolyhedron(ray([1, 1, 1], [-1, -1, -1]), TETRAHEDRON));
    expect(r.t).toBeCloseTo(2 / 3, 14);
    expect(r.face).toBe(3);
  });
  it('degenerate face: collinear vertices', () => {
    const bad: Polyhedron = { vertices: [...CUBE.vertices, [2, 0, 0]], faces: [...CUBE.faces.slice(0, 5), [0, 1, 8]] };
    expect(intersectRayPolyhedron(ray([-1, 0.5, 0.5], [1, 0, 0]), bad)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('degenerate face: fewer than 3 vertices', () => {
    const bad: Polyhedron = { vertices: CUBE.vertices, faces: [...CUBE.faces.slice(0, 5), [0, 1]] };
    expect(intersectRayPolyhedron(ray([-1, 0.5, 0.5], [1, 0, 0]), bad)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('fewer than 4 faces: degenerate (not a closed polyhedron)', () => {
    const open: Polyhedron = { vertices: TETRAHEDRON.vertices, faces: TETRAHEDRON.faces.slice(0, 3) };
    expect(intersectRayPolyhedron(ray([0.1, 0.1, 5], [0, 0, -1]), open)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('zero direction: degenerate', () => {
    expect(intersectRayPolyhedron(ray([0.5, 0.5, 0.5], [0, 0, 0]), CUBE)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
});

describe('misuse throws, naming the argument', () => {
  const good = ray([-1, 0.5, 0.5], [1, 0, 0]);
  const call = (r: unknown, p: unknown) => () => intersectRayPolyhedron(r as Ray, p as Polyhedron);
  it('wrong tuple length', () => {
    expect(call(good, { vertices: [[0, 0], ...CUBE.vertices.slice(1)], faces: CUBE.faces })).toThrow(/intersectRayPolyhedron: polyhedron\.vertices\[0\] must have 3 components/);
    expect(call({ origin: [0, 0, 0], direction: [1, 0] }, CUBE)).toThrow(/intersectRayPolyhedron: ray\.direction must have 3 components/);
  });
  it('NaN', () => {
    expect(call(good, { vertices: [[0, 0, 0], [1, NaN, 0], ...CUBE.vertices.slice(2)], faces: CUBE.faces })).toThrow(/polyhedron\.vertices\[1\]\[1\] must be a finite number, got NaN/);
  });
  it('±Infinity', () => {
    expect(call({ origin: [-Infinity, 0, 0], direction: [1, 0, 0] }, CUBE)).toThrow(/intersectRayPolyhedron: ray\.origin\[0\] must be a finite number, got -Infinity/);
    expect(call(good, { vertices: [...CUBE.vertices.slice(0, 7), [1, 1, Infinity]], faces: CUBE.faces })).toThrow(/polyhedron\.vertices\[7\]\[2\] must be a finite number, got Infinity/);
  });
  it('a face index that is not a vertex', () => {
    expect(call(good, { vertices: CUBE.vertices, faces: [...CUBE.faces.slice(0, 5), [1, 3, 8, 5]] })).toThrow(/polyhedron\.faces\[5\]\[2\] = 8 is not a vertex index/);
    expect(call(good, { vertices: CUBE.vertices, faces: [[0.5, 1, 2], ...CUBE.faces.slice(1)] })).toThrow(/polyhedron\.faces\[0\]\[0\] = 0\.5 is not a vertex index/);
  });
  it('not a polyhedron', () => {
    expect(call(good, { vertices: CUBE.vertices })).toThrow(/intersectRayPolyhedron: polyhedron must be \{ vertices, faces \}/);
    expect(call(good, null)).toThrow(/intersectRayPolyhedron: polyhedron must be/);
  });
});

// ---------------------------------------------------------------------------------------------

/** The notes' brute force: every face plane, keep the points inside, the smallest t ≥ 0. */
function bruteForce(r: Ray, poly: Polyhedron): number | null {
  let best: number | null = null;
  for (const face of poly.faces) {
    const pts = face.map((i) => poly.vertices[i]);
    const n = faceOutwardNormal(pts);
    if (n.kind !== 'ok') throw new Error('the generator makes proper faces');
    const plane = planeFromPointNormal(pts[0], n.value);
    if (plane.kind !== 'ok') throw new Error('a proper face has a plane');
    const h = intersectRayPlane(r, plane.value);
    if (h.kind !== 'hit') continue;
    if (pointInConvexPolyhedron(h.point, poly).kind !== 'inside') continue;
    if (best === null || h.t < best) best = h.t;
  }
  return best;
}

/** Outward unit normals and a vertex of every face, computed independently of the core. */
function facesOf(poly: Polyhedron): { n: Vec3; p: Vec3 }[] {
  return poly.faces.map((f) => {
    const [a, b, c] = f.map((i) => poly.vertices[i]);
    const n0: Vec3 = [
      (b[1] - a[1]) * (c[2] - b[2]) - (b[2] - a[2]) * (c[1] - b[1]),
      (b[2] - a[2]) * (c[0] - b[0]) - (b[0] - a[0]) * (c[2] - b[2]),
      (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]),
    ];
    return { n: scaleV(n0, 1 / norm(n0)), p: a };
  });
}

/** max over faces of the signed distance (≤ 0 inside, 0 on the surface). */
const outsideBy = (p: Vec3, poly: Polyhedron) => Math.max(...facesOf(poly).map((f) => dotV(f.n, subV(p, f.p))));

/** A random convex polyhedron and a ray: aimed at it, random, or starting inside. */
const polyhedronCase = fc
  .record({
    poly: convexPolyhedron, origin: point(10), dir: direction(), jitter: uniform(0, 1.5),
    weights: fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }), mode: fc.constantFrom('aimed', 'aimed', 'random', 'inside'),
  })
  .map(({ poly, origin, dir, jitter, weights, mode }) => {
    const inner = convexCombination(poly.vertices, weights);
    if (mode === 'inside') return { poly, ray: ray(inner, dir) };
    if (mode === 'random') return { poly, ray: ray(origin, dir) };
    const target = addV(inner, scaleV(dir, jitter / norm(dir)));
    const towards = subV(target, origin);
    return { poly, ray: ray(origin, norm(towards) > 1e-3 ? scaleV(towards, norm(dir) / norm(towards)) : dir) };
  });

const scaleOf = (r: Ray, poly: Polyhedron, t = 0) => norm(r.origin) + extent(poly.vertices) + Math.abs(t) * norm(r.direction);

describe('properties (seeded, 1,000 runs each)', () => {
  it('the generator makes convex polyhedra with outward faces', () => {
    fc.assert(
      fc.property(convexPolyhedron, (poly) => {
        const c = centroid(poly.vertices);
        for (const f of facesOf(poly)) expect(dotV(f.n, subV(c, f.p))).toBeLessThan(0);
      }),
      RUNS,
    );
    expect(det9([1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(1);
    expect(affine([1, 2, 3], [1, 0, 0, 0, 1, 0, 0, 0, 1], [1, 1, 1])).toEqual([2, 3, 4]);
    expect(SHAPES).toHaveLength(3);
  });

  it('equals the notes’ brute force (face planes + point-in-polyhedron, smallest t ≥ 0) on random convex polyhedra', () => {
    let hits = 0, grazing = 0;
    fc.assert(
      fc.property(polyhedronCase, ({ poly, ray: r }) => {
        const ours = intersectRayPolyhedron(r, poly);
        const brute = bruteForce(r, poly);
        const lv = norm(r.direction);
        const scale = scaleOf(r, poly);
        if (brute === null) {
          if (ours.kind === 'hit') {
            // Only a ray that grazes the surface may be reported as touching where the brute
            // force's tolerance happened to reject every candidate.
            grazing++;
            check((ours.interval[1] - ours.interval[0]) * lv <= 1e-9 * scale, `ours hits at t = ${ours.t}, the brute force misses`);
          }
          return;
        }
        if (ours.kind !== 'hit') throw new Error(`the brute force hits at t = ${brute}, ours reports ${ours.reason}`);
        hits++;
        expectClose(ours.t * lv, brute * lv, scaleOf(r, poly, brute), 1e-10, 't vs brute force');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(500);
    expect(grazing).toBeLessThan(5);
  });

  it('hits lie on the ray at t and on the surface (inside, and on some face plane)', () => {
    fc.assert(
      fc.property(polyhedronCase, ({ poly, ray: r }) => {
        const res = intersectRayPolyhedron(r, poly);
        if (res.kind !== 'hit') return;
        const scale = scaleOf(r, poly, res.t);
        expect(res.t).toBeGreaterThanOrEqual(0);
        expectNear(res.point, at(r, res.t), scale, 1e-15, 'the point is P0 + t v');
        expectClose(outsideBy(res.point, poly), 0, scale, TOL, 'on the surface');
        const f = facesOf(poly)[res.face];
        expectClose(dotV(f.n, subV(res.point, f.p)), 0, scale, TOL, 'on the reported face’s plane');
        expect(pointInConvexPolyhedron(res.point, poly).kind).toBe('inside');
        const [enter, exit] = res.interval;
        expect(enter).toBeLessThanOrEqual(exit);
        expect(res.inside).toBe(enter < 0);
        if ((exit - enter) * norm(r.direction) > 1e-6 * scale) {
          check(outsideBy(at(r, (enter + exit) / 2), poly) < 0, 'the middle of the interval is inside');
        }
      }),
      RUNS,
    );
  });

  it('t is independent of |v|: scaling v by k > 0 divides t by k; by a power of two, exactly', () => {
    fc.assert(
      fc.property(polyhedronCase, scaleFactor, powerOfTwo, ({ poly, ray: r }, k, p2) => {
        const a = intersectRayPolyhedron(r, poly);
        const c = intersectRayPolyhedron(ray(r.origin, scaleV(r.direction, p2)), poly);
        expect(c.kind).toBe(a.kind);
        if (a.kind === 'hit' && c.kind === 'hit') {
          expect(c.t).toBe(a.t / p2);
          expect(c.interval).toEqual([a.interval[0] / p2, a.interval[1] / p2]);
        }
        const b = intersectRayPolyhedron(ray(r.origin, scaleV(r.direction, k)), poly);
        if (a.kind === 'hit' && (a.interval[1] - a.interval[0]) * norm(r.direction) > 1e-9 * scaleOf(r, poly)) {
          expect(b.kind).toBe('hit');
          expectClose((b as { t: number }).t * k * norm(r.direction), a.t * norm(r.direction), scaleOf(r, poly, a.t), TOL, 't · k');
        }
      }),
      RUNS,
    );
  });
});

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('convex shapes at extreme scales and offsets, extreme rays: never NaN, hits finite', () => {
    fc.assert(
      fc.property(fc.constantFrom(...SHAPES), extremeNumber, extremeVec3, extremeVec3, extremeVec3, (shape, size, offset, o, v) => {
        const vertices = shape.vertices.map((p) => addV(scaleV(p, size), offset));
        fc.pre(vertices.every((p) => p.every(Number.isFinite)));
        expectSane(intersectRayPolyhedron(ray(o, v), { vertices, faces: shape.faces }));
      }),
      RUNS,
    );
  });
  it('arbitrary extreme vertices (not even convex): never NaN, never a throw', () => {
    fc.assert(
      fc.property(fc.array(extremeVec3, { minLength: 4, maxLength: 4 }), extremeVec3, extremeVec3, (vertices, o, v) => {
        expectSane(intersectRayPolyhedron(ray(o, v), { vertices, faces: TETRAHEDRON.faces }));
      }),
      RUNS,
    );
  });
});

describe('every magnitude: the polyhedron and the ray scaled by powers of two', () => {
  const scaledPoly = (poly: Polyhedron, s: number): Polyhedron => ({ vertices: poly.vertices.map((p) => scaleV(p, s)), faces: poly.faces });
  // The unit cube [0, 1]³ moved to (1, 2, 3), and rays at it from (5, 5, 5): one through its centre, one passing it by.
  const boxAt: Polyhedron = { vertices: CUBE.vertices.map((p) => addV(p, [1, 2, 3])), faces: CUBE.faces };
  const through: Ray = ray([5, 5, 5], [-3.5, -2.5, -1.5]);
  const past: Ray = ray([5, 5, 5], [-3.5, 0.5, -1.5]);

  it('a polyhedron 2^-1000 ≈ 1e-301 across, |v| ≈ 2^150 (each face’s t underflows in plain arithmetic): the miss is a miss, the hit a hit', () => {
    const s = 2 ** -1000, k = 2 ** 150;
    const tiny = scaledPoly(boxAt, s);
    expect(intersectRayPolyhedron(ray(scaleV(past.origin, s), scaleV(past.direction, k)), tiny)).toMatchObject({ kind: 'miss', reason: 'outside' });
    // Its t, about 0.6 · 2^-1150, is below the smallest double: it rounds to 0.
    expect(intersectRayPolyhedron(ray(scaleV(through.origin, s), scaleV(through.direction, k)), tiny)).toMatchObject({ kind: 'hit', t: 0 });
    expect(hitOf(intersectRayPolyhedron(ray(scaleV(through.origin, s), scaleV(through.direction, 2 ** -20)), tiny)).t).toBe(hitOf(intersectRayPolyhedron(through, boxAt)).t * 2 ** -980);
  });
  it('a polyhedron 2^1000 ≈ 1e301 across, |v| ≈ 2^-150: a hit whose t overflows is a degenerate miss, not “outside”', () => {
    const s = 2 ** 1000, k = 2 ** -150;
    const huge = scaledPoly(boxAt, s);
    expect(intersectRayPolyhedron(ray(scaleV(through.origin, s), scaleV(through.direction, k)), huge)).toMatchObject({ kind: 'miss', reason: 'degenerate', message: expect.stringContaining('t overflows') });
    expect(intersectRayPolyhedron(ray(scaleV(past.origin, s), scaleV(past.direction, k)), huge)).toMatchObject({ kind: 'miss', reason: 'outside' });
  });
  it('scaled by 2^k (k in −500 … 500): the same hit or miss, and t exactly — invariant, or scaled with the positions', () => {
    fc.assert(fc.property(polyhedronCase, fc.integer({ min: -500, max: 500 }), ({ poly, ray: r }, k) => {
      const s = 2 ** k;
      const a = intersectRayPolyhedron(r, poly);
      // Origin, polyhedron and direction scaled by s: t is invariant. Positions only: t scales by s.
      for (const [rs, factor] of [[ray(scaleV(r.origin, s), scaleV(r.direction, s)), 1], [ray(scaleV(r.origin, s), r.direction), s]] as const) {
        const b = intersectRayPolyhedron(rs, scaledPoly(poly, s));
        expect(b.kind === 'hit' ? 'hit' : b.reason, `× 2^${k}`).toBe(a.kind === 'hit' ? 'hit' : a.reason);
        const tOut = new Float64Array(1);
        intersectRaysPolyhedron(rayBatchOf([rs]), scaledPoly(poly, s), tOut);
        expect(tOut[0], 'the batch').toBe(b.kind === 'hit' ? b.t : Infinity);
        if (a.kind === 'hit' && b.kind === 'hit') {
          expect(b.t).toBe(a.t * factor);
          expect(b.face).toBe(a.face);
        }
      }
    }), RUNS);
  });
});
