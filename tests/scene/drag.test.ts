// Where a dragged handle goes: the constraint planes and lines, snapping, tidying.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Ray, Vector3 } from 'three';
import { constrainedPoint, LIMIT, snapPoint, tidy, type DragFrame } from '../../src/scene/drag';

const frame3 = (viewDir = new Vector3(0, 0, -1), upAxis: 0 | 1 | 2 = 1): DragFrame => ({ dim: 3, upAxis, viewDir });
const ray = (o: [number, number, number], d: [number, number, number]) => new Ray(new Vector3(...o), new Vector3(...d).normalize());

describe('constrainedPoint', () => {
  it('view mode: the plane through the anchor facing the camera', () => {
    const p = constrainedPoint(ray([1, 2, 10], [0, 0, -1]), 'view', new Vector3(0, 0, 3), frame3(), new Vector3());
    expect(p?.toArray()).toEqual([1, 2, 3]);
  });

  it('ground mode keeps the height (math y, or math z when z is up)', () => {
    const r = ray([0, 5, 5], [1, -1, -1]);
    expect(constrainedPoint(r, 'ground', new Vector3(9, 2, 9), frame3(), new Vector3())!.y).toBeCloseTo(2, 12);
    const rz = ray([0, 5, 5], [1, -1, -1]);
    expect(constrainedPoint(rz, 'ground', new Vector3(9, 9, 1), frame3(new Vector3(0, 0, -1), 2), new Vector3())!.z).toBeCloseTo(1, 12);
  });

  it('axis modes: the closest point of the axis line through the anchor to the pointer ray', () => {
    const p = constrainedPoint(ray([3, 5, 10], [0, 0, -1]), 'x', new Vector3(1, 1, 1), frame3(), new Vector3());
    expect(p!.x).toBeCloseTo(3, 12);
    expect(p!.y).toBe(1);
    expect(p!.z).toBe(1);
  });

  it('returns null when the ray is parallel to the constraint or it lies behind the camera', () => {
    expect(constrainedPoint(ray([0, 0, 10], [1, 0, 0]), 'view', new Vector3(), frame3(), new Vector3())).toBeNull();
    expect(constrainedPoint(ray([0, 0, 10], [0, 0, -1]), 'z', new Vector3(), frame3(), new Vector3())).toBeNull();
    expect(constrainedPoint(ray([0, 0, 10], [0, 0, 1]), 'view', new Vector3(), frame3(), new Vector3())).toBeNull();
  });

  it('2D: always the plane z = 0, whatever the mode', () => {
    const f: DragFrame = { dim: 2, upAxis: 2, viewDir: new Vector3(0, 0, -1) };
    for (const mode of ['view', 'ground', 'z'] as const) {
      const p = constrainedPoint(ray([2, 3, 10], [0, 0, -1]), mode, new Vector3(0, 0, 0), f, new Vector3());
      expect(p?.toArray()).toEqual([2, 3, 0]);
    }
  });

  it('property: a 2D drag stays in z = 0 in every mode, from any pointer ray, snapped or not', () => {
    const f: DragFrame = { dim: 2, upAxis: 2, viewDir: new Vector3(0.3, -0.2, -1).normalize() };
    const coord = fc.double({ min: -50, max: 50, noNaN: true });
    fc.assert(
      fc.property(coord, coord, coord, coord, coord, fc.double({ min: 0.5, max: 60, noNaN: true }), fc.constantFrom('view', 'ground', 'x', 'y', 'z'), fc.constantFrom(0, 0.5, 1),
        (ax, ay, ox, oy, dx, oz, mode, step) => {
          const r = new Ray(new Vector3(ox, oy, oz), new Vector3(dx, 1 - Math.abs(dx) / 50, -oz).normalize());
          const p = constrainedPoint(r, mode, new Vector3(ax, ay, 0), f, new Vector3());
          if (p) expect(snapPoint(p, mode, step, f).z).toBe(0);
        }),
      { seed: 2, numRuns: 400 },
    );
  });

  it('clamps grazing drags to ±LIMIT', () => {
    const p = constrainedPoint(ray([0, 0, 1], [1, 0, -1e-5]), 'view', new Vector3(), frame3(), new Vector3());
    expect(p!.x).toBe(LIMIT);
  });
});

describe('snapPoint', () => {
  it('snaps the coordinates the mode moves, and only those', () => {
    const f = frame3();
    expect(snapPoint(new Vector3(1.26, 0.74, 0.3), 'view', 0.5, f).toArray()).toEqual([1.5, 0.5, 0.5]);
    expect(snapPoint(new Vector3(1.26, 0.74, 0.3), 'ground', 0.5, f).toArray()).toEqual([1.5, 0.74, 0.5]);
    expect(snapPoint(new Vector3(1.26, 0.74, 0.3), 'y', 0.5, f).toArray()).toEqual([1.26, 0.5, 0.3]);
    expect(snapPoint(new Vector3(1.26, 0.74, 0.3), 'view', 0, f).toArray()).toEqual([1.26, 0.74, 0.3]);
  });
});

describe('tidy', () => {
  it('rounds float noise away and turns −0 into 0', () => {
    expect(tidy(0.1 + 0.2)).toBe(0.3);
    expect(Object.is(tidy(-0), 0)).toBe(true);
    expect(Object.is(tidy(-1e-9), 0)).toBe(true);
  });
});
