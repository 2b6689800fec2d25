// Ray–ellipsoid (SPEC topic 20): scale by M = diag(1/a, 1/b, 1/c), intersect the unit sphere,
// keep t. Every branch by name, misuse, and properties (on both objects, equal half-axes = the
// sphere, |v| independence, extreme inputs).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectRayEllipsoid, intersectRaySphere, type Ellipsoid, type Ray, type Vec3 } from '../../../src/core';
import {
  RUNS, TOL, addV, at, direction, expectClose, expectNear, expectSane, extremeNonNegative, extremeVec3, norm,
  point, powerOfTwo, scaleFactor, scaleV, subV, uniform,
} from './support/arbitraries';

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });

describe('intersectRayEllipsoid: every branch', () => {
  const e: Ellipsoid = { center: [0, 0, 10], radii: [1, 2, 4] };
  it('hit from outside: the near root along z (half-axis c = 4), the other root, inside: false', () => {
    const r = intersectRayEllipsoid(ray([0, 0, 0], [0, 0, 2]), e);
    expect(r).toMatchObject({ kind: 'hit', t: 3, point: [0, 0, 6], other: { t: 7, point: [0, 0, 14] }, inside: false });
  });
  it('hit along x uses half-axis a: (−5, 0, 10) toward +x meets x = −1', () => {
    expect(intersectRayEllipsoid(ray([-5, 0, 10], [1, 0, 0]), e)).toMatchObject({ kind: 'hit', t: 4, point: [-1, 0, 10] });
  });
  it('no-real-roots: passes outside (inside the bounding sphere of radius 4, but outside the ellipsoid)', () => {
    expect(intersectRayEllipsoid(ray([-5, 2.5, 10], [1, 0, 0]), e)).toMatchObject({ kind: 'miss', reason: 'no-real-roots' });
  });
  it('behind-origin: the ellipsoid is behind P0', () => {
    expect(intersectRayEllipsoid(ray([0, 0, 20], [0, 0, 1]), e)).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
  });
  it('origin inside: the far root, inside: true, the other root negative', () => {
    const r = intersectRayEllipsoid(ray([0, 0, 10], [0, 1, 0]), e);
    expect(r).toMatchObject({ kind: 'hit', t: 2, point: [0, 2, 10], other: { t: -2 }, inside: true });
  });
  it('tangent: touches at (1, 0, 10)', () => {
    const r = intersectRayEllipsoid(ray([1, -5, 10], [0, 1, 0]), e);
    if (r.kind !== 'hit') throw new Error('expected a tangent hit');
    expect(r.t).toBeCloseTo(5, 12);
    expect(r.other.t).toBeCloseTo(5, 12);
  });
  it('zero half-axis: degenerate (flat: M does not exist), also for −0', () => {
    expect(intersectRayEllipsoid(ray([0, 0, 0], [0, 0, 1]), { center: [0, 0, 10], radii: [1, 0, 4] })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    expect(intersectRayEllipsoid(ray([0, 0, 0], [0, 0, 1]), { center: [0, 0, 10], radii: [-0, 1, 4] })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('zero direction: degenerate', () => {
    expect(intersectRayEllipsoid(ray([0, 0, 0], [0, 0, 0]), e)).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('too flat for the floating-point range: degenerate (P0 M overflows)', () => {
    expect(intersectRayEllipsoid(ray([0, 0, 0], [1, 0, 0]), { center: [1e10, 0, 0], radii: [1e-300, 1, 1] })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('equal half-axes: exactly the sphere of that radius', () => {
    const r = ray([1, 2, 3], [0.3, -0.2, 1]);
    const c: Vec3 = [2, 1, 9];
    expect(intersectRayEllipsoid(r, { center: c, radii: [2, 2, 2] })).toEqual(intersectRaySphere(r, { center: c, radius: 2 }));
  });
});

describe('misuse throws, naming the argument', () => {
  const good = ray([0, 0, 0], [1, 0, 0]);
  const e: Ellipsoid = { center: [5, 0, 0], radii: [1, 1, 1] };
  const call = (r: unknown, el: unknown) => () => intersectRayEllipsoid(r as Ray, el as Ellipsoid);
  it('wrong tuple length', () => {
    expect(call(good, { center: [5, 0, 0], radii: [1, 1] })).toThrow(/intersectRayEllipsoid: ellipsoid\.radii must have 3 components/);
    expect(call({ origin: [0, 0, 0, 0], direction: [1, 0, 0] }, e)).toThrow(/intersectRayEllipsoid: ray\.origin must have 3 components/);
  });
  it('NaN', () => {
    expect(call(good, { center: [5, NaN, 0], radii: [1, 1, 1] })).toThrow(/ellipsoid\.center\[1\] must be a finite number, got NaN/);
  });
  it('±Infinity', () => {
    expect(call(good, { center: [5, 0, 0], radii: [1, Infinity, 1] })).toThrow(/ellipsoid\.radii\[1\] must be a finite number, got Infinity/);
    expect(call({ origin: [0, 0, 0], direction: [-Infinity, 0, 0] }, e)).toThrow(/ray\.direction\[0\] must be a finite number, got -Infinity/);
  });
  it('negative half-axis (a RangeError naming which)', () => {
    expect(call(good, { center: [5, 0, 0], radii: [1, 1, -2] })).toThrow(RangeError);
    expect(call(good, { center: [5, 0, 0], radii: [1, 1, -2] })).toThrow(/intersectRayEllipsoid: ellipsoid\.radii\[2\] must be ≥ 0, got -2/);
  });
  it('not an object', () => {
    expect(call(good, null)).toThrow(/intersectRayEllipsoid: ellipsoid must be/);
    expect(call(undefined, e)).toThrow(/intersectRayEllipsoid: ray must be/);
  });
});

/** A ray and an ellipsoid with half-axes in [0.1, 8]; half the rays aimed near it. */
const ellipsoidCase = fc
  .record({
    origin: point(10), center: point(10), radii: fc.tuple(uniform(0.1, 8), uniform(0.1, 8), uniform(0.1, 8)),
    aim: point(3), dir: direction(), aimed: fc.boolean(),
  })
  .map(({ origin, center, radii, aim, dir, aimed }) => {
    const towards = subV(addV(center, aim), origin);
    const d = aimed && norm(towards) > 1e-3 ? scaleV(towards, norm(dir) / norm(towards)) : dir;
    return { ray: ray(origin, d), ellipsoid: { center, radii } as Ellipsoid };
  });

/** |(P − C) M|: 1 on the surface. */
const level = (p: Vec3, e: Ellipsoid) => norm([(p[0] - e.center[0]) / e.radii[0], (p[1] - e.center[1]) / e.radii[1], (p[2] - e.center[2]) / e.radii[2]]);
const scaleOf = (r: Ray, e: Ellipsoid, t = 0) =>
  (norm(r.origin) + norm(e.center) + Math.max(...e.radii) + Math.abs(t) * norm(r.direction)) / Math.min(...e.radii);

describe('properties (seeded, 1,000 runs each)', () => {
  it('hits lie on the ray at t and on the ellipsoid (both roots)', () => {
    let hits = 0;
    fc.assert(
      fc.property(ellipsoidCase, ({ ray: r, ellipsoid }) => {
        const res = intersectRayEllipsoid(r, ellipsoid);
        if (res.kind !== 'hit') return;
        hits++;
        expect(res.t).toBeGreaterThanOrEqual(0);
        for (const p of [res, res.other]) {
          expectNear(p.point, at(r, p.t), norm(r.origin) + Math.abs(p.t) * norm(r.direction), 1e-15, 'the point is P0 + t v');
          expectClose(level(p.point, ellipsoid), 1, scaleOf(r, ellipsoid, p.t), TOL, '|(P − C) M| = 1');
        }
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(300);
  });

  it('equal half-axes agree with the sphere of that radius', () => {
    fc.assert(
      fc.property(ellipsoidCase, ({ ray: r, ellipsoid }) => {
        const radius = ellipsoid.radii[0];
        const a = intersectRayEllipsoid(r, { center: ellipsoid.center, radii: [radius, radius, radius] });
        const b = intersectRaySphere(r, { center: ellipsoid.center, radius });
        expect(a.kind).toBe(b.kind);
        if (a.kind === 'hit' && b.kind === 'hit') {
          const lv = norm(r.direction);
          expectClose(a.t * lv, b.t * lv, scaleOf(r, { center: ellipsoid.center, radii: [radius, radius, radius] }) * radius, TOL, 't');
        }
      }),
      RUNS,
    );
  });

  it('t is independent of |v|: scaling v by k > 0 divides t by k; by a power of two, exactly', () => {
    fc.assert(
      fc.property(ellipsoidCase, scaleFactor, powerOfTwo, ({ ray: r, ellipsoid }, k, p2) => {
        const a = intersectRayEllipsoid(r, ellipsoid);
        const b = intersectRayEllipsoid(ray(r.origin, scaleV(r.direction, k)), ellipsoid);
        const c = intersectRayEllipsoid(ray(r.origin, scaleV(r.direction, p2)), ellipsoid);
        expect(c.kind).toBe(a.kind);
        if (a.kind === 'hit' && c.kind === 'hit') expect(c.t).toBe(a.t / p2);
        // A generic k rounds v M differently: only near tangency may the kind change.
        if (a.kind === 'hit' && b.kind === 'hit') {
          const lv = norm(r.direction);
          expectClose(b.t * k * lv, a.t * lv, scaleOf(r, ellipsoid, a.t) * Math.min(...ellipsoid.radii), 1e-10, 't · k');
        }
      }),
      RUNS,
    );
  });
});

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('every result is a miss/degenerate with a reason or a hit with finite t and point — never NaN', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, fc.tuple(extremeNonNegative, extremeNonNegative, extremeNonNegative), (o, v, c, radii) => {
        expectSane(intersectRayEllipsoid(ray(o, v), { center: c, radii }));
      }),
      RUNS,
    );
  });
});
