// Goal evaluation: equals with tol / relTol / the default tolerance, min / max,
// "of" (length, x, y, z), tuples component by component, exists, and readouts that do not exist
// (null, absent, not finite) — each verdict with its message in the goal's own words.
import { describe, expect, it } from 'vitest';
import type { TaskGoal } from '../../src/demos/task-spec';
import { DEFAULT_TOL, evaluateGoal, evaluateGoals, goalLabel, goalWants } from '../../src/tasks';

const readouts = {
  'Δ': 1.3,
  zero: 6.123233995736766e-17,
  P: [1, 2, 2],
  'A + kB': [3, 4, 0],
  t: null,
  u: [0.6, 0.8],
  bad: Number.NaN,
  badTuple: [1, Number.POSITIVE_INFINITY],
};

const check = (goal: TaskGoal) => evaluateGoal(goal, readouts);

describe('equals on a number', () => {
  it('holds within tol, either side, boundary included', () => {
    expect(check({ readout: 'Δ', equals: 1, tol: 0.3 }).passed).toBe(true);
    expect(check({ readout: 'Δ', equals: 1.6, tol: 0.3 }).passed).toBe(true);
    expect(check({ readout: 'Δ', equals: 1, tol: 0.29 }).passed).toBe(false);
    expect(check({ readout: 'Δ', equals: 1.6, tol: 0.29 }).passed).toBe(false);
  });
  it('relTol is a fraction of |equals|; with tol, the larger of the two counts', () => {
    expect(check({ readout: 'Δ', equals: 1.25, relTol: 0.05 }).passed).toBe(true); // 0.0625 ≥ 0.05
    expect(check({ readout: 'Δ', equals: 1.25, relTol: 0.03 }).passed).toBe(false); // 0.0375 < 0.05
    expect(check({ readout: 'Δ', equals: 1.25, relTol: 0.03, tol: 0.05 }).passed).toBe(true);
    expect(check({ readout: 'Δ', equals: -1.25, relTol: 0.03 }).passed).toBe(false);
  });
  it('without tol or relTol: the panel precision, so rounding noise passes and a visible difference does not', () => {
    expect(check({ readout: 'zero', equals: 0 }).passed).toBe(true);
    expect(check({ readout: 'Δ', equals: 1.3 + DEFAULT_TOL / 2 }).passed).toBe(true);
    expect(check({ readout: 'Δ', equals: 1.301 }).passed).toBe(false);
  });
  it('the message names the value and says too high / too low, in the goal\u2019s words when it has them', () => {
    const high = check({ readout: 'Δ', equals: 0, tol: 0.05, feedback: { high: 'the ray still cuts the sphere twice', low: 'it misses' } });
    expect(high).toEqual({ readout: 'Δ', passed: false, value: 1.3, message: 'Δ = 1.3: the ray still cuts the sphere twice' });
    expect(check({ readout: 'Δ', equals: 2, tol: 0.05, feedback: { high: 'x', low: 'it misses' } }).message).toBe('Δ = 1.3: it misses');
    expect(check({ readout: 'Δ', equals: 2, tol: 0.05, feedback: { off: 'not there' } }).message).toBe('Δ = 1.3: not there');
    expect(check({ readout: 'Δ', equals: 0, tol: 0.05 }).message).toBe('Δ = 1.3: too high; the goal is 0 ± 0.05');
    expect(check({ readout: 'Δ', equals: 2, tol: 0.05 }).message).toBe('Δ = 1.3: too low; the goal is 2 ± 0.05');
    expect(check({ readout: 'Δ', equals: -2, tol: 0.05 }).message).toBe('Δ = 1.3: too high; the goal is −2 ± 0.05');
  });
  it('a passing goal says so, in its ok words when it has them', () => {
    expect(check({ readout: 'Δ', equals: 1.3, tol: 0.1 }).message).toBe('Δ = 1.3, as asked (1.3 ± 0.1)');
    expect(check({ readout: 'Δ', equals: 1.3, tol: 0.1, feedback: { ok: 'two hits' } }).message).toBe('Δ = 1.3: two hits');
  });
});

describe('min / max', () => {
  it('bounds are inclusive; either or both may be given', () => {
    expect(check({ readout: 'Δ', min: 1.3 }).passed).toBe(true);
    expect(check({ readout: 'Δ', max: 1.3 }).passed).toBe(true);
    expect(check({ readout: 'Δ', min: 1.31 }).passed).toBe(false);
    expect(check({ readout: 'Δ', max: 1.29 }).passed).toBe(false);
    expect(check({ readout: 'Δ', min: 1, max: 2 }).passed).toBe(true);
    expect(check({ readout: 'Δ', min: 1.5, max: 2 }).passed).toBe(false);
  });
  it('messages', () => {
    expect(check({ readout: 'Δ', max: -1 }).message).toBe('Δ = 1.3: too high; the goal is at most −1');
    expect(check({ readout: 'Δ', min: 2, max: 3 }).message).toBe('Δ = 1.3: too low; the goal is between 2 and 3');
    expect(check({ readout: 'Δ', max: -1, feedback: { high: 'the line still meets the sphere' } }).message).toBe('Δ = 1.3: the line still meets the sphere');
  });
});

