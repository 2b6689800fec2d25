import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import demo from '../../src/demos/handedness';
import { applyTransform, compose, handedness, rotationX, rotationY, rotationZ, scaling } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf } from './lib/ops-run';

const RAD = Math.PI / 180;

describe('handedness demo', () => {
  it('default: a turned but unmirrored frame is right-handed and can be aligned', () => {
    const out = run(demo, stateOf(demo));
    expect(out.readouts['det[x;y;z]']).toBe(1);
    expect(out.readouts["det[x';y';z']"]).toBeCloseTo(1, 12);
    expect(out.formula.tone).toBe('ok');
    expect(allTex(out.formula)).toContain('same hand');
    const verdict = out.byKey('verdict');
    expect(verdict).toMatchObject({ kind: 'label', color: 'ok' });
  });

  it('preset: the mirrored frame is left-handed (det = −1) and no rotation can align it', () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts["det[x';y';z']"]).toBe(-1);
    expect(out.readouts["z'"]).toEqual([0, 0, -1]);
    expect(allTex(out.formula)).toContain('-1 < 0 \\Rightarrow \\text{left-handed}');
    expect(allTex(out.formula)).toContain('opposite hands');
    expect(out.byKey('verdict')).toMatchObject({ color: 'bad', text: 'cannot be aligned (opposite hand)' });
    expect(out.byKey('user-caption')).toMatchObject({ kind: 'label', text: 'yours: left-handed' });
  });

  it('half turns about all three axes bring the frame back onto the fixed one', () => {
    const out = run(demo, stateOf(demo, { yaw: 180, pitch: 180, roll: 180, mirror: false }));
    expect(allTex(out.formula)).toContain('aligned: the two frames coincide');
    expect(out.byKey('verdict')).toMatchObject({ text: 'aligned with the fixed frame' });
  });

  it('no yaw, pitch or roll changes the sign of the determinant; the mirror always flips it', () => {
    const angle = fc.double({ min: -180, max: 180, noNaN: true });
    fc.assert(
      fc.property(angle, angle, angle, fc.boolean(), (yaw, pitch, roll, mirror) => {
        const out = run(demo, stateOf(demo, { yaw, pitch, roll, mirror }));
        expect(out.readouts["det[x';y';z']"]).toBeCloseTo(mirror ? -1 : 1, 9);
      }),
      { numRuns: 200, seed: 7 },
    );
  });

  it('has no degenerate branch: a rotated or mirrored frame always spans space (tone ok)', () => {
    for (const mirror of [false, true]) {
      const out = run(demo, stateOf(demo, { yaw: -180, pitch: 90, roll: 45, mirror }));
      expect(out.formula.tone).toBe('ok');
      expect(out.formula.message).toBeUndefined();
    }
  });

  it('readouts equal the core: axes = e · M Rz Rx Ry, det from handedness()', () => {
    const s = { yaw: -70, pitch: 33, roll: 125, mirror: true };
    const out = run(demo, stateOf(demo, s));
    const T = compose(compose(compose(scaling(1, 1, -1), rotationZ(s.roll * RAD)), rotationX(s.pitch * RAD)), rotationY(s.yaw * RAD));
    const axes = ([[1, 0, 0], [0, 1, 0], [0, 0, 1]] as Vec3[]).map((e) => applyTransform(e, T));
    expect(out.readouts["x'"]).toEqual(axes[0]);
    expect(out.readouts["y'"]).toEqual(axes[1]);
    expect(out.readouts["z'"]).toEqual(axes[2]);
    const h = handedness(axes[0], axes[1], axes[2]);
    expect(h.kind).toBe('left-handed');
    expect(out.readouts["det[x';y';z']"]).toBe(h.kind === 'degenerate' ? null : h.det);
  });
});
