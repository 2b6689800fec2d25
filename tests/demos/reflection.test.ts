import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/reflection';
import { angleBetween, length, projectOnto, reflect, sub } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('reflection demo', () => {
  it('preset: N = <2,2,0>, L = <0,2,0> → p = <1,1,0>, q = <1,−1,0>, R = <2,0,0>, |R| = |L| = 2', () => {
    const r = runPreset(demo);
    expect(r.readouts['N•L']).toBe(4);
    expect(r.readouts.p).toEqual([1, 1, 0]);
    expect(r.readouts.q).toEqual([1, -1, 0]);
    expect(r.readouts.R).toEqual([2, 0, 0]);
    expect(r.readouts['|R|']).toBe(2);
    expect(r.readouts['|L|']).toBe(2);
    expect(r.readouts['θL°']).toBeCloseTo(45, 12);
    expect(r.readouts['θR°']).toBeCloseTo(45, 12);
    expect(r.tex).toContain('45^\\circ = 45^\\circ');
    expect(r.formula.tone).toBe('ok');
  });

  it('default: non-unit N = <0,1.5,0> is divided by |N|² = 2.25', () => {
    const r = run(demo);
    expect(r.readouts.p).toEqual([0, 2, 0]);
    expect(r.readouts.R).toEqual([2, 2, -1]);
    expect(r.readouts['|R|']).toBe(3);
    expect(r.tex).toContain('\\dfrac{3}{2.25}');
  });

  it('draws p, q twice, R, the surface patch, a right angle and two equal angles', () => {
    const r = run(demo);
    expect(drawable(r, 'R')).toMatchObject({ kind: 'arrow', from: [0, 0, 0], to: [2, 2, -1] });
    expect(drawable(r, 'q1')).toMatchObject({ kind: 'arrow', from: [-2, 2, 1], to: [0, 2, 0] });
    expect(drawable(r, 'q2')).toMatchObject({ kind: 'arrow', from: [0, 2, 0], to: [2, 2, -1] });
    expect(drawable(r, 'surface')).toMatchObject({ kind: 'plane', normal: [0, 1.5, 0], d: 0 });
    expect(drawable(r, 'perp')?.kind).toBe('right-angle');
    const a = drawable(r, 'in');
    const b = drawable(r, 'out');
    expect(a?.kind).toBe('angle');
    expect(b?.kind).toBe('angle');
    expect(a?.label?.replace(/^θ = /, '')).toBe(b?.label?.replace(/^θ = /, ''));
  });

  it('degenerate: a zero normal N — warn, no surface, no R', () => {
    const r = run(demo, { N: [0, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/zero normal/);
    for (const k of ['surface', 'N', 'p', 'R', 'q1', 'q2', 'in', 'out']) expect(r.keys).not.toContain(k);
    expect(r.readouts.R).toBeNull();
  });

  it('light behind the surface (N • L < 0) is reported', () => {
    const r = run(demo, { L: [1, -2, 0], N: [0, 1, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/behind/);
    expect((r.readouts.R as number[]).map((x) => x + 0)).toEqual([-1, -2, 0]);
  });

  it('L lying in the surface (N • L = 0): named in the panel and on L and R — the light only grazes, R = −L', () => {
    const r = run(demo, { L: [2, 0, 1], N: [0, 1.5, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/^N • L = 0: L lies in the surface, so the light only grazes it/);
    expect(r.readouts.R).toEqual([-2, 0, -1]);
    expect(drawable(r, 'L')).toMatchObject({ label: 'L (in the surface)' });
    expect(drawable(r, 'R')).toMatchObject({ label: 'R = −L (in the surface)' });
    // Up to the core's tolerance: a rounding error off the surface is still in it.
    const near = run(demo, { L: [0.1 * 3, 0.1 + 0.2 - 0.3, 0.7], N: [0, 1, 0] });
    expect(near.formula.message).toMatch(/L lies in the surface/);
    // A visible tilt is not.
    expect(run(demo, { L: [2, 0.01, 1], N: [0, 1.5, 0] }).formula.tone).toBe('ok');
  });

  it('L along N reflects onto itself; no angle arcs for a zero angle', () => {
    const r = run(demo, { L: [0, 3, 0], N: [0, 1, 0] });
    expect(r.readouts.R).toEqual([0, 3, 0]);
    expect(r.keys).not.toContain('in');
    expect(r.keys).not.toContain('perp');
  });

  it('degenerate: a zero L has no direction — warn, no arrows', () => {
    const r = run(demo, { L: [0, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/zero vector/);
    for (const k of ['L', 'R', 'q1', 'q2', 'in', 'out']) expect(r.keys).not.toContain(k);
  });

  it('readouts equal what the core computes', () => {
    const L: Vec3 = [1.25, 2, -0.5];
    const N: Vec3 = [0.3, 1.7, 0.4];
    const r = run(demo, { L, N });
    const R = reflect(L, N);
    const p = projectOnto(L, N);
    if (R.kind !== 'ok' || p.kind !== 'ok') throw new Error('expected values');
    expect(r.readouts.R).toEqual(R.value);
    expect(r.readouts.p).toEqual(p.value);
    expect(r.readouts.q).toEqual(sub(p.value, L));
    expect(r.readouts['|R|']).toBe(length(R.value));
    expect(r.readouts['|R|'] as number).toBeCloseTo(length(L), 12);
    const a = angleBetween(L, N);
    const b = angleBetween(R.value as Vec3, N);
    if (a.kind !== 'ok' || b.kind !== 'ok') throw new Error('expected angles');
    expect(r.readouts['θL°']).toBe((a.value * 180) / Math.PI);
    expect(r.readouts['θR°']).toBe((b.value * 180) / Math.PI);
    expect(r.readouts['θR°'] as number).toBeCloseTo(r.readouts['θL°'] as number, 10);
  });
});
