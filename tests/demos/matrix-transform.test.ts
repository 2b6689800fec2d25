import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/matrix-transform';
import { applyTransform, compose, det, rotationX, rotationY, rotationZ, shear, translation } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { allTex, presetState, run, stateOf } from './lib/ops-run';

const flat = (m: readonly (readonly number[])[]) => m.flatMap((r) => [...r]);

describe('matrix-transform demo', () => {
  it('preset: a quarter turn about x, then about y, does not commute with the reverse order', () => {
    const out = run(demo, presetState(demo));
    const T1 = rotationX(Math.PI / 2);
    const T2 = rotationY(Math.PI / 2);
    expect(out.readouts.T1T2).toEqual(flat(compose(T1, T2)));
    expect(out.readouts.T2T1).toEqual(flat(compose(T2, T1)));
    expect(out.formula.lines[2].result).toBe(
      '\\begin{bmatrix} 0 & 0 & -1 & 0 \\\\ 1 & 0 & 0 & 0 \\\\ 0 & -1 & 0 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}',
    );
    expect(out.formula.lines[3].result).toBe(
      '\\begin{bmatrix} 0 & 1 & 0 & 0 \\\\ 0 & 0 & 1 & 0 \\\\ 1 & 0 & 0 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}',
    );
    expect(allTex(out.formula)).toContain('the order matters');
    expect(out.formula.tone).toBe('ok');
  });

  it('default: rotate then translate differs from translate then rotate', () => {
    const out = run(demo, stateOf(demo));
    const x12 = out.readouts['x T1 T2'] as number[];
    const x21 = out.readouts['x T2 T1'] as number[];
    [-0.5, 1.6, 0].forEach((v, i) => expect(x12[i]).toBeCloseTo(v, 12));
    [-2.5, 3.6, 0].forEach((v, i) => expect(x21[i]).toBeCloseTo(v, 12));
    expect(out.formula.lines[1].substituted).toBe('\\operatorname{Tr}_x(2)');
    expect(out.formula.lines[1].result).toContain('2 & 0 & 0 & 1');
  });

  it('a uniform scale commutes with a rotation', () => {
    const out = run(demo, stateOf(demo, { T1: 'rotateZ', a1: 0.5, T2: 'scale', a2: 2 }));
    expect(allTex(out.formula)).toContain('these two commute');
  });

  it('draws the original F and both images, each a valid polyhedron of the same faces', () => {
    const out = run(demo, stateOf(demo));
    const shapes = ['F', 'F12', 'F21'].map((k) => out.byKey(k));
    for (const s of shapes) {
      if (!s || s.kind !== 'polyhedron') throw new Error('polyhedron expected');
      for (const f of s.faces) for (const i of f) expect(i).toBeLessThan(s.vertices.length);
    }
    const [F, F12] = shapes as unknown as { vertices: Vec3[] }[];
    const T12 = compose(rotationZ(Math.PI / 2), translation(2, 0, 0));
    expect(F12.vertices).toEqual(F.vertices.map((v) => applyTransform(v, T12)));
  });

  it('degenerate: a scale factor of 0 makes T1 T2 singular (warn; the flattened images are still drawn)', () => {
    const out = run(demo, stateOf(demo, { T1: 'scaleX', a1: 0 }));
    expect(out.readouts['det(T1T2)']).toBe(0);
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('singular');
    const F12 = out.byKey('F12');
    if (!F12 || F12.kind !== 'polyhedron') throw new Error('polyhedron expected');
    // Every corner is squashed onto one plane: x T1 has x = 0, then T2 moves it to x = 2.
    for (const v of F12.vertices) expect(v[0]).toBe(2);
  });

  it('readouts equal the core for a shear then a translation and a point x', () => {
    const x: Vec3 = [0.5, -1, 2];
    const out = run(demo, stateOf(demo, { T1: 'shear', a1: 1.5, T2: 'translate', a2: -1, x }));
    const T1 = shear({ xy: 1.5 });
    const T2 = translation(-1, 0, 0);
    expect(out.readouts.T1).toEqual(flat(T1));
    expect(out.readouts.T2).toEqual(flat(T2));
    expect(out.readouts.T1T2).toEqual(flat(compose(T1, T2)));
    expect(out.readouts['det(T1T2)']).toBe(det(compose(T1, T2)));
    expect(out.readouts['x T1 T2']).toEqual(applyTransform(x, compose(T1, T2)));
    expect(out.readouts['x T2 T1']).toEqual(applyTransform(x, compose(T2, T1)));
  });
});
