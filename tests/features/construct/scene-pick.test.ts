// What a click picks for a tool (src/features/construct/scene-pick.ts), with a simple projector:
// the camera looks down −z from z = 10 (x right, y up, 50 px per unit, the origin at (400, 300)).
// Points win over curves, curves over surfaces; thin objects are hit within a few pixels; the
// ground and surfaces give places; rounding keeps places readable.
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/core/types';
import type { Drawable } from '../../../src/scene/drawables';
import { drawableKey } from '../../../src/features/construct/drawables';
import { CURVE_PX, POINT_PX, groundPlace, objectsAt, roundPlace, type PointerRay } from '../../../src/features/construct/scene-pick';

const view = { toClient: (p: Vec3) => ({ x: 400 + 50 * p[0], y: 300 - 50 * p[1], visible: p[2] < 10 }) };
/** The ray through a client position: straight down −z (an orthographic camera). */
const rayAt = (x: number, y: number): PointerRay => ({ origin: [(x - 400) / 50, (300 - y) / 50, 10], direction: [0, 0, -1] });
const at = (drawables: Drawable[], x: number, y: number) => objectsAt(drawables, view, rayAt(x, y), x, y);
const key = drawableKey;

describe('objectsAt', () => {
  const scene: Drawable[] = [
    { kind: 'point', key: key('P'), at: [1, 1, 0] },
    { kind: 'arrow', key: key('u'), from: [0, 0, 0], to: [2, 0, 0] },
    { kind: 'line', key: key('l'), origin: [0, -2, 0], direction: [1, 0, 0] },
    { kind: 'plane', key: key('π'), normal: [0, 0, 1], d: -1, center: [0, 0, -1], size: 8 },
    { kind: 'sphere', key: key('S'), center: [-4, 3, 0], radius: 1 },
    { kind: 'polygon', key: key('T'), vertices: [[3, 3, 0], [5, 3, 0], [5, 5, 0]] },
    { kind: 'point', key: 'lens:marker', at: [1, 1, 0] },
  ];

  it('a point within POINT_PX, before the curves and surfaces under it; companions’ drawables are not objects', () => {
    const hits = at(scene, 450 + POINT_PX - 2, 250);
    expect(hits.map((h) => h.id)).toEqual(['P', 'π']);
    expect(at(scene, 450 + POINT_PX + 2, 250).map((h) => h.id)).toEqual(['π']);
  });

  it('a vector along its shaft within CURVE_PX, and at its tip like a point; a line far along it', () => {
    expect(at(scene, 450, 300 + CURVE_PX - 1)[0]).toMatchObject({ id: 'u', tier: 1 });
    expect(at(scene, 450, 300 + CURVE_PX + 1)[0].id).toBe('π');
    expect(at(scene, 500 + POINT_PX - 5, 300 - 5)[0].id).toBe('u');
    expect(at(scene, 400 + 50 * 7, 400 + 4)[0]).toMatchObject({ id: 'l', tier: 1 });
  });

  it('surfaces by the ray, with the place it meets them; the nearest first', () => {
    const sphere = at(scene, 400 - 200, 300 - 150);
    expect(sphere[0]).toMatchObject({ id: 'S', tier: 2 });
    expect(sphere[0].place![2]).toBeCloseTo(1, 9);
    expect(sphere.map((h) => h.id)).toEqual(['S', 'π']);
    expect(at(scene, 400 + 50 * 4.2, 300 - 50 * 3.2).map((h) => h.id)).toEqual(['T', 'π']);
    expect(at(scene, 400 + 50 * 3.2, 300 - 50 * 4).map((h) => h.id)).toEqual(['π']); // outside the triangle
    expect(at(scene, 400 + 50 * 9, 300 - 50 * 9)).toEqual([]); // beyond the plane's patch
  });

  it('a polygon whose first three vertices are collinear: hit inside at its plane, missed outside', () => {
    // The square (0,0)-(2,0)-(2,2)-(0,2) at z = 1, with an extra vertex mid-edge first: the first three
    // vertices lie on one line, so a normal from them alone would be zero.
    const square: Drawable[] = [{ kind: 'polygon', key: key('Q'), vertices: [[0, 0, 1], [1, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1]] }];
    const inside = at(square, 400 + 50 * 1.5, 300 - 50 * 1.5);
    expect(inside).toHaveLength(1);
    expect(inside[0]).toMatchObject({ id: 'Q', tier: 2 });
    expect(inside[0].distance).toBeCloseTo(9, 12);
    expect(inside[0].place).toEqual([1.5, 1.5, 1]);
    expect(at(square, 400 + 50 * 2.5, 300 - 50 * 1)).toEqual([]);
  });

  it('a surface behind the pointer is not picked; a polygon seen edge on is not hit off its edges', () => {
    const behind: Drawable[] = [
      { kind: 'plane', key: key('β'), normal: [0, 0, 1], d: 11, center: [0, 0, 11] },
      { kind: 'sphere', key: key('Σ'), center: [0, 0, 12], radius: 1 },
    ];
    expect(at(behind, 400, 300)).toEqual([]);
    const edgeOn: Drawable[] = [{ kind: 'polygon', key: key('E'), vertices: [[3, 0, 0], [5, 0, 0], [5, 0, 2]] }];
    expect(at(edgeOn, 400, 300)).toEqual([]);
  });

  it('nothing behind the camera or off screen', () => {
    const behind: Drawable[] = [{ kind: 'point', key: key('B'), at: [0, 0, 20] }];
    expect(at(behind, 400, 300)).toEqual([]);
  });
});

describe('groundPlace, roundPlace', () => {
  it('meets the ground (up axis = 0) in front of the camera, never along it or too far', () => {
    expect(groundPlace({ origin: [1, 5, 2], direction: [0, -1, 0] }, 1)).toEqual([1, 0, 2]);
    expect(groundPlace({ origin: [1, 2, 5], direction: [0, 0, -1] }, 2)).toEqual([1, 2, 0]);
    expect(groundPlace({ origin: [1, 5, 2], direction: [0, 1, 0] }, 1)).toBeNull();
    expect(groundPlace({ origin: [0, 1, 0], direction: [1, 0, 0] }, 1)).toBeNull();
    expect(groundPlace({ origin: [0, 1, 0], direction: [1 / Math.hypot(1, 1e-6), -1e-6 / Math.hypot(1, 1e-6), 0] }, 1)).toBeNull();
    expect(groundPlace({ origin: [0, 1, 0], direction: [0.6, -0.8, 0] }, 1)).toEqual([0.75, 0, 0]);
  });
  it('roundPlace: multiples of the step, no −0, no float noise', () => {
    expect(roundPlace([0.123, -0.04, 2.96], 0.1)).toEqual([0.1, 0, 3]);
    expect(roundPlace([0.3, 0.7, -1.26], 0.25)).toEqual([0.25, 0.75, -1.25]);
    expect(Object.is(roundPlace([-0.01, 0, 0], 0.1)[0], 0)).toBe(true);
  });
});
