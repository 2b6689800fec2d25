import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/projection';
import { add, dot, projectOnto, projectOntoPlane, sub } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf } from './lib/ops-run';

describe('projection demo', () => {
  it('default: B = <1, 3, 3> onto A = <4, 0, 2>: p = (10 / 20) A = <2, 0, 1>, r = <−1, 3, 2>, p + r = B', () => {
    const out = run(demo, stateOf(demo));
    expect(out.readouts.p).toEqual([2, 0, 1]);
    expect(out.readouts.r).toEqual([-1, 3, 2]);
    expect(out.readouts['p + r']).toEqual([1, 3, 3]);
    expect(out.readouts['A•B']).toBe(10);
    expect(out.readouts['|A|²']).toBe(20);
    expect(out.formula.lines[0].substituted).toBe('\\dfrac{10}{20}\\, \\langle 4, 0, 2 \\rangle');
    expect(out.formula.lines[0].result).toBe('\\langle 2, 0, 1 \\rangle');
    expect(out.byKey('right')).toMatchObject({ kind: 'right-angle', at: [2, 0, 1] });
    expect(out.byKey('p')).toMatchObject({ label: 'p = proj_A B' });
  });

  it('preset: something the defaults do not show — a negative projection onto a vector that is not a unit vector', () => {
    const preset = presetState(demo);
    expect(preset).not.toEqual(stateOf(demo));
    const out = run(demo, preset);
    expect(out.readouts['A•B']).toBe(-5);
    expect(out.readouts['|A|²']).toBe(5);
    expect(out.readouts.p).toEqual([-2, -1, -0]);
    expect(out.readouts.r).toEqual([-1, 2, -2]);
    expect(out.formula.lines[0].substituted).toBe('\\dfrac{-5}{5}\\, \\langle 2, 1, 0 \\rangle');
    expect(out.formula.lines[0].result).toBe('\\langle -2, -1, 0 \\rangle');
    expect(out.byKey('right')).toMatchObject({ kind: 'right-angle', at: [-2, -1, -0] });
    // Its view looks across the plane of A and B (not edge-on): within 30° of its normal A × B.
    const v = demo.preset!.view as Vec3;
    const n: Vec3 = [-2, 4, 5];
    expect(dot(v, n) / Math.hypot(...v) / Math.hypot(...n)).toBeGreaterThan(Math.cos(Math.PI / 6));
  });

  it('plane mode: p = B − proj_N B lies in the plane, r = proj_N B, p + r = B', () => {
    const B: Vec3 = [1, 3, 3];
    const N: Vec3 = [0, 2, 1];
    const out = run(demo, stateOf(demo, { onto: 'N', B, N }));
    const p = out.readouts.p as Vec3;
    const r = out.readouts.r as Vec3;
    expect(dot(p, N)).toBeCloseTo(0, 12);
    expect(add(p, r)).toEqual(out.readouts['p + r']);
    (out.readouts['p + r'] as Vec3).forEach((x, i) => expect(x).toBeCloseTo(B[i], 12));
    expect(out.readouts['B•N']).toBe(9);
    expect(out.readouts['|N|²']).toBe(5);
    expect(out.readouts['A•B']).toBeNull();
    expect(out.byKey('plane')).toMatchObject({ kind: 'plane', normal: N, d: 0 });
    expect(out.byKey('right')).toBeDefined();
  });

  it('degenerate: A = 0 has no direction to project onto (warn, no p, r or right angle)', () => {
    const out = run(demo, stateOf(demo, { onto: 'A', A: [0, 0, 0] }));
    expect(out.formula.tone).toBe('warn');
    const core = projectOnto([1, 3, 3], [0, 0, 0]);
    expect(core.kind).toBe('degenerate');
    expect(out.formula.message).toBe(core.kind === 'degenerate' ? core.message : undefined);
    for (const k of ['p', 'r', 'right', 'A', 'A-line']) expect(out.byKey(k)).toBeUndefined();
    expect(out.readouts.p).toBeNull();
    expect(out.readouts.r).toBeNull();
  });

  it('degenerate: a plane with normal N = 0 (warn, no plane, p or r)', () => {
    const out = run(demo, stateOf(demo, { onto: 'N', N: [0, 0, 0] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('normal N is the zero vector');
    for (const k of ['plane', 'p', 'r', 'r-copy', 'right']) expect(out.byKey(k)).toBeUndefined();
    expect(out.readouts['p + r']).toBeNull();
  });

  it('N = 0 does not matter when projecting onto A', () => {
    const out = run(demo, stateOf(demo, { onto: 'A', N: [0, 0, 0] }));
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.p).toEqual([2, 0, 1]);
  });

  it('B ⟂ A: p = 0, the right angle is between A and B at the origin', () => {
    const out = run(demo, stateOf(demo, { onto: 'A', A: [1, 0, 0], B: [0, 2, 1] }));
    expect(out.readouts.p).toEqual([0, 0, 0]);
    expect(out.byKey('p')).toBeUndefined();
    expect(out.byKey('right')).toMatchObject({ at: [0, 0, 0], u: [1, 0, 0], v: [0, 2, 1] });
  });

  it('readouts equal the core for a non-trivial state, in both modes', () => {
    const A: Vec3 = [1.5, -2, 0.5];
    const B: Vec3 = [-1, 2.5, 3];
    const N: Vec3 = [0.25, 1, -2];
    const onA = run(demo, stateOf(demo, { onto: 'A', A, B, N }));
    const p = projectOnto(B, A);
    if (p.kind !== 'ok') throw new Error('projection expected');
    expect(onA.readouts.p).toEqual(p.value);
    expect(onA.readouts.r).toEqual(sub(B, p.value));
    const onN = run(demo, stateOf(demo, { onto: 'N', A, B, N }));
    const q = projectOntoPlane(B, N);
    const r = projectOnto(B, N);
    if (q.kind !== 'ok' || r.kind !== 'ok') throw new Error('projection expected');
    expect(onN.readouts.p).toEqual(q.value);
    expect(onN.readouts.r).toEqual(r.value);
    expect(allTex(onN.formula)).toContain('\\operatorname{proj}_N B');
  });
});
