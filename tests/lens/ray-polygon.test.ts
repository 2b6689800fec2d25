import { describe, expect, it } from 'vitest';
import { intersectRayPolygon, type Vec3 } from '../../src/core';
import { exactRayPolygon, qToDouble, ulpsBetween } from '../../src/core/exact';
import rayPolygonDemo from '../../src/demos/ray-polygon';
import { lensReport } from '../../src/features/lens/lens-states';
import { stateFor } from './support';

/** The notes' ray–polygon in doubles, written again: fan-sum N, D = N • p0, t, then n(i) • P ≤ n(i) • p(i). */
function plainRayPolygon(P0: Vec3, v: Vec3, pts: readonly Vec3[]): { t: number; inside: boolean } | null {
  const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  let N: Vec3 = [0, 0, 0];
  for (let i = 1; i + 1 < pts.length; i++) {
    const c = cross(sub(pts[i], pts[0]), sub(pts[i + 1], pts[0]));
    N = [N[0] + c[0], N[1] + c[1], N[2] + c[2]];
  }
  const Nv = dot(N, v);
  if (Nv === 0) return null;
  const t = (dot(N, pts[0]) - dot(N, P0)) / Nv;
  const P: Vec3 = [P0[0] + t * v[0], P0[1] + t * v[1], P0[2] + t * v[2]];
  const inside = pts.every((p, i) => {
    const n = cross(sub(pts[(i + 1) % pts.length], p), N);
    return dot(n, P) <= dot(n, p);
  });
  return { t, inside };
}

describe('ray-polygon lens', () => {
  const states = [
    stateFor('ray-polygon'),
    stateFor('ray-polygon', { P0: [0.31, 0.57, 5.3], v: [-0.27, 0.23, -2.1], p1: [2.1, -2.2, 0.55] }),
  ];
  for (const [i, s] of states.entries()) {
    it(`state ${i}: the numbers are the exact module, the notes' formulas and the core`, () => {
      const { ray, vertices } = rayPolygonDemo.compute(s);
      const rep = lensReport('ray-polygon', s);
      const exact = exactRayPolygon(ray, vertices);
      if (exact.kind !== 'hit') throw new Error('these states hit');
      const plain = plainRayPolygon(ray.origin, ray.direction, vertices)!;
      expect(rep.methods[0].value).toBe(plain.t);
      expect(rep.methods[0].answer).toMatch(plain.inside ? /^hit/ : /outside/);
      const core = intersectRayPolygon(ray, vertices);
      expect(rep.methods[2].value).toBe(core.kind === 'hit' ? core.t : null);
      expect(rep.exact.value).toBe(qToDouble(exact.t));
      for (const m of rep.methods) expect(m.ulps64).toBe(ulpsBetween(m.value!, exact.t));
      expect(rep.edges).toHaveLength(4);
      expect(rep.edges!.map((e) => e.exactSign)).toEqual(exact.tests!.kind !== 'degenerate' ? exact.tests!.tests.map((t) => t.sign) : []);
    });
  }
  it('its preset (a ray in the plane): the core and the exact reference use the edges; the textbook has no answer', () => {
    const rep = lensReport('ray-polygon', stateFor('ray-polygon', {}, true));
    expect(rep.exact.answer).toMatch(/in the plane/);
    expect(rep.methods[0].answer).toMatch(/no answer/);
    expect(rep.methods[0].value).toBeNull();
    expect(rep.methods[2].ulps).toBe(0);
    expect(rep.verdicts).toEqual([]);
  });
  it('a ray landing 7e-15 outside an edge: every float method calls it a hit (false hit); the core by its tolerance', () => {
    const rep = lensReport('ray-polygon', stateFor('ray-polygon', { P0: [0.301, 0.1, 5], v: [2 - 0.301, 0.37 - 0.1, -5], p0: [-2, -2, 0], p1: [2, -2, 0], p3: [-2, 2, 0], α: 1, β: 1 }));
    expect(rep.exact.answer).toMatch(/outside, exactly/);
    expect(rep.methods[0].verdict).toMatchObject({ kind: 'false-hit', cause: 'rounding' });
    expect(rep.methods[2].verdict).toMatchObject({ kind: 'false-hit', cause: 'tolerance' });
    expect(rep.methods[0].verdict!.message).toMatch(/outside edge 1/);
  });
});
