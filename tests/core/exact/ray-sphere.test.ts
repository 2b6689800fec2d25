import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectRaySphere, type Ray, type Sphere, type Vec3 } from '../../../src/core';
import {
  exactRaySphere, exactSphereSurfaceDistance, qAdd, qCompare, qMul, qSign, qSub, surdSign, surdToDouble, ulpsBetween,
  Q_ZERO, type ExactRaySphereResult, type Surd,
} from '../../../src/core/exact';
import { expectMisuse } from '../helpers';
import { agreement, point3, seeded, small, uniform } from './support';

function hit(r: ExactRaySphereResult) {
  if (r.kind !== 'hit') throw new Error(`expected a hit, got ${r.kind} ${r.reason}`);
  return r;
}

/** a t² − 2 b t + c for t = p + q √r, exactly: [rational part, coefficient of √r]. */
function quadraticAt(t: Surd, a: typeof Q_ZERO, b: typeof Q_ZERO, c: typeof Q_ZERO) {
  const sq = qAdd(qMul(t.p, t.p), qMul(qMul(t.q, t.q), t.r)); // rational part of t²
  const rational = qAdd(qSub(qMul(a, sq), qMul(qAdd(b, b), t.p)), c);
  const irrational = qMul(t.q, qSub(qMul(a, t.p), b)); // (2 a p q − 2 b q) / 2
  return { rational, irrational: qSign(t.r) === 0 ? Q_ZERO : irrational };
}

describe('exactRaySphere: hand-checked cases', () => {
  const sphere: Sphere = { center: [0, 0, 10], radius: 1 };
  it('a ray along z with v = <0, 0, 2> hits at t = 4.5, the far side at 5.5', () => {
    const r = hit(exactRaySphere({ origin: [0, 0, 0], direction: [0, 0, 2] }, sphere));
    expect(surdToDouble(r.t)).toBe(4.5);
    expect(surdToDouble(r.other)).toBe(5.5);
    expect(r.inside).toBe(false);
    expect(r.tangent).toBe(false);
  });
  it('the default ray-sphere demo: P0 (−4, 3, 0), v <2, 0, 0>, C (1, 0, 0), r 5 → t = 0.5 and 4.5', () => {
    const r = hit(exactRaySphere({ origin: [-4, 3, 0], direction: [2, 0, 0] }, { center: [1, 0, 0], radius: 5 }));
    expect([surdToDouble(r.t), surdToDouble(r.other)]).toEqual([0.5, 4.5]);
  });
  it('a tangent ray hits exactly once (Δ = 0 exactly)', () => {
    const r = hit(exactRaySphere({ origin: [-5, 1, 10], direction: [1, 0, 0] }, sphere));
    expect(r.tangent).toBe(true);
    expect(surdToDouble(r.t)).toBe(5);
    expect(qSign(r.quadratic.disc)).toBe(0);
  });
  it('a ray passing 1 + 2^-52 from the centre misses, exactly (no real roots)', () => {
    const r = exactRaySphere({ origin: [-5, 1 + 2 ** -52, 10], direction: [1, 0, 0] }, sphere);
    expect(r.kind === 'miss' && r.reason).toBe('no-real-roots');
  });
  it('P0 inside: t is the far root, the other root is negative', () => {
    const r = hit(exactRaySphere({ origin: [0, 0, 10.5], direction: [0, 0, 1] }, sphere));
    expect(r.inside).toBe(true);
    expect(surdToDouble(r.t)).toBe(0.5);
    expect(surdToDouble(r.other)).toBe(-1.5);
  });
  it('P0 on the surface, pointing in: t = 0 exactly; pointing out: t = 0 is the far root (the core calls that inside too)', () => {
    const inward = hit(exactRaySphere({ origin: [0, 0, 9], direction: [0, 0, 1] }, sphere));
    expect(surdSign(inward.t)).toBe(0);
    expect(inward.inside).toBe(false);
    const outward = hit(exactRaySphere({ origin: [0, 0, 9], direction: [0, 0, -1] }, sphere));
    expect(surdSign(outward.t)).toBe(0);
    expect(outward.inside).toBe(true);
    expect(intersectRaySphere({ origin: [0, 0, 9], direction: [0, 0, -1] }, sphere)).toMatchObject({ kind: 'hit', t: 0, inside: true });
    expect(surdToDouble(outward.other)).toBe(-2);
  });
  it('a sphere behind the origin: both roots negative, exactly', () => {
    const r = exactRaySphere({ origin: [0, 0, 0], direction: [0, 0, -1] }, sphere);
    expect(r.kind === 'miss' && r.reason).toBe('behind-origin');
    expect(r.kind === 'miss' && r.roots && surdToDouble(r.roots.far)).toBe(-9);
  });
  it('v = 0 is degenerate; a negative radius and NaN are misuse', () => {
    expect(exactRaySphere({ origin: [0, 0, 0], direction: [0, 0, 0] }, sphere).kind).toBe('miss');
    expectMisuse(() => exactRaySphere({ origin: [0, 0, 0], direction: [0, 0, 1] }, { center: [0, 0, 0], radius: -1 }), 'exactRaySphere', 'sphere.radius');
    expectMisuse(() => exactRaySphere({ origin: [0, NaN, 0], direction: [0, 0, 1] }, sphere), 'exactRaySphere', 'ray.origin');
  });
  it('surface distance: exact sign and value (|p − C| − r)', () => {
    expect(surdToDouble(exactSphereSurfaceDistance([0, 0, 13], sphere))).toBe(2);
    expect(surdSign(exactSphereSurfaceDistance([0, 0, 9], sphere))).toBe(0);
    expect(surdSign(exactSphereSurfaceDistance([0, 2 ** -30, 9], sphere))).toBe(1);
    expect(surdToDouble(exactSphereSurfaceDistance([0, 2 ** -30, 9], sphere))).toBeCloseTo(2 ** -61, 30);
  });
});

