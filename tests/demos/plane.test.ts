import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/plane';
import { cross, planeFromPoints, vectorBetween } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { run, runPreset } from './apps-helpers';

describe('plane demo', () => {
  it("preset: the notes' plane through (1,1,1), (1,0,1), (2,1,2) reads x − z = 0", () => {
    const r = runPreset(demo);
    expect(r.readouts.N).toEqual([-1, 0, 1]); // the core's (P2 − P1) × (P3 − P1)
    expect(r.readouts.D).toBe(0);
    expect(r.readouts['A, B, C, D']).toEqual([1, 0, -1, 0]);
    const last = r.formula.lines[r.formula.lines.length - 1];
    expect(last.result).toBe('x - z = 0');
    expect(r.formula.tone).toBe('ok');
  });

  it("preset: shows the notes' cross product <0,1,0> × <1,0,1> = <1,0,−1>", () => {
    const r = runPreset(demo);
    expect(r.readouts['N (notes)']).toEqual([1, 0, -1]);
    expect(r.tex).toContain('\\langle 0, 1, 0 \\rangle \\times \\langle 1, 0, 1 \\rangle');
    expect(r.tex).toContain('\\langle 1, 0, -1 \\rangle');
  });

  it('the equation is tidied by a common factor: 4x + 4y + 4z = 8 reads x + y + z = 2', () => {
    const r = run(demo, { P1: [2, 0, 0], P2: [0, 2, 0], P3: [0, 0, 2] });
    expect(r.readouts.N).toEqual([4, 4, 4]);
    expect(r.readouts['A, B, C, D']).toEqual([1, 1, 1, 2]);
    expect(r.tex).toContain('x + y + z = 2');
  });

  it('degenerate: collinear points define no plane (warn, no plane, no normal)', () => {
    const r = run(demo, { P1: [0, 0, 0], P2: [1, 1, 1], P3: [3, 3, 3] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/one line/);
    expect(r.keys).not.toContain('plane');
    expect(r.keys).not.toContain('N');
    expect(r.readouts.N).toBeNull();
    expect(r.readouts['A, B, C, D']).toBeNull();
  });

  it('degenerate: coincident points define no plane', () => {
    const r = run(demo, { P1: [1, 2, 3], P2: [1, 2, 3], P3: [0, 0, 1] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/coincide/);
    expect(r.keys).not.toContain('plane');
    expect(r.keys).not.toContain('N');
  });

  it('readouts equal what the core computes', () => {
    const P1: Vec3 = [0.5, -1, 2];
    const P2: Vec3 = [3, 0.25, -1];
    const P3: Vec3 = [-2, 1.5, 0.75];
    const r = run(demo, { P1, P2, P3 });
    const plane = planeFromPoints(P1, P2, P3);
    if (plane.kind !== 'ok') throw new Error('expected a plane');
    expect(r.readouts.N).toEqual(plane.value.normal);
    expect(r.readouts.D).toBe(plane.value.d);
    expect(r.readouts['N (notes)']).toEqual(cross(vectorBetween(P2, P1), vectorBetween(P1, P3)));
    const [A, B, C, D] = r.readouts['A, B, C, D'] as number[];
    // The tidy equation is the same plane: a multiple of (N, D).
    const k = A / plane.value.normal[0];
    expect(B).toBeCloseTo(k * plane.value.normal[1], 12);
    expect(C).toBeCloseTo(k * plane.value.normal[2], 12);
    expect(D).toBeCloseTo(k * plane.value.d, 12);
  });
});
