// Validation of states from outside, and handle positions of point / vector inputs.
import { describe, expect, it } from 'vitest';
import type { DemoDefinition } from '../../../src/demos/types';
import { defaultState, handlePosition, validatePartial, valueForHandle } from '../../../src/shell/state/state';

const demo: DemoDefinition<null> = {
  id: 't', title: 't', part: 1, topics: [], explanation: '', dim: 3,
  inputs: [
    { kind: 'point', name: 'A', description: 'a', default: [1, 2, 3] },
    { kind: 'vector', name: 'v', description: 'v', default: [1, 0, 0], from: 'A' },
    { kind: 'vector', name: 'w', description: 'w', default: [0, 1, 0], from: [5, 5, 5] },
    { kind: 'vector', name: 'u', description: 'u', default: [0, 0, 1] },
    { kind: 'scalar', name: 'k', description: 'k', default: 1, min: 0, max: 2, step: 0.1 },
    { kind: 'choice', name: 'm', description: 'm', default: 'a', options: [{ value: 'a', label: 'A' }, { value: 'b', label: 'B' }] },
    { kind: 'toggle', name: 'on', description: 'on', default: false },
  ],
  compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}), describe: () => 'a test demo',
};

describe('validatePartial', () => {
  it('accepts right values, clamps scalars, refuses the rest with reasons', () => {
    const { values, rejected } = validatePartial(demo, {
      A: [0, 0, 0], v: [1, 2], w: [1, NaN, 2], u: 'x', k: 5, m: 'c', on: 'yes', extra: 1,
    });
    expect(values).toEqual({ A: [0, 0, 0], k: 2 });
    expect(rejected.map((r) => r.name)).toEqual(['v', 'w', 'u', 'm', 'on', 'extra']);
  });

  it('refuses anything that is not an object', () => {
    for (const bad of [null, 3, 'x', [1, 2]]) expect(validatePartial(demo, bad).rejected).toHaveLength(1);
  });
});

describe('handles', () => {
  const s = defaultState(demo);
  const byName = (n: string) => demo.inputs.find((i) => i.name === n)!;
  it('a point handle is the point, a vector handle its tip (from + vector)', () => {
    expect(handlePosition(demo, byName('A'), s)).toEqual([1, 2, 3]);
    expect(handlePosition(demo, byName('v'), s)).toEqual([2, 2, 3]);
    expect(handlePosition(demo, byName('w'), s)).toEqual([5, 6, 5]);
    expect(handlePosition(demo, byName('u'), s)).toEqual([0, 0, 1]);
    expect(handlePosition(demo, byName('k'), s)).toBeNull();
  });
  it('inverts: the value that puts the handle at a position', () => {
    expect(valueForHandle(demo, byName('v'), s, [4, 4, 4], (x) => x)).toEqual([3, 2, 1]);
    expect(valueForHandle(demo, byName('A'), s, [4, 4, 4], (x) => x)).toEqual([4, 4, 4]);
  });
});
