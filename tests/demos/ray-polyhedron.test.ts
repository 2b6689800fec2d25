import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/ray-polyhedron';
import { solidOf, solids } from '../../src/demos/lib/rays-polyhedra';
import { faceOutwardNormal, intersectRayPolyhedron, pointInConvexPolyhedron, type Vec3 } from '../../src/core';
import { allFiniteDrawables, byKey, run, tex } from './rays-helpers';

describe('ray-polyhedron demo', () => {
  it('every solid has its faces counter-clockwise seen from outside (outward normals)', () => {
    const C: Vec3 = [0.5, -1, 2];
    for (const { value } of solids) {
      const poly = solidOf(value, C, 1.3);
      expect(pointInConvexPolyhedron(C, poly).kind).toBe('inside');
      poly.faces.forEach((face) => {
        const pts = face.map((k) => poly.vertices[k]);
        const n = faceOutwardNormal(pts);
        if (n.kind !== 'ok') throw new Error(`${value}: degenerate face`);
        const centroid = pts.reduce<number[]>((s, p) => s.map((x, i) => x + p[i] / pts.length), [0, 0, 0]);
        expect(n.value.reduce((s, x, i) => s + x * (centroid[i] - C[i]), 0), `${value} face ${face}`).toBeGreaterThan(0);
      });
    }
  });

  it('defaults: enters the cube through front face 0 at t = 1.75; the other face crossings are candidates', () => {
    const out = run(demo);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBe(1.75);
    expect(out.readouts.face).toBe(0);
    expect(out.readouts.interval).toEqual([1.75, 3.25]);
    expect(out.readouts['front faces']).toEqual([0, 3, 5]);
    expect(out.readouts['inside t_i']).toEqual([1.75, 3.25]);
    expect(out.readouts.P).toEqual([-1.5, expect.closeTo(0.65, 12), 0.95]);
    expect(tex(out.formula)).toContain('\\text{front faces: } 0, 3, 5');
    const poly = byKey(out.drawables, 'polyhedron');
    expect(poly?.kind === 'polyhedron' && poly.faceColors).toEqual(['result', undefined, undefined, 'input3', undefined, 'input3']);
    // Each candidate says front or back face and ✓ (on the solid) or ✗ in words and marks.
    expect(byKey(out.drawables, 'candidate-1')).toMatchObject({ color: 'ok', label: 't1 = 3.25 back ✓' });
    expect(byKey(out.drawables, 'candidate-5')).toMatchObject({ color: 'bad', label: 't5 = 0.833 front ✗' });
    // Crossings far from the solid are left out (face 4 at t = 5.833, face 2 at t = 12.5), and so
    // are those behind P0 off the solid (face 3, t = −2.5).
    expect(byKey(out.drawables, 'candidate-4')).toBeUndefined();
    expect(byKey(out.drawables, 'candidate-3')).toBeUndefined();
    expect(byKey(out.drawables, 'candidate-2')).toBeUndefined();
    expect(byKey(out.drawables, 'candidate-0')).toBeUndefined(); // the winner is drawn as the hit
    expect(byKey(out.drawables, 'hit')?.label).toBe('hit t0 = 1.75');
  });

  it('preset: from inside the cube the hit is the exit point t = 2 through face 1; the entry t0 = −4 is behind P0, not ticked', () => {
    const out = run(demo, demo.preset!.state);
    expect(out.formula.tone).toBe('ok');
    expect(out.readouts.t).toBe(2);
    expect(out.readouts.face).toBe(1);
    expect(out.readouts.interval).toEqual([-4, 2]);
    expect(out.readouts.P).toEqual([1.5, 1, 0.25]);
    expect(tex(out.formula)).toContain('P_0 \\text{ is inside: the exit point}');
    expect(tex(out.formula)).toContain('t_{0} = -4\\ (\\text{behind } P_0),\\ t_{1} = 2\\ \\checkmark');
    expect(byKey(out.drawables, 'hit')?.label).toBe('exit t1 = 2 (P0 inside)');
    expect(byKey(out.drawables, 'candidate-0')).toMatchObject({ color: 'ok', dashed: true, label: 't0 = −4 (behind P0)' });
    // v ends short of the exit point: their labels are apart.
    const v = byKey(out.drawables, 'v');
    expect(v?.kind === 'arrow' && Math.hypot(...v.to.map((x, i) => x - [1.5, 1, 0.25][i]))).toBeGreaterThan(0.5);
  });

  it('a ✓ never marks a negative t, in the picture or in the panel', () => {
    for (const state of [demo.preset!.state, { P0: [0, 0, 0] }, { P0: [3, 0, 0], v: [1, 0, 0] }, { P0: [1, 1, 1], v: [-1, -0.5, 0.2] }]) {
      const out = run(demo, state);
      for (const d of out.drawables) {
        if (d.label?.includes('✓')) expect(Number(d.label.match(/= (−?[\d.]+)/)![1].replace('−', '-')), d.label).toBeGreaterThanOrEqual(0);
      }
      for (const m of tex(out.formula).matchAll(/t_\{\d\} = (-?[\d.]+)\\ \\checkmark/g)) expect(Number(m[1])).toBeGreaterThanOrEqual(0);
    }
  });

  describe('degenerate and missing cases', () => {
    it('outside: the ray passes the cube by, every candidate is outside', () => {
      const out = run(demo, { P0: [-5, 4, 2], v: [2, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray passes the polyhedron by: no face point is inside it');
      expect(out.readouts.t).toBeNull();
      expect(out.readouts['inside t_i']).toEqual([]);
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(out.drawables.filter((d) => d.key?.startsWith('candidate-')).every((d) => d.color === 'bad')).toBe(true);
    });

    it('behind the origin: the cube is behind P0', () => {
      const out = run(demo, { v: [-2, 0.2, 0.6] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the polyhedron is behind the ray origin (t < 0)');
      expect(tex(out.formula)).toContain('\\text{behind } P_0');
      expect(byKey(out.drawables, 'hit')).toBeUndefined();
      expect(byKey(out.drawables, 'candidate-0')).toMatchObject({ color: 'ok', dashed: true });
    });

    it('size 0: the polyhedron collapses to a point, nothing of it drawn', () => {
      const out = run(demo, { size: 0 });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toContain('face 0');
      expect(out.readouts['front faces']).toBeNull();
      for (const key of ['polyhedron', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
    });

    it('zero direction v: the message, no arrow, no hit', () => {
      const out = run(demo, { v: [0, 0, 0] });
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toBe('the ray direction v is the zero vector');
      for (const key of ['v', 'ray', 'hit']) expect(byKey(out.drawables, key)).toBeUndefined();
      expect(byKey(out.drawables, 'polyhedron')).toBeDefined();
      expect(allFiniteDrawables(out.drawables)).toBe(true);
    });
  });

  for (const shape of ['tetrahedron', 'octahedron']) {
    it(`readouts equal what the core computes (${shape})`, () => {
      const state = { shape, C: [0.3, -0.2, 0.4], size: 1.7, P0: [-4.2, 0.9, 1.3], v: [1.9, -0.15, -0.35] };
      const core = intersectRayPolyhedron(
        { origin: state.P0 as unknown as Vec3, direction: state.v as unknown as Vec3 },
        solidOf(shape, state.C as unknown as Vec3, state.size),
      );
      if (core.kind !== 'hit') throw new Error('expected a hit');
      const out = run(demo, state);
      expect(out.readouts.t).toBe(core.t);
      expect(out.readouts.P).toEqual(core.point);
      expect(out.readouts.face).toBe(core.face);
      expect(out.readouts.interval).toEqual(core.interval);
      expect(out.readouts['front faces']).toEqual(core.faces.filter((f) => f.front).map((f) => f.face));
    });
  }
});
