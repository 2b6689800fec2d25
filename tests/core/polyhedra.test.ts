// src/core/polyhedra.ts (SPEC topics 11 and 16): outward face normals and point in a convex
// polyhedron — against an independent test: a unit cube / tetrahedron moved by a random affine
// map with det > 0 (which keeps the faces counter-clockwise from outside), with the truth read
// off the point's coordinates before the map (box coordinates, barycentric coordinates).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { faceOutwardNormal, pointInConvexPolyhedron } from '../../src/core';
import type { Polyhedron, Vec3 } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, positiveAffine, rowTimes, norm, dotOf, subOf,
  extremeVec3, expectNoNaN, expectAllFinite, crossOf,
  uniform,
} from './helpers';

const cube: Polyhedron = {
  vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
  faces: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]],
};
const tetra: Polyhedron = {
  vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
  faces: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
};

function mapped(poly: Polyhedron, f: (v: Vec3) => Vec3): Polyhedron {
  return { vertices: poly.vertices.map(f), faces: poly.faces };
}

/** Local coordinates of the test point, and the truth with a margin of 1e-6 from the boundary. */
const local = fc.tuple(
  uniform(-0.5, 1.5),
  uniform(-0.5, 1.5),
  uniform(-0.5, 1.5),
);
const MARGIN = 1e-6;
function boxTruth(x: Vec3): boolean | null {
  if (x.every((c) => c > MARGIN && c < 1 - MARGIN)) return true;
  if (x.some((c) => c < -MARGIN || c > 1 + MARGIN)) return false;
  return null; // too close to the boundary to call
}
function tetraTruth(x: Vec3): boolean | null {
  // Barycentric coordinates of x = λ1 e1 + λ2 e2 + λ3 e3 (+ λ0 · 0): λ = x, λ0 = 1 − Σ x.
  const lambda = [1 - x[0] - x[1] - x[2], x[0], x[1], x[2]];
  if (lambda.every((l) => l > MARGIN)) return true;
  if (lambda.some((l) => l < -MARGIN)) return false;
  return null;
}

