// Ray–plane (SPEC topic 21): t = (D − N • P0) / (N • v). Every branch by name, misuse, properties
// (on both objects, the exact rational answer, |v| independence, extreme inputs), and three.js's
// Ray.intersectPlane / Ray.distanceToPlane as a differential oracle.
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { intersectRayPlane, type Plane, type Ray, type Vec3 } from '../../../src/core';
import {
  RUNS, TOL, at, direction, dotV, expectClose, expectNear, expectSane, extremeNumber, extremeVec3, norm, point,
  powerOfTwo, scaleFactor, scaleV, uniform,
} from './support/arbitraries';
import { exactPlaneT } from './support/exact';

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });

describe('intersectRayPlane: every branch', () => {
  it('hit: t = (D − N • P0) / (N • v), with neither N nor v of unit length', () => {
    // Plane 2z = 8 (z = 4), from (1, 1, 0) along <0, 3, 2>: t = (8 − 0) / 4 = 2.
    expect(intersectRayPlane(ray([1, 1, 0], [0, 3, 2]), { normal: [0, 0, 2], d: 8 })).toEqual({ kind: 'hit', t: 2, point: [1, 7, 4] });
  });
  it('parallel: N • v = 0 and P0 off the plane', () => {
    expect(intersectRayPlane(ray([0, 0, 0], [1, 1, 0]), { normal: [0, 0, 1], d: 4 })).toMatchObject({ kind: 'miss', reason: 'parallel' });
  });
  it('in-plane: N • v = 0 and N • P0 = D', () => {
    expect(intersectRayPlane(ray([3, -2, 4], [1, 1, 0]), { normal: [0, 0, 1], d: 4 })).toMatchObject({ kind: 'miss', reason: 'in-plane' });
  });
  it('behind-origin carries the (negative) t at which the line meets the plane', () => {
    const r = intersectRayPlane(ray([0, 0, 0], [0, 0, 2]), { normal: [0, 0, 2], d: -8 });
    expect(r).toMatchObject({ kind: 'miss', reason: 'behind-origin', t: -2 });
  });
  it('zero normal: degenerate (no plane)', () => {
    expect(intersectRayPlane(ray([0, 0, 0], [0, 0, 1]), { normal: [0, 0, 0], d: 0 })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('zero direction: degenerate', () => {
    expect(intersectRayPlane(ray([0, 0, 0], [0, -0, 0]), { normal: [0, 0, 1], d: 4 })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('P0 on the plane, ray crossing it: t = 0 (not −0) whichever way it goes', () => {
    for (const v of [[0, 1, 1], [0, 1, -1]] as Vec3[]) {
      const r = intersectRayPlane(ray([5, 5, 4], v), { normal: [0, 0, 1], d: 4 });
      expect(r).toEqual({ kind: 'hit', t: 0, point: [5, 5, 4] });
      if (r.kind === 'hit') expect(Object.is(r.t, 0)).toBe(true);
    }
  });
  it('nearly parallel within the relative tolerance counts as parallel; a visible tilt does not', () => {
    expect(intersectRayPlane(ray([0, 0, 0], [1, 0, 1e-13]), { normal: [0, 0, 1], d: 4 })).toMatchObject({ reason: 'parallel' });
    const tilted = intersectRayPlane(ray([0, 0, 0], [1, 0, 1e-9]), { normal: [0, 0, 1], d: 4 });
    expect(tilted.kind).toBe('hit');
    expect((tilted as { t: number }).t / 4e9).toBeCloseTo(1, 12);
  });
  it('t beyond the floating-point range: degenerate, not Infinity', () => {
    expect(intersectRayPlane(ray([-1e300, 0, 0], [1e-11, 1, 0]), { normal: [1, 0, 0], d: 1e300 })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('a finite t whose point overflows: degenerate, not a hit at Infinity', () => {
    // The plane x = 1e308 from (0, 1.5e308, 0) along <1, 1, 0>: t = 1e308, but y = 2.5e308.
    const r = intersectRayPlane(ray([0, 1.5e308, 0], [1, 1, 0]), { normal: [1, 0, 0], d: 1e308 });
    expectSane(r);
    expect(r).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
});

describe('misuse throws, naming the argument', () => {
  const good = ray([0, 0, 0], [1, 0, 0]);
  const plane: Plane = { normal: [1, 0, 0], d: 2 };
  const call = (r: unknown, p: unknown) => () => intersectRayPlane(r as Ray, p as Plane);
  it('wrong tuple length', () => {
    expect(call(good, { normal: [1, 0], d: 2 })).toThrow(/intersectRayPlane: plane\.normal must have 3 components/);
    expect(call({ origin: [0, 0], direction: [1, 0, 0] }, plane)).toThrow(/intersectRayPlane: ray\.origin must have 3 components/);
  });
  it('NaN', () => {
    expect(call(good, { normal: [1, 0, 0], d: NaN })).toThrow(/intersectRayPlane: plane\.d must be a finite number, got NaN/);
    expect(call({ origin: [0, NaN, 0], direction: [1, 0, 0] }, plane)).toThrow(/ray\.origin\[1\] must be a finite number, got NaN/);
  });
  it('±Infinity', () => {
    expect(call(good, { normal: [1, 0, 0], d: -Infinity })).toThrow(/plane\.d must be a finite number, got -Infinity/);
    expect(call(good, { normal: [Infinity, 0, 0], d: 1 })).toThrow(/plane\.normal\[0\] must be a finite number, got Infinity/);
  });
  it('not an object', () => {
    expect(call(good, null)).toThrow(/intersectRayPlane: plane must be/);
    expect(call('ray', plane)).toThrow(/intersectRayPlane: ray must be/);
  });
  it('numbers written as strings (which JavaScript arithmetic would coerce) are refused', () => {
    expect(call({ origin: ['0', '0', '0'], direction: [1, 0, 0] }, plane)).toThrow(/intersectRayPlane: ray\.origin\[0\] must be a finite number/);
    expect(call(good, { normal: [1, 0, 0], d: '2' })).toThrow(/intersectRayPlane: plane\.d must be a finite number/);
    expect(call(good, { normal: [1, '0', 0], d: 2 })).toThrow(/intersectRayPlane: plane\.normal\[1\] must be a finite number/);
  });
});

/** A ray and a plane `N • P = d` (N of any length), the plane within ~10 of the origin. */
const planeCase = fc
  .record({ origin: point(10), dir: direction(), normal: direction(), offset: uniform(-10, 10) })
  .map(({ origin, dir, normal, offset }) => ({ ray: ray(origin, dir), plane: { normal, d: offset * norm(normal) } as Plane }));

/** |cos| of the angle between v and N. */
const cosine = (r: Ray, p: Plane) => Math.abs(dotV(r.direction, p.normal)) / (norm(r.direction) * norm(p.normal));
const scaleOf = (r: Ray, p: Plane, t = 0) => norm(r.origin) + Math.abs(p.d) / norm(p.normal) + Math.abs(t) * norm(r.direction);

describe('properties (seeded, 1,000 runs each)', () => {
  it('hits lie on the ray at t and on the plane', () => {
    let hits = 0;
    fc.assert(
      fc.property(planeCase, ({ ray: r, plane }) => {
        const res = intersectRayPlane(r, plane);
        if (res.kind !== 'hit') return;
        hits++;
        expect(res.t).toBeGreaterThanOrEqual(0);
        const scale = scaleOf(r, plane, res.t);
        expectNear(res.point, at(r, res.t), scale, 1e-15, 'the point is P0 + t v');
        expectClose(dotV(plane.normal, res.point) / norm(plane.normal), plane.d / norm(plane.normal), scale, TOL, 'N̂ • P = d / |N|');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(300);
  });

  it('t matches the exact rational answer (BigInt) to within the problem’s conditioning', () => {
    fc.assert(
      fc.property(planeCase, ({ ray: r, plane }) => {
        const cos = cosine(r, plane);
        fc.pre(cos > 1e-6);
        const exact = exactPlaneT(r.origin, r.direction, plane.normal, plane.d)!;
        const res = intersectRayPlane(r, plane);
        expect(res.kind === 'hit' ? 'hit' : (res as { reason: string }).reason).toBe(exact >= 0 ? 'hit' : 'behind-origin');
        const t = (res as { t: number }).t;
        // Distance along the ray = t |v|; its rounding error is ~eps · (the scene's size) / cos.
        expectClose(t * norm(r.direction), exact * norm(r.direction), scaleOf(r, plane) / cos, 1e-14, 't |v| vs exact');
      }),
      RUNS,
    );
  });

  it('t is independent of |v|: scaling v by k > 0 divides t by k; by a power of two, exactly', () => {
    fc.assert(
      fc.property(planeCase, scaleFactor, powerOfTwo, ({ ray: r, plane }, k, p2) => {
        fc.pre(cosine(r, plane) > 1e-9);
        const a = intersectRayPlane(r, plane);
        const b = intersectRayPlane(ray(r.origin, scaleV(r.direction, k)), plane);
        const c = intersectRayPlane(ray(r.origin, scaleV(r.direction, p2)), plane);
        expect(b.kind).toBe(a.kind);
        expect(c.kind).toBe(a.kind);
        const ta = (a as { t: number }).t, tb = (b as { t: number }).t, tc = (c as { t: number }).t;
        expectClose(tb * k * norm(r.direction), ta * norm(r.direction), scaleOf(r, plane) / cosine(r, plane), TOL, 't · k');
        expect(tc).toBe(ta / p2);
      }),
      RUNS,
    );
  });

  it('the side of P0 and the sign of N • v decide hit / behind-origin / parallel', () => {
    fc.assert(
      fc.property(planeCase, ({ ray: r, plane }) => {
        fc.pre(cosine(r, plane) > 1e-9);
        const side = dotV(plane.normal, r.origin) - plane.d; // > 0: on N's side
        fc.pre(Math.abs(side) > 1e-9 * scaleOf(r, plane) * norm(plane.normal));
        const towards = side * dotV(plane.normal, r.direction) < 0;
        expect(intersectRayPlane(r, plane).kind).toBe(towards ? 'hit' : 'miss');
      }),
      RUNS,
    );
  });
});

describe('differential: three.js Ray.intersectPlane / Ray.distanceToPlane (unit normal, constant = −d/|N|)', () => {
  it('agrees with ours on random ordinary inputs (away from parallel)', () => {
    const threeRay = new THREE.Ray();
    const threePlane = new THREE.Plane();
    const target = new THREE.Vector3();
    let hits = 0;
    fc.assert(
      fc.property(planeCase, ({ ray: r, plane }) => {
        fc.pre(cosine(r, plane) > 1e-9);
        const ln = norm(plane.normal);
        threeRay.origin.set(...r.origin);
        threeRay.direction.set(...r.direction); // distanceToPlane works in units of the given direction
        threePlane.normal.set(...plane.normal).normalize();
        threePlane.constant = -plane.d / ln;
        const t3 = threeRay.distanceToPlane(threePlane);
        const p3 = threeRay.intersectPlane(threePlane, target);
        const ours = intersectRayPlane(r, plane);
        const scale = scaleOf(r, plane) / cosine(r, plane);
        if (t3 === null) {
          expect(p3).toBeNull();
          expect(ours).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
          return;
        }
        if (ours.kind !== 'hit') throw new Error(`three hits at t = ${t3}, we report ${ours.reason}`);
        hits++;
        expectClose(ours.t * norm(r.direction), t3 * norm(r.direction), scale, 1e-12, 't vs three');
        expectNear(ours.point, p3!.toArray(), scale, 1e-12, 'point vs three');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(300);
  });
});

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('a plane behind the origin stays behind when its t underflows (positions 2^-1000, |v| 2^150: t ≈ −2^-1150)', () => {
    const s = 2 ** -1000;
    const r = ray([0, 0, 3 * s], [0, 2 ** 149, 2 ** 150]);
    expect(intersectRayPlane(r, { normal: [0, 0, 1], d: s })).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
    expect(intersectRayPlane(ray(r.origin, [0, 2 ** 149, -(2 ** 150)]), { normal: [0, 0, 1], d: s })).toMatchObject({ kind: 'hit', t: 0 });
  });
  it('every result is a miss/degenerate with a reason or a hit with finite t and point — never NaN', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, extremeNumber, (o, v, n, d) => {
        const res = intersectRayPlane(ray(o, v), { normal: n, d });
        expectSane(res);
        if (res.kind === 'miss' && res.reason === 'behind-origin') expect(Number.isFinite(res.t)).toBe(true);
      }),
      RUNS,
    );
  });
});
