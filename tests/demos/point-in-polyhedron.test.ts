import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/point-in-polyhedron';
import { cross, faceOutwardNormal, normalize, pointInConvexPolyhedron, dot, sub } from '../../src/core';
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

  it('preset view: p = (2, 2, 2) shows outside the cube (beyond its outline), not in front of its middle as along the diagonal', () => {
    const preset = demo.preset!;
    const solid = placeSolid('cube', [0, 0, 0], 1.5);
    const p = preset.state.p as unknown as Vec3;
    // The lab's default oblique view, nearly along the diagonal: p falls inside the cube's outline.
    expect(outsideOutline([0.58, 0.45, 0.68], solid.vertices, p)).toBeLessThan(0);
    // The preset's view: p lies clearly beyond the outline (by a third of the half-edge or more).
    expect(preset.view).toBeDefined();
    expect(outsideOutline(preset.view as Vec3, solid.vertices, p)).toBeGreaterThan(0.5);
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

/**
 * How far `p` lies outside the outline of `vertices` seen along `view` (orthographic, y up on
 * screen): the distance from its image to the convex hull of theirs, negative when inside.
 */
function outsideOutline(view: Vec3, vertices: readonly Vec3[], p: Vec3): number {
  const d = normalize(view);
  if (d.kind !== 'ok') throw new Error('view');
  const right = normalize(cross([0, 1, 0], d.value));
  if (right.kind !== 'ok') throw new Error('view along y');
  const up = cross(d.value, right.value);
  const image = (q: Vec3): [number, number] => [dot(q, right.value), dot(q, up)];
  const hull = convexHull(vertices.map(image));
  const [x, y] = image(p);
  let inside = true;
  let nearest = Infinity;
  hull.forEach((a, i) => {
    const b = hull[(i + 1) % hull.length];
    const ex = b[0] - a[0], ey = b[1] - a[1];
    if (ex * (y - a[1]) - ey * (x - a[0]) < 0) inside = false; // right of a counter-clockwise edge
    const t = Math.max(0, Math.min(1, ((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey)));
    nearest = Math.min(nearest, Math.hypot(x - a[0] - t * ex, y - a[1] - t * ey));
  });
  return inside ? -nearest : nearest;
}

/** Counter-clockwise convex hull (monotone chain). */
function convexHull(points: [number, number][]): [number, number][] {
  const pts = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const turn = (o: number[], a: number[], b: number[]) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list: [number, number][]) => {
    const h: [number, number][] = [];
    for (const q of list) {
      while (h.length >= 2 && turn(h[h.length - 2], h[h.length - 1], q) <= 0) h.pop();
      h.push(q);
    }
    h.pop();
    return h;
  };
  return [...half(pts), ...half([...pts].reverse())];
}
