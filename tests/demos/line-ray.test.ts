import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/line-ray';
import { lineThrough, pointAt, scale, vectorBetween } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('line-ray demo', () => {
  it("preset: the notes' line through <2,1,3> and <4,0,5> gives <6,−1,7> at t = 2", () => {
    const r = runPreset(demo);
    expect(r.readouts.v).toEqual([2, -1, 2]);
    expect(r.readouts.t).toBe(2);
    expect(r.readouts.tv).toEqual([4, -2, 4]);
    expect(r.readouts.p).toEqual([6, -1, 7]);
    expect(r.tex).toContain('x = 2 + 2t,\\; y = 1 - t,\\; z = 3 + 2t');
    expect(r.tex).toContain('\\langle 2, 1, 3 \\rangle + \\langle 4, -2, 4 \\rangle');
    expect(r.formula.lines.find((l) => l.symbolic === 'p = P + t\\,v')?.result).toBe('\\langle 6, -1, 7 \\rangle');
    expect(r.formula.tone).toBe('ok');
  });

  it('preset: points out that the notes misprint the sum as <4, −1, 7>', () => {
    const r = runPreset(demo);
    expect(r.formula.message).toContain('⟨4, −1, 7⟩');
    expect(r.formula.message).toContain('⟨6, −1, 7⟩');
    expect(r.formula.message).toMatch(/misprint/);
    expect(r.tex).toContain('\\langle 4, -1, 7 \\rangle');
    // …only for the notes' example
    expect(run(demo, { P: [2, 1, 3], Q: [4, 0, 5], t: 1 }).formula.message).toBeUndefined();
  });

  it('degenerate: coincident points give no line (warn, no line, no point p)', () => {
    const r = run(demo, { P: [1, 2, 3], Q: [1, 2, 3] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/coincide/);
    expect(r.keys).not.toContain('line');
    expect(r.keys).not.toContain('p');
    expect(r.keys).not.toContain('v');
    expect(r.readouts.p).toBeNull();
    expect(r.readouts.v).toEqual([0, 0, 0]);
  });

  it('ray with t < 0: warns that the point is not on the ray and marks it', () => {
    const r = run(demo, { ray: true, t: -1 });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/not on the ray/);
    expect(drawable(r, 'p')?.color).toBe('bad');
    expect(drawable(r, 'line')).toMatchObject({ kind: 'line', ray: true });
    expect(r.tex).toContain('\\text{not on the ray}');
  });

  it('ray with t ≥ 0, and a line with t < 0, are fine', () => {
    expect(run(demo, { ray: true, t: 0.5 }).formula.tone).toBe('ok');
    const line = run(demo, { ray: false, t: -1 });
    expect(line.formula.tone).toBe('ok');
    expect(drawable(line, 'p')?.color).toBe('hit');
    expect(drawable(line, 'line')).toMatchObject({ ray: false });
  });

  it('readouts equal what the core computes', () => {
    const P: Vec3 = [-1.5, 0.25, 2];
    const Q: Vec3 = [3, -2, 0.5];
    const t = -0.75;
    const r = run(demo, { P, Q, t });
    const line = lineThrough(P, Q);
    if (line.kind !== 'ok') throw new Error('expected a line');
    expect(r.readouts.v).toEqual(vectorBetween(P, Q));
    expect(r.readouts.p).toEqual(pointAt(line.value, t));
    expect(r.readouts.tv).toEqual(scale(vectorBetween(P, Q), t));
  });
});
