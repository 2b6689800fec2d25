import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/point-in-polyhedron';
import { faceOutwardNormal, pointInConvexPolyhedron, dot, sub } from '../../src/core';
import { placeSolid, solidNames } from '../../src/demos/lib/apps-solids';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('point-in-polyhedron demo', () => {
  it('preset: p beyond a cube corner fails exactly the three faces x, y, z = +1.5', () => {
    const r = runPreset(demo);
    expect(r.readouts.failing).toBe(3);
    expect(r.readouts['n(1)']).toEqual([18, 0, 0]);
    expect(r.readouts['n(1)•p']).toBe(36);
    expect(r.readouts['n(1)•p(1)']).toBe(27);
    const solid = drawable(r, 'solid');
    expect(solid?.kind).toBe('polyhedron');
    if (solid?.kind !== 'polyhedron') return;
    expect(solid.faceColors).toEqual([undefined, 'bad', undefined, 'bad', undefined, 'bad']);
    expect(r.tex).toContain('\\text{outside: faces 1, 3, 5 fail}');
    expect(drawable(r, 'p')).toMatchObject({ color: 'bad', label: 'p (outside)' });
    expect(r.keys.filter((k) => /^n\d$/.test(k))).toEqual(['n1', 'n3', 'n5']);
  });

  it('every solid has outward faces (counter-clockwise seen from outside)', () => {
    for (const name of solidNames) {
      const s = placeSolid(name, [1, -2, 0.5], 1.3);
      for (const f of s.faces) {
        const n = faceOutwardNormal(f.map((k) => s.vertices[k]));
        if (n.kind !== 'ok') throw new Error(`${name}: degenerate face`);
        expect(dot(n.value, sub(s.vertices[f[0]], [1, -2, 0.5])), `${name} face ${f.join(',')}`).toBeGreaterThan(0);
      }
    }
  });

  it('a point inside passes every face test, for each solid', () => {
    for (const solid of solidNames) {
      const r = run(demo, { solid, C: [0, 0, 0], s: 2, p: [0.2, -0.1, 0.3] });
      expect(r.readouts.failing, solid).toBe(0);
      expect(drawable(r, 'p')?.color).toBe('ok');
      expect(r.tex).toContain('\\text{inside}');
    }
  });

  it('a point on a face counts as inside', () => {
    const r = run(demo, { solid: 'cube', C: [0, 0, 0], s: 1.5, p: [1.5, 0.2, -0.4] });
    expect(r.readouts.failing).toBe(0);
  });

  it('degenerate: size s = 0 gives no solid — warn, no polyhedron drawn', () => {
    const r = run(demo, { s: 0 });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/not positive/);
    expect(r.keys).not.toContain('solid');
    expect(r.readouts.failing).toBeNull();
  });

  it('readouts equal what the core computes', () => {
    const C: Vec3 = [0.5, -0.25, 1];
    const p: Vec3 = [1.4, 0.9, 2.1];
    const r = run(demo, { solid: 'octahedron', C, s: 1.75, p });
    const t = pointInConvexPolyhedron(p, placeSolid('octahedron', C, 1.75));
    if (t.kind === 'degenerate') throw new Error('expected a solid');
    t.tests.forEach((test, i) => {
      expect(r.readouts[`n(${i})`]).toEqual(test.normal);
      expect(r.readouts[`n(${i})•p`]).toBe(test.value);
      expect(r.readouts[`n(${i})•p(${i})`]).toBe(test.limit);
    });
    expect(r.readouts.failing).toBe(t.tests.filter((x) => !x.passes).length);
    expect(r.readouts.failing).toBeGreaterThan(0);
  });
});
