import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/line-line';
import { intersectLines, type Vec3 } from '../../src/core';
import { allFiniteDrawables, byKey, run, tex } from './rays-helpers';

describe('line-line demo', () => {
  it('defaults: N = v0 × v1, n1 = v1 × N, t = 1.8, s = 1.4, P = (0.6, 0.8, 0.3)', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.N).toEqual([-2.5, 0, 5]);
    expect(out.readouts.n1).toEqual([10, 6.25, 5]);
    expect(out.readouts.t).toBeCloseTo(1.8, 12);
    expect(out.readouts.s).toBeCloseTo(1.4, 12);
    const P = out.readouts.P as number[];
    [0.6, 0.8, 0.3].forEach((x, i) => expect(P[i]).toBeCloseTo(x, 12));
    const t = tex(out.formula);
    expect(t).toContain('\\dfrac{12.5 - (-43.75)}{31.25} | t = 1.8');
    expect(t).toContain('s = 1.4');
    expect(t).toContain('P = (0.6, 0.8, 0.3)');
    expect(byKey(out.drawables, 'line-P0')).toMatchObject({ ray: true });
    expect(byKey(out.drawables, 'line-P1')).toMatchObject({ ray: false });
    expect(byKey(out.drawables, 'hit')?.label).toBe('P (t = 1.8, s = 1.4)');
    expect(byKey(out.drawables, 'right-n1')?.kind).toBe('right-angle');
  });

  it('in the plane z = 0: the inputs are dropped onto it, the crossing keeps t and s', () => {
    const out = run(demo, { space: 'z0' });
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBeCloseTo(1.8, 12);
    expect(out.readouts.s).toBeCloseTo(1.4, 12);
    expect((out.readouts.P as number[])[2]).toBe(0);
    expect(byKey(out.drawables, 'drop-P0')).toMatchObject({ from: [-3, -1, -1.5], to: [-3, -1, 0], dashed: true });
    expect(byKey(out.drawables, 'P0')).toMatchObject({ at: [-3, -1, 0] });
  });

  it('preset: skew lines 1.5 apart, with their common perpendicular drawn', () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toBe('the lines are skew: not in one plane, so they never meet (their distance is 1.5)');
    expect(out.readouts.distance).toBe(1.5);
    expect(out.readouts.t).toBeNull();
    expect(tex(out.formula)).toContain('\\dfrac{|7.5|}{5} | d = 1.5 \\ne 0');
    const seg = byKey(out.drawables, 'skew-distance');
    expect(seg?.kind).toBe('segment');
    if (seg?.kind !== 'segment') return;
    [0.6, 0.8, 0].forEach((x, i) => expect(seg.from[i]).toBeCloseTo(x, 12));
    [0.6, 0.8, 1.5].forEach((x, i) => expect(seg.to[i]).toBeCloseTo(x, 12));
    expect(byKey(out.drawables, 'hit')).toBeUndefined();
  });

  it('the same skew lines flattened onto z = 0 meet', () => {
    const out = run(demo, { ...demo.preset!.state, space: 'z0' });
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBeCloseTo(1.8, 12);
  });

  describe('degenerate and missing cases', () => {
    it('parallel: N = 0 and distinct lines', () => {
      const out = run(demo, { v1: [4, 2, 2] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the lines are parallel (N = v0 × v1 = 0) and distinct: they never meet');
      expect(out.formula.lines).toHaveLength(1);
      expect(out.formula.lines[0].result).toContain('N = 0');
      for (const key of ['hit', 'N', 'n1', 'behind']) expect(byKey(out.drawables, key)).toBeUndefined();
    });

    it('coincident: the same line', () => {
      const out = run(demo, { P1: [-1, 0, -0.5], v1: [-2, -1, -1] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the two lines are the same line: every point is common');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('behind the origin of the first ray: t = −0.2 drawn dimmed', () => {
      const out = run(demo, { P0: [1, 1, 0.5] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the lines cross behind the origin of the first ray (t < 0)');
      expect(out.readouts.t).toBeCloseTo(-0.2, 12);
      expect(out.readouts.s).toBeCloseTo(1.4, 12);
      expect(tex(out.formula)).toContain('< 0:\\ \\text{behind } P_0');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'behind')).toMatchObject({ opacity: 0.4, label: 't = −0.2 (s = 1.4, behind P0)' });
    });

    it('behind the origin of the second ray: s < 0', () => {
      const out = run(demo, { v1: [1, -2, 0.5], secondIsRay: true });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the lines cross behind the origin of the second ray (s < 0)');
      expect(out.readouts.s).toBeCloseTo(-1.4, 12);
      expect(byKey(out.drawables, 'behind')?.label).toBe('t = 1.8 (s = −1.4, behind P1)');
    });

    it('the same crossing counts when both are lines', () => {
      const out = run(demo, { P0: [1, 1, 0.5], firstIsRay: false });
      expect(out.formula.tone).toBe('ok');
      expect(out.readouts.t).toBeCloseTo(-0.2, 12);
    });

    it('zero direction v0: no line, no arrow', () => {
      const out = run(demo, { v0: [0, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the direction v0 is the zero vector, so it is no line');
      for (const key of ['v0', 'line-P0', 'hit', 'N']) expect(byKey(out.drawables, key)).toBeUndefined();
      expect(allFiniteDrawables(out.drawables)).toBe(true);
    });
  });

  it('readouts equal what the core computes for a non-trivial state', () => {
    // Two lines through the common point X = (0.4, −0.7, 1.1).
    const X = [0.4, -0.7, 1.1];
    const v0 = [1.3, 0.2, -0.6], v1 = [-0.5, 1.1, 0.35];
    const P0 = X.map((x, i) => x - 1.7 * v0[i]);
    const P1 = X.map((x, i) => x - 0.9 * v1[i]);
    const core = intersectLines(
      { origin: P0 as unknown as Vec3, direction: v0 as unknown as Vec3 },
      { origin: P1 as unknown as Vec3, direction: v1 as unknown as Vec3 },
      { firstIsRay: true, secondIsRay: true },
    );
    if (core.kind !== 'hit') throw new Error(`expected a hit, got ${core.kind === 'miss' ? core.reason : ''}`);
    const out = run(demo, { P0, v0, P1, v1, firstIsRay: true, secondIsRay: true });
    expect(out.readouts.t).toBe(core.t);
    expect(out.readouts.s).toBe(core.s);
    expect(out.readouts.P).toEqual(core.point);
  });
});
