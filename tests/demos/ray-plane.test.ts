import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/ray-plane';
import { intersectRayPlane, planeFromPointNormal, type Vec3 } from '../../src/core';
import { byKey, run, tex } from './rays-helpers';

describe('ray-plane demo', () => {
  it('defaults: D = N • Q = 2, t = (2 − 6) / (−1) = 4, P = (2, 1, 0)', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts).toEqual({ D: 2, 'N•P0': 6, 'N•v': -1, t: 4, P: [2, 1, 0] });
    const t = tex(out.formula);
    expect(t).toContain('\\dfrac{2 - 6}{-1} | t = 4');
    expect(t).toContain('P = (2, 1, 0)');
    expect(byKey(out.drawables, 'hit')).toMatchObject({ at: [2, 1, 0], label: 'hit P (t = 4)' });
    expect(byKey(out.drawables, 'plane')).toMatchObject({ kind: 'plane', normal: [1, 0, 2], d: 2 });
    expect(byKey(out.drawables, 'N')).toMatchObject({ kind: 'arrow', from: [0, 0, 1], to: [1, 0, 3], label: 'N' });
  });

  it('preset: the plane is behind the ray, t = −4 drawn dimmed at the would-be point', () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toBe('the plane is behind the ray origin (t < 0)');
    expect(out.readouts.t).toBe(-4);
    expect(out.readouts.P).toBeNull();
    expect(tex(out.formula)).toContain('t = -4 < 0');
    expect(byKey(out.drawables, 'hit')).toBeUndefined();
    expect(byKey(out.drawables, 'behind')).toMatchObject({ at: [2, 1, 0], opacity: 0.4, dashed: true, label: 't = −4 (behind P0)' });
    expect(byKey(out.drawables, 'ray-behind')).toMatchObject({ dashed: true });
  });

  describe('degenerate and missing cases', () => {
    it('parallel: N • v = 0 and P0 off the plane', () => {
      const out = run(demo, { v: [2, 1, -1] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray is parallel to the plane: N • v = 0, and P0 is not on it');
      expect(out.readouts['N•v']).toBe(0);
      expect(out.readouts.t).toBeNull();
      expect(tex(out.formula)).toContain('\\text{parallel, no hit}');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'behind')).toBeUndefined();
    });

    it('in the plane: N • v = 0 and N • P0 = D', () => {
      const out = run(demo, { P0: [2, 1, 0], v: [2, 1, -1] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray lies in the plane: N • v = 0 and N • P0 = D');
      expect(tex(out.formula)).toContain('\\text{the ray lies in the plane}');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('zero normal N: no plane, nothing of it drawn', () => {
      const out = run(demo, { N: [0, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the normal N is the zero vector, so it defines no plane');
      expect(out.readouts.D).toBeNull();
      for (const key of ['plane', 'N', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
    });

    it('zero direction v: the message, no arrow, no hit', () => {
      const out = run(demo, { v: [0, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray direction v is the zero vector');
      expect(out.formula.lines).toHaveLength(1);
      for (const key of ['v', 'ray', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
    });
  });

  it('readouts equal what the core computes for a non-trivial state', () => {
    const state = { P0: [1.3, -2.2, 3.1], v: [-0.4, 0.9, -1.7], Q: [0.2, 0.5, -0.6], N: [0.3, -1.1, 2.4] };
    const plane = planeFromPointNormal(state.Q as unknown as Vec3, state.N as unknown as Vec3);
    if (plane.kind !== 'ok') throw new Error('expected a plane');
    const core = intersectRayPlane({ origin: state.P0 as unknown as Vec3, direction: state.v as unknown as Vec3 }, plane.value);
    if (core.kind !== 'hit') throw new Error('expected a hit');
    const out = run(demo, state);
    expect(out.readouts.D).toBe(plane.value.d);
    expect(out.readouts.t).toBe(core.t);
    expect(out.readouts.P).toEqual(core.point);
  });
});
