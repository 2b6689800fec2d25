// Framing (src/scene/camera/framing.ts): the default camera direction of a left-handed world is the
// mirror of the right-handed one (the same side of the figure faces the viewer), the part of the
// canvas left free by occluders along its edges, and the camera that frames points and spheres
// tightly with room for labels at any aspect.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix4, PerspectiveCamera, Vector3 } from 'three';
import { cross, dot, length, type Vec3 } from '../../../src/core';
import { defaultViewDirection, fitDistance, fitPoints, freeRect, LABEL_ROOM_PX, LABEL_ROOM_SHARE } from '../../../src/scene/camera/framing';
import { displayMatrix, type WorldOptions } from '../../../src/scene/world';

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

  it('a toolbar of separate button groups along the top takes a band off as deep as the deepest', () => {
    // The lab's toolbar over an 870 px canvas: five groups, none 40 % of the width alone.
    const groups = [10, 10, 83, 36, 101, 10, 250, 36, 361, 10, 115, 36, 485, 10, 76, 36, 569, 10, 203, 38];
    expect(freeRect(870, 754, groups)).toEqual({ x: 0, y: 48, w: 870, h: 706 });
    // Two small boxes in the top corners do not cover 40 % of the edge together.
    expect(freeRect(870, 754, [10, 10, 83, 36, 780, 10, 80, 36])).toEqual({ x: 0, y: 0, w: 870, h: 754 });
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

describe('fitPoints', () => {
  const vfov = (42 * Math.PI) / 180;
  const room = (size: number) => Math.max(LABEL_ROOM_PX, LABEL_ROOM_SHARE * size);

  /** The spheres' screen extents (CSS px) for the fitted camera: min x, max x, min y, max y of their silhouettes. */
  function extents(spheres: number[], dir: Vector3, width: number, height: number, free: { x: number; y: number; w: number; h: number }, least = 0) {
    const fit = fitPoints(spheres, dir, vfov, width, height, free, least);
    const cam = new PerspectiveCamera(42, width / height, 0.001, 1e6);
    cam.position.copy(fit.position);
    cam.lookAt(fit.target);
    cam.updateMatrixWorld();
    const pxPerTan = height / 2 / Math.tan(vfov / 2);
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    /** The slopes (x / depth) of the two planes through the camera's y axis tangent to a circle at (c, depth) of radius r. */
    const tangents = (c: number, depth: number, r: number): [number, number] => {
      const root = r * Math.sqrt(Math.max(0, c * c + depth * depth - r * r));
      const den = depth * depth - r * r;
      return [(c * depth - root) / den, (c * depth + root) / den];
    };
    for (let i = 0; i < spheres.length; i += 4) {
      const p = new Vector3(spheres[i], spheres[i + 1], spheres[i + 2]).applyMatrix4(cam.matrixWorldInverse);
      const depth = -p.z;
      const r = spheres[i + 3];
      expect(depth).toBeGreaterThan(r);
      const [xa, xb] = tangents(p.x, depth, r);
      const [ya, yb] = tangents(p.y, depth, r);
      x0 = Math.min(x0, width / 2 + xa * pxPerTan); x1 = Math.max(x1, width / 2 + xb * pxPerTan);
      y0 = Math.min(y0, height / 2 - yb * pxPerTan); y1 = Math.max(y1, height / 2 - ya * pxPerTan);
    }
    return { x0, x1, y0, y1, fit };
  }

  it('property: every point ends up inside the free part less the label room, and the content spans it across or down (or the camera stands right at the nearest point)', () => {
    const coord = fc.integer({ min: -40, max: 40 }).map((n) => n / 2);
    const sphere = fc.tuple(coord, coord, coord, fc.constantFrom(0, 0, 0.5, 2));
    const direction = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.05, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }));
    const canvas = fc.constantFrom([870, 754, 0, 46, 870, 570], [390, 523, 0, 0, 390, 523], [640, 400, 0, 0, 640, 400], [1200, 500, 300, 0, 900, 500]);
    fc.assert(
      fc.property(fc.array(sphere, { minLength: 2, maxLength: 12 }), direction, canvas, (list, d, [W, H, fx, fy, fw, fh]) => {
        const spheres = list.flat();
        const dir = new Vector3(...d).normalize();
        const free = { x: fx, y: fy, w: fw, h: fh };
        const { x0, x1, y0, y1, fit } = extents(spheres, dir, W, H, free);
        const tol = 0.5;
        const inner = { x0: fx + room(W), x1: fx + fw - room(W), y0: fy + room(H), y1: fy + fh - room(H) };
        expect(x0).toBeGreaterThanOrEqual(inner.x0 - tol);
        expect(x1).toBeLessThanOrEqual(inner.x1 + tol);
        expect(y0).toBeGreaterThanOrEqual(inner.y0 - tol);
        expect(y1).toBeLessThanOrEqual(inner.y1 + tol);
        // Tight: of points alone, the extremes touch both sides across or both sides down.
        if (list.every((s) => s[3] === 0)) {
          const across = Math.abs(x0 - inner.x0) < 1 && Math.abs(x1 - inner.x1) < 1;
          const down = Math.abs(y0 - inner.y0) < 1 && Math.abs(y1 - inner.y1) < 1;
          // Unless the camera stands just in front of the nearest point (content along the view).
          const nearest = fit.position.dot(dir) - Math.max(...list.map((s) => new Vector3(s[0], s[1], s[2]).dot(dir)));
          expect(across || down || nearest < 2e-3).toBe(true);
        }
      }),
      { seed: 5, numRuns: 300 },
    );
  });

  it('a lone sphere fills the shorter free side less the label room, landscape and portrait', () => {
    for (const [w, h] of [[870, 754], [390, 524], [640, 400]]) {
      const { x0, x1, y0, y1 } = extents([1, 2, 3, 2], new Vector3(0.58, 0.45, 0.68).normalize(), w, h, { x: 0, y: 0, w, h });
      const short = Math.min(w - 2 * room(w), h - 2 * room(h));
      expect(Math.max(x1 - x0, y1 - y0)).toBeGreaterThan(short - 2);
      expect(Math.max(x1 - x0, y1 - y0)).toBeLessThan(short + 8);
    }
  });

  it('a portrait canvas frames from further away than a landscape one of the same height', () => {
    const dir = new Vector3(0, 0, 1);
    const pts = [-3, 0, 0, 0, 3, 0, 0, 0, 0, 1, 0, 0];
    expect(fitPoints(pts, dir, vfov, 390, 524, { x: 0, y: 0, w: 390, h: 524 }).distance)
      .toBeGreaterThan(fitPoints(pts, dir, vfov, 870, 524, { x: 0, y: 0, w: 870, h: 524 }).distance);
  });

  it('with a least distance: the camera stands back to it, the content still (nearly) centred in the free part', () => {
    const dir = new Vector3(0.58, 0.45, 0.68).normalize();
    const pts = [0, 0, 0, 0, 3, 1, 0, 0, 1, 2, 2, 0];
    const free = { x: 0, y: 46, w: 870, h: 570 };
    const tight = fitPoints(pts, dir, vfov, 870, 754, free);
    const back = extents(pts, dir, 870, 754, free, 2 * tight.distance);
    expect(back.fit.distance).toBeCloseTo(2 * tight.distance, 9);
    // Centred in the camera's offsets: in pixels, within a few per cent (points at different depths).
    expect(Math.abs((back.x0 + back.x1) / 2 - (free.x + free.w / 2))).toBeLessThan(0.03 * free.w);
    expect(Math.abs((back.y0 + back.y1) / 2 - (free.y + free.h / 2))).toBeLessThan(0.03 * free.h);
  });

  it('the orbit target lies on the viewing axis, at the depth of the content\'s middle', () => {
    const dir = new Vector3(1, 1, 1).normalize();
    const { fit } = extents([0, 0, 0, 0, 4, 0, 0, 0, 0, 4, 0, 0], dir, 800, 600, { x: 0, y: 0, w: 800, h: 600 });
    const axis = fit.position.clone().sub(fit.target).normalize();
    expect(axis.distanceTo(dir)).toBeLessThan(1e-9);
    expect(fit.position.distanceTo(fit.target)).toBeCloseTo(fit.distance, 9);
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
