// Ray–sphere, algebraic (SPEC topic 18) and geometric (topic 19): every branch by name, misuse,
// properties (on both objects, the two methods agree, |v| independence, extreme inputs),
// three.js as a differential oracle, and the accuracy the stable forms buy (exact BigInt answers).
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  intersectRaySphere, intersectRaySphereGeometric,
  type Ray, type RaySphereResult, type Sphere, type Vec3,
} from '../../../src/core';
import {
  RUNS, TOL, addV, at, crossV, direction, dotV, expectClose, expectNear, expectSane, extremeNonNegative,
  extremeVec3, nearby, norm, point, powerOfTwo, scaleFactor, scaleV, subV, uniform,
} from './support/arbitraries';
import { exactSphereRoots, exactSphereT } from './support/exact';

const both = [
  ['algebraic', (ray: Ray, sphere: Sphere) => intersectRaySphere(ray, sphere)],
  ['geometric', (ray: Ray, sphere: Sphere) => intersectRaySphereGeometric(ray, sphere)],
] as const;

const ray = (origin: Vec3, direction: Vec3): Ray => ({ origin, direction });

function hit(r: RaySphereResult) {
  if (r.kind !== 'hit') throw new Error(`expected a hit, got ${r.kind} (${r.reason}: ${r.message})`);
  return r;
}

