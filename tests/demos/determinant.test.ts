import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/determinant';
import { det, parallelepipedVolume } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf } from './lib/ops-run';

describe('determinant demo', () => {
  it('preset: det [[4, 2], [5, 3]] = 4·3 − 2·5 = 2, a parallelogram of area 2', () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts['det[u;v]']).toBe(2);
    expect(out.readouts.area).toBe(2);
    expect(out.readouts['det[u;v;w]']).toBeNull();
    const line = out.formula.lines[0];
    expect(line.substituted).toContain('4 \\cdot 3 - 2 \\cdot 5');
    expect(line.result).toBe('2');
    expect(out.formula.tone).toBe('ok');
    expect(out.byKey('parallelogram')).toMatchObject({ kind: 'polygon', vertices: [[0, 0, 0], [4, 2, 0], [9, 5, 0], [5, 3, 0]] });
    expect(out.byKey('turn')).toMatchObject({ label: 'counter-clockwise' });
  });

  it('preset: the thin parallelogram has its area written at its far corner u + v, not between the tips of u and v', () => {
    const out = run(demo, presetState(demo));
    expect(out.byKey('parallelogram')).not.toHaveProperty('label');
    expect(out.byKey('area')).toMatchObject({ kind: 'label', at: [9, 5, 0], text: 'area 2' });
    // The default's wide parallelogram keeps the label at its centre.
    expect(run(demo, stateOf(demo)).byKey('parallelogram')).toMatchObject({ label: 'area 5' });
  });

  it('2D mode uses only x and y and draws in the plane z = 0', () => {
    const out = run(demo, stateOf(demo, { mode: '2D', u: [4, 2, 7], v: [5, 3, -1] }));
    expect(out.readouts['det[u;v]']).toBe(2);
    expect(out.byKey('u')).toMatchObject({ to: [4, 2, 0] });
    expect(out.byKey('w')).toBeUndefined();
  });

  it('the sign is the orientation: swapping u and v gives −2, clockwise', () => {
    const out = run(demo, stateOf(demo, { mode: '2D', u: [5, 3, 0], v: [4, 2, 0] }));
    expect(out.readouts['det[u;v]']).toBe(-2);
    expect(out.readouts.area).toBe(2);
    expect(out.byKey('turn')).toMatchObject({ label: 'clockwise', color: 'bad' });
  });

  it('3D mode: det [u; v; w] by cofactors is the signed volume of the parallelepiped', () => {
    const out = run(demo, stateOf(demo, { mode: '3D' }));
    expect(out.readouts['det[u;v;w]']).toBe(10);
    expect(out.readouts.volume).toBe(10);
    expect(out.readouts['det[u;v]']).toBeNull();
    expect(out.byKey('box')).toMatchObject({ kind: 'parallelepiped', u: [3, 1, 0], v: [1, 2, 0], w: [0.5, 0.5, 2] });
    expect(allTex(out.formula)).toContain('\\text{u, v, w right-handed}');
  });

  it('2D degenerate: parallel u and v span no parallelogram (warn, no polygon)', () => {
    const out = run(demo, stateOf(demo, { mode: '2D', u: [2, 1, 0], v: [4, 2, 0] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('u and v are parallel');
    expect(out.byKey('parallelogram')).toBeUndefined();
    expect(out.byKey('turn')).toBeUndefined();
    expect(out.readouts.area).toBe(0);
  });

  it('2D degenerate: a zero vector u (warn, no polygon, no arrow for u)', () => {
    const out = run(demo, stateOf(demo, { mode: '2D', u: [0, 0, 3] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.byKey('parallelogram')).toBeUndefined();
    expect(out.byKey('u')).toBeUndefined();
  });

  it('3D degenerate: w = u + v lies in the plane of u and v (warn, no parallelepiped)', () => {
    const out = run(demo, stateOf(demo, { mode: '3D', u: [1, 2, 3], v: [-2, 0, 1], w: [-1, 2, 4] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('u, v and w lie in one plane');
    expect(out.byKey('box')).toBeUndefined();
    expect(out.readouts.volume).toBe(0);
  });

  it('readouts equal the core for a non-trivial 3D state', () => {
    const u: Vec3 = [1.5, -2, 0.25];
    const v: Vec3 = [0.5, 1, -3];
    const w: Vec3 = [-2, 0.75, 1];
    const out = run(demo, stateOf(demo, { mode: '3D', u, v, w }));
    expect(out.readouts['det[u;v;w]']).toBe(det([u, v, w]));
    expect(out.readouts.volume).toBe(parallelepipedVolume(u, v, w));
  });
});
