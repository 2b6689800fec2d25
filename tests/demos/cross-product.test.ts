import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import demo from '../../src/demos/cross-product';
import { angleBetween, cross, crossMatrix, dot, length, matMul } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { presetState, run, stateOf, zeroArrows } from './lib/ops-run';

describe('cross-product demo', () => {
  it("preset: the notes' <0, 1, 0> × <1, 0, 1> = <1, 0, −1>, area sqrt(2)", () => {
    const out = run(demo, presetState(demo));
    expect(out.readouts['a × b']).toEqual([1, 0, -1]);
    expect(out.readouts['|a × b|']).toBe(Math.sqrt(2));
    expect(out.formula.lines[0].result).toBe('\\langle 1, 0, -1 \\rangle');
    expect(out.formula.lines[1].result).toBe('\\begin{bmatrix} 1 \\\\ 0 \\\\ -1 \\end{bmatrix}');
    expect(out.formula.lines[2].result).toContain('\\sqrt{2}');
    expect(out.byKey('axb')).toMatchObject({ kind: 'arrow', to: [1, 0, -1], label: 'a × b' });
    expect(out.byKey('parallelogram')).toMatchObject({ kind: 'polygon', vertices: [[0, 0, 0], [0, 1, 0], [1, 1, 1], [1, 0, 1]] });
  });

  it('the matrix form crossMatrix(a) · b equals a × b', () => {
    const c = fc.integer({ min: -5, max: 5 });
    const v = fc.tuple(c, c, c);
    fc.assert(
      fc.property(v, v, (a, b) => {
        const out = run(demo, stateOf(demo, { a, b }));
        const col = (out.result as { Mb: number[][] }).Mb.map((row) => row[0]);
        expect(col).toEqual(cross(a, b).map((x) => x + 0));
      }),
      { numRuns: 100, seed: 3 },
    );
  });

  it('a × b is orthogonal to a and b and follows a → b', () => {
    const out = run(demo, stateOf(demo));
    expect(out.readouts['a•(a×b)']).toBe(0);
    expect(out.readouts['b•(a×b)']).toBe(0);
    expect(out.byKey('turn')).toMatchObject({ kind: 'angle', u: [2, 0, 1], v: [1, 1, -1] });
  });

  it('degenerate: parallel a and b give the zero vector (warn, no a × b, no parallelogram)', () => {
    const out = run(demo, stateOf(demo, { a: [1, 2, 3], b: [-2, -4, -6] }));
    expect(out.readouts['a × b']).toEqual([0, 0, 0]);
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('a and b are parallel');
    expect(out.byKey('axb')).toBeUndefined();
    expect(out.byKey('parallelogram')).toBeUndefined();
    expect(out.byKey('right-a')).toBeUndefined();
  });

  it('degenerate: a zero vector a (warn, no arrow to nowhere)', () => {
    const out = run(demo, stateOf(demo, { a: [0, 0, 0] }));
    expect(out.formula.tone).toBe('warn');
    expect(out.formula.message).toContain('a is the zero vector');
    expect(out.readouts['θ°']).toBeNull();
    expect(zeroArrows(out.drawables)).toEqual([]);
    expect(out.byKey('a')).toBeUndefined();
  });

  it('readouts equal the core for a non-trivial state', () => {
    const a: Vec3 = [1.5, -2, 0.5];
    const b: Vec3 = [-1, 0.25, 3];
    const out = run(demo, stateOf(demo, { a, b }));
    const c = cross(a, b);
    const theta = angleBetween(a, b);
    if (theta.kind !== 'ok') throw new Error('angle expected');
    expect(out.readouts['a × b']).toEqual(c);
    expect(out.readouts['|a × b|']).toBe(length(c));
    expect(out.readouts['θ°']).toBe((theta.value * 180) / Math.PI);
    expect(out.readouts['a•(a×b)']).toBe(dot(a, c));
    expect(matMul(crossMatrix(a), b.map((x) => [x])).map((r) => r[0])).toEqual(c);
  });
});