describe('exactRaySphere: properties', () => {
  const scene = fc.record({ o: point3(), v: point3(), c: point3(), r: uniform(0, 50) });
  it('t is exactly a root of a t² − 2 b t + c = 0 (for the given doubles, rational inputs)', () => {
    fc.assert(fc.property(scene, ({ o, v, c, r }) => {
      const res = exactRaySphere({ origin: o, direction: v }, { center: c, radius: r });
      if (res.kind !== 'hit') return;
      const { a, b, c: k } = res.quadratic;
      for (const t of [res.t, res.other]) {
        const at = quadraticAt(t, a, b, k);
        expect(qSign(at.rational)).toBe(0);
        expect(qSign(at.irrational)).toBe(0);
      }
    }), seeded(401));
  });
  it('the choice is consistent: t ≥ 0, t ≤ other unless inside, and the roots are ordered', () => {
    fc.assert(fc.property(scene, ({ o, v, c, r }) => {
      const res = exactRaySphere({ origin: o, direction: v }, { center: c, radius: r });
      if (res.kind !== 'hit') return;
      expect(surdSign(res.t)).toBeGreaterThanOrEqual(0);
      expect(qCompare(res.roots.near.p, res.roots.far.p)).toBe(0);
      expect(surdSign(res.roots.far) >= surdSign(res.roots.near)).toBe(true);
      expect(res.inside).toBe(surdSign(res.other) < 0);
    }), seeded(402));
  });
  it('hits and misses agree with the core away from tangency', () => {
    fc.assert(fc.property(scene, ({ o, v, c, r }) => {
      const ray: Ray = { origin: o, direction: v };
      const e = exactRaySphere(ray, { center: c, radius: r });
      const k = intersectRaySphere(ray, { center: c, radius: r });
      if (e.kind === 'hit' || e.reason === 'no-real-roots') {
        const q = e.quadratic!;
        // Skip near-tangent scenes (|Δ| small relative to b²), where rounding may decide.
        fc.pre(Math.abs(surdToDouble({ p: q.disc, q: Q_ZERO, r: Q_ZERO })) > 1e-6 * surdToDouble({ p: qMul(q.b, q.b), q: Q_ZERO, r: Q_ZERO }));
      }
      expect(k.kind).toBe(e.kind);
    }), seeded(403));
  });
});

describe('exactRaySphere against the core (stable forms) on ordinary scenes', () => {
  it('integer scenes: the core is within 1 ulp in 80% of hits and never beyond 4', () => {
    const a = agreement(7, 400, (u) => {
      const int = () => Math.round((u() * 2 - 1) * 10);
      const o: Vec3 = [int(), int(), int()], c: Vec3 = [int(), int(), int()];
      const r = 0.5 + Math.abs(int()) / 4;
      const A = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
      if (Math.hypot(...A) < 2 * r) return null; // P0 well outside: the near root is well-conditioned
      const v: Vec3 = [A[0] + int() / 20, A[1] + int() / 20, A[2] + int() / 20];
      const k = intersectRaySphere({ origin: o, direction: v }, { center: c, radius: r });
      const e = exactRaySphere({ origin: o, direction: v }, { center: c, radius: r });
      return k.kind === 'hit' && e.kind === 'hit' ? [ulpsBetween(k.t, e.t)] : null;
    });
    expect(a.within1).toBeGreaterThan(0.8);
    expect(a.max).toBeLessThanOrEqual(4);
  });
  it('small-integer axis-aligned scenes are exact in both (0 ulps)', () => {
    fc.assert(fc.property(small, small, fc.integer({ min: 1, max: 9 }), (z0, zc, r) => {
      fc.pre(z0 < zc - r);
      const k = intersectRaySphere({ origin: [0, 0, z0], direction: [0, 0, 1] }, { center: [0, 0, zc], radius: r });
      const e = hit(exactRaySphere({ origin: [0, 0, z0], direction: [0, 0, 1] }, { center: [0, 0, zc], radius: r }));
      expect(k.kind === 'hit' && ulpsBetween(k.t, e.t)).toBe(0);
    }), seeded(404));
  });
});
