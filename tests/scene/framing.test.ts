// Framing (src/scene/framing.ts): the default camera direction of a left-handed world is the
// mirror of the right-handed one (the same side of the figure faces the viewer), the part of the
// canvas left free by occluders along its edges, and the distance that fits a sphere with room
// for labels at any aspect.
import { describe, expect, it } from 'vitest';
import { Matrix4, Vector3 } from 'three';
import { cross, dot, length, type Vec3 } from '../../src/core';
import { defaultViewDirection, fitDistance, freeRect, LABEL_ROOM_PX } from '../../src/scene/framing';
import { displayMatrix, type WorldOptions } from '../../src/scene/world';

const toMath = (dir: Vector3, world: WorldOptions): Vec3 => {
  const v = dir.clone().transformDirection(new Matrix4().copy(displayMatrix(world, 3)).invert());
  return [v.x, v.y, v.z];
};

describe('defaultViewDirection', () => {
  it('left-handed (y up): the right-handed direction mirrored in the display z', () => {
    const r = defaultViewDirection({ handedness: 'right', up: 'y' }, 3);
    const l = defaultViewDirection({ handedness: 'left', up: 'y' }, 3);
    expect(l.x).toBeCloseTo(r.x, 12);
    expect(l.y).toBeCloseTo(r.y, 12);
    expect(l.z).toBeCloseTo(-r.z, 12);
  });

  it('is the same direction in math coordinates for either handedness, y or z up', () => {
    for (const up of ['y', 'z'] as const) {
      const r = toMath(defaultViewDirection({ handedness: 'right', up }, 3), { handedness: 'right', up });
      const l = toMath(defaultViewDirection({ handedness: 'left', up }, 3), { handedness: 'left', up });
      l.forEach((x, i) => expect(x).toBeCloseTo(r[i], 12));
    }
  });

  it('cross-product\'s default plane of a and b is seen at more than 20°, from the same side, in both worlds', () => {
    const n = cross([2, 0, 1], [1, 1, -1]);
    const facing = (world: WorldOptions) => {
      const d = toMath(defaultViewDirection(world, 3), world);
      return dot(d, n) / (length(d) * length(n));
    };
    const right = facing({ handedness: 'right', up: 'y' });
    const left = facing({ handedness: 'left', up: 'y' });
    expect(Math.abs(left)).toBeGreaterThan(Math.sin((20 * Math.PI) / 180));
    expect(Math.sign(left)).toBe(Math.sign(right));
  });

  it('2D: always from +z', () => {
    expect(defaultViewDirection({ handedness: 'left', up: 'z' }, 2).toArray()).toEqual([0, 0, 1]);
  });
});

describe('freeRect', () => {
  it('a toolbar along the top and a help box along the bottom take bands off', () => {
    expect(freeRect(870, 754, [10, 10, 760, 36, 10, 616, 416, 128])).toEqual({ x: 0, y: 46, w: 870, h: 570 });
  });

  it('a small box in a corner, or a panel along the side, does not take a band off the top', () => {
    expect(freeRect(800, 600, [700, 10, 90, 40])).toEqual({ x: 0, y: 0, w: 800, h: 600 });
    expect(freeRect(800, 600, [600, 0, 200, 600])).toEqual({ x: 0, y: 0, w: 600, h: 600 });
  });

  it('never leaves less than half of a dimension, and ignores what lies outside the canvas', () => {
    expect(freeRect(400, 400, [0, 0, 400, 300])).toEqual({ x: 0, y: 0, w: 400, h: 400 });
    expect(freeRect(400, 400, [0, -100, 400, 50])).toEqual({ x: 0, y: 0, w: 400, h: 400 });
  });
});

describe('fitDistance', () => {
  const vfov = (42 * Math.PI) / 180;
  /** The sphere's angular half-size in the narrower direction of the free part, at the fitted distance. */
  function fits(width: number, height: number) {
    const free = { x: 0, y: 0, w: width, h: height };
    const d = fitDistance(2, vfov, width, height, free);
    const half = Math.asin(2 / d);
    // Half-extent in px of the sphere's silhouette on screen (perspective: tan of the angle).
    const pxPerTan = height / 2 / Math.tan(vfov / 2);
    return { d, radiusPx: Math.tan(half) * pxPerTan };
  }

  it('leaves room for labels on every side, landscape and portrait', () => {
    for (const [w, h] of [[870, 754], [390, 524], [640, 400]]) {
      const { radiusPx } = fits(w, h);
      expect(radiusPx).toBeLessThanOrEqual(Math.min(w, h) / 2 - LABEL_ROOM_PX + 1e-6);
    }
  });

  it('a portrait canvas frames from further away than a landscape one of the same height', () => {
    expect(fits(390, 524).d).toBeGreaterThan(fits(870, 524).d);
  });
});
