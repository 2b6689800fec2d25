// src/core/distances.ts (SPEC topics 13 and 14): point–line and point–plane distances.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  closestPointOnLine, distancePointLine, signedDistancePointPlane, distancePointPlane, closestPointOnPlane,
} from '../../src/core';
import type { Line, Plane, Vec, Vec3 } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, close, expectCloseVec, vec3, nonZeroVec3, vecPairAnyDim, vecN, norm, dotOf, subOf,
  crossOf, extremeVec3, extremeVecN, extreme, expectNoNaN, expectAllFinite, ordinary,
} from './helpers';

const L = <V extends Vec>(origin: V, direction: V): Line<V> => ({ origin, direction });

describe('closestPointOnLine', () => {
  it('the foot of the perpendicular and its t = (w • v) / |v|², exact on small integers', () => {
    expect(ok(closestPointOnLine([3, 4, 0], L([0, 0, 0], [2, 0, 0])))).toEqual({ point: [3, 0, 0], t: 1.5 });
    expect(ok(closestPointOnLine([1, 0, 0], L([0, 0, 0], [1, 1, 0])))).toEqual({ point: [0.5, 0.5, 0], t: 0.5 });
    expect(ok(closestPointOnLine([5, 5], L([1, 1], [3, 0])))).toEqual({ point: [5, 1], t: 4 / 3 });
  });
  it('a point on the line is its own foot; t may be negative (a line, not a ray)', () => {
    expect(ok(closestPointOnLine([-2, -2, -2], L([0, 0, 0], [1, 1, 1])))).toEqual({ point: [-2, -2, -2], t: -2 });
  });
  it('works in 4D', () => {
    expect(ok(closestPointOnLine([1, 2, 3, 4], L([0, 0, 0, 0], [0, 0, 0, 2])))).toEqual({ point: [0, 0, 0, 4], t: 2 });
  });
  it('closestPointOnLine reports a zero direction', () => {
    expect(closestPointOnLine([1, 2, 3], L([0, 0, 0], [0, 0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('a very short direction: t overflows, the foot of the perpendicular does not (it used to be NaN)', () => {
    const r = ok(closestPointOnLine([1e300, 0, 0], L([0, 0, 0], [1e-300, 1e-300, 0])));
    expectAllFinite('point', r.point);
    expectCloseVec(r.point, [5e299, 5e299, 0], 1e-14, 1e300);
  });
});

describe('distancePointLine', () => {
  it('|v × w| / |v|, exact on small integers', () => {
    expect(ok(distancePointLine([0, 0, 2], L([0, 0, 0], [1, 1, 0])))).toBe(2);
    expect(ok(distancePointLine([0, 0, 5], L([0, 0, 0], [3, 4, 0])))).toBe(5);
    expect(ok(distancePointLine([5, 0, 0], L([0, 0, 0], [0, 3, 4])))).toBe(5);
    expect(ok(distancePointLine([7, 3, 9], L([7, 3, 1], [0, 7, 0])))).toBe(8);
  });
  it('2D: the determinant form', () => {
    expect(ok(distancePointLine([4, -3], L([0, 0], [3, 4])))).toBe(5);
    expect(ok(distancePointLine([0, 2], L([0, 0], [5, 0])))).toBe(2);
  });
  it('n-D: the rejection of w from v', () => {
    expect(ok(distancePointLine([0, 0, 0, 2], L([0, 0, 0, 0], [1, 0, 0, 0])))).toBe(2);
    expect(ok(distancePointLine([0, 0, 0, 2], L([0, 0, 0, 0], [1, 1, 1, 1])))).toBeCloseTo(Math.sqrt(3), 15);
  });
  it('a point on the line is at distance 0', () => {
    expect(ok(distancePointLine([2, 4, 6], L([0, 0, 0], [1, 2, 3])))).toBe(0);
  });
  it('distancePointLine reports a zero direction', () => {
    expect(distancePointLine([1, 2, 3], L([0, 0, 0], [0, 0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
    expect(distancePointLine([1, 2], L([0, 0], [-0, 0]))).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('very short and very long directions give the same distance', () => {
    for (const s of [1e-300, 1e-150, 1e150, 1e300]) {
      expect(ok(distancePointLine([0, 0, 5], L([0, 0, 0], [3 * s, 4 * s, 0])))).toBeCloseTo(5, 13);
      expect(ok(distancePointLine([0, 5], L([0, 0], [s, 0])))).toBeCloseTo(5, 13);
    }
  });
});

describe('signedDistancePointPlane, distancePointPlane, closestPointOnPlane', () => {
  const plane: Plane = { normal: [0, 0, 2], d: 2 }; // z = 1
  it('(N • p − d) / |N|, positive on the side N points to, exact on small integers', () => {
    expect(ok(signedDistancePointPlane([1, 2, 3], plane))).toBe(2);
    expect(ok(signedDistancePointPlane([1, 2, -3], plane))).toBe(-4);
    expect(ok(signedDistancePointPlane([3, 4, 5], { normal: [3, 4, 0], d: 5 }))).toBe(4);
  });
  it('a point on the plane is at distance 0', () => {
    expect(ok(signedDistancePointPlane([7, -8, 1], plane))).toBe(0);
  });
  it('distancePointPlane is the absolute value', () => {
    expect(ok(distancePointPlane([1, 2, -3], plane))).toBe(4);
    expect(ok(distancePointPlane([1, 2, 3], plane))).toBe(2);
  });
  it('closestPointOnPlane drops the perpendicular', () => {
    expect(ok(closestPointOnPlane([1, 2, 3], plane))).toEqual([1, 2, 1]);
    expect(ok(closestPointOnPlane([1, 2, 1], plane))).toEqual([1, 2, 1]);
  });
  it('signedDistancePointPlane reports a zero normal', () => {
    expect(signedDistancePointPlane([1, 2, 3], { normal: [0, 0, 0], d: 0 })).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('distancePointPlane reports a zero normal', () => {
    expect(distancePointPlane([1, 2, 3], { normal: [0, 0, 0], d: 1 })).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('closestPointOnPlane reports a zero normal', () => {
    expect(closestPointOnPlane([1, 2, 3], { normal: [0, 0, 0], d: 1 })).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('long normals: the distance and the foot stay finite (s · N used to overflow)', () => {
    const pl: Plane = { normal: [1e300, 1e300, 0], d: 0 };
    expect(ok(signedDistancePointPlane([1e300, 0, 0], pl))).toBeCloseTo(Math.SQRT1_2 * 1e300, -290);
    const foot = ok(closestPointOnPlane([1e300, 0, 0], pl));
    expectCloseVec(foot, [5e299, -5e299, 0], 1e-14, 1e300);
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [];
  for (const [fn, f] of Object.entries({ closestPointOnLine, distancePointLine }) as [string, (p: Vec, l: Line<Vec>) => unknown][]) {
    cases.push([fn, 'p', () => f([], L([0], [1]))]);
    // No line at all is named as a whole, as every core function taking a line, ray or plane does.
    cases.push([fn, 'line', () => f([1, 2], undefined as unknown as Line<Vec>)]);
    cases.push([fn, 'line.origin', () => f([1, 2], L([0, 0, 0], [1, 0, 0]))]);
    cases.push([fn, 'line.direction', () => f([1, 2, 3], L([0, 0, 0], [1, 0]))]);
    for (const bad of NON_FINITE) {
      cases.push([fn, 'p', () => f([1, bad, 3], L([0, 0, 0], [1, 0, 0]))]);
      cases.push([fn, 'line.origin', () => f([1, 2, 3], L([0, 0, bad], [1, 0, 0]))]);
      cases.push([fn, 'line.direction', () => f([1, 2], L([0, 0], [bad, 0]))]);
    }
  }
  const planeFns = { signedDistancePointPlane, distancePointPlane, closestPointOnPlane } as Record<string, (p: Vec3, pl: Plane) => unknown>;
  for (const [fn, f] of Object.entries(planeFns)) {
    cases.push([fn, 'p', () => f([1, 2] as unknown as Vec3, { normal: [0, 0, 1], d: 0 })]);
    cases.push([fn, 'plane', () => f([1, 2, 3], undefined as unknown as Plane)]);
    cases.push([fn, 'plane.normal', () => f([1, 2, 3], { normal: [0, 1] as unknown as Vec3, d: 0 })]);
    cases.push([fn, 'plane.d', () => f([1, 2, 3], { normal: [0, 0, 1] } as unknown as Plane)]);
    for (const bad of NON_FINITE) {
      cases.push([fn, 'p', () => f([bad, 2, 3], { normal: [0, 0, 1], d: 0 })]);
      cases.push([fn, 'plane.normal', () => f([1, 2, 3], { normal: [0, bad, 1], d: 0 })]);
      cases.push([fn, 'plane.d', () => f([1, 2, 3], { normal: [0, 0, 1], d: bad })]);
    }
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  const lineCase = vecPairAnyDim.chain(([o, v]) => fc.tuple(fc.constant(o), fc.constant(v), vecN(o.length))).filter(([, v]) => norm(v) > 1e-2);
  it('distancePointLine equals the distance to closestPointOnLine, whose offset is ⟂ v (2…6 dimensions)', () => {
    fc.assert(
      fc.property(lineCase, ([o, v, p]) => {
        const line = L(o, v);
        const d = ok(distancePointLine(p, line));
        const { point, t } = ok(closestPointOnLine(p, line));
        const scale = norm(subOf(p, o)) + norm(o) + 1;
        expect(close(d, norm(subOf(p, point)), 1e-12, scale)).toBe(true);
        expect(Math.abs(dotOf(subOf(p, point), v))).toBeLessThanOrEqual(1e-12 * scale * norm(v));
        expectCloseVec(point, o.map((x, i) => x + t * v[i]), 1e-15, scale);
      }),
      seeded(9001),
    );
  });
  it('t independence: scaling the direction by k ≠ 0 keeps the distance (and the foot); t scales by 1/k', () => {
    fc.assert(
      fc.property(lineCase, ordinary.filter((k) => Math.abs(k) > 1e-2), ([o, v, p], k) => {
        const a = ok(distancePointLine(p, L(o, v)));
        const b = ok(distancePointLine(p, L(o, v.map((x) => k * x))));
        const scale = norm(subOf(p, o)) + 1;
        expect(close(a, b, 1e-12, scale)).toBe(true);
        const f1 = ok(closestPointOnLine(p, L(o, v)));
        const f2 = ok(closestPointOnLine(p, L(o, v.map((x) => k * x))));
        expectCloseVec(f1.point, f2.point, 1e-12, scale + norm(o));
        expect(close(f2.t * k, f1.t, 1e-12, Math.abs(f1.t) + 1)).toBe(true);
      }),
      seeded(9002),
    );
  });
  it('moving the origin along the line keeps the distance', () => {
    fc.assert(
      fc.property(lineCase, ordinary, ([o, v, p], s) => {
        const a = ok(distancePointLine(p, L(o, v)));
        const b = ok(distancePointLine(p, L(o.map((x, i) => x + s * v[i]), v)));
        expect(close(a, b, 1e-11, norm(subOf(p, o)) + Math.abs(s) * norm(v) + 1)).toBe(true);
      }),
      seeded(9003),
    );
  });
  it('3D: |v × w| / |v| is the notes\' formula', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), vec3, (o, v, p) => {
        const w = subOf(p, o);
        const d = ok(distancePointLine(p, L(o, v)));
        expect(close(d, norm(crossOf(v, w)) / norm(v), 1e-13, norm(w) + 1e-300)).toBe(true);
      }),
      seeded(9004),
    );
  });
  it('plane: |signed| = distance, the foot is on the plane, and p − foot = signed · N̂', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), ordinary, (p, n, d) => {
        const plane = { normal: n, d };
        const s = ok(signedDistancePointPlane(p, plane));
        expect(ok(distancePointPlane(p, plane))).toBe(Math.abs(s));
        const foot = ok(closestPointOnPlane(p, plane));
        const scale = norm(p) + Math.abs(d) / norm(n) + 1;
        expect(Math.abs(ok(signedDistancePointPlane(foot, plane)))).toBeLessThanOrEqual(1e-12 * scale);
        expectCloseVec(subOf(p, foot), n.map((x) => (s * x) / norm(n)), 1e-12, scale);
      }),
      seeded(9005),
    );
  });
  it('plane: the signed distance is the length of the projection of p − a onto N, a any point of the plane', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), vec3, (p, n, a) => {
        const plane = { normal: n, d: dotOf(n, a) };
        const s = ok(signedDistancePointPlane(p, plane));
        expect(close(s, dotOf(subOf(p, a), n) / norm(n), 1e-12, norm(p) + norm(a) + 1)).toBe(true);
        // scaling the plane equation (N, d) by k > 0 keeps it, by k < 0 flips the sign
        const k = 3.5;
        expect(close(ok(signedDistancePointPlane(p, { normal: n.map((x) => k * x) as unknown as Vec3, d: k * plane.d })), s, 1e-12, norm(p) + norm(a) + 1)).toBe(true);
        expect(close(ok(signedDistancePointPlane(p, { normal: n.map((x) => -x) as unknown as Vec3, d: -plane.d })), -s, 1e-12, norm(p) + norm(a) + 1)).toBe(true);
      }),
      seeded(9006),
    );
  });
});

describe('differential tests against three.js', () => {
  it('Plane.distanceToPoint = signedDistancePointPlane (three: unit normal, constant = −d / |N|)', () => {
    // three's Plane is normal • P + constant = 0 with a unit normal; ours is N • P = d with any N:
    // the same plane is normal = N / |N|, constant = −d / |N|.
    fc.assert(
      fc.property(vec3, nonZeroVec3(), ordinary, (p, n, d) => {
        const ln = norm(n);
        const three = new THREE.Plane(new THREE.Vector3(n[0] / ln, n[1] / ln, n[2] / ln), -d / ln);
        const s = ok(signedDistancePointPlane(p, { normal: n, d }));
        expect(close(three.distanceToPoint(new THREE.Vector3(...p)), s, 1e-12, norm(p) + Math.abs(d) / ln + 1)).toBe(true);
        const foot = new THREE.Vector3();
        three.projectPoint(new THREE.Vector3(...p), foot);
        expectCloseVec(ok(closestPointOnPlane(p, { normal: n, d })), [foot.x, foot.y, foot.z], 1e-12, norm(p) + Math.abs(d) / ln + 1);
      }),
      seeded(9101),
    );
  });
  it('Line3.closestPointToPoint (unclamped) = closestPointOnLine, and its parameter = t', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), vec3, (o, v, p) => {
        const line = new THREE.Line3(new THREE.Vector3(...o), new THREE.Vector3(o[0] + v[0], o[1] + v[1], o[2] + v[2]));
        const P = new THREE.Vector3(...p);
        const out = new THREE.Vector3();
        line.closestPointToPoint(P, false, out);
        const ours = ok(closestPointOnLine(p, L(o, v)));
        const scale = norm(o) + norm(p) + 1;
        expectCloseVec(ours.point, [out.x, out.y, out.z], 1e-9, scale);
        expect(close(ours.t, line.closestPointToPointParameter(P, false), 1e-9, Math.abs(ours.t) + 1)).toBe(true);
        expect(close(ok(distancePointLine(p, L(o, v))), out.distanceTo(P), 1e-9, scale)).toBe(true);
      }),
      seeded(9102),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('every function of distances.ts on inputs from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, extreme, (p, o, v, d) => {
        const line = L(o, v);
        // The distance to a line is at most |p − origin|, and the foot is within 2 |p − origin|
        // of p: both representable.
        expectAllFinite('distancePointLine', distancePointLine(p, line));
        const c = closestPointOnLine(p, line);
        expectNoNaN('closestPointOnLine', c); // t = |w| / |v| may truly overflow
        if (c.kind === 'ok') expectAllFinite('closestPointOnLine.point', c.value.point);
        const plane = { normal: v, d };
        // (N • p − d) / |N| can truly exceed the range (d / |N| with a tiny N): never NaN.
        expectNoNaN('signedDistancePointPlane', signedDistancePointPlane(p, plane));
        expectNoNaN('distancePointPlane', distancePointPlane(p, plane));
        expectNoNaN('closestPointOnPlane', closestPointOnPlane(p, plane));
        // Through the origin (d = 0) the distance is at most |p|, the foot within |p| of p.
        expectAllFinite('signedDistancePointPlane (d = 0)', signedDistancePointPlane(p, { normal: v, d: 0 }));
        expectAllFinite('closestPointOnPlane (d = 0)', closestPointOnPlane(p, { normal: v, d: 0 }));
      }),
      seeded(9201),
    );
  });
  it('2D and 5D lines', () => {
    fc.assert(
      fc.property(fc.constantFrom(2, 5).chain((n) => fc.tuple(extremeVecN(n), extremeVecN(n), extremeVecN(n))), ([p, o, v]) => {
        expectAllFinite('distancePointLine', distancePointLine(p, L(o, v)));
        const c = closestPointOnLine(p, L(o, v));
        if (c.kind === 'ok') expectAllFinite('closestPointOnLine.point', c.value.point);
      }),
      seeded(9202),
    );
  });
});
