// Each demo's text alternative (describe), for its default state and its preset: the sentences
// are written by hand from the notes' numbers — they are the spec. The generic properties (never
// throws, no noise) are in all-demos.test.ts.
import { describe, expect, it } from 'vitest';
import { findDemo } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { defaults, presetOf } from './arbitraries';

function describeState(demo: DemoDefinition<unknown>, state: DemoState): string {
  return demo.describe!(state, demo.compute(state));
}

const SENTENCES: Readonly<Record<string, { readonly default: string; readonly preset: string }>> = {
  handedness: {
    default: 'Your frame x′ = ⟨0.8, 0, −0.6⟩, y′ = ⟨0.36, 0.8, 0.48⟩, z′ = ⟨0.48, −0.6, 0.64⟩ is right-handed (det = 1), like the fixed frame x, y, z, so a turn can lay it onto the fixed one.',
    preset: 'Your frame x′ = ⟨1, 0, 0⟩, y′ = ⟨0, 1, 0⟩, z′ = ⟨0, 0, −1⟩ is mirrored and left-handed (det = −1), while the fixed frame x, y, z is right-handed: no turn can lay one onto the other, only a mirror.',
  },
  'points-vectors': {
    default: 'The point (2, 3) is shown with the vector v = ⟨2, 3⟩ of length √13 ≈ 3.606, drawn from the origin and from three other start points. The vector from P (1, −1) to Q (4, 3) is Q − P = ⟨3, 4⟩ of length 5; its unit vector is u = ⟨0.6, 0.8⟩.',
    preset: 'The point (2, 3) is shown with the vector v = ⟨2, 3⟩ of length √13 ≈ 3.606, drawn from the origin and from three other start points. The vector from P (1, −1) to Q (3, 2) is Q − P = ⟨2, 3⟩, the same vector as v, of length √13 ≈ 3.606; its unit vector is u = ⟨0.555, 0.832⟩.',
  },
  determinant: {
    default: 'In the plane, u = ⟨3, 1⟩ and v = ⟨1, 2⟩ span a parallelogram of area 5. det [u; v] = 5 is positive: v turns counter-clockwise from u.',
    preset: 'In the plane, u = ⟨4, 2⟩ and v = ⟨5, 3⟩ span a parallelogram of area 2. det [u; v] = 2 is positive: v turns counter-clockwise from u.',
  },
};

describe('describe(): the picture in words', () => {
  for (const [id, s] of Object.entries(SENTENCES)) {
    const demo = findDemo(id)!;
    it(`${id}: default`, () => expect(describeState(demo, defaults(demo))).toBe(s.default));
    it(`${id}: preset`, () => expect(describeState(demo, presetOf(demo))).toBe(s.preset));
  }
});
