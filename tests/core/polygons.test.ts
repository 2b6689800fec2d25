// src/core/polygons.ts (SPEC topics 11 and 15): polygon normal, outward edge normals, point in
// a convex polygon — against an independent crossing-number test on random convex polygons.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { polygonNormal, edgeOutwardNormals, pointInConvexPolygon, pointInConvexPolygonNotes } from '../../src/core';
import type { Vec, Vec2, Vec3, Polygon } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, norm, dotOf, crossOf, subOf, rotation3, rowTimes, vec3,
  extreme, extremeVec3, expectNoNaN, expectAllFinite, expectCloseVec,
  uniform,
} from './helpers';

const square: Vec[] = [[0, 0], [2, 0], [2, 2], [0, 2]];
const square3: Vec3[] = [[0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1]];

// ---------------------------------------------------------------------------------------------
// The independent oracle: the crossing-number (ray-casting) test of a 2D polygon, and the
// distance to its boundary (so that generated points keep away from the edges).

function crossingNumberInside([x, y]: Vec, poly: readonly Vec[]): boolean {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

function distanceToBoundary(p: Vec, poly: readonly Vec[]): number {
  let best = Infinity;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i];
    const b = poly[(i + 1) % poly.length];
    const ab = subOf(b, a);
    const t = Math.min(1, Math.max(0, dotOf(subOf(p, a), ab) / dotOf(ab, ab)));
    best = Math.min(best, norm(subOf(p, a.map((x, k) => x + t * ab[k]))));
  }
  return best;
}

interface ConvexCase {
  /** Counter-clockwise 2D vertices on an ellipse. */
  poly: Vec[];
  /** A test point at least 1e-6 · size from the boundary. */
  p: Vec;
  size: number;
  inside: boolean;
}

/** Random convex polygons: 3…10 sorted angles on a random rotated ellipse, and a test point. */
const convexCase: fc.Arbitrary<ConvexCase> = fc
  .record({
    n: fc.integer({ min: 3, max: 10 }),
    angles: fc.uniqueArray(fc.integer({ min: 0, max: 3599 }), { minLength: 10, maxLength: 10 }),
    a: uniform(0.5, 20),
    b: uniform(0.5, 20),
    phi: uniform(0, 2 * Math.PI),
    cx: uniform(-50, 50),
    cy: uniform(-50, 50),
    u: uniform(-1.5, 1.5),
    v: uniform(-1.5, 1.5),
  })
  .map(({ n, angles, a, b, phi, cx, cy, u, v }) => {
    const th = angles.slice(0, n).sort((x, y) => x - y).map((k) => (k * 2 * Math.PI) / 3600);
    const c = Math.cos(phi);
    const s = Math.sin(phi);
    const poly = th.map((t) => {
      const x = a * Math.cos(t);
      const y = b * Math.sin(t);
      return [cx + c * x - s * y, cy + s * x + c * y];
    });
    const size = Math.max(a, b);
    const p = [cx + u * size, cy + v * size];
    return { poly, p, size, inside: crossingNumberInside(p, poly) };
  })
  .filter(({ poly, p, size }) => distanceToBoundary(p, poly) > 1e-6 * size);

/** A 2D point (x, y) of the polygon's plane placed in 3D by rotation R, translation t and height h. */
function embed([x, y]: Vec, R: number[][], t: Vec3, h = 0): Vec3 {
  const r = rowTimes([x, y, h], R);
  return [r[0] + t[0], r[1] + t[1], r[2] + t[2]];
}

