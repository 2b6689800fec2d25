import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/ray-ellipsoid';
import { intersectRayEllipsoid, length, type Vec3 } from '../../src/core';
import { allFiniteDrawables, byKey, run, tex } from './rays-helpers';

describe('ray-ellipsoid demo', () => {
  it('defaults: v1 = v M, P1 = P0 M − C M and the scaled quadratic 2.25t² − 6t + 3.36 = 0, hit at t = 0.8', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.v1).toEqual([1.5, 0, 0]);
    expect(out.readouts.P1).toEqual([-2, 0.48, 0.36]);
    expect(out.readouts['|v1|²']).toBe(2.25);
    expect(out.readouts['P1•v1']).toBe(-3);
    expect(out.readouts['|P1|²−1']).toBeCloseTo(3.36, 12);
    expect(out.readouts.t).toBeCloseTo(0.8, 12);
    expect(out.readouts.t2).toBeCloseTo(28 / 15, 12);
    const P = out.readouts.P as number[];
    [-0.6, 1.2, 0.72].forEach((x, i) => expect(P[i]).toBeCloseTo(x, 12));
    const t = tex(out.formula);
    expect(t).toContain('M = \\begin{bmatrix} 0.5 & 0 & 0 \\\\ 0 & 0.4 & 0 \\\\ 0 & 0 & 0.5 \\end{bmatrix}');
    expect(t).toContain('v_1 = \\langle 1.5, 0, 0 \\rangle,\\ P_1 = \\langle -2, 0.48, 0.36 \\rangle');
    expect(t).toContain('2.25\\, t^2 - 6\\, t + 3.36 = 0');
    expect(t).toContain('\\dfrac{3 \\mp 1.2}{2.25} = 0.8,\\ 1.867');
    expect(byKey(out.drawables, 'ellipsoid')).toMatchObject({ radii: [2, 2.5, 2] });
    expect(byKey(out.drawables, 'hit')?.label).toBe('hit t = 0.8');
    expect(byKey(out.drawables, 'unit-sphere')).toBeUndefined();
  });

  it('preset: the scaled space shows the unit sphere hit by P1 + t v1 at the same t', () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('ok');
    expect(byKey(out.drawables, 'unit-sphere')).toMatchObject({ kind: 'sphere', center: [0, 0, 0], radius: 1 });
    const scaledHit = byKey(out.drawables, 'scaled-hit');
    expect(scaledHit?.kind).toBe('point');
    if (scaledHit?.kind !== 'point') return;
    expect(length(scaledHit.at)).toBeCloseTo(1, 12);
    expect(scaledHit.label).toBe('same t = 0.8');
  });

  it('a ray starting inside: the far root is the exit', () => {
    const out = run(demo, { P0: [1, 0, 0] });
    expect(out.readouts.t).toBeCloseTo(2 / 3, 12);
    expect(out.readouts.t1).toBeCloseTo(-2 / 3, 12);
    expect(byKey(out.drawables, 'hit')?.label).toBe('exit t = 0.667 (P0 inside)');
  });

  it('a tangent ray (Δ = 0): the ray grazes the ellipsoid at the tip of its half-axis b — one touching point, named', () => {
    const out = run(demo, { P0: [-3, 2.5, 0] });
    expect(out.formula.tone).toBe('ok');
    expect(out.formula.message).toBe('The ray grazes the ellipsoid: Δ = 0, so the two roots coincide at t = 1.333 and the ray touches the ellipsoid at the single point P = (1, 2.5, 0).');
    expect(tex(out.formula)).toContain('\\Delta = 0:\\ \\text{one double root, the ray grazes the ellipsoid}');
    expect(byKey(out.drawables, 'hit')).toMatchObject({ label: 'grazes: touches at t = 1.333' });
    expect(byKey(out.drawables, 'other')).toBeUndefined();
    const behind = run(demo, { P0: [-3, 2.5, 0], v: [-3, 0, 0] });
    expect(behind.formula.message).toMatch(/grazes the ellipsoid behind P0/);
    expect(run(demo, { P0: [-3, 2.49, 0] }).formula.message).toBeUndefined();
  });

  describe('degenerate and missing cases', () => {
    it('a zero half-axis: M does not exist, the flat ellipsoid is not drawn, no hit', () => {
      const out = run(demo, { b: 0, scaled: true });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('a half-axis of the ellipsoid is zero, so it is flat and M = diag(1/a, 1/b, 1/c) does not exist');
      expect(out.formula.lines).toHaveLength(1);
      expect(out.formula.lines[0].result).toContain('does not exist');
      expect(out.readouts.v1).toBeNull();
      expect(out.readouts.t).toBeNull();
      for (const key of ['ellipsoid', 'hit', 'other', 'unit-sphere', 'axis-b']) expect(byKey(out.drawables, key)).toBeUndefined();
      expect(byKey(out.drawables, 'axis-a')).toBeDefined();
    });

    it('zero direction v: the message, no arrow, no hit', () => {
      const out = run(demo, { v: [0, 0, 0], scaled: true });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray direction v is the zero vector');
      expect(out.formula.lines).toHaveLength(2);
      for (const key of ['v', 'ray', 'hit', 'scaled-ray']) expect(byKey(out.drawables, key)).toBeUndefined();
      expect(allFiniteDrawables(out.drawables)).toBe(true);
    });

    it('no real roots: the ray passes the ellipsoid by', () => {
      const out = run(demo, { P0: [-3, 3, 0.72] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the ray's line passes outside the ellipsoid (negative discriminant)");
      expect(tex(out.formula)).toContain('< 0');
      expect(out.readouts.t).toBeNull();
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('behind the origin: both roots negative, drawn dimmed', () => {
      const out = run(demo, { v: [-3, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the ellipsoid lies behind the ray's origin (both roots are negative)");
      expect(out.readouts.t1).toBeCloseTo(-28 / 15, 12);
      expect(out.readouts.t2).toBeCloseTo(-0.8, 12);
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'behind-2')?.label).toBe('t = −0.8 (behind P0)');
    });
  });

  it('readouts equal what the core computes for a non-trivial state', () => {
    const state = { P0: [-4.1, 1.3, -0.9], v: [1.7, -0.35, 0.4], C: [0.3, 0.1, -0.2], a: 2.6, b: 1.4, c: 1.9 };
    const core = intersectRayEllipsoid(
      { origin: state.P0 as unknown as Vec3, direction: state.v as unknown as Vec3 },
      { center: state.C as unknown as Vec3, radii: [state.a, state.b, state.c] },
    );
    if (core.kind !== 'hit') throw new Error('expected a hit');
    const out = run(demo, state);
    expect(out.readouts.t).toBe(core.t);
    expect(out.readouts.P).toEqual(core.point);
    expect(out.readouts.t2).toBe(core.other.t);
  });
});
