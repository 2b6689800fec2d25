import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import demo from '../../src/demos/handedness';
import { cross, dot, handedness, length, rotationX, applyTransform } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf } from './lib/ops-run';

const close = (a: readonly number[], b: readonly number[]) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 12));

describe('handedness demo', () => {
  it('default: a turned but unmirrored frame is right-handed and can be aligned', () => {
    const out = run(demo, stateOf(demo));
    expect(out.readouts['det[x;y;z]']).toBe(1);
    expect(out.readouts["det[x';y';z']"]).toBeCloseTo(1, 12);
    close(out.readouts["z'"] as number[], [0.576, -0.28, 0.768]);
    expect(out.formula.tone).toBe('ok');
    expect(allTex(out.formula)).toContain('same hand');
    expect(out.byKey('verdict')).toMatchObject({ kind: 'label', color: 'ok', text: 'can be aligned (same hand)' });
  });

  it('preset: the mirrored frame is left-handed (det = −1) and no turn can align it', () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts["det[x';y';z']"]).toBe(-1);
    close(out.readouts["z'"] as number[], [0, 0, -1]);
    expect(allTex(out.formula)).toContain('-1 < 0 \\Rightarrow \\text{left-handed}');
    expect(allTex(out.formula)).toContain('opposite hands');
    expect(out.byKey('verdict')).toMatchObject({ color: 'bad', text: 'cannot be aligned (opposite hand)' });
    expect(out.byKey('user-caption')).toMatchObject({ kind: 'label', text: 'yours: left-handed' });
  });

  it("x′ and y′ are draggable vectors at the tips of the turned frame's axes; there are no angle sliders", () => {
    const names = demo.inputs.map((i) => i.name);
    expect(names).toEqual(["x'", "y'", 'mirror']);
    for (const name of ["x'", "y'"]) {
      const input = demo.inputs.find((i) => i.name === name)!;
      expect(input.kind).toBe('vector');
      const user = run(demo, stateOf(demo)).byKey('user');
      expect(user?.kind === 'axes' && input.kind === 'vector' && input.from).toEqual(user?.kind === 'axes' ? user.origin : null);
    }
  });

  it('dragged off the unit sphere and off the right angle, the frame is made orthonormal (Gram–Schmidt)', () => {
    const out = run(demo, stateOf(demo, { "x'": [2, 0, 0], "y'": [1, 1, 0] }));
    expect(out.readouts["x'"]).toEqual([1, 0, 0]);
    expect(out.readouts["y'"]).toEqual([0, 1, 0]);
    expect(out.readouts["z'"]).toEqual([0, 0, 1]);
    expect(allTex(out.formula)).toContain('aligned: the two frames coincide');
    expect(out.byKey('verdict')).toMatchObject({ text: 'aligned with the fixed frame' });
    // The handles sit where they were dragged: dashed segments show them.
    expect(out.byKey("x'-dragged")).toMatchObject({ kind: 'segment', to: [4, 1.5, 0] });
    expect(out.byKey("y'-dragged")).toMatchObject({ kind: 'segment', to: [3, 2.5, 0] });
  });

  it('any drag keeps the frame orthonormal, z′ = ±x′ × y′, and the mirror alone decides the sign of det', () => {
    const v = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }));
    fc.assert(
      fc.property(v, v, fc.boolean(), (x, y, mirror) => {
        const out = run(demo, stateOf(demo, { "x'": x, "y'": y, mirror }));
        if (out.formula.tone === 'warn') return; // x′ = 0 or y′ ∥ x′: tested below
        const [X, Y, Z] = ["x'", "y'", "z'"].map((k) => out.readouts[k] as Vec3);
        for (const a of [X, Y, Z]) expect(length(a)).toBeCloseTo(1, 9);
        expect(dot(X, Y)).toBeCloseTo(0, 9);
        close(Z, cross(X, Y).map((c) => (mirror ? -c : c)));
        expect(out.readouts["det[x';y';z']"]).toBeCloseTo(mirror ? -1 : 1, 9);
        expect(dot(X, x as Vec3)).toBeGreaterThan(0); // x̂′ points along the dragged x′
      }),
      { numRuns: 200, seed: 7 },
    );
  });

  it('degenerate: x′ = 0, or y′ along x′, gives no frame and says why', () => {
    const zero = run(demo, stateOf(demo, { "x'": [0, 0, 0] }));
    expect(zero.formula.tone).toBe('warn');
    expect(zero.formula.message).toContain('x′ is the zero vector');
    expect(zero.byKey('user')).toBeUndefined();
    expect(zero.readouts["z'"]).toBeNull();
    const along = run(demo, stateOf(demo, { "x'": [1, 1, 0], "y'": [-2, -2, 0] }));
    expect(along.formula.tone).toBe('warn');
    expect(along.formula.message).toContain('y′ lies along x′');
    expect(along.byKey('verdict')).toMatchObject({ text: 'no frame' });
  });

  it('a quarter turn about x (cos 90° = 6.123e−17) reads as 0 in the panel and the description', () => {
    const y = applyTransform([0, 1, 0], rotationX(Math.PI / 2));
    expect(Math.abs(y[1])).toBeGreaterThan(0); // the noise is there in the numbers
    const state = stateOf(demo, { "x'": [1, 0, 0], "y'": y });
    const out = run(demo, state);
    const tex = allTex(out.formula);
    expect(tex).not.toMatch(/10\^\{-1\d\}/);
    expect(tex).toContain('\\langle 0, 0, 1 \\rangle');
    const text = demo.describe!(state, out.result);
    expect(text).toContain('y′ = ⟨0, 0, 1⟩');
    expect(text).not.toMatch(/e[-−]1\d/);
  });

  it('readouts equal the core: x̂′ = x′ / |x′|, det from handedness()', () => {
    const out = run(demo, stateOf(demo, { "x'": [0, 3, 4], "y'": [1, 0, 0], mirror: true }));
    close(out.readouts["x'"] as number[], [0, 0.6, 0.8]);
    const axes = ["x'", "y'", "z'"].map((k) => out.readouts[k] as Vec3);
    const h = handedness(axes[0], axes[1], axes[2]);
    expect(h.kind).toBe('left-handed');
    expect(out.readouts["det[x';y';z']"]).toBe(h.kind === 'degenerate' ? null : h.det);
  });
});
