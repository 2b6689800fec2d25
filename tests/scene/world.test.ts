// The display mapping: right / left-handed, y / z up; 2D is always the identity.
import { describe, expect, it } from 'vitest';
import { Matrix4, Vector3 } from 'three';
import { displayMatrix, upAxisIndex } from '../../src/scene/world';
import { clipLine } from '../../src/scene/objects/segment';

const map = (m: Matrix4, v: [number, number, number]) => new Vector3(...v).applyMatrix4(m).toArray().map((x) => x + 0);

describe('displayMatrix', () => {
  it('is orthogonal with det +1 right-handed and −1 left-handed', () => {
    for (const up of ['y', 'z'] as const) {
      expect(displayMatrix({ handedness: 'right', up }, 3).determinant()).toBe(1);
      expect(displayMatrix({ handedness: 'left', up }, 3).determinant()).toBe(-1);
    }
  });

  it('shows the up axis as three.js +y', () => {
    expect(map(displayMatrix({ handedness: 'right', up: 'y' }, 3), [0, 1, 0])).toEqual([0, 1, 0]);
    expect(map(displayMatrix({ handedness: 'right', up: 'z' }, 3), [0, 0, 1])).toEqual([0, 1, 0]);
    expect(map(displayMatrix({ handedness: 'left', up: 'z' }, 3), [0, 0, 1])).toEqual([0, 1, 0]);
    expect(upAxisIndex({ handedness: 'right', up: 'z' }, 3)).toBe(2);
  });

  it('keeps x to the right and mirrors one axis for left-handed', () => {
    expect(map(displayMatrix({ handedness: 'left', up: 'y' }, 3), [1, 0, 0])).toEqual([1, 0, 0]);
    expect(map(displayMatrix({ handedness: 'left', up: 'y' }, 3), [0, 0, 1])).toEqual([0, 0, -1]);
  });

  it('is the identity for 2D demos', () => {
    expect(displayMatrix({ handedness: 'left', up: 'z' }, 2).equals(new Matrix4())).toBe(true);
  });
});

describe('clipLine', () => {
  it('clips a line to the view box, a ray only forward', () => {
    const o = new Vector3(0, 0, 0);
    const d = new Vector3(2, 0, 0);
    expect(clipLine(o, d, 10, false)).toEqual([-5, 5]);
    expect(clipLine(o, d, 10, true)).toEqual([0, 5]);
    expect(clipLine(new Vector3(20, 0, 0), d, 10, true)).toBeNull();
    expect(clipLine(new Vector3(0, 20, 0), d, 10, false)).toBeNull();
  });
});