describe('intersectRaySphere and intersectRaySphereGeometric: every branch', () => {
  describe.each(both)('%s', (_, intersect) => {
    it('hit from outside: the smallest t ≥ 0, its point, the other root, inside: false', () => {
      const r = hit(intersect(ray([0, 0, 0], [0, 0, 2]), { center: [0, 3, 10], radius: 5 }));
      expect(r.t).toBeCloseTo(3, 14); // distances 10 ∓ 4 along v̂, |v| = 2
      expect(r.other.t).toBeCloseTo(7, 14);
      expect(r.inside).toBe(false);
      expectNear(r.point, [0, 0, 6], 10, 1e-15);
      expectNear(r.other.point, [0, 0, 14], 10, 1e-15);
    });
    it('no-real-roots: the line passes outside the sphere', () => {
      expect(intersect(ray([0, 0, 0], [1, 0, 0]), { center: [5, 3, 0], radius: 2 })).toMatchObject({ kind: 'miss', reason: 'no-real-roots' });
    });
    it('behind-origin: both roots negative (the sphere is behind P0)', () => {
      expect(intersect(ray([0, 0, 0], [1, 0, 0]), { center: [-5, 0, 0], radius: 2 })).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
    });
    it('zero direction: degenerate', () => {
      expect(intersect(ray([0, 0, 0], [0, 0, 0]), { center: [5, 0, 0], radius: 2 })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
      expect(intersect(ray([0, 0, 0], [-0, 0, -0]), { center: [5, 0, 0], radius: 2 })).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    });
    it('tangent: a double root, t = other.t, the touching point', () => {
      const r = hit(intersect(ray([-5, 1, 0], [1, 0, 0]), { center: [0, 0, 0], radius: 1 }));
      expect(r.t).toBeCloseTo(5, 14);
      expect(r.other.t).toBeCloseTo(5, 14);
      expectNear(r.point, [0, 1, 0], 5, 1e-15);
    });
    it('origin inside: the far root, inside: true, the other root negative', () => {
      const r = hit(intersect(ray([1, 0, 0], [2, 0, 0]), { center: [0, 0, 0], radius: 3 }));
      expect(r.inside).toBe(true);
      expect(r.t).toBe(1); // exits at x = 3
      expect(r.point).toEqual([3, 0, 0]);
      expect(r.other.t).toBe(-2); // the line entered at x = −3
    });
    it('origin on the surface, pointing in: t = 0 and the exit as the other root', () => {
      const r = hit(intersect(ray([0, 0, 0], [0, 0, 1]), { center: [0, 0, 5], radius: 5 }));
      expect(r.t).toBe(0);
      expect(r.point).toEqual([0, 0, 0]);
      expect(r.other.t).toBe(10);
    });
    it('origin on the surface, pointing out: t = 0, the other root behind', () => {
      const r = hit(intersect(ray([0, 0, 0], [0, 0, -1]), { center: [0, 0, 5], radius: 5 }));
      expect(r.t).toBe(0);
      expect(r.other.t).toBe(-10);
    });
    it('origin on the surface, tangent there: t = 0 twice', () => {
      const r = hit(intersect(ray([0, 5, 0], [3, 0, 0]), { center: [0, 0, 0], radius: 5 }));
      expect(r.t).toBe(0);
      expect(r.other.t).toBe(0);
    });
    it('zero radius: a point sphere is hit only through its centre', () => {
      expect(hit(intersect(ray([0, 0, 0], [2, 0, 0]), { center: [4, 0, 0], radius: 0 })).t).toBe(2);
      expect(intersect(ray([0, 0, 0], [2, 0, 0]), { center: [4, 1, 0], radius: 0 })).toMatchObject({ reason: 'no-real-roots' });
    });
    it('a finite t whose point overflows (a sphere reaching past 1.8e308): degenerate, not a hit at Infinity', () => {
      const r = intersect(ray([1.5e308, 0, 0], [1, 0, 0]), { center: [1.5e308, 0, 0], radius: 1e308 });
      expectSane(r);
      expect(r).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    });
    it('t beyond the floating-point range: degenerate, not Infinity', () => {
      const r = intersect(ray([0, 0, 0], [1e-300, 0, 0]), { center: [1e10, 0, 0], radius: 1 }); // t ≈ 1e310
      expect(r).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    });
  });

  describe('geometric only (topic 19)', () => {
    it('the early exit q > r: no-real-roots with steps A, R, s, q and no h', () => {
      const r = intersectRaySphereGeometric(ray([0, 0, 0], [0, 0, 2]), { center: [0, 6, 8], radius: 5 });
      expect(r).toMatchObject({ kind: 'miss', reason: 'no-real-roots' });
      if (r.kind !== 'miss' || !r.steps) throw new Error('expected a miss with steps');
      expect(r.steps.A).toEqual([0, 6, 8]);
      expect(r.steps.R).toEqual([0, 0, 8]);
      expect(r.steps.s).toBe(8);
      expect(r.steps.q).toBe(6);
      expect('h' in r.steps).toBe(false);
    });
    it('a hit reports steps A, R, s, q, h in world units, t = (s ∓ h) / |v|', () => {
      const r = intersectRaySphereGeometric(ray([0, 0, 0], [0, 0, 2]), { center: [0, 3, 10], radius: 5 });
      if (r.kind !== 'hit') throw new Error('expected a hit');
      expect(r.steps).toEqual({ A: [0, 3, 10], R: [0, 0, 10], s: 10, q: 3, h: 4 });
      expect(r.t).toBeCloseTo((10 - 4) / 2, 14);
      expect(r.other.t).toBeCloseTo((10 + 4) / 2, 14);
    });
    it('signedProjection: false reproduces the notes’ pitfall: a ray pointing away is reported as a hit', () => {
      const away = ray([0, 0, 0], [0, 0, -1]);
      const sphere: Sphere = { center: [0, 0, 10], radius: 1 };
      expect(intersectRaySphereGeometric(away, sphere)).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
      expect(intersectRaySphere(away, sphere)).toMatchObject({ kind: 'miss', reason: 'behind-origin' });
      const wrong = intersectRaySphereGeometric(away, sphere, { signedProjection: false });
      if (wrong.kind !== 'hit') throw new Error('the pitfall should report a hit');
      expect(wrong.steps.s).toBe(10); // |R|, not the signed −10
      expect(wrong.t).toBe(9); // the "hit" at (0, 0, −9): nowhere near the sphere
      expect(wrong.point).toEqual([0, 0, -9]);
    });
    it('signedProjection: false agrees with the default when the ray points toward the sphere', () => {
      const toward = ray([0, 0, 0], [0, 0, 1]);
      const sphere: Sphere = { center: [0, 1, 10], radius: 2 };
      expect(intersectRaySphereGeometric(toward, sphere, { signedProjection: false })).toEqual(intersectRaySphereGeometric(toward, sphere));
    });
    it('the early exit happens before h is computed, for either sign convention', () => {
      const r = intersectRaySphereGeometric(ray([0, 0, 0], [0, 0, -1]), { center: [0, 6, 8], radius: 5 }, { signedProjection: false });
      expect(r).toMatchObject({ kind: 'miss', reason: 'no-real-roots', steps: { s: 8, q: 6 } });
    });
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const good = ray([0, 0, 0], [1, 0, 0]);
  const sphere: Sphere = { center: [5, 0, 0], radius: 1 };
  describe.each([
    ['intersectRaySphere', intersectRaySphere],
    ['intersectRaySphereGeometric', intersectRaySphereGeometric],
  ] as const)('%s', (name, f) => {
    const call = (r: unknown, s: unknown) => () => f(r as Ray, s as Sphere);
    it('wrong tuple length', () => {
      expect(call({ origin: [0, 0], direction: [1, 0, 0] }, sphere)).toThrow(new RegExp(`${name}: ray\\.origin must have 3 components`));
      expect(call(good, { center: [5, 0, 0, 0], radius: 1 })).toThrow(/sphere\.center must have 3 components/);
      expect(call({ origin: [0, 0, 0], direction: [1, 0, 0, 0] }, sphere)).toThrow(/ray\.direction must have 3 components/);
    });
    it('NaN', () => {
      expect(call({ origin: [0, 0, 0], direction: [1, NaN, 0] }, sphere)).toThrow(/ray\.direction\[1\] must be a finite number, got NaN/);
      expect(call(good, { center: [5, 0, 0], radius: NaN })).toThrow(/sphere\.radius must be a finite number/);
    });
    it('±Infinity', () => {
      expect(call({ origin: [Infinity, 0, 0], direction: [1, 0, 0] }, sphere)).toThrow(/ray\.origin\[0\] must be a finite number, got Infinity/);
      expect(call(good, { center: [5, -Infinity, 0], radius: 1 })).toThrow(/sphere\.center\[1\] must be a finite number, got -Infinity/);
      expect(call(good, { center: [5, 0, 0], radius: Infinity })).toThrow(/sphere\.radius/);
    });
    it('negative radius (a RangeError)', () => {
      expect(call(good, { center: [5, 0, 0], radius: -1 })).toThrow(RangeError);
      expect(call(good, { center: [5, 0, 0], radius: -1 })).toThrow(new RegExp(`${name}: sphere\\.radius must be ≥ 0, got -1`));
    });
    it('not an object / not a tuple', () => {
      expect(call(null, sphere)).toThrow(new RegExp(`${name}: ray must be`));
      expect(call(good, undefined)).toThrow(new RegExp(`${name}: sphere must be`));
      expect(call({ origin: '0,0,0', direction: [1, 0, 0] }, sphere)).toThrow(/ray\.origin must be a tuple of numbers/);
    });
    it('numbers written as strings (which JavaScript arithmetic would coerce) are refused', () => {
      expect(call({ origin: [0, 0, 0], direction: ['1', 0, 0] }, sphere)).toThrow(new RegExp(`${name}: ray\\.direction\\[0\\] must be a finite number`));
      expect(call(good, { center: [5, 0, 0], radius: '1' })).toThrow(/sphere\.radius must be a finite number/);
      expect(call(good, { center: [5, 0, '0'], radius: 1 })).toThrow(/sphere\.center\[2\] must be a finite number/);
    });
  });
});

// ---------------------------------------------------------------------------------------------
// Properties on ordinary inputs.

/** A ray and a sphere; half the rays are aimed near the sphere so that many hit. */
const sphereCase = fc
  .record({ origin: point(10), center: point(10), radius: uniform(0.05, 8), aim: point(4), dir: direction(), aimed: fc.boolean() })
  .map(({ origin, center, radius, aim, dir, aimed }) => {
    const towards = subV(addV(center, aim), origin);
    const d = aimed && norm(towards) > 1e-3 ? scaleV(towards, norm(dir) / norm(towards)) : dir;
    return { ray: ray(origin, d), sphere: { center, radius } as Sphere };
  });

/** Distance from the centre to the ray's line, in plain doubles (for skipping near-tangent cases). */
function lineDistance(r: Ray, s: Sphere): number {
  const a = subV(s.center, r.origin);
  return norm(crossV(a, r.direction)) / norm(r.direction);
}

function scaleOf(r: Ray, s: Sphere, t = 0): number {
  return norm(r.origin) + norm(s.center) + s.radius + Math.abs(t) * norm(r.direction);
}

describe('properties (seeded, 1,000 runs each)', () => {
  it('hits lie on the ray at t and on the sphere, for both methods (and so does the other root)', () => {
    let hits = 0;
    fc.assert(
      fc.property(sphereCase, ({ ray: r, sphere }) => {
        for (const [, intersect] of both) {
          const res = intersect(r, sphere);
          if (res.kind !== 'hit') continue;
          hits++;
          for (const p of [res, res.other]) {
            const scale = scaleOf(r, sphere, p.t);
            expectNear(p.point, at(r, p.t), scale, 1e-15, 'the point is P0 + t v');
            expectClose(norm(subV(p.point, sphere.center)), sphere.radius, scale, TOL, '|P − C| = r');
          }
          expect(res.t).toBeGreaterThanOrEqual(0);
          if (!res.inside) expect(res.other.t).toBeGreaterThanOrEqual(res.t);
          else expect(res.other.t).toBeLessThanOrEqual(0);
        }
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(600); // the generator aims: the property is not vacuous
  });

  it('inside ⇔ |P0 − C| < r (away from the surface)', () => {
    fc.assert(
      fc.property(sphereCase, ({ ray: r, sphere }) => {
        const dist = norm(subV(r.origin, sphere.center));
        fc.pre(Math.abs(dist - sphere.radius) > 1e-9 * scaleOf(r, sphere));
        const res = intersectRaySphere(r, sphere);
        if (dist < sphere.radius) expect(res).toMatchObject({ kind: 'hit', inside: true });
        else if (res.kind === 'hit') expect(res.inside).toBe(false);
      }),
      RUNS,
    );
  });

  it('the algebraic and geometric methods agree: same kind and reason, t equal to 1e-12 relative (away from tangency)', () => {
    let compared = 0;
    fc.assert(
      fc.property(sphereCase, ({ ray: r, sphere }) => {
        const scale = scaleOf(r, sphere);
        // Near tangency the discriminant is ill-conditioned: either answer is right within the band.
        fc.pre(Math.abs(lineDistance(r, sphere) - sphere.radius) > 1e-9 * scale);
        const alg = intersectRaySphere(r, sphere);
        const geo = intersectRaySphereGeometric(r, sphere);
        expect(geo.kind).toBe(alg.kind);
        if (alg.kind !== 'hit' || geo.kind !== 'hit') {
          expect((geo as { reason: string }).reason).toBe((alg as { reason: string }).reason);
          return;
        }
        compared++;
        const lv = norm(r.direction);
        // t in units of |v|: relative to the scene's size (t itself may be ~0 at the surface).
        expectClose(geo.t * lv, alg.t * lv, Math.max(Math.abs(alg.t) * lv, scale * 1e-3), TOL, 't');
        expectClose(geo.other.t * lv, alg.other.t * lv, Math.max(Math.abs(alg.other.t) * lv, scale * 1e-3), TOL, 'other.t');
        expect(geo.inside).toBe(alg.inside);
      }),
      RUNS,
    );
    expect(compared).toBeGreaterThan(300);
  });

  it('near tangency the two methods may disagree on hit/miss only within a tolerance band', () => {
    // Rays whose line passes at q = r (1 + δ) from the centre, |δ| ≤ 1e-10: either answer is
    // acceptable, but a reported hit must lie on the sphere to within the band.
    fc.assert(
      fc.property(point(10), direction(), uniform(0.1, 5), uniform(-1e-10, 1e-10), (o, d, radius, delta) => {
        const u = scaleV(d, 1 / norm(d));
        const p0 = crossV(u, Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]);
        const perp = scaleV(p0, 1 / norm(p0));
        const foot = addV(o, scaleV(u, 3 + 2 * radius)); // the closest point of the line to C, ahead of P0
        const sphere: Sphere = { center: addV(foot, scaleV(perp, radius * (1 + delta))), radius };
        const r = ray(o, d);
        for (const res of [intersectRaySphere(r, sphere), intersectRaySphereGeometric(r, sphere)]) {
          expectSane(res);
          if (res.kind === 'hit') {
            expectClose(norm(subV(res.point, sphere.center)), radius, scaleOf(r, sphere, res.t), 1e-9, 'near-tangent hit on the sphere');
          } else {
            expect(res.reason).toBe('no-real-roots');
          }
        }
      }),
      RUNS,
    );
  });

  it('t is independent of |v|: scaling v by k > 0 divides t by k (both methods)', () => {
    fc.assert(
      fc.property(sphereCase, scaleFactor, ({ ray: r, sphere }, k) => {
        fc.pre(Math.abs(lineDistance(r, sphere) - sphere.radius) > 1e-9 * scaleOf(r, sphere));
        const scaled = ray(r.origin, scaleV(r.direction, k));
        for (const [, intersect] of both) {
          const a = intersect(r, sphere);
          const b = intersect(scaled, sphere);
          expect(b.kind).toBe(a.kind);
          if (a.kind === 'hit' && b.kind === 'hit') {
            const lv = norm(r.direction);
            expectClose(b.t * k * lv, a.t * lv, scaleOf(r, sphere, a.t), TOL, 't · k');
            expectClose(b.other.t * k * lv, a.other.t * lv, scaleOf(r, sphere, a.other.t), TOL, 'other.t · k');
            expectNear(b.point, a.point, scaleOf(r, sphere, a.t));
          }
        }
      }),
      RUNS,
    );
  });

  it('scaling the scene by 2^j (|j| ≤ 150, across the internal 2^±100 scaling threshold) scales t by 2^j exactly', () => {
    fc.assert(
      fc.property(sphereCase, fc.integer({ min: -150, max: 150 }), fc.integer({ min: -150, max: 150 }), ({ ray: r, sphere }, j, jv) => {
        const k = 2 ** j, kv = 2 ** jv;
        const scaled = ray(scaleV(r.origin, k), scaleV(r.direction, kv));
        const s2: Sphere = { center: scaleV(sphere.center, k), radius: sphere.radius * k };
        for (const [, intersect] of both) {
          const a = intersect(r, sphere);
          const b = intersect(scaled, s2);
          expect(b.kind).toBe(a.kind);
          if (a.kind === 'hit' && b.kind === 'hit') {
            expect(b.t).toBe((a.t * k) / kv);
            expect(b.other.t).toBe((a.other.t * k) / kv);
            expect(b.inside).toBe(a.inside);
          }
        }
      }),
      RUNS,
    );
  });

  it('scaling v by a power of two divides t by it exactly (both methods)', () => {
    fc.assert(
      fc.property(sphereCase, powerOfTwo, ({ ray: r, sphere }, k) => {
        const scaled = ray(r.origin, scaleV(r.direction, k));
        for (const [, intersect] of both) {
          const a = intersect(r, sphere);
          const b = intersect(scaled, sphere);
          expect(b.kind).toBe(a.kind);
          if (a.kind === 'hit' && b.kind === 'hit') {
            expect(b.t).toBe(a.t / k);
            expect(b.other.t).toBe(a.other.t / k);
          }
        }
      }),
      RUNS,
    );
  });
});

describe('differential: three.js Ray.intersectSphere (unit directions; point or null; far point from inside)', () => {
  it('agrees with ours on random ordinary inputs (away from tangency)', () => {
    const threeRay = new THREE.Ray();
    const threeSphere = new THREE.Sphere();
    const target = new THREE.Vector3();
    let hits = 0;
    fc.assert(
      fc.property(sphereCase, ({ ray: r, sphere }) => {
        const scale = scaleOf(r, sphere);
        fc.pre(Math.abs(lineDistance(r, sphere) - sphere.radius) > 1e-6 * scale);
        fc.pre(Math.abs(norm(subV(r.origin, sphere.center)) - sphere.radius) > 1e-6 * scale);
        threeRay.origin.set(...r.origin);
        threeRay.direction.set(...r.direction).normalize(); // three assumes |direction| = 1; ours does not
        threeSphere.center.set(...sphere.center);
        threeSphere.radius = sphere.radius;
        const theirs = threeRay.intersectSphere(threeSphere, target);
        const ours = intersectRaySphere(r, sphere);
        if (theirs === null) {
          expect(ours.kind).toBe('miss');
          return;
        }
        if (ours.kind !== 'hit') throw new Error(`three hits at ${theirs.toArray()}, we report ${ours.kind} (${ours.reason})`);
        hits++;
        expectNear(ours.point, theirs.toArray(), scale, 1e-9, 'hit point vs three');
        // three's distance along its unit direction is our t · |v|.
        expectClose(ours.t * norm(r.direction), theirs.distanceTo(threeRay.origin), scale, 1e-9, 't |v| vs three');
      }),
      RUNS,
    );
    expect(hits).toBeGreaterThan(300);
  });
});

// ---------------------------------------------------------------------------------------------
// Accuracy: the stable forms (Haines et al.) against the textbook formula, with exact answers.

/** The notes' quadratic verbatim in doubles (what the issue calls the naive form). */
function naiveT(r: Ray, s: Sphere): number | null {
  const a = subV(s.center, r.origin);
  const v = r.direction;
  const qa = dotV(v, v);
  const qb = dotV(a, v);
  const qc = dotV(a, a) - s.radius * s.radius;
  const disc = qb * qb - qa * qc;
  if (disc < 0) return null;
  const t0 = (qb - Math.sqrt(disc)) / qa;
  const t1 = (qb + Math.sqrt(disc)) / qa;
  return t0 >= 0 ? t0 : t1 >= 0 ? t1 : null;
}

/** A unit-direction ray from the origin and a unit sphere `far` away, its line offset by q from C. */
function farCase(g: Vec3, q: number, far: number): { r: Ray; s: Sphere } {
  const d = scaleV(g, 1 / norm(g));
  const w0 = crossV(d, Math.abs(d[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]);
  const w = scaleV(w0, 1 / norm(w0));
  return { r: ray([0, 0, 0], d), s: { center: addV(scaleV(d, far), scaleV(w, q)), radius: 1 } };
}

describe('accuracy: a unit sphere far away (the issue demands the stable forms)', () => {
  it('the ray from the origin toward (1e7, 0, 0), radius 1: t = 1e7 − 1 exactly (both methods)', () => {
    const r = ray([0, 0, 0], [1, 0, 0]);
    const s: Sphere = { center: [1e7, 0, 0], radius: 1 };
    expect(hit(intersectRaySphere(r, s)).t).toBe(1e7 - 1);
    expect(hit(intersectRaySphereGeometric(r, s)).t).toBe(1e7 - 1);
    expect(hit(intersectRaySphere(r, s)).other.t).toBe(1e7 + 1);
  });

  it('integer geometry: a sphere of radius 5 at 1e9 along <3, 4, 0>: t = (1e9 − 5) / 5 = 199999999 exactly; the textbook formula is off by 1', () => {
    const r = ray([0, 0, 0], [3, 4, 0]);
    const s: Sphere = { center: [6e8, 8e8, 0], radius: 5 };
    expect(hit(intersectRaySphere(r, s)).t).toBe(199999999);
    expect(hit(intersectRaySphereGeometric(r, s)).t).toBe(199999999);
    expect(naiveT(r, s)).toBe(2e8); // b² − ac cancels completely: 1e18 − 25 rounds to 1e18
  });

  it('the exact reference itself: BigInt roots match hand-computed ones', () => {
    expect(exactSphereRoots([0, 0, 0], [0, 0, 2], [0, 3, 10], 5)).toEqual([3, 7]);
    expect(exactSphereT([0, 0, 0], [1, 0, 0], [1e7, 0, 0], 1)).toBe(1e7 - 1);
    expect(exactSphereT([0, 0, 0], [3, 4, 0], [6e8, 8e8, 0], 5)).toBe(199999999);
    expect(exactSphereRoots([0, 0, 0], [1, 0, 0], [5, 3, 0], 2)).toBeNull();
  });

  it('oblique unit-direction rays at 1e7: ours within 4 ulps of the exact answer; the textbook formula ≥ 1000× worse', () => {
    let worstOurs = 0, worstGeo = 0, worstNaive = 0;
    fc.assert(
      fc.property(point(1).filter((g) => norm(g) > 0.1), uniform(0, 0.9), (g, q) => {
        const { r, s } = farCase(g, q, 1e7);
        const exact = exactSphereT(r.origin, r.direction, s.center, s.radius);
        fc.pre(exact !== null);
        const ours = hit(intersectRaySphere(r, s));
        const geo = hit(intersectRaySphereGeometric(r, s));
        const errOurs = Math.abs(ours.t - exact!) / exact!;
        const errGeo = Math.abs(geo.t - exact!) / exact!;
        expect(errOurs).toBeLessThanOrEqual(4 * Number.EPSILON);
        expect(errGeo).toBeLessThanOrEqual(4 * Number.EPSILON);
        const naive = naiveT(r, s);
        worstOurs = Math.max(worstOurs, errOurs);
        worstGeo = Math.max(worstGeo, errGeo);
        worstNaive = Math.max(worstNaive, naive === null ? Infinity : Math.abs(naive - exact!) / exact!);
      }),
      RUNS,
    );
    expect(worstOurs).toBeLessThan(1e-15);
    expect(worstNaive).toBeGreaterThan(1e-12);
    expect(worstNaive).toBeGreaterThan(1000 * Math.max(worstOurs, worstGeo));
  });

  it('a grazing ray at 1e7 (q ≥ 0.9999 r): ours hits with the chord right to 1e-4; the textbook form misses or gets it wrong', () => {
    // Grazing is ill-conditioned: q carries an absolute error of ~1 ulp of 1e7 whatever the method,
    // and the chord 2h = 2 sqrt(r² − q²) amplifies it by q / h ≈ 70. So ours is held to 1e-13
    // relative in t and 1e-4 in the chord; the textbook form is off by far more, or misses.
    let naiveWrong = 0, cases = 0;
    fc.assert(
      fc.property(point(1).filter((g) => norm(g) > 0.1), uniform(0.9999, 0.99999), (g, q) => {
        const { r, s } = farCase(g, q, 1e7);
        const roots = exactSphereRoots(r.origin, r.direction, s.center, s.radius);
        fc.pre(roots !== null && roots[0] > 0);
        cases++;
        const [t0, t1] = roots!;
        for (const res of [intersectRaySphere(r, s), intersectRaySphereGeometric(r, s)]) {
          const ours = hit(res);
          expect(Math.abs(ours.t - t0) / t0).toBeLessThanOrEqual(1e-13);
          expect(Math.abs(ours.other.t - t1) / t1).toBeLessThanOrEqual(1e-13);
          expect(Math.abs(ours.other.t - ours.t - (t1 - t0)) / (t1 - t0)).toBeLessThanOrEqual(1e-4);
        }
        const naive = naiveT(r, s);
        if (naive === null || Math.abs(naive - t0) > 1e-2 * (t1 - t0)) naiveWrong++;
      }),
      RUNS,
    );
    expect(naiveWrong).toBeGreaterThan(cases / 2);
  });

  it('three.js (unit directions) is orders of magnitude less accurate than ours at 1e7', () => {
    const threeRay = new THREE.Ray();
    const threeSphere = new THREE.Sphere();
    const target = new THREE.Vector3();
    let worstOurs = 0, worstThree = 0;
    for (let i = 0; i < 100; i++) {
      const g: Vec3 = [Math.cos(i), Math.sin(i * 1.3), Math.cos(i * 0.7) + 0.2];
      const { r, s } = farCase(g, (i % 10) / 12, 1e7);
      const exact = exactSphereT(r.origin, r.direction, s.center, 1)!;
      const ours = hit(intersectRaySphere(r, s));
      threeRay.origin.set(...r.origin);
      threeRay.direction.set(...r.direction);
      threeSphere.center.set(...s.center);
      threeSphere.radius = 1;
      const p = threeRay.intersectSphere(threeSphere, target)!;
      worstOurs = Math.max(worstOurs, Math.abs(ours.t - exact));
      worstThree = Math.max(worstThree, Math.abs(dotV(p.toArray(), r.direction) - exact));
    }
    expect(worstOurs).toBeLessThan(4e-9); // a couple of ulps of 1e7
    expect(worstThree).toBeGreaterThan(1000 * worstOurs);
  });
});

// ---------------------------------------------------------------------------------------------
// Extreme values.

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('every result is a miss/degenerate with a reason or a hit with finite t and point — never NaN', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, extremeNonNegative, (o, v, c, radius) => {
        const r = ray(o, v);
        const s: Sphere = { center: c, radius };
        expectSane(intersectRaySphere(r, s));
        expectSane(intersectRaySphereGeometric(r, s));
        expectSane(intersectRaySphereGeometric(r, s, { signedProjection: false }));
      }),
      RUNS,
    );
  });

  it('an origin a few ulps from the centre (tiny, even subnormal, A = C − P0) is still handled', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, fc.integer({ min: -4, max: 4 }), extremeNonNegative, (c, v, ulps, radius) => {
        const o: Vec3 = [nearby(c[0], ulps), nearby(c[1], -ulps), c[2]];
        for (const res of [intersectRaySphere(ray(o, v), { center: c, radius }), intersectRaySphereGeometric(ray(o, v), { center: c, radius })]) {
          expectSane(res);
        }
      }),
      RUNS,
    );
  });

  it('a tiny sphere around a tiny offset: A subnormal, the origin inside', () => {
    // C − P0 = 2^-1049 (subnormal), radius 2^-1040: the origin is inside, t ≈ 2^-1040.
    const o: Vec3 = [1e-300, 0, 0];
    const c: Vec3 = [1e-300 + 2 ** -1049, 0, 0]; // the next double: C − P0 = 2^-1049, subnormal
    expect(c[0] - o[0]).toBe(2 ** -1049);
    for (const [, intersect] of both) {
      const res = intersect(ray(o, [1, 0, 0]), { center: c, radius: 2 ** -1040 });
      expectSane(res);
      expect(res.kind).toBe('hit');
    }
  });

  it('P0 on a huge sphere, v tiny and tangent: t = 0 twice (the scale factors 2^997 / 2^-996 must not meet 0 · ∞)', () => {
    for (const [, intersect] of both) {
      const res = intersect(ray([0, 0, 0], [1e-300, 0, 0]), { center: [0, 1e300, 0], radius: 1e300 });
      expectSane(res);
      expect(res).toMatchObject({ kind: 'hit', t: 0, other: { t: 0 } });
    }
  });

  it('a huge sphere (r = 1e300) hit from far inside: finite t for both methods', () => {
    for (const [, intersect] of both) {
      const res = intersect(ray([0, 5e299, 0], [1, 0, 0]), { center: [0, 0, 0], radius: 1e300 });
      expectSane(res);
      const h = hit(res);
      expect(h.inside).toBe(true);
      expect(h.t / (Math.sqrt(0.75) * 1e300)).toBeCloseTo(1, 12);
    }
  });
});
