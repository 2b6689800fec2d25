import { describe, expect, it } from 'vitest';
import { intersectRayPlane, planeFromPointNormal, type Vec3 } from '../../src/core';
import { exactPlaneDistance, exactPlaneThrough, exactRayPlane, FLOAT32, qToDouble, surdToDouble, ulpsBetween } from '../../src/core/exact';
import { lensReport } from '../../src/features/lens/lens-states';
import { stateFor } from './support';

/** t = (D − N • P0) / (N • v), D = N • Q, verbatim in doubles, or in float32 with `f = Math.fround`. */
function plainT(P0: Vec3, v: Vec3, Q: Vec3, N: Vec3, f: (x: number) => number = (x) => x): number | null {
  const [p, w, q, n] = [P0, v, Q, N].map((a) => a.map(f));
  const dot = (a: number[], b: number[]) => f(f(f(a[0] * b[0]) + f(a[1] * b[1])) + f(a[2] * b[2]));
  const Nv = dot(n, w);
  return Nv === 0 ? null : f(f(dot(n, q) - dot(n, p)) / Nv);
}

describe('ray-plane lens: the numbers are the exact module and the three formulas', () => {
  const states = [
    stateFor('ray-plane'),
    stateFor('ray-plane', {}, true), // the preset: plane behind P0
    stateFor('ray-plane', { P0: [-2.1, -1.3, 4.7], v: [1.1, 0.45, -1.3], Q: [0.2, 0.1, 1.3], N: [1.3, 0.1, 2.2] }),
  ];
  for (const [i, s] of states.entries()) {
    it(`state ${i}`, () => {
      const [P0, v, Q, N] = (['P0', 'v', 'Q', 'N'] as const).map((k) => s[k] as Vec3);
      const rep = lensReport('ray-plane', s);
      const exact = exactRayPlane({ origin: P0, direction: v }, exactPlaneThrough(Q, N));
      if (!('t' in exact)) throw new Error('these states cross the plane');
      expect(rep.exact.value).toBe(qToDouble(exact.t));
      expect(rep.methods[0].value).toBe(plainT(P0, v, Q, N));
      expect(rep.methods[1].value).toBe(plainT(P0, v, Q, N, Math.fround));
      const plane = planeFromPointNormal(Q, N);
      const core = plane.kind === 'ok' ? intersectRayPlane({ origin: P0, direction: v }, plane.value) : null;
      expect(rep.methods[2].value).toBe(core && 't' in core ? core.t : null);
      expect(rep.methods[1].ulps).toBe(ulpsBetween(rep.methods[1].value!, exact.t, FLOAT32));
      for (const m of rep.methods) {
        expect(m.ulps64).toBe(ulpsBetween(m.value!, exact.t));
        expect(m.pointDistance).toBe(surdToDouble(exactPlaneDistance(m.point!, exactPlaneThrough(Q, N))));
      }
    });
  }
});

describe('ray-plane verdicts', () => {
  it('N • v = 0.1 + 0.2 − 0.3 ≠ 0 exactly: the core calls the ray parallel (its tolerance); the textbook is off by 2×', () => {
    const rep = lensReport('ray-plane', stateFor('ray-plane', { P0: [0, 0, 0], v: [0.1, 0.2, -0.3], Q: [0, 0, 1], N: [1, 1, 1] }));
    expect(rep.exact.answer).toMatch(/^hit/);
    expect(rep.methods[2].verdict).toMatchObject({ kind: 'false-miss', cause: 'tolerance' });
    expect(rep.methods[2].verdict!.message).toMatch(/parallel .*tolerance/);
    // The textbook's N • v = 5.55e-17 is twice the exact 2.78e-17: its t is half the true one.
    expect(rep.methods[0].verdict).toBeNull();
    expect(rep.methods[0].relativeError).toBeCloseTo(0.5, 10);
    expect(rep.readouts['ulps textbook']).toBeGreaterThan(1e15);
  });
  it('N • v = (1 − 2^-60) − 1 + 2^-60 = 0 exactly, 2^-60 in doubles: the textbook reports a false hit', () => {
    const rep = lensReport('ray-plane', stateFor('ray-plane', { P0: [0, 0, 0], v: [1 - 2 ** -30, -1, 2 ** -30], Q: [0, 0, 1], N: [1 + 2 ** -30, 1, 2 ** -30] }));
    expect(rep.exact.answer).toMatch(/parallel/);
    expect(rep.exact.value).toBeNull();
    expect(rep.methods[0].verdict).toMatchObject({ kind: 'false-hit', cause: 'rounding' });
    expect(rep.methods[0].value).toBe(2 ** 30);
    expect(rep.methods[2].verdict).toBeNull(); // the core calls it parallel, rightly
    expect(rep.readouts['ulps textbook']).toBeNull();
  });
  it('D = 0.1 + 0.2 rounds up to P0\'s 0.30000000000000004: exactly behind P0, the textbook says t = 0, a hit', () => {
    const rep = lensReport('ray-plane', stateFor('ray-plane', { P0: [0.1 + 0.2, 0, 0], v: [1, 0, 0], Q: [0.1, 0.2, 0], N: [1, 1, 0] }));
    expect(rep.exact.answer).toMatch(/behind/);
    expect(rep.methods[0].verdict).toMatchObject({ kind: 'behind-origin' });
    expect(rep.methods[0].value).toBe(0);
  });
});
