import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/distance-point-line';
import { closestPointOnLine, cross, distancePointLine, dot, length, sub, vectorBetween } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('distance-point-line demo', () => {
  it('preset: v = <2,0,0> is not a unit vector, |v × w| = 6 over |v| = 2 gives dist = 3', () => {
    const r = runPreset(demo);
    expect(r.readouts.w).toEqual([1, 3, 0]);
    expect(r.readouts['v × w']).toEqual([0, 0, 6]);
    expect(r.readouts['|v × w|']).toBe(6);
    expect(r.readouts['|v|']).toBe(2);
    expect(r.readouts.dist).toBe(3);
    expect(r.readouts.t).toBe(0.5);
    expect(r.readouts.foot).toEqual([1, 0, 0]);
    expect(r.tex).toContain('\\dfrac{6}{2}');
    expect(r.formula.tone).toBe('ok');
  });

  it('draws the parallelogram of v and w, the foot, and a right angle there', () => {
    const r = runPreset(demo);
    expect(drawable(r, 'parallelogram')).toMatchObject({ kind: 'polygon', vertices: [[0, 0, 0], [2, 0, 0], [3, 3, 0], [1, 3, 0]] });
    expect(drawable(r, 'foot')).toMatchObject({ kind: 'point', at: [1, 0, 0] });
    expect(drawable(r, 'perp')).toMatchObject({ kind: 'right-angle', at: [1, 0, 0] });
    expect(drawable(r, 'dist')).toMatchObject({ kind: 'segment', from: [1, 0, 0], to: [1, 3, 0] });
  });

  it('shows square roots exactly where they are', () => {
    const r = run(demo); // v = <2,1,1>, w = <3,3,1>, v × w = <−2,1,3>
    expect(r.tex).toContain('\\dfrac{\\sqrt{14}}{\\sqrt{6}}');
  });

  it('degenerate: a zero direction v is no line — warn, no line, no foot, no parallelogram', () => {
    const r = run(demo, { v: [0, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/zero vector/);
    for (const k of ['line', 'v', 'foot', 'parallelogram', 'dist', 'perp']) expect(r.keys).not.toContain(k);
    expect(r.readouts.dist).toBeNull();
    expect(r.readouts.foot).toBeNull();
  });

  it('p on the line: distance 0, said so, no right angle or zero-area parallelogram drawn', () => {
    const r = run(demo, { P1: [0, 0, 0], v: [1, 2, 3], p: [2, 4, 6] });
    expect(r.readouts.dist).toBe(0);
    expect(r.formula.message).toMatch(/lies on the line/);
    expect(r.keys).not.toContain('perp');
    expect(r.keys).not.toContain('parallelogram');
  });

  it('readouts equal what the core computes', () => {
    const P1: Vec3 = [1.25, -0.5, 2];
    const v: Vec3 = [-0.75, 2, 1.5];
    const p: Vec3 = [3, 1, -2.25];
    const r = run(demo, { P1, v, p });
    const line = { origin: P1, direction: v };
    const w = vectorBetween(P1, p);
    const d = distancePointLine(p, line);
    const c = closestPointOnLine(p, line);
    if (d.kind !== 'ok' || c.kind !== 'ok') throw new Error('expected a line');
    expect(r.readouts.w).toEqual(w);
    expect(r.readouts['v × w']).toEqual(cross(v, w));
    expect(r.readouts.dist).toBe(d.value);
    expect(r.readouts.t).toBe(c.value.t);
    expect(r.readouts.foot).toEqual(c.value.point);
    // the foot really is the foot of the perpendicular
    expect(dot(sub(p, c.value.point as Vec3), v)).toBeCloseTo(0, 12);
    expect(length(sub(p, c.value.point as Vec3))).toBeCloseTo(d.value, 12);
  });
});