describe('tuples', () => {
  it('equals compares component by component, each within the tolerance', () => {
    expect(check({ readout: 'P', equals: [1.04, 1.96, 2], tol: 0.05 }).passed).toBe(true);
    expect(check({ readout: 'P', equals: [1, 2, 2.06], tol: 0.05 }).passed).toBe(false);
    // relTol is relative to the largest |component| of the target: 0.02 · 2 = 0.04.
    expect(check({ readout: 'P', equals: [1.03, 2, 2], relTol: 0.02 }).passed).toBe(true);
    expect(check({ readout: 'P', equals: [1.05, 2, 2], relTol: 0.02 }).passed).toBe(false);
  });
  it('the default message names the worst coordinate', () => {
    expect(check({ readout: 'P', equals: [1, 2.5, 2], tol: 0.05 }).message).toBe('P = ⟨1, 2, 2⟩: not yet ⟨1, 2.5, 2⟩ ± 0.05 (y is off by 0.5)');
    expect(check({ readout: 'P', equals: [1, 2.5, 2], tol: 0.05, feedback: { off: 'P is elsewhere' } }).message).toBe('P = ⟨1, 2, 2⟩: P is elsewhere');
  });
  it('a tuple of another length, or a number for a tuple goal, fails with a message', () => {
    const r = check({ readout: 'u', equals: [0.6, 0.8, 0], tol: 0.05 });
    expect(r.passed).toBe(false);
    expect(r.message).toMatch(/2 entries, but the goal compares 3 entries/);
    expect(check({ readout: 'Δ', equals: [1.3], tol: 0.05 }).message).toMatch(/a number, but the goal compares 1 entries/);
    expect(check({ readout: 'P', equals: 3, tol: 0.05 }).message).toMatch(/a tuple, but the goal compares a number/);
    expect(check({ readout: 'P', min: 0 }).passed).toBe(false);
  });
  it('of: "length" compares |v|; of: "x" / "y" / "z" one coordinate', () => {
    const len = check({ readout: 'P', of: 'length', equals: 3, tol: 0.001 });
    expect(len).toMatchObject({ passed: true, value: 3 });
    expect(len.message).toBe('|P| = 3, as asked (3 ± 0.001)');
    expect(check({ readout: 'A + kB', of: 'length', min: 5 }).passed).toBe(true);
    expect(check({ readout: 'A + kB', of: 'length', max: 4.9 }).message).toBe('|A + kB| = 5: too high; the goal is at most 4.9');
    expect(check({ readout: 'P', of: 'y', equals: 2 })).toMatchObject({ passed: true, value: 2 });
    expect(check({ readout: 'A + kB', of: 'x', max: 2 }).message).toBe('(A + kB).x = 3: too high; the goal is at most 2');
    expect(check({ readout: 'P', of: 'z', min: 2.5 }).passed).toBe(false);
  });
  it('of on a tuple without that coordinate, or on a number, fails with a message', () => {
    expect(check({ readout: 'u', of: 'z', equals: 0 })).toMatchObject({ passed: false, value: null, message: 'u.z: u has no z (it has 2 entries)' });
    expect(check({ readout: 'Δ', of: 'length', equals: 1.3 }).message).toBe('|Δ|: Δ is a number, not a tuple with a length');
  });
});

describe('readouts that do not exist', () => {
  it('null: not passed, with a clear message (the goal\u2019s missing words when it has them)', () => {
    expect(check({ readout: 't', min: 0 })).toEqual({ readout: 't', passed: false, value: null, message: 't does not exist in this state: the goal is at least 0' });
    expect(check({ readout: 't', min: 0, feedback: { missing: 'the ray misses' } }).message).toBe('t does not exist in this state: the ray misses');
    expect(check({ readout: 't', equals: [1, 2], tol: 1 }).passed).toBe(false);
  });
  it('absent from the readouts, NaN or ±Infinity count as not existing', () => {
    expect(check({ readout: 'no such', equals: 0 }).passed).toBe(false);
    expect(check({ readout: 'bad', max: 100 })).toMatchObject({ passed: false, value: null });
    expect(check({ readout: 'badTuple', of: 'length', max: 100 })).toMatchObject({ passed: false, value: null });
    // Not the prototype's either.
    expect(check({ readout: 'constructor', exists: true }).passed).toBe(false);
  });
  it('exists: true / false', () => {
    expect(check({ readout: 't', exists: false })).toMatchObject({ passed: true, value: null, message: 't does not exist in this state, as asked (not to exist)' });
    expect(check({ readout: 't', exists: true, feedback: { missing: 'no hit' } })).toMatchObject({ passed: false, message: 't does not exist in this state: no hit' });
    expect(check({ readout: 'Δ', exists: true }).passed).toBe(true);
    expect(check({ readout: 'P', exists: false, feedback: { off: 'the ray still hits' } })).toMatchObject({ passed: false, value: [1, 2, 2], message: 'P = ⟨1, 2, 2⟩: the ray still hits' });
  });
});

describe('evaluateGoals', () => {
  it('passes only when every goal holds, one verdict per goal in order', () => {
    const both = evaluateGoals({ goals: [{ readout: 'Δ', min: 1 }, { readout: 'P', of: 'length', equals: 3 }] }, readouts);
    expect(both.passed).toBe(true);
    const one = evaluateGoals({ goals: [{ readout: 'Δ', min: 1 }, { readout: 't', exists: true }] }, readouts);
    expect(one.passed).toBe(false);
    expect(one.goals.map((g) => g.passed)).toEqual([true, false]);
  });
});

describe('labels and wants', () => {
  it('say what is compared and what the goal wants', () => {
    expect(goalLabel({ readout: 'v', of: 'length', min: 1 })).toBe('|v|');
    expect(goalLabel({ readout: 'unit Vz', of: 'z', min: 1 })).toBe('(unit Vz).z');
    expect(goalWants({ readout: 'x', equals: 5 })).toBe('5');
    expect(goalWants({ readout: 'x', equals: [1, -2], tol: 0.1 })).toBe('⟨1, −2⟩ ± 0.1');
    expect(goalWants({ readout: 'x', exists: true })).toBe('to exist');
  });
});