describe('faceOutwardNormal', () => {
  it('a triangle: (p1 − p0) × (p2 − p1)', () => {
    expect(ok(faceOutwardNormal([[0, 0, 0], [1, 0, 0], [0, 1, 0]]))).toEqual([0, 0, 1]);
    expect(ok(faceOutwardNormal([[1, 0, 0], [0, 1, 0], [0, 0, 1]]))).toEqual([1, 1, 1]);
  });
  it('every face of the unit cube points out of the cube', () => {
    const expected = [[0, 0, -2], [0, 0, 2], [0, -2, 0], [2, 0, 0], [0, 2, 0], [-2, 0, 0]];
    cube.faces.forEach((f, i) => {
      const n = ok(faceOutwardNormal(f.map((k) => cube.vertices[k])));
      expect(n.map((x) => Math.sign(x))).toEqual(expected[i].map((x) => Math.sign(x)));
      expect(norm(n)).toBe(2); // the fan sum: twice the area
    });
  });
  it('three collinear vertices in a face do not make it fail', () => {
    expect(ok(faceOutwardNormal([[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]]))).toEqual([0, 0, 8]);
  });
  it('faceOutwardNormal reports too few vertices', () => {
    expect(faceOutwardNormal([])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
    expect(faceOutwardNormal([[0, 0, 0], [1, 0, 0]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
  });
  it('faceOutwardNormal reports collinear vertices', () => {
    expect(faceOutwardNormal([[0, 0, 0], [1, 1, 1], [2, 2, 2]])).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
  });
  it('faceOutwardNormal reports repeated vertices', () => {
    expect(faceOutwardNormal([[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3]])).toMatchObject({ reason: 'collinear' });
  });
});

describe('pointInConvexPolyhedron', () => {
  it('the unit cube: inside, outside on each side', () => {
    expect(pointInConvexPolyhedron([0.5, 0.5, 0.5], cube).kind).toBe('inside');
    for (const p of [[1.5, 0.5, 0.5], [-0.5, 0.5, 0.5], [0.5, 1.5, 0.5], [0.5, -0.5, 0.5], [0.5, 0.5, 1.5], [0.5, 0.5, -0.5]] as Vec3[]) {
      expect(pointInConvexPolyhedron(p, cube).kind).toBe('outside');
    }
  });
  it('points on a face, an edge or a vertex count as inside', () => {
    expect(pointInConvexPolyhedron([1, 0.5, 0.5], cube).kind).toBe('inside');
    expect(pointInConvexPolyhedron([1, 1, 0.5], cube).kind).toBe('inside');
    expect(pointInConvexPolyhedron([1, 1, 1], cube).kind).toBe('inside');
  });
  it('reports every face test, with the failing one', () => {
    const r = pointInConvexPolyhedron([2, 0.5, 0.5], cube);
    if (r.kind === 'degenerate') throw new Error('unexpected degenerate');
    expect(r.tests.filter((t) => !t.passes).map((t) => t.index)).toEqual([3]);
    expect(r.tests[3]).toMatchObject({ index: 3, normal: [2, 0, 0], value: 4, limit: 2, passes: false });
  });
  it('the tetrahedron: inside, beyond the slanted face, behind a coordinate face', () => {
    expect(pointInConvexPolyhedron([0.2, 0.2, 0.2], tetra).kind).toBe('inside');
    expect(pointInConvexPolyhedron([0.4, 0.4, 0.4], tetra).kind).toBe('outside');
    expect(pointInConvexPolyhedron([0.2, -0.1, 0.2], tetra).kind).toBe('outside');
    expect(pointInConvexPolyhedron([1 / 3, 1 / 3, 1 / 3], tetra).kind).toBe('inside'); // on the slanted face
  });
  it('pointInConvexPolyhedron reports too few faces (a closed polyhedron needs 4)', () => {
    const r = pointInConvexPolyhedron([0, 0, 0], { vertices: tetra.vertices, faces: tetra.faces.slice(0, 3) });
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/4 faces/);
    expect(pointInConvexPolyhedron([0, 0, 0], { vertices: [], faces: [] }).kind).toBe('degenerate');
  });
  it('pointInConvexPolyhedron reports a face with too few vertices, naming the face', () => {
    const r = pointInConvexPolyhedron([0, 0, 0], { vertices: tetra.vertices, faces: [...tetra.faces.slice(0, 3), [1, 2]] });
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/^face 3: /);
  });
  it('pointInConvexPolyhedron reports a collinear face, naming the face', () => {
    const verts: Vec3[] = [...tetra.vertices, [2, 0, 0]];
    const r = pointInConvexPolyhedron([0, 0, 0], { vertices: verts, faces: [tetra.faces[0], [0, 1, 4], ...tetra.faces.slice(2)] });
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/^face 1: /);
  });
  it.each([1e-200, 1e-110, 1e-60, 1e60, 1e110, 1e200])('the unit cube scaled by %s: same answers (the raw test under- or overflowed)', (s) => {
    const c = mapped(cube, (v) => v.map((x) => x * s) as unknown as Vec3);
    expect(pointInConvexPolyhedron([0.5 * s, 0.5 * s, 0.5 * s], c).kind).toBe('inside');
    expect(pointInConvexPolyhedron([3 * s, 0.5 * s, 0.5 * s], c).kind).toBe('outside');
    expect(pointInConvexPolyhedron([s, 0.5 * s, 0.5 * s], c).kind).toBe('inside'); // on a face
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const P = (p: Partial<Polyhedron> | unknown) => p as Polyhedron;
  const cases: [string, string, () => unknown][] = [
    ['faceOutwardNormal', 'face', () => faceOutwardNormal(undefined as unknown as Vec3[])],
    ['faceOutwardNormal', 'face[1]', () => faceOutwardNormal([[0, 0, 0], [1, 0] as unknown as Vec3, [0, 1, 0]])],
    ['pointInConvexPolyhedron', 'p', () => pointInConvexPolyhedron([1, 2] as unknown as Vec3, cube)],
    ['pointInConvexPolyhedron', 'polyhedron', () => pointInConvexPolyhedron([0, 0, 0], P(undefined))],
    ['pointInConvexPolyhedron', 'polyhedron', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: cube.vertices }))],
    ['pointInConvexPolyhedron', 'polyhedron.vertices[1]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: [[0, 0, 0], [1, 1]], faces: [] }))],
    ['pointInConvexPolyhedron', 'polyhedron.faces[0]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: cube.vertices, faces: [5] }))],
    ['pointInConvexPolyhedron', 'polyhedron.faces[1][2]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: tetra.vertices, faces: [[0, 1, 2], [0, 1, 4]] }))],
    ['pointInConvexPolyhedron', 'polyhedron.faces[0][0]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: tetra.vertices, faces: [[-1, 1, 2]] }))],
    ['pointInConvexPolyhedron', 'polyhedron.faces[0][1]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: tetra.vertices, faces: [[0, 1.5, 2]] }))],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['faceOutwardNormal', 'face[2]', () => faceOutwardNormal([[0, 0, 0], [1, 0, 0], [0, bad, 0]])]);
    cases.push(['pointInConvexPolyhedron', 'p', () => pointInConvexPolyhedron([0, 0, bad], cube)]);
    cases.push(['pointInConvexPolyhedron', 'polyhedron.vertices[3]', () =>
      pointInConvexPolyhedron([0, 0, 0], mapped(tetra, (v) => (v[2] === 1 ? [0, 0, bad] : v)))]);
    cases.push(['pointInConvexPolyhedron', 'polyhedron.faces[0][0]', () => pointInConvexPolyhedron([0, 0, 0], P({ vertices: tetra.vertices, faces: [[bad, 1, 2]] }))]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('an affinely mapped cube (det > 0) agrees with the box coordinates of the point', () => {
    fc.assert(
      fc.property(positiveAffine, local, ({ A, t }, x) => {
        const truth = boxTruth(x);
        fc.pre(truth !== null);
        const f = (v: Vec3): Vec3 => {
          const r = rowTimes(v, A);
          return [r[0] + t[0], r[1] + t[1], r[2] + t[2]];
        };
        expect(pointInConvexPolyhedron(f(x), mapped(cube, f)).kind).toBe(truth ? 'inside' : 'outside');
      }),
      seeded(7001),
    );
  });
  it('an affinely mapped tetrahedron (det > 0) agrees with the barycentric coordinates of the point', () => {
    fc.assert(
      fc.property(positiveAffine, local, ({ A, t }, x) => {
        const truth = tetraTruth(x);
        fc.pre(truth !== null);
        const f = (v: Vec3): Vec3 => {
          const r = rowTimes(v, A);
          return [r[0] + t[0], r[1] + t[1], r[2] + t[2]];
        };
        expect(pointInConvexPolyhedron(f(x), mapped(tetra, f)).kind).toBe(truth ? 'inside' : 'outside');
      }),
      seeded(7002),
    );
  });
  it('a mirrored map (det < 0) with the faces reversed (to stay counter-clockwise from outside) agrees too', () => {
    fc.assert(
      fc.property(positiveAffine, local, fc.boolean(), ({ A, t }, x, useCube) => {
        const truth = useCube ? boxTruth(x) : tetraTruth(x);
        fc.pre(truth !== null);
        const M = [A[0].map((c) => -c), A[1], A[2]];
        const f = (v: Vec3): Vec3 => {
          const r = rowTimes(v, M);
          return [r[0] + t[0], r[1] + t[1], r[2] + t[2]];
        };
        const base = useCube ? cube : tetra;
        const poly = { vertices: base.vertices.map(f), faces: base.faces.map((fc_) => [...fc_].reverse()) };
        expect(pointInConvexPolyhedron(f(x), poly).kind).toBe(truth ? 'inside' : 'outside');
      }),
      seeded(7003),
    );
  });
  it('the decision is scale-invariant: the mapped shapes scaled by 10^e (any e)', () => {
    fc.assert(
      fc.property(positiveAffine, local, fc.integer({ min: -290, max: 290 }), fc.boolean(), ({ A, t }, x, e, useCube) => {
        const truth = useCube ? boxTruth(x) : tetraTruth(x);
        fc.pre(truth !== null);
        const s = 10 ** e;
        const f = (v: Vec3): Vec3 => {
          const r = rowTimes(v, A);
          return [(r[0] + t[0]) * s, (r[1] + t[1]) * s, (r[2] + t[2]) * s];
        };
        expect(pointInConvexPolyhedron(f(x), mapped(useCube ? cube : tetra, f)).kind).toBe(truth ? 'inside' : 'outside');
      }),
      seeded(7004),
    );
  });
  it('face normals of a mapped shape point away from its centroid and are perpendicular to the face edges', () => {
    fc.assert(
      fc.property(positiveAffine, fc.boolean(), ({ A, t }, useCube) => {
        const f = (v: Vec3): Vec3 => {
          const r = rowTimes(v, A);
          return [r[0] + t[0], r[1] + t[1], r[2] + t[2]];
        };
        const poly = mapped(useCube ? cube : tetra, f);
        const c = [0, 1, 2].map((k) => poly.vertices.reduce((s, v) => s + v[k], 0) / poly.vertices.length);
        for (const face of poly.faces) {
          const pts = face.map((k) => poly.vertices[k]);
          const n = ok(faceOutwardNormal(pts));
          expect(dotOf(n, subOf(pts[0], c))).toBeGreaterThan(0);
          const e = subOf(pts[1], pts[0]);
          expect(Math.abs(dotOf(n, e))).toBeLessThanOrEqual(1e-12 * norm(n) * norm(e));
          // for a triangle it is exactly (p1 − p0) × (p2 − p1) up to rounding
          if (pts.length === 3) {
            const m = crossOf(subOf(pts[1], pts[0]), subOf(pts[2], pts[1]));
            expect(norm(subOf(m, n))).toBeLessThanOrEqual(1e-12 * norm(m));
          }
        }
      }),
      seeded(7005),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('faceOutwardNormal and pointInConvexPolyhedron on vertices from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(fc.array(extremeVec3, { minLength: 4, maxLength: 4 }), extremeVec3, (verts, p) => {
        const n = faceOutwardNormal(verts.slice(0, 3));
        expectNoNaN('faceOutwardNormal', n);
        if (n.kind === 'ok') expectAllFinite('faceOutwardNormal', n);
        expectNoNaN('pointInConvexPolyhedron', pointInConvexPolyhedron(p, { vertices: verts, faces: tetra.faces }));
        expectNoNaN('pointInConvexPolyhedron', pointInConvexPolyhedron(p, mapped(cube, (v) => v.map((x, k) => x * verts[0][k] + verts[1][k]) as unknown as Vec3)));
      }),
      seeded(7101),
    );
  });
});
