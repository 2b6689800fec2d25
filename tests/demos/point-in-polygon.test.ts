import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/point-in-polygon';
import { cross, dot, edgeOutwardNormals, pointInConvexPolygon, polygonNormal, vectorBetween } from '../../src/core';
import type { Vec2, Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

const pentagon: Record<string, Vec2> = { P0: [2, -2], P1: [3, 1], P2: [0, 3], P3: [-3, 1], P4: [-2, -2] };

function reversed(): Record<string, Vec2> {
  return { P0: pentagon.P4, P1: pentagon.P3, P2: pentagon.P2, P3: pentagon.P1, P4: pentagon.P0 };
}

describe('point-in-polygon demo', () => {
  it("preset: p just outside edge 0 fails only that test, with the notes' normal N = e(0) × e(1) = <0, 0, 11>: n(0) • p = 110 > n(0) • P0 = 88", () => {
    const r = runPreset(demo);
    expect(r.readouts.N).toEqual([0, 0, 11]);
    expect(r.readouts['n(0)']).toEqual([33, -11]);
    expect(r.readouts['n(0)•p']).toBe(110);
    expect(r.readouts['n(0)•P0']).toBe(88);
    expect(r.readouts.failing).toBe(1);
    expect(r.tex).toContain('N = e(0) \\times e(1) \\langle 1, 3, 0 \\rangle \\times \\langle -3, 2, 0 \\rangle \\langle 0, 0, 11 \\rangle');
    expect(r.tex).toContain('110 & > & 88 & \\text{fails}');
    expect(r.tex).toContain('\\text{outside (fails edge 0)}');
    expect(drawable(r, 'half0')?.color).toBe('bad');
    expect(drawable(r, 'n0')?.color).toBe('bad');
    for (const i of [1, 2, 3, 4]) expect(drawable(r, `half${i}`)?.color).toBe('ok');
    expect(drawable(r, 'p')).toMatchObject({ color: 'bad', label: 'p (outside)' });
    expect(r.formula.tone).toBe('ok');
  });

  it('default: p inside passes all five tests, all edges lit ok', () => {
    const r = run(demo);
    expect(r.readouts.failing).toBe(0);
    for (let i = 0; i < 5; i++) expect(drawable(r, `half${i}`)?.color).toBe('ok');
    expect(drawable(r, 'p')).toMatchObject({ color: 'ok', label: 'p (inside)' });
    expect(r.tex).toContain('\\text{inside}');
  });

  it('a point on an edge counts as inside (≤)', () => {
    const r = run(demo, { p: [2.5, -0.5] });
    expect(r.readouts.failing).toBe(0);
    expect(r.readouts['n(0)•p']).toBe(r.readouts['n(0)•P0']);
  });

  it('clockwise vertices: warns that the test assumes counter-clockwise, N points down, normals still outward', () => {
    const r = run(demo, { ...reversed(), p: [0.5, 0.5] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/clockwise/);
    expect((r.readouts.N as number[])[2]).toBeLessThan(0);
    expect(r.readouts.failing).toBe(0);
    expect(run(demo, { ...reversed(), p: [5, 5] }).readouts.failing).toBeGreaterThan(0);
  });

  it('non-convex: warns, and shows the test calling an inside point outside', () => {
    const r = run(demo, { P2: [0, 0.5], p: [2, 0.5] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/corner at P2 bends inward/);
    expect(r.formula.message).toMatch(/not convex/);
    // (2, 0.5) is inside this polygon, yet the line of edge 2 cuts it off
    expect(r.readouts.failing).toBe(1);
    expect(drawable(r, 'half2')?.color).toBe('bad');
  });

  it('self-intersecting (a pentagram order): warns that the edges cross', () => {
    const star = { P0: pentagon.P0, P1: pentagon.P2, P2: pentagon.P4, P3: pentagon.P1, P4: pentagon.P3 };
    const r = run(demo, star);
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/cross each other/);
  });

  it('degenerate: all vertices on one line — warn, no normals, no half-planes', () => {
    const r = run(demo, { P0: [0, 0], P1: [1, 1], P2: [2, 2], P3: [3, 3], P4: [4, 4] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/one line/);
    expect(r.keys.filter((k) => /^(n|half|edge-line)\d$/.test(k))).toEqual([]);
    expect(r.readouts.N).toBeNull();
    expect(r.readouts.failing).toBeNull();
  });

  it("the fan-sum (Newell) normal is an option, explained in the panel: N = <0, 0, 42>, each n(i) a positive multiple of the notes'", () => {
    const notes = run(demo, { p: [3, -1] });
    const fan = run(demo, { p: [3, -1], N: 'fan' });
    expect(fan.readouts.N).toEqual([0, 0, 42]);
    expect(fan.readouts['n(0)']).toEqual([126, -42]);
    expect(fan.readouts['n(0)•p']).toBe(420);
    expect(fan.formula.tone).toBe('ok');
    expect(fan.formula.message).toMatch(/fan sum .* over every vertex \(Newell's normal\), not the notes' e\(0\) × e\(1\)/);
    expect(notes.formula.message).toBeUndefined();
    expect(fan.readouts.failing).toBe(notes.readouts.failing);
  });

  it("notes' normal: P1 = P2 makes e(1) = 0 and N = e(0) × e(1) = 0 — warns, and points to the fan sum", () => {
    const r = run(demo, { P2: [3, 1] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/P1 and P2 coincide, so e\(1\) = 0, and the notes' normal N = e\(0\) × e\(1\) is the zero vector/);
    expect(r.formula.message).toMatch(/fan-sum normal/);
    expect(r.readouts.N).toBeNull();
  });

  it("notes' normal: a reflex corner at P1 flips N = e(0) × e(1), turning every test inside out — says so", () => {
    const r = run(demo, { P1: [0, -1], p: [0.5, 0.5] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/corner at P1 bends inward, so N = e\(0\) × e\(1\) = ⟨0, 0, −8⟩ points against/);
    expect((r.readouts.N as number[])[2]).toBe(-8);
  });

  it('two coincident vertices (fan-sum normal): warns that the zero-length edge tests nothing', () => {
    const r = run(demo, { P2: [3, 1], N: 'fan' });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/P1 and P2 coincide: edge 1 has zero length/);
    expect(r.keys).not.toContain('n1');
    expect(r.keys).not.toContain('half1');
  });

  it("readouts (notes' normal) are the notes' cross products, and decide as the core does", () => {
    const P: Vec2[] = [[1.5, -1.25], [2.75, 0.5], [0.25, 2.2], [-2.1, 0.9], [-1.3, -1.8]];
    const p: Vec2 = [2.4, 1.1];
    const r = run(demo, { P0: P[0], P1: P[1], P2: P[2], P3: P[3], P4: P[4], p });
    const lift = (v: Vec2): Vec3 => [v[0], v[1], 0];
    const N = cross(lift(vectorBetween(P[0], P[1])), lift(vectorBetween(P[1], P[2])));
    expect(r.readouts.N).toEqual(N);
    const t = pointInConvexPolygon(p, P);
    if (t.kind === 'degenerate') throw new Error('expected a polygon');
    P.forEach((q, i) => {
      const n = cross(lift(vectorBetween(q, P[(i + 1) % 5])), N);
      expect(r.readouts[`n(${i})`]).toEqual([n[0], n[1]]);
      expect(r.readouts[`n(${i})•p`]).toBe(dot(n, lift(p)));
      expect(r.readouts[`n(${i})•P${i}`]).toBe(dot(n, lift(q)));
    });
    expect(r.readouts.failing).toBe(t.tests.filter((x) => !x.passes).length);
  });

  it('readouts (fan-sum normal) equal what the core computes', () => {
    const P: Vec2[] = [[1.5, -1.25], [2.75, 0.5], [0.25, 2.2], [-2.1, 0.9], [-1.3, -1.8]];
    const p: Vec2 = [2.4, 1.1];
    const r = run(demo, { P0: P[0], P1: P[1], P2: P[2], P3: P[3], P4: P[4], p, N: 'fan' });
    const N = polygonNormal(P);
    const n = edgeOutwardNormals(P);
    const t = pointInConvexPolygon(p, P);
    if (N.kind !== 'ok' || n.kind !== 'ok' || t.kind === 'degenerate') throw new Error('expected a polygon');
    expect(r.readouts.N).toEqual(N.value);
    t.tests.forEach((test, i) => {
      expect(r.readouts[`n(${i})`]).toEqual(n.value[i]);
      expect(r.readouts[`n(${i})•p`]).toBe(test.value);
      expect(r.readouts[`n(${i})•P${i}`]).toBe(test.limit);
    });
    expect(r.readouts.failing).toBe(t.tests.filter((x) => !x.passes).length);
    expect(r.readouts.failing).toBeGreaterThan(0);
  });
});
