import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { demos } from '../../src/demos/registry';
import type { DemoState, StateValue } from '../../src/demos/types';
import { hasLens, LENS_DEMOS, type LensReport } from '../../src/lens';
import { fartherState, lensReport } from '../../src/features/lens/lens-states';
import { seeded } from '../core/exact/support';
import { stateFor } from './support';

function wellFormed(rep: LensReport): void {
  expect(rep.methods.map((m) => m.method)).toEqual(['textbook', 'float32', 'stable']);
  expect(Object.keys(rep.readouts)).toEqual(expect.arrayContaining(['ulps textbook', 'ulps float32', 'ulps stable']));
  for (const m of rep.methods) {
    expect(typeof m.answer).toBe('string');
    expect(m.answer.length).toBeGreaterThan(0);
    if (m.value === null || rep.exact.value === null) expect(m.ulps).toBeNull();
    if (m.ulps !== null) {
      expect(Number.isInteger(m.ulps) || m.ulps === Infinity).toBe(true);
      expect(m.bitsLost).toBe(Math.log2(m.ulps + 1));
    }
    if (m.verdict) {
      expect(m.verdict.method).toBe(m.method);
      expect(m.verdict.message).toMatch(/exactly/);
    }
  }
  expect(rep.verdicts).toEqual(rep.methods.flatMap((m) => (m.verdict ? [m.verdict] : [])));
}

describe('every lens', () => {
  it('knows the five demos of the issue, and they exist', () => {
    expect([...LENS_DEMOS].sort()).toEqual(['line-line', 'point-in-polygon', 'ray-plane', 'ray-polygon', 'ray-sphere']);
    for (const id of LENS_DEMOS) expect(demos.some((d) => d.id === id)).toBe(true);
    expect(hasLens('ray-sphere')).toBe(true);
    expect(hasLens('dot-product')).toBe(false);
  });
  for (const id of LENS_DEMOS) {
    it(`${id}: defaults, preset and every farther step give a well-formed report`, () => {
      for (const base of [stateFor(id), stateFor(id, {}, true)]) {
        for (let k = 0; k <= 9; k++) wellFormed(lensReport(id, fartherState(id, base, k)));
      }
    });
  }
});

/** A random finite state for a demo: every point/vector/scalar input replaced, values up to ±1e15. */
function randomState(id: string): fc.Arbitrary<DemoState> {
  const demo = demos.find((d) => d.id === id)!;
  const num = fc.oneof(
    fc.double({ min: -1e15, max: 1e15, noNaN: true }),
    fc.integer({ min: -5, max: 5 }),
    fc.double({ min: -10, max: 10, noNaN: true }),
  );
  const parts: Record<string, fc.Arbitrary<StateValue>> = {};
  for (const input of demo.inputs) {
    if (input.kind === 'point' || input.kind === 'vector') parts[input.name] = fc.array(num, { minLength: input.default.length, maxLength: input.default.length });
    else if (input.kind === 'scalar') parts[input.name] = fc.double({ min: input.min, max: input.max, noNaN: true });
  }
  return fc.record(parts).map((over) => stateFor(id, over));
}

describe('no lens throws on a finite state (values up to ±1e15, degenerate ones included)', () => {
  for (const id of LENS_DEMOS) {
    it(id, () => {
      fc.assert(fc.property(randomState(id), (s) => wellFormed(lensReport(id, s))), { ...seeded(900), numRuns: 150 });
    });
  }
});
