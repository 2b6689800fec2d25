import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/distance-point-plane';
import { closestPointOnPlane, distancePointPlane, planeFromPointNormal, projectOnto, signedDistancePointPlane, vectorBetween } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('distance-point-plane demo', () => {
  it('preset: N = <1,2,2>, D = 1, p = (2,3,4): (16 − 1) / 3 = 5', () => {
    const r = runPreset(demo);
    expect(r.readouts.D).toBe(1);
    expect(r.readouts['N • p']).toBe(16);
    expect(r.readouts['signed dist']).toBe(5);
    expect(r.readouts.dist).toBe(5);
    expect(r.readouts['p − a']).toEqual([1, 3, 4]);
    expect(r.tex).toContain('\\dfrac{15}{3}');
    expect(r.tex).toContain('x + 2y + 2z = 1');
    expect(r.formula.tone).toBe('ok');
    expect(r.formula.message).toMatch(/side N points to/);
  });

  it('draws the projection of p − a onto N, with a right angle, and the nearest point', () => {
    const r = runPreset(demo);
    const proj = r.readouts['proj_N (p − a)'] as number[];
    expect(proj.map((x) => x * 9)).toEqual([15, 30, 30].map((x) => expect.closeTo(x, 12)) as never);
    expect(drawable(r, 'proj')).toMatchObject({ kind: 'arrow', from: [1, 0, 0] });
    expect(drawable(r, 'perp')?.kind).toBe('right-angle');
    expect(drawable(r, 'foot')?.kind).toBe('point');
    expect(drawable(r, 'plane')).toMatchObject({ kind: 'plane', normal: [1, 2, 2], d: 1 });
  });

  it('which side: a point behind the plane gets a negative signed distance and says so', () => {
    const r = run(demo, { a: [1, 0, 0], N: [1, 2, 2], p: [0, -1, -1] });
    expect(r.readouts['signed dist']).toBe(-5 / 3);
    expect(r.readouts.dist).toBe(5 / 3);
    expect(r.formula.message).toMatch(/opposite to N/);
  });

  it('a point in the plane: distance 0, no drop segment', () => {
    const r = run(demo, { a: [1, 0, 0], N: [1, 2, 2], p: [1, 1, -1] });
    expect(r.readouts['signed dist']).toBe(0);
    expect(r.formula.message).toMatch(/lies in the plane/);
    expect(r.keys).not.toContain('drop');
  });

  it('degenerate: a zero normal N is no plane — warn, no plane, no projection', () => {
    const r = run(demo, { N: [0, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/zero vector/);
    for (const k of ['plane', 'N', 'proj', 'foot', 'drop']) expect(r.keys).not.toContain(k);
    expect(r.readouts.dist).toBeNull();
    expect(r.readouts['signed dist']).toBeNull();
  });

  it('readouts equal what the core computes', () => {
    const a: Vec3 = [0.5, -1.25, 2];
    const N: Vec3 = [-1.5, 0.75, 2.25];
    const p: Vec3 = [3, 1.5, -0.5];
    const r = run(demo, { a, N, p });
    const plane = planeFromPointNormal(a, N);
    if (plane.kind !== 'ok') throw new Error('expected a plane');
    const s = signedDistancePointPlane(p, plane.value);
    const d = distancePointPlane(p, plane.value);
    const f = closestPointOnPlane(p, plane.value);
    const pr = projectOnto(vectorBetween(a, p), N);
    if (s.kind !== 'ok' || d.kind !== 'ok' || f.kind !== 'ok' || pr.kind !== 'ok') throw new Error('expected values');
    expect(r.readouts.D).toBe(plane.value.d);
    expect(r.readouts['signed dist']).toBe(s.value);
    expect(r.readouts.dist).toBe(d.value);
    expect(r.readouts.foot).toEqual(f.value);
    expect(r.readouts['proj_N (p − a)']).toEqual(pr.value);
  });
});
