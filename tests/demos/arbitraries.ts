// Shared by the generic demo tests (not a test file itself): the states a user can drag, type or
// pick into, for any demo's declared inputs, and the default / preset states.
import fc from 'fast-check';
import type { DemoDefinition, DemoState, InputSpec, StateValue } from '../../src/demos/types';

/** The demo's default state. */
export function defaults(demo: DemoDefinition<unknown>): Record<string, StateValue> {
  return Object.fromEntries(demo.inputs.map((i) => [i.name, i.default]));
}

/** The demo's preset merged over its defaults (the defaults when it has none). */
export function presetOf(demo: DemoDefinition<unknown>): Record<string, StateValue> {
  return { ...defaults(demo), ...(demo.preset?.state ?? {}) } as Record<string, StateValue>;
}

/** Coordinates a drag can produce: small integers (hits degenerate cases often) and reals. */
const coord = fc.oneof(fc.integer({ min: -4, max: 4 }), fc.double({ min: -8, max: 8, noNaN: true }));

function arbitraryValue(input: InputSpec, dim: number): fc.Arbitrary<StateValue> {
  switch (input.kind) {
    case 'point':
    case 'vector':
      return fc.oneof(
        { weight: 6, arbitrary: fc.array(coord, { minLength: dim, maxLength: dim }) },
        { weight: 1, arbitrary: fc.constant(new Array(dim).fill(0)) },
        { weight: 1, arbitrary: fc.constant(input.default as number[]) },
      );
    case 'scalar':
      return fc.oneof(fc.double({ min: input.min, max: input.max, noNaN: true }), fc.constant(input.min), fc.constant(0));
    case 'choice':
      return fc.constantFrom(...input.options.map((o) => o.value));
    case 'toggle':
      return fc.boolean();
  }
}

/** Any state of the demo a drag, a typed value or a dropdown can reach (zero vectors and coincident points too). */
export function arbitraryState(demo: DemoDefinition<unknown>): fc.Arbitrary<DemoState> {
  return fc.record(Object.fromEntries(demo.inputs.map((i) => [i.name, arbitraryValue(i, demo.dim)])));
}

/** `count` states of `arbitraryState(demo)`, the same ones on every run (seeded). */
export function sampleStates(demo: DemoDefinition<unknown>, count: number, seed = 2024): DemoState[] {
  return fc.sample(arbitraryState(demo), { numRuns: count, seed });
}
