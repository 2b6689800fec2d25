import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/ray-polygon';
import { intersectRayPolygon, pointInConvexPolygon, polygonNormal, type Vec3 } from '../../src/core';
import { allFiniteDrawables, byKey, run, tex } from './rays-helpers';

describe('ray-polygon demo', () => {
  it('defaults: the plane point t = 2.1875 passes all four edge tests', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.p2).toEqual([2.8, 2, expect.closeTo(1.1, 12)]);
    expect(out.readouts.t).toBe(2.1875);
    expect(out.readouts['t (plane)']).toBe(2.1875);
    expect(out.readouts.P).toEqual([-0.046875, 1.046875, 0.625]);
    expect(tex(out.formula)).toContain('\\text{inside every edge}');
    for (let i = 0; i < 4; i++) expect(byKey(out.drawables, `edge-${i}`)).toMatchObject({ color: 'ok', label: `e(${i}) ✓ inside` });
    expect(byKey(out.drawables, 'hit')?.label).toBe('hit t = 2.188');
  });

  it('the quadrilateral is built in its plane: p2 = p0 + α (p1 − p0) + β (p3 − p0) stays coplanar for any drag', () => {
    const out = run(demo, { p0: [0.3, -1, 2], p1: [3, 1.5, -1], p3: [-1, 2.5, 1.7], α: 1.9, β: 0.65 });
    const [p0, p1, p2, p3] = out.result.vertices;
    const tri = polygonNormal([p0, p1, p3]);
    if (tri.kind !== 'ok') throw new Error('expected a plane');
    const n = tri.value;
    const off = (p: Vec3) => n[0] * (p[0] - p0[0]) + n[1] * (p[1] - p0[1]) + n[2] * (p[2] - p0[2]);
    expect(Math.abs(off(p2))).toBeLessThan(1e-12);
    expect(pointInConvexPolygon(p1, [p0, p2, p3]).kind).toBe('outside'); // convex: no vertex inside the others' triangle
    expect(pointInConvexPolygon(p3, [p0, p1, p2]).kind).toBe('outside');
  });

  it("preset: a ray lying in the polygon's plane meets edge 3 at t = 1.5 by the edge-crossing method", () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBe(1.5);
    expect(out.readouts.P).toEqual([-2, 1.25, 0]);
    expect(out.readouts['t (plane)']).toBeNull();
    const t = tex(out.formula);
    expect(t).toContain('\\text{the ray lies in the plane}');
    expect(t).toContain('against each edge');
    expect(byKey(out.drawables, 'hit')?.label).toBe('hit t = 1.5 (in plane)');
  });

  it('in the plane with P0 inside the polygon: t = 0', () => {
    const out = run(demo, { ...demo.preset!.state, P0: [0, 0, 0] });
    expect(out.readouts.t).toBe(0);
    expect(tex(out.formula)).toContain('P_0 \\text{ is inside the polygon}');
  });

  describe('degenerate and missing cases', () => {
    it("'report in plane' on: the in-plane ray is reported, no hit", () => {
      const out = run(demo, { ...demo.preset!.state, reportInPlane: true });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray lies in the plane: N • v = 0 and N • P0 = D');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('in the plane but passing the polygon by', () => {
      const out = run(demo, { ...demo.preset!.state, P0: [-5, 5, 0], v: [1, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the ray runs in the polygon's plane but never crosses the polygon");
      expect(tex(out.formula)).toContain('\\text{no crossing with } t \\ge 0');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('outside: the plane point fails edge 1, which is lit red', () => {
      const out = run(demo, { P0: [5, 0.5, 5] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the ray meets the polygon's plane outside the polygon (it fails the test of edge 1)");
      expect(out.readouts.t).toBeNull();
      expect(out.readouts['t (plane)']).toBe(1.90625);
      expect(byKey(out.drawables, 'edge-1')).toMatchObject({ color: 'bad', label: 'e(1) ✗ outside' });
      expect(byKey(out.drawables, 'plane-point')?.label).toMatch(/^✗ plane point t = .*: outside$/);
      expect(byKey(out.drawables, 'edge-0')?.color).toBe('ok');
      expect(byKey(out.drawables, 'plane-point')).toMatchObject({ color: 'bad' });
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('parallel: N • v = 0 with P0 off the plane', () => {
      const out = run(demo, { v: [1, 0, 0.125] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray is parallel to the plane: N • v = 0, and P0 is not on it');
      expect(out.readouts['N•v']).toBe(0);
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'edge-0')?.color).toBe('helper');
    });

    it('behind the origin: the would-be plane point dimmed, with its negative t', () => {
      const out = run(demo, { v: [0.25, -0.25, 2] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe("the polygon's plane is behind the ray origin (t < 0)");
      expect(out.readouts['t (plane)']).toBe(-2.1875);
      expect(byKey(out.drawables, 'behind')).toMatchObject({ opacity: 0.4, label: 't = −2.188 (behind P0)' });
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
    });

    it('no area: p0, p1, p3 on one line', () => {
      const out = run(demo, { p3: [6, -2, 1] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toContain('the polygon has no area: its vertices lie on one line');
      expect(out.readouts.N).toBeNull();
      expect(tex(out.formula)).toContain('\\text{no plane: the polygon has no area}');
      for (const key of ['polygon', 'N', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
    });

    it('zero direction v: the message, no arrow, no hit', () => {
      const out = run(demo, { v: [0, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray direction v is the zero vector');
      for (const key of ['v', 'ray', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
      expect(allFiniteDrawables(out.drawables)).toBe(true);
    });
  });

  it('readouts equal what the core computes for a non-trivial state', () => {
    const state = { P0: [0.7, -0.4, 4.2], v: [-0.3, 0.45, -1.6], p0: [-1.8, -2.1, 0.3], p1: [2.4, -1.7, -0.2], p3: [-1.5, 2.2, 0.9], α: 1.35, β: 0.85 };
    const out = run(demo, state);
    const vertices = out.result.vertices;
    const ray = { origin: state.P0 as unknown as Vec3, direction: state.v as unknown as Vec3 };
    const core = intersectRayPolygon(ray, vertices);
    if (core.kind !== 'hit') throw new Error('expected a hit');
    expect(out.readouts.t).toBe(core.t);
    expect(out.readouts.P).toEqual(core.point);
    const tests = pointInConvexPolygon(core.point, vertices);
    if (tests.kind === 'degenerate') throw new Error('expected tests');
    expect(out.readouts['n(i)•P']).toEqual(tests.tests.map((t) => t.value));
    expect(out.readouts['n(i)•p(i)']).toEqual(tests.tests.map((t) => t.limit));
  });
});
