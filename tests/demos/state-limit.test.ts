// The value limit of a state (src/demos/state.ts): ±1e6, or ±1e15 while a toggle with a
// valueLimit (the precision lens) is on; a toggle cannot narrow the limit under a far value.
import { describe, expect, it } from 'vitest';
import { defaultState, LENS_VALUE_LIMIT, namesBeyond, validatePartial, validateValue, VALUE_LIMIT, valueLimit } from '../../src/demos/state';
import raySphere from '../../src/demos/ray-sphere';

describe('valueLimit', () => {
  it('±1e6, or ±1e15 while lens is on', () => {
    expect(valueLimit(raySphere, defaultState(raySphere))).toBe(VALUE_LIMIT);
    expect(valueLimit(raySphere, { ...defaultState(raySphere), lens: true })).toBe(LENS_VALUE_LIMIT);
    expect(valueLimit(raySphere, { lens: 'yes' })).toBe(VALUE_LIMIT);
  });
  it('namesBeyond lists the inputs with a number beyond the limit', () => {
    expect(namesBeyond(raySphere, { ...defaultState(raySphere), C: [1e7, 0, 0], r: 5 }, 1e6)).toEqual(['C']);
    expect(namesBeyond(raySphere, defaultState(raySphere), 1e6)).toEqual([]);
  });
});

describe('validatePartial with the lens', () => {
  const far = { C: [1e12, -3, 1e15] };
  it('far values need lens: true, in the partial or in the current state', () => {
    expect(validatePartial(raySphere, far).rejected).toEqual([{ name: 'C', reason: 'too large (beyond ±1000000)' }]);
    expect(validatePartial(raySphere, { ...far, lens: true }).values).toEqual({ ...far, lens: true });
    expect(validatePartial(raySphere, far, { ...defaultState(raySphere), lens: true }).values).toEqual(far);
    expect(validatePartial(raySphere, far, defaultState(raySphere)).values).toEqual({});
  });
  it('beyond ±1e15 is refused even with the lens on; scalars are still clamped to their range', () => {
    const r = validatePartial(raySphere, { C: [2e15, 0, 0], r: 1e9, lens: true });
    expect(r.rejected).toEqual([{ name: 'C', reason: 'too large (beyond ±1000000000000000)' }]);
    expect(r.values).toEqual({ r: 6, lens: true });
  });
  it('turning the lens off while the state keeps a far value is refused; with the value brought near in the same partial it is not', () => {
    const current = { ...defaultState(raySphere), lens: true, C: [1e7, 0, 0] };
    const off = validatePartial(raySphere, { lens: false }, current);
    expect(off.values).toEqual({});
    expect(off.rejected).toEqual([{ name: 'lens', reason: 'stays on while C is beyond ±1000000: bring it nearer first' }]);
    expect(validatePartial(raySphere, { lens: false, C: [1, 0, 0] }, current).values).toEqual({ lens: false, C: [1, 0, 0] });
    // Without a current state (a link), nothing to keep: lens: false just holds the old limit.
    expect(validatePartial(raySphere, { lens: false }).values).toEqual({ lens: false });
  });
  it('validateValue takes the limit as an argument (±1e6 by default)', () => {
    const C = raySphere.inputs.find((i) => i.name === 'C')!;
    expect(validateValue(raySphere, C, [1e7, 0, 0]).ok).toBe(false);
    expect(validateValue(raySphere, C, [1e7, 0, 0], 1e15)).toEqual({ ok: true, value: [1e7, 0, 0] });
  });
});
