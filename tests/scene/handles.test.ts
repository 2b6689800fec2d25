// The drag label of a handle (src/scene/handles.ts): a vector's tip shows the vector, a point its position.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { dragText } from '../../src/scene/handles';

describe('dragText', () => {
  it('a vector drawn from a point shows its value, not where its tip is', () => {
    expect(dragText({ name: 'v', position: new Vector3(3, 1, 2), vector: [2, -1, 0.5] }, 3)).toBe('v = ⟨2, −1, 0.5⟩');
  });

  it('a 2D vector shows two components', () => {
    expect(dragText({ name: 'u', position: new Vector3(1, 2, 0), vector: [1, 2] }, 2)).toBe('u = ⟨1, 2⟩');
  });

  it('a point shows its position by the lab\'s display rule (3 decimals), with a real minus sign and no −0', () => {
    expect(dragText({ name: 'P0', position: new Vector3(-1.2564, -0.001, 3) }, 3)).toBe('P0 (−1.256, −0.001, 3)');
    expect(dragText({ name: 'P0', position: new Vector3(-1.2564, -0.0001, -0) }, 3)).toBe('P0 (−1.256, −1e−4, 0)');
    expect(dragText({ name: 'p', position: new Vector3(0.5, -2, 0) }, 2)).toBe('p (0.5, −2)');
  });
});
