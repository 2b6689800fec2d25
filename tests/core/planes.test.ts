// src/core/planes.ts (SPEC topic 10): planes N • P = d from a point and a normal, or from three points.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { planeFromPointNormal, planeFromPoints } from '../../src/core';
import type { Vec3 } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, close, expectCloseVec, vec3, norm, dotOf, crossOf, subOf,
  extremeVec3, expectAllFinite, expectNoNaN, nonZeroVec3,
} from './helpers';

/** Three points whose edges are clearly not parallel (sin of the angle between them ≥ 1e-3). */
const triangle = fc.tuple(vec3, vec3, vec3).filter(([a, b, c]) => {
  const ab = subOf(b, a);
  const ac = subOf(c, a);
  const lab = norm(ab);
  const lac = norm(ac);
  return lab > 1e-2 && lac > 1e-2 && norm(crossOf(ab, ac)) >= 1e-3 * lab * lac;
});

describe('planeFromPointNormal', () => {
  it('N • P = N • a: normal <A, B, C> through (a, b, c) gives Ax + By + Cz = Aa + Bb + Cc', () => {
    expect(ok(planeFromPointNormal([1, 2, 3], [4, 5, 6]))).toEqual({ normal: [4, 5, 6], d: 32 });
  });
  it('keeps the normal as given (not normalized)', () => {
    expect(ok(planeFromPointNormal([0, 0, 5], [0, 0, 2]))).toEqual({ normal: [0, 0, 2], d: 10 });
  });
  it('planeFromPointNormal reports a zero normal', () => {
    const r = planeFromPointNormal([1, 2, 3], [0, 0, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('planeFromPointNormal reports a zero normal written with −0', () => {
    expect(planeFromPointNormal([1, 2, 3], [-0, 0, -0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('a tiny normal is still a normal (no tolerance on its length)', () => {
    expect(planeFromPointNormal([1, 2, 3], [0, 0, 1e-300]).kind).toBe('ok');
  });
  it('d does not come out NaN when N • a overflows with mixed signs', () => {
    expect(ok(planeFromPointNormal([1e300, -1e300, 0], [1e300, 1e300, 0])).d).toBe(0);
  });
});

describe('planeFromPoints', () => {
  it('the notes\' example (1,1,1), (1,0,1), (2,1,2): N = (b − a) × (c − a) = <−1, 0, 1>, x − z = 0', () => {
    expect(ok(planeFromPoints([1, 1, 1], [1, 0, 1], [2, 1, 2]))).toEqual({ normal: [-1, 0, 1], d: 0 });
  });
  it('the normal points to the side from which a → b → c runs counter-clockwise', () => {
    expect(ok(planeFromPoints([0, 0, 0], [1, 0, 0], [0, 1, 0]))).toEqual({ normal: [0, 0, 1], d: 0 });
    expect(ok(planeFromPoints([0, 0, 0], [0, 1, 0], [1, 0, 0]))).toEqual({ normal: [0, 0, -1], d: 0 });
  });
  it('d places the plane: z = 5', () => {
    expect(ok(planeFromPoints([0, 0, 5], [2, 0, 5], [0, 3, 5]))).toEqual({ normal: [0, 0, 6], d: 30 });
  });
  it.each([
    ['a = b', [1, 2, 3], [1, 2, 3], [4, 5, 7]],
    ['b = c', [1, 2, 3], [4, 5, 7], [4, 5, 7]],
    ['a = c', [4, 5, 7], [1, 2, 3], [4, 5, 7]],
    ['all three', [1, 1, 1], [1, 1, 1], [1, 1, 1]],
  ] as [string, Vec3, Vec3, Vec3][])('planeFromPoints reports coincident points (%s)', (_, a, b, c) => {
    const r = planeFromPoints(a, b, c);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/coincide/);
  });
  it('planeFromPoints reports collinear points', () => {
    const r = planeFromPoints([0, 0, 0], [1, 1, 1], [3, 3, 3]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'collinear' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/one line/);
  });
  it('planeFromPoints reports collinear points with c between a and b, or behind a', () => {
    expect(planeFromPoints([0, 0, 0], [4, 2, 0], [2, 1, 0])).toMatchObject({ reason: 'collinear' });
    expect(planeFromPoints([0, 0, 0], [4, 2, 0], [-2, -1, 0])).toMatchObject({ reason: 'collinear' });
  });
  it('planeFromPoints reports nearly collinear points (relative to the edge lengths), and accepts a visible bend', () => {
    expect(planeFromPoints([0, 0, 0], [1, 0, 0], [2, 1e-14, 0])).toMatchObject({ reason: 'collinear' });
    expect(planeFromPoints([0, 0, 0], [1, 0, 0], [2, 1e-9, 0]).kind).toBe('ok');
  });
  it('collinearity is judged relative to the scale: the same shapes at 1e-200 and 1e200', () => {
    for (const s of [1e-200, 1e200]) {
      expect(planeFromPoints([0, 0, 0], [s, 0, 0], [2 * s, 1e-14 * s, 0])).toMatchObject({ reason: 'collinear' });
      expect(planeFromPoints([0, 0, 0], [s, 0, 0], [2 * s, 1e-9 * s, 0]).kind).toBe('ok');
    }
  });
  it('far from the origin the plane stays finite (d = N • a used to overflow: Infinity, or NaN)', () => {
    // Edges 1e-10 and ~2e284 long: N ≈ 1e274, and N • a ≈ 1e574 overflowed.
    for (const c of [[1e300 + 2e284, 1e300 - 2e284, 0], [1e300 + 2e284, 1e300 + 2e284, 0]] as Vec3[]) {
      const p = ok(planeFromPoints([1e300, 1e300, 0], [1e300, 1e300, 1e-10], c));
      expectAllFinite('plane', p);
      const ln = norm(p.normal);
      expect(Math.abs(dotOf(p.normal.map((x) => x / ln), [1e300, 1e300, 0]) - p.d / ln)).toBeLessThanOrEqual(1e-12 * 2e300);
    }
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [
    ['planeFromPointNormal', 'point', () => planeFromPointNormal([1, 2] as unknown as Vec3, [0, 0, 1])],
    ['planeFromPointNormal', 'normal', () => planeFromPointNormal([1, 2, 3], [0, 1] as unknown as Vec3)],
    ['planeFromPointNormal', 'normal', () => planeFromPointNormal([1, 2, 3], undefined as unknown as Vec3)],
    ['planeFromPoints', 'a', () => planeFromPoints([1, 2] as unknown as Vec3, [0, 0, 1], [1, 0, 0])],
    ['planeFromPoints', 'b', () => planeFromPoints([1, 2, 3], [0, 0, 1, 1] as unknown as Vec3, [1, 0, 0])],
    ['planeFromPoints', 'c', () => planeFromPoints([1, 2, 3], [0, 0, 1], 'c' as unknown as Vec3)],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['planeFromPointNormal', 'point', () => planeFromPointNormal([bad, 0, 0], [0, 0, 1])]);
    cases.push(['planeFromPointNormal', 'normal', () => planeFromPointNormal([0, 0, 0], [0, 0, bad])]);
    cases.push(['planeFromPoints', 'a', () => planeFromPoints([0, bad, 0], [1, 0, 0], [0, 1, 0])]);
    cases.push(['planeFromPoints', 'b', () => planeFromPoints([0, 0, 0], [bad, 0, 0], [0, 1, 0])]);
    cases.push(['planeFromPoints', 'c', () => planeFromPoints([0, 0, 0], [1, 0, 0], [0, 1, bad])]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('the three points lie on planeFromPoints(a, b, c), and N is perpendicular to both edges', () => {
    fc.assert(
      fc.property(triangle, ([a, b, c]) => {
        const { normal, d } = ok(planeFromPoints(a, b, c));
        const ln = norm(normal);
        const size = Math.max(norm(a), norm(b), norm(c));
        for (const p of [a, b, c]) expect(Math.abs(dotOf(normal, p) - d)).toBeLessThanOrEqual(1e-13 * ln * size);
        expect(Math.abs(dotOf(normal, subOf(b, a)))).toBeLessThanOrEqual(1e-13 * ln * size);
        // counter-clockwise from the tip of N: (b − a) × (c − a) points along N
        expect(dotOf(crossOf(subOf(b, a), subOf(c, a)), normal)).toBeGreaterThan(0);
      }),
      seeded(5001),
    );
  });
  it('a cyclic relabelling (b, c, a) gives the same plane; swapping two points flips the normal', () => {
    fc.assert(
      fc.property(triangle, ([a, b, c]) => {
        const p = ok(planeFromPoints(a, b, c));
        const q = ok(planeFromPoints(b, c, a));
        const r = ok(planeFromPoints(b, a, c));
        const unit = (n: Vec3) => n.map((x) => x / norm(n));
        expectCloseVec(unit(q.normal), unit(p.normal), 1e-9);
        expectCloseVec(unit(r.normal), unit(p.normal).map((x) => -x), 1e-9);
        expect(close(q.d / norm(q.normal), p.d / norm(p.normal), 1e-9, Math.max(1, norm(a), norm(b), norm(c)))).toBe(true);
      }),
      seeded(5002),
    );
  });
  it('planeFromPointNormal: the point is on the plane and every point + (a vector ⟂ N) is too', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), vec3, (a, n, w) => {
        const { normal, d } = ok(planeFromPointNormal(a, n));
        expect(normal).toBe(n);
        const t = crossOf(n, w); // ⟂ n
        const q = a.map((x, i) => x + t[i]);
        expect(Math.abs(dotOf(normal, q) - d)).toBeLessThanOrEqual(1e-12 * norm(n) * (norm(a) + norm(t) + 1));
      }),
      seeded(5003),
    );
  });
  it('matches three.js Plane.setFromCoplanarPoints (unit normal; constant = −d / |N|)', () => {
    // three: normal = normalize((c − b) × (a − b)) = normalize((b − a) × (c − a)), constant = −normal • a.
    // Its plane is normal • P + constant = 0; ours is N • P = d, so constant = −d / |N|.
    fc.assert(
      fc.property(triangle, ([a, b, c]) => {
        const V = (v: Vec3) => new THREE.Vector3(...v);
        const three = new THREE.Plane().setFromCoplanarPoints(V(a), V(b), V(c));
        const { normal, d } = ok(planeFromPoints(a, b, c));
        const ln = norm(normal);
        expectCloseVec(normal.map((x) => x / ln), [three.normal.x, three.normal.y, three.normal.z], 1e-9);
        expect(close(three.constant, -d / ln, 1e-9, Math.max(1, norm(a)))).toBe(true);
      }),
      seeded(5004),
    );
  });
  it('collinear and coincident are scale-invariant decisions (same triangle scaled by 10^e, any e)', () => {
    fc.assert(
      fc.property(triangle, fc.integer({ min: -290, max: 290 }), ([a, b, c], e) => {
        const s = (v: Vec3): Vec3 => [v[0] * 10 ** e, v[1] * 10 ** e, v[2] * 10 ** e];
        const p = ok(planeFromPoints(s(a), s(b), s(c)));
        const q = ok(planeFromPoints(a, b, c));
        expectCloseVec(p.normal.map((x) => x / norm(p.normal)), q.normal.map((x) => x / norm(q.normal)), 1e-9);
        const line = planeFromPoints(s(a), s(b), s(a.map((x, i) => 3 * b[i] - 2 * x) as unknown as Vec3));
        expect(line.kind).toBe('degenerate');
      }),
      seeded(5005),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('planeFromPoints and planeFromPointNormal on inputs from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, (a, b, c) => {
        // A plane through three finite points is always representable: an ok plane is finite.
        expectAllFinite('planeFromPoints', planeFromPoints(a, b, c));
        // N • a may truly exceed the range (d = ±Infinity then), but is never NaN.
        expectNoNaN('planeFromPointNormal', planeFromPointNormal(a, b));
      }),
      seeded(5101),
    );
  });
});
