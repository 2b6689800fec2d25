import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/add-scale';
import { add, scale } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf, zeroArrows } from './lib/ops-run';

describe('add-scale demo', () => {
  it("preset: the notes' <2, 4, −1> + <5, 1, 6> = <7, 5, 5> (k = 1)", () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts['A + kB']).toEqual([7, 5, 5]);
    expect(out.readouts['A + B']).toEqual([7, 5, 5]);
    expect(out.formula.lines[1].substituted).toBe('\\langle 2, 4, -1 \\rangle + \\langle 5, 1, 6 \\rangle');
    expect(out.formula.lines[1].result).toBe('\\langle 7, 5, 5 \\rangle');
    expect(out.byKey('sum')).toMatchObject({ kind: 'arrow', to: [7, 5, 5], label: 'A + B' });
    expect(out.byKey('chain-0')).toMatchObject({ from: [2, 4, -1], to: [7, 5, 5] });
  });

  it("the notes' <2, 5, 1> * 3 = <6, 15, 3>: B = <2, 5, 1>, k = 3, drawn as A + B + B + B", () => {
    const out = run(demo, stateOf(demo, { A: [1, 0, 0], B: [2, 5, 1], k: 3 }));
    expect(out.readouts.kB).toEqual([6, 15, 3]);
    expect(out.formula.lines[0].substituted).toBe('3\\,\\langle 2, 5, 1 \\rangle');
    expect(out.formula.lines[0].result).toBe('\\langle 6, 15, 3 \\rangle');
    expect(allTex(out.formula)).toContain('A + 3B = A + B + B + B');
    expect(out.keys.filter((k) => k?.startsWith('chain-'))).toEqual(['chain-0', 'chain-1', 'chain-2']);
    expect(out.byKey('chain-2')).toMatchObject({ to: [7, 15, 3] });
  });

  it('negative, fractional k: A − 1.5B = A − B − 0.5B, ending at A + kB', () => {
    const out = run(demo, stateOf(demo, { A: [2, 1, 0], B: [2, 0, 2], k: -1.5 }));
    expect(out.readouts['A + kB']).toEqual([-1, 1, -3]);
    expect(out.byKey('chain-0')).toMatchObject({ label: '−B', to: [0, 1, -2] });
    expect(out.byKey('chain-1')).toMatchObject({ label: '−0.5B', to: [-1, 1, -3] });
    expect(out.byKey('sum')).toMatchObject({ label: 'A − 1.5B' });
    expect(allTex(out.formula)).toContain('A - 1.5B = A - B - 0.5B');
  });

  it('parallel check: A = 2B and A = −B are parallel, with c', () => {
    expect(run(demo, stateOf(demo, { A: [2, 4, 6], B: [1, 2, 3] })).readouts.c).toBeCloseTo(2, 12);
    const opposite = run(demo, stateOf(demo, { A: [-1, 0.5, 2], B: [1, -0.5, -2] }));
    expect(opposite.readouts.c).toBeCloseTo(-1, 12);
    expect(allTex(opposite.formula)).toContain('A = -1\\,B');
    const not = run(demo, stateOf(demo));
    expect(not.readouts.c).toBeNull();
    expect(allTex(not.formula)).toContain('no number c gives A = cB');
  });

  it('B = 0: nothing to walk, so no B arrow and no chain (no arrows to nowhere)', () => {
    const out = run(demo, stateOf(demo, { B: [0, 0, 0], k: 3 }));
    expect(out.byKey('B')).toBeUndefined();
    expect(out.keys.some((k) => k?.startsWith('chain-'))).toBe(false);
    expect(zeroArrows(out.drawables)).toEqual([]);
    expect(out.readouts['A + kB']).toEqual(out.readouts['A + B']);
    expect(allTex(out.formula)).toContain('B = 0 = 0\\,A');
  });

  it('A + kB = 0: the result is drawn as a point at the origin, not an arrow', () => {
    const out = run(demo, stateOf(demo, { A: [2, -2, 1], B: [1, -1, 0.5], k: -2 }));
    expect(out.byKey('sum')).toBeUndefined();
    expect(out.byKey('sum-zero')).toMatchObject({ kind: 'point', at: [0, 0, 0] });
    expect(zeroArrows(out.drawables)).toEqual([]);
  });

  it('readouts equal the core for a non-trivial state', () => {
    const A: Vec3 = [1.25, -3, 0.5];
    const B: Vec3 = [-0.75, 2, 1.5];
    const out = run(demo, stateOf(demo, { A, B, k: 2.5 }));
    expect(out.readouts.kB).toEqual(scale(B, 2.5));
    expect(out.readouts['A + kB']).toEqual(add(A, scale(B, 2.5)));
    expect(out.readouts['A + B']).toEqual(add(A, B));
  });
});