describe('polygonNormal', () => {
  it('a triangle: e(0) × e(1), exactly', () => {
    expect(ok(polygonNormal([[0, 0, 0], [2, 0, 0], [0, 3, 0]]))).toEqual([0, 0, 6]);
    expect(ok(polygonNormal([[1, 1, 1], [1, 0, 1], [2, 1, 2]]))).toEqual([-1, 0, 1]);
  });
  it('a 2D polygon: <0, 0, 2 · area>, positive when counter-clockwise', () => {
    expect(ok(polygonNormal(square))).toEqual([0, 0, 8]);
    expect(ok(polygonNormal([...square].reverse()))).toEqual([0, 0, -8]);
  });
  it('a 3D polygon off the origin', () => {
    expect(ok(polygonNormal(square3))).toEqual([0, 0, 8]);
  });
  it('three consecutive collinear vertices do not make it fail (fan sum)', () => {
    // e(0) × e(1) = 0 here: (1,0) then (1,0).
    expect(ok(polygonNormal([[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]))).toEqual([0, 0, 8]);
  });
  it('polygonNormal reports too few vertices (one, two)', () => {
    expect(polygonNormal([[0, 0]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
    expect(polygonNormal([[0, 0, 0], [1, 1, 1]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
  });
  it('polygonNormal reports collinear vertices', () => {
    const r = polygonNormal([[0, 0], [1, 1], [3, 3]]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/no area/);
  });
  it('polygonNormal reports repeated vertices (a zero-area polygon)', () => {
    expect(polygonNormal([[1, 2, 3], [1, 2, 3], [1, 2, 3]])).toMatchObject({ reason: 'collinear' });
    expect(polygonNormal([[0, 0], [1, 0], [0, 0], [1, 0]])).toMatchObject({ reason: 'collinear' });
  });
  it('polygonNormal reports a nearly collinear polygon (relative to its size), at any scale', () => {
    for (const s of [1e-250, 1, 1e250]) {
      expect(polygonNormal([[0, 0], [s, 0], [2 * s, 1e-14 * s]])).toMatchObject({ reason: 'collinear' });
      expect(polygonNormal([[0, 0], [s, 0], [2 * s, 1e-6 * s]]).kind).toBe('ok');
    }
  });
});

describe('edgeOutwardNormals', () => {
  it('the square: n(i) = e(i) × N, pointing out of each edge, 2D for a 2D polygon', () => {
    expect(ok(edgeOutwardNormals(square))).toEqual([[0, -16], [16, 0], [0, 16], [-16, 0]]);
  });
  it('a 3D polygon keeps 3D normals, perpendicular to N', () => {
    const n = ok(edgeOutwardNormals(square3));
    expect(n).toEqual([[0, -16, 0], [16, 0, 0], [0, 16, 0], [-16, 0, 0]]);
  });
  it('a clockwise polygon still gets outward normals (its N flips with it)', () => {
    const cw = [...square].reverse();
    const n = ok(edgeOutwardNormals(cw));
    const centre = [1, 1];
    n.forEach((ni, i) => expect(dotOf(ni, subOf(centre, cw[i]))).toBeLessThan(0));
  });
  it('edgeOutwardNormals reports too few vertices', () => {
    expect(edgeOutwardNormals([[0, 0], [1, 0]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
  });
  it('edgeOutwardNormals reports collinear vertices', () => {
    expect(edgeOutwardNormals([[0, 0, 0], [1, 1, 1], [2, 2, 2]])).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
  });
});

describe('pointInConvexPolygon', () => {
  it('inside and outside', () => {
    expect(pointInConvexPolygon([1, 1], square).kind).toBe('inside');
    expect(pointInConvexPolygon([3, 1], square).kind).toBe('outside');
    expect(pointInConvexPolygon([-0.001, 1], square).kind).toBe('outside');
  });
  it('a point on an edge counts as inside (≤)', () => {
    expect(pointInConvexPolygon([2, 1], square).kind).toBe('inside');
    expect(pointInConvexPolygon([1, 0], square).kind).toBe('inside');
  });
  it('a vertex counts as inside', () => {
    expect(pointInConvexPolygon([2, 2], square).kind).toBe('inside');
  });
  it('reports every edge test: n(i) • p ≤ n(i) • p(i)', () => {
    const r = pointInConvexPolygon([3, 1], square);
    if (r.kind === 'degenerate') throw new Error('unexpected degenerate');
    expect(r.tests.map((t) => t.passes)).toEqual([true, false, true, true]);
    expect(r.tests[1]).toEqual({ index: 1, normal: [16, 0, 0], value: 48, limit: 32, passes: false });
  });
  it('a clockwise polygon works too', () => {
    expect(pointInConvexPolygon([1, 1], [...square].reverse()).kind).toBe('inside');
    expect(pointInConvexPolygon([3, 1], [...square].reverse()).kind).toBe('outside');
  });
  it('a 3D point off the plane is judged by its projection (a prism)', () => {
    expect(pointInConvexPolygon([1, 1, 50], square3).kind).toBe('inside');
    expect(pointInConvexPolygon([3, 1, 1], square3).kind).toBe('outside');
  });
  it('a repeated vertex (a zero-length edge) constrains nothing', () => {
    const poly = [[0, 0], [2, 0], [2, 0], [2, 2], [0, 2]];
    expect(pointInConvexPolygon([1, 1], poly).kind).toBe('inside');
    expect(pointInConvexPolygon([3, 1], poly).kind).toBe('outside');
  });
  it('pointInConvexPolygon reports too few vertices', () => {
    expect(pointInConvexPolygon([0, 0], [[0, 0], [1, 1]])).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
  });
  it('pointInConvexPolygon reports collinear vertices', () => {
    expect(pointInConvexPolygon([0, 0], [[0, 0], [1, 1], [2, 2]])).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
  });
  it.each([1e-200, 1e-90, 1e-40, 1e40, 1e90, 1e130, 1e200])(
    'the same square scaled by %s: same answers (the raw test under- or overflowed)',
    (s) => {
      const sq = square.map((v) => v.map((x) => x * s));
      expect(pointInConvexPolygon([s, s], sq).kind).toBe('inside');
      expect(pointInConvexPolygon([3 * s, s], sq).kind).toBe('outside');
      expect(pointInConvexPolygon([2 * s, s], sq).kind).toBe('inside'); // on the edge
      const tilted: Vec3[] = [[0, 0, 0], [s, s, 0], [s, s, s], [0, 0, s]];
      expect(pointInConvexPolygon([s / 2, s / 2, s / 2], tilted).kind).toBe('inside');
      expect(pointInConvexPolygon([s / 2, s / 2, 2 * s], tilted).kind).toBe('outside');
    },
  );
});

describe("pointInConvexPolygonNotes: the notes' normal N = e(0) × e(1)", () => {
  const sq = square as Vec2[];
  it("decides as pointInConvexPolygon for a counter-clockwise convex polygon, with the notes' n(i) and values", () => {
    const r = pointInConvexPolygonNotes([3, 1], sq);
    expect(r.N).toEqual({ kind: 'ok', value: [0, 0, 4] });
    expect(r.n).toEqual({ kind: 'ok', value: [[0, -8], [8, 0], [0, 8], [-8, 0]] });
    if (r.test.kind === 'degenerate') throw new Error('unexpected degenerate');
    expect(r.test.kind).toBe('outside');
    expect(r.test.tests[1]).toEqual({ index: 1, normal: [8, 0, 0], value: 24, limit: 16, passes: false });
    expect(pointInConvexPolygonNotes([1, 1], sq).test.kind).toBe('inside');
    expect(pointInConvexPolygonNotes([2, 1], sq).test.kind).toBe('inside'); // on the edge: ≤
  });
  it('agrees with the crossing-number test on random counter-clockwise convex polygons (points away from the boundary)', () => {
    fc.assert(fc.property(convexCase, ({ poly, p, inside }) => {
      const r = pointInConvexPolygonNotes(p as Vec2, poly as Vec2[]);
      expect(r.test.kind).toBe(inside ? 'inside' : 'outside');
    }), { ...seeded(6010), numRuns: 300 });
  });
  it('a clockwise polygon works too (e(i) and N both turn); a reflex corner at P1 turns every n(i) inward, as the formula does', () => {
    expect(pointInConvexPolygonNotes([1, 1], [...sq].reverse()).test.kind).toBe('inside');
    expect(pointInConvexPolygonNotes([3, 1], [...sq].reverse()).test.kind).toBe('outside');
    const r = pointInConvexPolygonNotes([1, 1.5], [[0, 0], [1, 0.5], [2, 0], [2, 2], [0, 2]]);
    expect(r.N).toEqual({ kind: 'ok', value: [0, 0, -1] });
    if (r.test.kind === 'degenerate') throw new Error('unexpected degenerate');
    expect(r.test.tests.every((t) => !t.passes)).toBe(true);
  });
  it("fails when e(0) × e(1) = 0, saying why (where the fan sum would not)", () => {
    const r = pointInConvexPolygonNotes([1, 1], [[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]);
    expect(r.test).toEqual({ kind: 'degenerate', reason: 'collinear', message: "P0, P1 and P2 lie on one line, so e(0) and e(1) are parallel, and the notes' normal N = e(0) × e(1) is the zero vector" });
    expect(r.N).toBe(r.test);
    expect(pointInConvexPolygon([1, 1], [[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]).kind).toBe('inside');
    expect(pointInConvexPolygonNotes([1, 1], [[0, 0], [0, 0], [2, 0], [2, 2]]).test).toMatchObject({ message: /^P0 and P1 coincide/ });
    expect(pointInConvexPolygonNotes([1, 1], [[0, 0], [2, 0], [2, 0], [2, 2]]).test).toMatchObject({ message: /^P1 and P2 coincide/ });
    expect(pointInConvexPolygonNotes([0, 0], [[0, 0], [1, 1]]).test).toMatchObject({ kind: 'degenerate', reason: 'too-few-vertices' });
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [];
  const fns = {
    polygonNormal: (poly: Polygon<Vec>) => polygonNormal(poly),
    edgeOutwardNormals: (poly: Polygon<Vec>) => edgeOutwardNormals(poly),
    pointInConvexPolygon: (poly: Polygon<Vec>) => pointInConvexPolygon(poly?.[0] ?? [0, 0], poly),
    pointInConvexPolygonNotes: (poly: Polygon<Vec>) => pointInConvexPolygonNotes([0, 0], poly as Polygon<Vec2>),
  };
  for (const [fn, f] of Object.entries(fns)) {
    cases.push([fn, 'polygon', () => f([])]);
    cases.push([fn, 'polygon', () => f(undefined as unknown as Polygon<Vec>)]);
    cases.push([fn, 'polygon[0]', () => f([[1, 2, 3, 4], [0, 0, 0, 0], [1, 1, 1, 1]])]);
    cases.push([fn, 'polygon[0]', () => f([[1], [2], [3]])]);
    cases.push([fn, 'polygon[2]', () => f([[0, 0], [1, 0], [1, 1, 1]])]);
    for (const bad of NON_FINITE) {
      cases.push([fn, 'polygon[1]', () => f([[0, 0], [bad, 0], [1, 1]])]);
      cases.push([fn, 'polygon[2]', () => f([[0, 0, 0], [1, 0, 0], [1, 1, bad]])]);
    }
  }
  cases.push(['pointInConvexPolygon', 'p', () => pointInConvexPolygon([1, 1, 1], square)]);
  cases.push(['pointInConvexPolygon', 'p', () => pointInConvexPolygon([1, 1], square3)]);
  for (const bad of NON_FINITE) cases.push(['pointInConvexPolygon', 'p', () => pointInConvexPolygon([bad, 1], square)]);
  cases.push(['pointInConvexPolygonNotes', 'polygon', () => pointInConvexPolygonNotes([1, 1], square3 as unknown as Polygon<Vec2>)]);
  cases.push(['pointInConvexPolygonNotes', 'p', () => pointInConvexPolygonNotes([1, 1, 1] as unknown as Vec2, square as unknown as Polygon<Vec2>)]);
  for (const bad of NON_FINITE) cases.push(['pointInConvexPolygonNotes', 'p', () => pointInConvexPolygonNotes([bad, 1], square as unknown as Polygon<Vec2>)]);
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('2D: pointInConvexPolygon agrees with the crossing-number test (points away from the boundary)', () => {
    fc.assert(
      fc.property(convexCase, ({ poly, p, inside }) => {
        expect(pointInConvexPolygon(p, poly).kind).toBe(inside ? 'inside' : 'outside');
        expect(pointInConvexPolygon(p, [...poly].reverse()).kind).toBe(inside ? 'inside' : 'outside');
      }),
      seeded(6001),
    );
  });
  it('3D: the same polygon rotated and moved into space, the point lifted off the plane, still agrees', () => {
    fc.assert(
      fc.property(convexCase, rotation3, vec3, uniform(-30, 30), ({ poly, p, inside }, R, t, h) => {
        const poly3 = poly.map((v) => embed(v, R, t));
        expect(pointInConvexPolygon(embed(p, R, t, h), poly3).kind).toBe(inside ? 'inside' : 'outside');
      }),
      seeded(6002),
    );
  });
  it('the decision is scale-invariant: polygon and point scaled by 10^e (any e) and moved', () => {
    fc.assert(
      fc.property(convexCase, rotation3, fc.integer({ min: -290, max: 290 }), vec3, ({ poly, p, inside }, R, e, t) => {
        const s = 10 ** e;
        const tt: Vec3 = [t[0] * s, t[1] * s, t[2] * s];
        const poly3 = poly.map((v) => embed(v.map((x) => x * s), R, tt));
        expect(pointInConvexPolygon(embed(p.map((x) => x * s), R, tt), poly3).kind).toBe(inside ? 'inside' : 'outside');
      }),
      seeded(6003),
    );
  });
  it('every vertex and every edge midpoint counts as inside', () => {
    fc.assert(
      fc.property(convexCase, rotation3, vec3, ({ poly }, R, t) => {
        const poly3 = poly.map((v) => embed(v, R, t));
        poly3.forEach((v, i) => {
          const w = poly3[(i + 1) % poly3.length];
          expect(pointInConvexPolygon(v, poly3).kind).toBe('inside');
          expect(pointInConvexPolygon(v.map((x, k) => (x + w[k]) / 2), poly3).kind).toBe('inside');
        });
      }),
      seeded(6004),
    );
  });
  it('the normal has length 2 · area (shoelace) and is perpendicular to every edge; edge normals point out', () => {
    fc.assert(
      fc.property(convexCase, rotation3, vec3, ({ poly }, R, t) => {
        // Shoelace relative to the first vertex (translation-invariant rounding).
        const [x0, y0] = poly[0];
        let twiceArea = 0;
        let size = 0;
        poly.forEach(([x, y], i) => {
          const [x2, y2] = poly[(i + 1) % poly.length];
          twiceArea += (x - x0) * (y2 - y0) - (x2 - x0) * (y - y0);
          size = Math.max(size, Math.hypot(x - x0, y - y0));
        });
        const poly3 = poly.map((v) => embed(v, R, t));
        const N = ok(polygonNormal(poly3));
        expect(Math.abs(norm(N) - twiceArea)).toBeLessThanOrEqual(1e-12 * poly.length * size * Math.max(size, 1));
        const centroid = [0, 1, 2].map((k) => poly3.reduce((s, v) => s + v[k], 0) / poly3.length);
        const normals = ok(edgeOutwardNormals(poly3));
        poly3.forEach((v, i) => {
          const e = subOf(poly3[(i + 1) % poly3.length], v);
          expect(Math.abs(dotOf(e, N))).toBeLessThanOrEqual(1e-9 * norm(e) * norm(N));
          expectCloseVec(normals[i], crossOf(e, N), 1e-12, norm(e) * norm(N));
          expect(dotOf(normals[i], subOf(centroid, v))).toBeLessThan(0);
        });
      }),
      seeded(6005),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('all three functions on random polygons of coordinates from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(fc.array(extremeVec3, { minLength: 1, maxLength: 6 }), extremeVec3, (poly, p) => {
        const n = polygonNormal(poly);
        expectNoNaN('polygonNormal', n);
        if (n.kind === 'ok') expectAllFinite('polygonNormal', n); // a direction: always representable
        expectNoNaN('edgeOutwardNormals', edgeOutwardNormals(poly));
        const r = pointInConvexPolygon(p, poly);
        expectNoNaN('pointInConvexPolygon', r);
      }),
      seeded(6101),
    );
  });
  it('2D polygons of extreme coordinates', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(extreme, extreme), { minLength: 3, maxLength: 6 }), fc.tuple(extreme, extreme), (poly, p) => {
        expectNoNaN('pointInConvexPolygon', pointInConvexPolygon(p, poly));
        expectNoNaN('edgeOutwardNormals', edgeOutwardNormals(poly));
      }),
      seeded(6102),
    );
  });
});

describe('polygonNormal far outside the ordinary range', () => {
  it('a square of side 1e-309 (subnormal) has a finite normal along +z', () => {
    const s = 1e-309;
    const n = polygonNormal([[0, 0, 0], [s, 0, 0], [s, s, 0], [0, s, 0]]);
    if (n.kind !== 'ok') throw new Error(`expected a normal, got ${n.reason}`);
    expect(n.value.every(Number.isFinite)).toBe(true);
    expect(n.value[0]).toBe(0);
    expect(n.value[1]).toBe(0);
    expect(n.value[2]).toBeGreaterThan(0);
  });
  it('subnormal points on one line are collinear, not a NaN normal', () => {
    expect(polygonNormal([[0, 0, 0], [0, 0, 0], [0, 0, 3e-324], [0, 0, 5e-324]]).kind).toBe('degenerate');
  });
  it('a sliver 1e-141 wide at z = 4e127 gives no NaN', () => {
    const n = polygonNormal([[0, 0, 4e127], [2e-141, 0, 4e127], [2e-141, 2e-141, 4e127]]);
    if (n.kind !== 'ok') throw new Error(`expected a normal, got ${n.reason}`);
    expect(n.value.every(Number.isFinite)).toBe(true);
  });
  it('self-cancelling lobes are reported as having no area', () => {
    const n = polygonNormal([[0, 0], [2, 2], [2, 0], [0, 2], [0, 1]]);
    expect(n).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
    if (n.kind === 'degenerate') expect(n.message).toMatch(/cancel/);
  });
});
