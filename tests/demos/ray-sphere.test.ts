import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/ray-sphere';
import { intersectRaySphere, intersectRaySphereGeometric } from '../../src/core';
import { allFiniteDrawables, byKey, run, tex } from './rays-helpers';

describe('ray-sphere demo', () => {
  it('defaults: a clean hit, the quadratic 4t² − 20t + 9 = 0 with Δ = 64 and roots 0.5, 4.5', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.A).toEqual([5, -3, 0]);
    expect(out.readouts['A•v']).toBe(10);
    expect(out.readouts['|v|²']).toBe(4);
    expect(out.readouts['|A|²−r²']).toBe(9);
    expect(out.readouts['Δ']).toBe(64);
    expect(out.readouts.t).toBeCloseTo(0.5, 12);
    expect(out.readouts.t2).toBeCloseTo(4.5, 12);
    expect(out.readouts.P).toEqual([expect.closeTo(-3, 12), 3, 0]);
    const t = tex(out.formula);
    expect(t).toContain('4\\, t^2 - 20\\, t + 9 = 0');
    expect(t).toContain('\\Delta = 64');
    expect(t).toContain('\\dfrac{10 \\mp 8}{4} = 0.5,\\ 4.5');
    expect(byKey(out.drawables, 'hit')?.label).toBe('hit t = 0.5');
    expect(byKey(out.drawables, 'other')?.label).toBe('far root t = 4.5');
  });

  it('geometric method: A, R, s, q, h from the core steps, with the right angle at the foot', () => {
    const out = run(demo, { method: 'geometric' });
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.R).toEqual([5, 0, 0]);
    expect(out.readouts.s).toBe(5);
    expect(out.readouts.q).toBe(3);
    expect(out.readouts.h).toBe(4);
    expect(out.readouts.t).toBeCloseTo(0.5, 12);
    const t = tex(out.formula);
    expect(t).toContain('s = 5,\\ q = 3 \\le r = 5');
    expect(t).toContain('h = 4');
    expect(t).toContain('\\dfrac{5 \\mp 4}{2} = 0.5,\\ 4.5');
    expect(byKey(out.drawables, 'right-q')).toMatchObject({ kind: 'right-angle', at: [1, 3, 0] });
    expect(byKey(out.drawables, 'q')?.label).toBe('q = 3');
    expect(byKey(out.drawables, 'h')?.label).toBe('h = 4');
    expect(byKey(out.drawables, 'R')?.label).toBe('R');
    // A is named at its middle (its tip is C, named there).
    expect(byKey(out.drawables, 'A')).not.toHaveProperty('label');
    expect(byKey(out.drawables, 'A-label')).toMatchObject({ kind: 'label', text: 'A', at: [-1.5, 1.5, 0] });
  });

  it("preset (the notes' pitfall): the signed s = −7 misses behind P0, the unsigned |R| = 7 reports a false hit at t = 3", () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toBe(
      "the sphere lies behind the ray's origin (both roots are negative); the notes' version with the unsigned |R| wrongly reports a hit at t = 3",
    );
    expect(out.readouts.s).toBe(-7);
    expect(out.readouts['s (|R|)']).toBe(7);
    expect(out.readouts.t).toBeNull();
    expect(out.readouts['t (|R|)']).toBeCloseTo(3, 12);
    expect(out.readouts.t1).toBeCloseTo(-11, 12);
    expect(out.readouts.t2).toBeCloseTo(-3, 12);
    expect(tex(out.formula)).toContain('s = |R| = 7 \\Rightarrow t = \\dfrac{7 \\mp 4}{1}');
    expect(tex(out.formula)).toContain('\\text{a false hit, since } A \\bullet v = -7 < 0');
    expect(byKey(out.drawables, 'hit')).toBeUndefined();
    expect(byKey(out.drawables, 'pitfall-hit')).toMatchObject({ color: 'bad', at: [-9, 3, 0], label: '✗ false hit t = 3' });
    expect(byKey(out.drawables, 'behind-2')).toMatchObject({ opacity: 0.4, label: 't = −3 (behind P0)' });
  });

  it('pitfall preset: P0, the false hit and the true roots are spread along the ray, not piled up; the far false root is not drawn', () => {
    const out = run(demo, demo.preset!.state);
    const xs = ['P0', 'pitfall-hit', 'behind-1', 'behind-2'].map((k) => {
      const d = byKey(out.drawables, k);
      return d?.kind === 'point' ? d.at[0] : NaN;
    });
    const sorted = [...xs].sort((a, b) => a - b);
    for (let i = 1; i < sorted.length; i++) expect(sorted[i] - sorted[i - 1]).toBeGreaterThanOrEqual(3);
    expect(byKey(out.drawables, 'pitfall-other')).toBeUndefined();
  });

  it('pitfall toggle on a ray pointing at the sphere: both versions agree, nothing wrong is drawn', () => {
    const out = run(demo, { method: 'geometric', pitfall: true });
    expect(out.formula.tone).toBe('ok');
    expect(tex(out.formula)).toContain('the same here');
    expect(byKey(out.drawables, 'pitfall-hit')).toBeUndefined();
  });

  it('a ray starting inside hits at the far root (the exit), the other root is behind P0', () => {
    const out = run(demo, { P0: [1, 0, 0] });
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBe(2.5);
    expect(out.readouts.t1).toBe(-2.5);
    expect(tex(out.formula)).toContain('P_0 \\text{ inside: the far root}');
    expect(byKey(out.drawables, 'hit')?.label).toBe('exit t = 2.5 (P0 inside)');
    expect(byKey(out.drawables, 'other')).toMatchObject({ opacity: 0.4, label: 't = −2.5 (behind P0)' });
  });

  it('pitfall from inside, pointing away from C: the notes give a wrong t, the correct exit stays', () => {
    const out = run(demo, { P0: [0, 1, 0], v: [-1, 0, 0], method: 'geometric', pitfall: true });
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBeCloseTo(Math.sqrt(24) - 1, 12);
    expect(out.readouts['t (|R|)']).toBeCloseTo(Math.sqrt(24) + 1, 12);
    expect(tex(out.formula)).toContain('\\text{wrong (the signed } s');
    expect(byKey(out.drawables, 'pitfall-hit')?.color).toBe('bad');
  });

  describe('degenerate and missing cases', () => {
    const far = { P0: [-4, 6, 0] };

    it('no real roots (algebraic): Δ < 0, the message, no hit drawn', () => {
      const out = run(demo, far);
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the ray's line passes outside the sphere (negative discriminant)");
      expect(out.readouts['Δ']).toBe(-44);
      expect(tex(out.formula)).toContain('\\Delta = -44 < 0');
      expect(out.readouts.t).toBeNull();
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'other')).toBeUndefined();
    });

    it('early exit (geometric): q = 6 > r = 5 stops before h', () => {
      const out = run(demo, { ...far, method: 'geometric' });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toContain('q = 6.000');
      expect(out.formula.message).toContain('more than r: no intersection');
      expect(out.formula.lines).toHaveLength(2);
      expect(out.formula.lines[1].result).toContain('q = 6 > r = 5 \\Rightarrow \\text{stop');
      expect(out.readouts.h).toBeNull();
      expect(byKey(out.drawables, 'q')?.label).toBe('q = 6 > r: stop');
      expect(byKey(out.drawables, 'h')).toBeUndefined();
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    describe('a tangent ray (Δ = 0): the ray grazes the sphere', () => {
      const graze = { P0: [-4, 5, 0] };
      for (const method of ['algebraic', 'geometric']) {
        it(`${method}: one touching point, named in the panel and on the point`, () => {
          const out = run(demo, { ...graze, method });
          expect(out.formula.tone).toBe('ok');
          expect(out.formula.message).toBe('The ray grazes the sphere: Δ = 0, so the two roots coincide at t = 2.5 and the ray touches the sphere at the single point P = (1, 5, 0).');
          expect(out.readouts.t).toBe(2.5);
          expect(byKey(out.drawables, 'hit')).toMatchObject({ at: [1, 5, 0], label: 'grazes: touches at t = 2.5' });
          expect(byKey(out.drawables, 'other')).toBeUndefined();
          expect(tex(out.formula)).toContain(method === 'algebraic' ? '\\Delta = 0:\\ \\text{one double root, the ray grazes the sphere}' : 'h = 0:\\ q = r');
        });
      }

      it('within the core tolerance: a tangent reached through rounding still grazes', () => {
        const out = run(demo, { P0: [-4, 0.1 + 0.2 + 4.7, 0], v: [0.1 * 3, 0, 0] });
        expect(out.formula.message).toMatch(/grazes the sphere/);
        expect(run(demo, { P0: [-4, 4.999, 0] }).formula.message).toBeUndefined(); // a visible chord is two points
      });

      it('behind P0: the line grazes behind the origin, no hit, one dimmed point', () => {
        const out = run(demo, { ...graze, v: [-2, 0, 0] });
        expect(out.formula.tone).toBe('warn');
        expect(out.formula.message).toBe("The ray's line grazes the sphere behind P0: Δ = 0 and the double root t = −2.5 is negative, so there is no hit.");
        expect(byKey(out.drawables, 'behind-1')).toMatchObject({ label: 't = −2.5 (grazes, behind P0)' });
        expect(byKey(out.drawables, 'behind-2')).toBeUndefined();
      });
    });

    it('behind the origin: both roots negative, drawn dimmed, no hit', () => {
      const out = run(demo, { v: [-2, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the sphere lies behind the ray's origin (both roots are negative)");
      expect(out.readouts.t1).toBeCloseTo(-4.5, 12);
      expect(out.readouts.t2).toBeCloseTo(-0.5, 12);
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'behind-1')?.opacity).toBe(0.4);
      expect(byKey(out.drawables, 'ray-behind')).toMatchObject({ dashed: true });
    });

    for (const method of ['algebraic', 'geometric']) {
      it(`zero direction v (${method}): the message, no arrow, no ray, no hit`, () => {
        const out = run(demo, { v: [0, 0, 0], method, pitfall: true });
        expect(out.formula.tone).toBe('warn');
        expect(out.formula.message).toBe('the ray direction v is the zero vector');
        expect(out.readouts.t).toBeNull();
        expect(out.readouts['Δ']).toBeNull();
        for (const key of ['v', 'ray', 'hit', 'other', 'R', 'h', 'pitfall-hit']) expect(byKey(out.drawables, key)).toBeUndefined();
        expect(allFiniteDrawables(out.drawables)).toBe(true);
      });
    }

    it('radius 0: the sphere is not drawn, the ray misses', () => {
      const out = run(demo, { r: 0 });
      expect(out.formula.tone).toBe('warn');
      expect(byKey(out.drawables, 'sphere')).toBeUndefined();
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });
  });

  it('readouts equal what the core computes for a non-trivial state', () => {
    const state = { P0: [-3.2, 1.1, 0.7], v: [1.3, -0.4, 0.2], C: [0.5, 0.2, -0.3], r: 2.2 };
    const ray = { origin: state.P0 as [number, number, number], direction: state.v as [number, number, number] };
    const sphere = { center: state.C as [number, number, number], radius: state.r };
    const core = intersectRaySphere(ray, sphere);
    const geo = intersectRaySphereGeometric(ray, sphere);
    const notes = intersectRaySphereGeometric(ray, sphere, { signedProjection: false });
    if (core.kind !== 'hit' || geo.kind !== 'hit' || notes.kind !== 'hit') throw new Error('expected hits');
    const a = run(demo, state);
    expect(a.readouts.t).toBe(core.t);
    expect(a.readouts.P).toEqual(core.point);
    expect(a.readouts.t2).toBe(core.other.t);
    const g = run(demo, { ...state, method: 'geometric', pitfall: true });
    expect(g.readouts.t).toBe(geo.t);
    expect(g.readouts.R).toEqual(geo.steps.R);
    expect(g.readouts.s).toBe(geo.steps.s);
    expect(g.readouts.q).toBe(geo.steps.q);
    expect(g.readouts.h).toBe(geo.steps.h);
    expect(g.readouts['t (|R|)']).toBe(notes.t);
  });
});
