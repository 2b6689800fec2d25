import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/dot-product';
import { angleBetween, dot, length } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { presetState, run, stateOf, zeroArrows } from './lib/ops-run';

describe('dot-product demo', () => {
  it("preset: the notes' <1, 2, 3> • <4, 5, 6> = 32", () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts['u•v']).toBe(32);
    expect(out.formula.lines[0].substituted).toBe('1 \\cdot 4 + 2 \\cdot 5 + 3 \\cdot 6');
    expect(out.formula.lines[0].result).toBe('32');
    expect(out.formula.lines[1].substituted).toBe('\\dfrac{32}{\\sqrt{14} \\cdot \\sqrt{77}}');
    expect(out.readouts.cosθ).toBeCloseTo(32 / Math.sqrt(14 * 77), 14);
    expect(out.formula.lines[2].result).toContain('acute');
    expect(out.byKey('theta')).toMatchObject({ kind: 'angle', color: 'ok' });
  });

  it('perpendicular vectors: u • v = 0, a right angle marker', () => {
    const out = run(demo, stateOf(demo, { u: [1, 2, 0], v: [-2, 1, 3] }));
    expect(out.readouts['u•v']).toBe(0);
    expect(out.readouts['θ°']).toBeCloseTo(90, 12);
    expect(out.formula.lines[2].result).toContain('right angle');
    expect(out.byKey('right')).toMatchObject({ kind: 'right-angle' });
    expect(out.byKey('theta')).toBeUndefined();
  });

  it('negative dot product: obtuse', () => {
    const out = run(demo, stateOf(demo, { u: [1, 0, 0], v: [-1, 1, 0] }));
    expect(out.readouts['u•v']).toBe(-1);
    expect(out.readouts['θ°']).toBeCloseTo(135, 12);
    expect(out.formula.lines[2].result).toContain('obtuse');
    expect(out.byKey('theta')).toMatchObject({ color: 'bad' });
  });

  it('a zero vector makes no angle (warn, θ = null, no angle or arrow for it)', () => {
    const out = run(demo, stateOf(demo, { u: [0, 0, 0], v: [1, 2, 3] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('u is the zero vector');
    expect(out.formula.message).toContain('a zero vector makes no angle');
    expect(out.readouts['θ°']).toBeNull();
    expect(out.readouts.cosθ).toBeNull();
    expect(out.readouts['u•v']).toBe(0);
    expect(out.byKey('theta')).toBeUndefined();
    expect(out.byKey('right')).toBeUndefined();
    expect(out.byKey('u')).toBeUndefined();
    expect(zeroArrows(out.drawables)).toEqual([]);
  });

  it('readouts equal the core for a non-trivial state', () => {
    const u: Vec3 = [2.5, -1, 0.75];
    const v: Vec3 = [-0.5, 3, 1.25];
    const out = run(demo, stateOf(demo, { u, v }));
    const theta = angleBetween(u, v);
    if (theta.kind !== 'ok') throw new Error('angle expected');
    expect(out.readouts['u•v']).toBe(dot(u, v));
    expect(out.readouts['|u|']).toBe(length(u));
    expect(out.readouts['|v|']).toBe(length(v));
    expect(out.readouts['θ°']).toBe((theta.value * 180) / Math.PI);
    expect(out.readouts.cosθ).toBeCloseTo(dot(u, v) / (length(u) * length(v)), 14);
  });

  it('the angle arc says acute or obtuse in words, not by its colour alone', () => {
    expect(run(demo, stateOf(demo)).byKey('theta')).toMatchObject({ color: 'ok', label: 'θ = 58.194° (acute)' });
    expect(run(demo, stateOf(demo, { u: [1, 0, 0], v: [-1, 1, 0] })).byKey('theta')).toMatchObject({ color: 'bad', label: 'θ = 135° (obtuse)' });
  });

  it('parallel vectors: no rounding noise in θ (7.1e−15°) in the panel or the description', () => {
    const state = stateOf(demo, { u: [0.1, 0.2, 0.3], v: [0.3, 0.6, 0.9] });
    const out = run(demo, state);
    const tex = out.formula.lines.map((l) => `${l.symbolic} ${l.substituted ?? ''} ${l.result ?? ''}`).join(' ');
    expect(tex).not.toMatch(/10\^\{-\d+\}/);
    expect(tex).toContain('0^\\circ');
    expect(demo.describe!(state, out.result)).toBe('u = ⟨0.1, 0.2, 0.3⟩ and v = ⟨0.3, 0.6, 0.9⟩ are parallel and point the same way: u • v = |u| |v| = 0.42, θ = 0° (cos θ = 1).');
  });
});
