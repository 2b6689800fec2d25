import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/points-vectors';
import { length, normalize, vectorBetween } from '../../src/core';
import { allTex, presetState, run, stateOf, zeroArrows } from './lib/ops-run';

describe('points-vectors demo', () => {
  it("preset: the notes' |<2, 3>| = sqrt(13), with the unit vector <2, 3> / sqrt(13)", () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts['Q − P']).toEqual([2, 3]);
    expect(out.readouts['|Q − P|']).toBe(Math.sqrt(13));
    expect(out.readouts['|v|']).toBe(Math.sqrt(13));
    expect(out.readouts.u).toEqual([2 / Math.sqrt(13), 3 / Math.sqrt(13)]);
    const tex = allTex(out.formula);
    expect(tex).toContain('\\sqrt{2^2 + 3^2} | \\sqrt{13} \\approx 3.606');
    expect(tex).toContain('\\dfrac{\\langle 2, 3 \\rangle}{\\sqrt{13}}');
    expect(out.formula.tone).toBe('ok');
    expect(out.byKey('tip-point')).toMatchObject({ kind: 'point', at: [2, 3], label: 'point (2, 3)' });
  });

  it('draws the same vector v from every start point', () => {
    const out = run(demo, stateOf(demo, { v: [2, 3] }));
    const copies = out.drawables.filter((d) => d.kind === 'arrow' && d.label === 'v');
    expect(copies.length).toBe(4);
    for (const c of copies) {
      if (c.kind !== 'arrow') throw new Error('arrow expected');
      expect(vectorBetween(c.from, c.to)).toEqual([2, 3]);
    }
  });

  it('P = Q: the zero vector has no unit vector (warn, no PQ or u arrow)', () => {
    const out = run(demo, stateOf(demo, { P: [1, 2], Q: [1, 2] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('P and Q coincide');
    expect(out.formula.message).toContain('the zero vector has no direction');
    expect(out.byKey('PQ')).toBeUndefined();
    expect(out.byKey('u')).toBeUndefined();
    expect(out.readouts.u).toBeNull();
    expect(out.readouts['|Q − P|']).toBe(0);
  });

  it('v = 0: no arrows to nowhere, only the point at the origin', () => {
    const out = run(demo, stateOf(demo, { v: [0, 0] }));
    expect(zeroArrows(out.drawables)).toEqual([]);
    expect(out.byKey('v')).toBeUndefined();
    expect(out.byKey('tip-point')).toMatchObject({ at: [0, 0] });
    expect(out.formula.tone).toBe('ok');
  });

  it('readouts equal the core for P = (−1.5, 2), Q = (3, −0.5)', () => {
    const P = [-1.5, 2];
    const Q = [3, -0.5];
    const out = run(demo, stateOf(demo, { P, Q, v: [-1, 4] }));
    const w = vectorBetween(P, Q);
    const u = normalize(w);
    expect(out.readouts['Q − P']).toEqual(w);
    expect(out.readouts['|Q − P|']).toBe(length(w));
    expect(out.readouts.u).toEqual(u.kind === 'ok' ? u.value : null);
    expect(out.readouts['|v|']).toBe(length([-1, 4]));
    expect(out.byKey('PQ')).toMatchObject({ from: P, to: Q });
  });
});
