import { describe, expect, it } from 'vitest';
import { sameData } from '../../src/scene/same-data';

// The reconciler skips an object's update when its drawable holds the same data as at its last
// update; sameData decides that, so each way two drawables can differ must make it false.
describe('sameData (same-data.ts: when a scene object can skip its update)', () => {
  const arrow = { kind: 'arrow', key: 'a', from: [0, 0, 0], to: [1, 2, 3], color: 'input', label: 'a' };

  it('equal: a fresh copy of the same drawable', () => {
    expect(sameData(arrow, structuredClone(arrow))).toBe(true);
  });

  it('equal: NaN entries (a hidden drawable stays hidden)', () => {
    expect(sameData({ at: [NaN, 0] }, { at: [NaN, 0] })).toBe(true);
  });

  it('differs: one coordinate', () => {
    expect(sameData(arrow, { ...arrow, to: [1, 2, 3.0000000001] })).toBe(false);
  });

  it('differs: a label text', () => {
    expect(sameData(arrow, { ...arrow, label: 'b' })).toBe(false);
  });

  it('differs: a field added or left out (same number of keys, other names too)', () => {
    expect(sameData(arrow, { ...arrow, dashed: true })).toBe(false);
    const { label: _, ...noLabel } = arrow;
    expect(sameData(arrow, noLabel)).toBe(false);
    expect(sameData({ a: 1, b: undefined }, { a: 1, c: undefined })).toBe(false);
  });

  it('differs: tuple lengths, nested lists (polyhedron faces)', () => {
    expect(sameData({ at: [1, 2] }, { at: [1, 2, 0] })).toBe(false);
    expect(sameData({ faces: [[0, 1, 2], [2, 3, 0]] }, { faces: [[0, 1, 2], [2, 3, 1]] })).toBe(false);
  });

  it('differs: an array against an object with the same entries, 0 against −0', () => {
    expect(sameData([1, 2], { 0: 1, 1: 2 })).toBe(false);
    expect(sameData({ x: 0 }, { x: -0 })).toBe(false);
  });
});
