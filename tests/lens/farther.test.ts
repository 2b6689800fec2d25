import { describe, expect, it } from 'vitest';
import { add, cross, dot, length, sub, type Vec2, type Vec3 } from '../../src/core';
import rayPolygonDemo from '../../src/demos/ray-polygon';
import { FARTHER_STEPS } from '../../src/lens';
import { fartherSeries, fartherState, lensReport } from '../../src/features/lens/lens-states';
import { stateFor } from './support';

const OBLIQUE_SPHERE = stateFor('ray-sphere', { P0: [-4.3, 3.1, 0.7], v: [2.2, -0.3, 0.1], C: [1.1, 0.2, -0.3], r: 5.2 });

describe('fartherState: what moves and what stays', () => {
  it('ray-sphere: the distance of C along the ray grows 10^k-fold, its offset from the line stays', () => {
    const s = OBLIQUE_SPHERE;
    const P0 = s.P0 as Vec3, v = s.v as Vec3;
    const along = (C: Vec3) => dot(sub(C, P0), v) / length(v);
    const offset = (C: Vec3) => length(cross(sub(C, P0), v)) / length(v);
    for (const k of [1, 4, 9]) {
      const C = fartherState('ray-sphere', s, k).C as Vec3;
      expect(along(C) / along(s.C as Vec3)).toBeCloseTo(10 ** k, 12 - k);
      expect(Math.abs(offset(C) - offset(s.C as Vec3))).toBeLessThan(1e-15 * 10 ** k * 20);
      expect(fartherState('ray-sphere', s, k).r).toBe(s.r);
    }
  });
  it('ray-plane: t becomes 10^k t (the plane point scales about P0)', () => {
    const s = stateFor('ray-plane');
    for (const k of [2, 6]) expect(lensReport('ray-plane', fartherState('ray-plane', s, k)).exact.value).toBe(4 * 10 ** k);
  });
  it('ray-polygon: the shape stays (same edges), the polygon slides along the ray', () => {
    const s = stateFor('ray-polygon');
    const a = rayPolygonDemo.compute(s).vertices, b = rayPolygonDemo.compute(fartherState('ray-polygon', s, 3)).vertices;
    for (let i = 0; i < 4; i++) {
      const ea = sub(a[(i + 1) % 4], a[i]), eb = sub(b[(i + 1) % 4], b[i]);
      expect(length(sub(ea, eb))).toBeLessThan(1e-11);
    }
    expect(lensReport('ray-polygon', fartherState('ray-polygon', s, 3)).exact.answer).toMatch(/^hit/);
  });
  it('line-line: the crossing moves to P0 + 10^k t v0', () => {
    const s = stateFor('line-line');
    const t0 = lensReport('line-line', s).exact.value!;
    expect(lensReport('line-line', fartherState('line-line', s, 5)).exact.value! / t0).toBeCloseTo(1e5, 6);
  });
  it('point-in-polygon: the whole figure moves by (10^k − 1)(w, w), w the width', () => {
    const s = stateFor('point-in-polygon');
    const m = fartherState('point-in-polygon', s, 2);
    expect(m.P0).toEqual(add(s.P0 as Vec2, [99 * 6, 99 * 6]));
    expect(m.p).toEqual(add(s.p as Vec2, [99 * 6, 99 * 6]));
  });
  it('k = 0 is the state itself; k outside 0 … 9 or not an integer is misuse', () => {
    expect(fartherState('ray-sphere', OBLIQUE_SPHERE, 0)).toBe(OBLIQUE_SPHERE);
    expect(() => fartherState('ray-sphere', OBLIQUE_SPHERE, 10)).toThrow(/fartherState: k/);
    expect(() => fartherState('ray-sphere', OBLIQUE_SPHERE, 1.5)).toThrow(/fartherState: k/);
  });
});

describe('fartherSeries: the error of each method against k', () => {
  const series = fartherSeries('ray-sphere', OBLIQUE_SPHERE);
  it('has one value per k for each method', () => {
    expect(series.k).toEqual(FARTHER_STEPS);
    expect(series.factor).toEqual(FARTHER_STEPS.map((k) => 10 ** k));
    for (const m of ['textbook', 'float32', 'stable'] as const) {
      expect(series.ulps[m]).toHaveLength(10);
      expect(series.bitsLost[m]).toHaveLength(10);
      expect(series.verdicts[m]).toHaveLength(10);
    }
  });
  it('the textbook formula falls apart (bits lost grow, monotone-ish), the stable form holds (a few ulps at every k)', () => {
    const bits = series.bitsLost.textbook.filter((b): b is number => b !== null);
    expect(bits.length).toBeGreaterThanOrEqual(6);
    for (let i = 1; i < bits.length; i++) expect(bits[i]).toBeGreaterThanOrEqual(bits[i - 1] - 3);
    expect(bits[bits.length - 1]).toBeGreaterThan(bits[0] + 15);
    for (const u of series.ulps.stable) expect(u).toBeLessThanOrEqual(8);
    expect(series.verdicts.stable.every((v) => v === null)).toBe(true);
  });
  it('equals the lens run at each k', () => {
    const k = 6;
    const rep = lensReport('ray-sphere', fartherState('ray-sphere', OBLIQUE_SPHERE, k));
    expect(series.ulps.textbook[k]).toBe(rep.readouts['ulps textbook']);
    expect(series.ulps.float32[k]).toBe(rep.readouts['ulps float32']);
    expect(series.relativeError.stable[k]).toBe(rep.methods[2].relativeError);
  });
});
