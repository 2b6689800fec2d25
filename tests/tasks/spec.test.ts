// parseTaskSpec: every class of bad spec is refused with a message that names the
// place, before the demo runs; a good spec comes back as a clean, frozen copy. Never throws.
import { describe, expect, it } from 'vitest';
import raySphere from '../../src/demos/ray-sphere';
import pointsVectors from '../../src/demos/points-vectors';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { MAX_GOALS, MAX_HINTS, parseTaskSpec } from '../../src/tasks';

const good = {
  id: 'graze', prompt: 'Drag v until the ray just grazes the sphere.',
  goals: [{ readout: 'Δ', equals: 0, tol: 0.5, feedback: { high: 'the ray still cuts the sphere twice' } }, { readout: 't', min: 0 }],
  lock: ['P0', 'C', 'r'], hints: ['Δ < 0 is a miss, Δ > 0 two hits.'], solution: { v: [0, -2, 0] }, attempts: 3,
};

/** ray-sphere with a compute that records the states it is given. */
function spied(): { demo: DemoDefinition<any>; states: DemoState[] } {
  const states: DemoState[] = [];
  const demo: DemoDefinition<any> = { ...raySphere, compute: (s: DemoState) => (states.push(s), raySphere.compute(s)) };
  return { demo, states };
}

/** The errors for `spec` (a function of `good`), asserting that the demo never ran. */
function errorsOf(spec: unknown): readonly string[] {
  const { demo, states } = spied();
  const r = parseTaskSpec(spec, demo);
  expect(r.kind).toBe('invalid');
  expect(states, 'the demo ran on a structurally bad spec').toEqual([]);
  return r.kind === 'invalid' ? r.errors : [];
}

const withGoal = (goal: unknown) => ({ ...good, goals: [goal], solution: undefined });

describe('a good spec', () => {
  it('comes back as a deeply frozen copy, equal to the input', () => {
    const r = parseTaskSpec(good, raySphere);
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    expect(r.spec).toEqual(good);
    expect(r.spec).not.toBe(good);
    expect(Object.isFrozen(r.spec) && Object.isFrozen(r.spec.goals[0]) && Object.isFrozen(r.spec.solution?.v)).toBe(true);
  });
  it('accepts the demo by id, a start state, and the minimal form', () => {
    expect(parseTaskSpec({ id: 'a', prompt: 'p', goals: [{ readout: 't', exists: true }] }, 'ray-sphere').kind).toBe('ok');
    const r = parseTaskSpec({ ...good, start: { P0: [-3, 3, 0], r: 4 } }, 'ray-sphere');
    expect(r.kind === 'invalid' ? r.errors : []).toEqual([]);
  });
  it('names readouts that exist only in some states (a choice option), found through the demo\u2019s sample states', () => {
    // R exists only with the geometric method (an option of "method").
    expect(parseTaskSpec({ id: 'a', prompt: 'p', goals: [{ readout: 'R', of: 'length', min: 0 }] }, raySphere).kind).toBe('ok');
  });
});

describe('refused before anything runs', () => {
  it('not an object, or an unknown demo', () => {
    expect(errorsOf(null)).toEqual(['expected an object, got null']);
    expect(errorsOf('graze')).toEqual(['expected an object, got the text “graze”']);
    expect(errorsOf([good])).toEqual(['expected an object, got a list']);
    expect(parseTaskSpec(good, 'no-such-demo')).toEqual({ kind: 'invalid', errors: ['“no-such-demo” is not a demo of the lab'] });
  });
  it('missing or wrong-typed fields', () => {
    expect(errorsOf({ prompt: 'p', goals: good.goals })).toContain('id: expected text, got nothing');
    expect(errorsOf({ ...good, id: 7 })).toContain('id: expected text, got 7');
    expect(errorsOf({ ...good, id: 'has space' })[0]).toMatch(/^id: “has space”: use letters, digits/);
    expect(errorsOf({ ...good, prompt: '  ' })).toContain('prompt: is empty');
    expect(errorsOf({ ...good, goals: undefined })).toContain('goals: missing: a task needs at least one goal');
    expect(errorsOf({ ...good, goals: [] })).toContain('goals: expected at least 1 entry');
    expect(errorsOf({ ...good, goals: {} })).toContain('goals: expected a list, got an object');
    expect(errorsOf({ ...good, lock: 'P0' })).toContain('lock: expected a list, got the text “P0”');
    expect(errorsOf({ ...good, attempts: 2.5 })).toContain('attempts: expected a whole number, got 2.5');
    expect(errorsOf({ ...good, attempts: 0 })).toContain('attempts: 0 is out of range (expected 1 to 100)');
    expect(errorsOf({ ...good, hints: [3] })).toContain('hints[0]: expected text, got 3');
    expect(errorsOf(withGoal({ readout: 'Δ', equals: '0' }))).toContain('goals[0].equals: expected a number, got the text “0”');
    expect(errorsOf(withGoal({ readout: 'Δ', exists: 'yes' }))).toContain('goals[0].exists: expected true or false, got the text “yes”');
    expect(errorsOf(withGoal({ readout: 'Δ', min: 0, feedback: 'words' }))).toContain('goals[0].feedback: expected an object, got the text “words”');
    expect(errorsOf(withGoal({ readout: 'P', of: 'w', min: 0 }))).toContain('goals[0].of: expected "length", "x", "y" or "z", got the text “w”');
  });
  it('goals that say nothing, or too much', () => {
    expect(errorsOf(withGoal({ readout: 'Δ' }))[0]).toMatch(/^goals\[0\]: say what the readout must do/);
    expect(errorsOf(withGoal({ readout: 'Δ', equals: 0, max: 1 }))).toContain('goals[0]: use one of "equals", "min" / "max" and "exists", not equals and min / max');
    expect(errorsOf(withGoal({ readout: 'Δ', min: 0, tol: 1 }))).toContain('goals[0].tol: goes with "equals" only');
    expect(errorsOf(withGoal({ readout: 't', exists: false, of: 'length' }))).toContain('goals[0].of: does not go with "exists"');
    expect(errorsOf(withGoal({ readout: 'Δ', min: 2, max: 1 }))).toContain('goals[0]: min 2 is above max 1');
    expect(errorsOf(withGoal({ readout: 'P', equals: [1, 2, 3], of: 'x' }))[0]).toMatch(/a tuple does not go with "of"/);
    expect(errorsOf(withGoal({ readout: 'Δ', equals: 0, tol: -1 }))).toContain('goals[0].tol: -1 is out of range (expected 0 to ∞)');
    expect(errorsOf(withGoal({ readout: 'Δ', equals: 0, relTol: 2 }))).toContain('goals[0].relTol: 2 is out of range (expected 0 to 1)');
  });
  it('NaN, ±Infinity and huge numbers (beyond 1e15)', () => {
    expect(errorsOf(withGoal({ readout: 'Δ', equals: Number.NaN }))).toContain('goals[0].equals: NaN is not allowed (expected a finite number)');
    expect(errorsOf(withGoal({ readout: 'Δ', max: Number.POSITIVE_INFINITY }))).toContain('goals[0].max: Infinity is not allowed (expected a finite number)');
    expect(errorsOf(withGoal({ readout: 'Δ', min: -1e16 }))).toContain('goals[0].min: -10000000000000000 is too large (at most ±1000000000000000)');
    expect(errorsOf(withGoal({ readout: 'P', equals: [0, 1e300, 0] }))).toContain('goals[0].equals[1]: 1e+300 is too large (at most ±1000000000000000)');
    expect(errorsOf(JSON.parse('{"id":"a","prompt":"p","goals":[{"readout":"Δ","equals":1e999}]}'))).toContain('goals[0].equals: Infinity is not allowed (expected a finite number)');
  });
  it('unknown keys, at every level', () => {
    expect(errorsOf({ ...good, script: 'alert(1)' })[0]).toMatch(/^unknown key “script” \(expected id, prompt, goals/);
    expect(errorsOf(withGoal({ readout: 'Δ', min: 0, onCheck: 'x' }))[0]).toMatch(/^goals\[0\]: unknown key “onCheck”/);
    expect(errorsOf(withGoal({ readout: 'Δ', min: 0, feedback: { loud: 'x' } }))[0]).toMatch(/^goals\[0\]\.feedback: unknown key “loud” \(expected low, high, off, missing, ok\)/);
  });
  it('prototype keys (__proto__, constructor, prototype), also from JSON text', () => {
    const text = '{"id":"a","prompt":"p","goals":[{"readout":"Δ","min":0}],"__proto__":{"polluted":true}}';
    const parsed = JSON.parse(text);
    expect(Object.keys(parsed)).toContain('__proto__');
    expect(errorsOf(parsed)).toContain('the key “__proto__” is not allowed');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(errorsOf(JSON.parse('{"id":"a","prompt":"p","goals":[{"readout":"Δ","min":0,"constructor":1}]}'))).toContain('goals[0]: the key “constructor” is not allowed');
    expect(errorsOf(JSON.parse('{"id":"a","prompt":"p","goals":[{"readout":"Δ","min":0,"feedback":{"prototype":"x"}}]}'))).toContain('goals[0].feedback: the key “prototype” is not allowed');
    expect(errorsOf(JSON.parse('{"id":"a","prompt":"p","goals":[{"readout":"Δ","min":0}],"solution":{"__proto__":{"r":1}}}'))).toContain('solution: the key “__proto__” is not allowed');
  });
  it('too-long texts, too many goals or hints', () => {
    expect(errorsOf({ ...good, prompt: 'x'.repeat(601) })).toContain('prompt: is too long (601 characters, at most 600)');
    expect(errorsOf({ ...good, hints: ['y'.repeat(301)] })).toContain('hints[0]: is too long (301 characters, at most 300)');
    expect(errorsOf({ ...good, id: 'i'.repeat(65) })).toContain('id: is too long (65 characters, at most 64)');
    expect(errorsOf(withGoal({ readout: 'Δ', min: 0, feedback: { low: 'z'.repeat(301) } }))).toContain('goals[0].feedback.low: is too long (301 characters, at most 300)');
    expect(errorsOf({ ...good, goals: Array(MAX_GOALS + 1).fill({ readout: 'Δ', min: 0 }) })).toContain(`goals: too many entries (${MAX_GOALS + 1}, at most ${MAX_GOALS})`);
    expect(errorsOf({ ...good, hints: Array(MAX_HINTS + 1).fill('h') })).toContain(`hints: too many entries (${MAX_HINTS + 1}, at most ${MAX_HINTS})`);
  });
  it('unknown input names in lock, start and solution; duplicates; everything locked', () => {
    expect(errorsOf({ ...good, lock: ['P0', 'Q'] })[0]).toMatch(/^lock\[1\]: “Q” is not an input of ray-sphere \(its inputs: P0, v, C, r, method, pitfall, lens\)/);
    expect(errorsOf({ ...good, lock: ['r', 'r'] })).toContain('lock[1]: r is listed twice');
    expect(errorsOf({ ...good, lock: ['P0', 'v', 'C', 'r', 'method', 'pitfall', 'lens'] })).toContain('lock: every input is locked: the student could change nothing');
    expect(errorsOf({ ...good, solution: { w: [1, 2, 3] } })[0]).toMatch(/^solution: “w” is not an input of ray-sphere/);
    expect(errorsOf({ ...good, start: { nope: 1 } })[0]).toMatch(/^start: “nope” is not an input/);
  });
  it('a solution that is not a valid state of the demo', () => {
    expect(errorsOf({ ...good, solution: { v: [0, -2] } })).toContain('solution.v: expected 3 numbers, got 2');
    expect(errorsOf({ ...good, solution: { v: [0, Number.NaN, 0] } })).toContain('solution.v: expected finite numbers');
    expect(errorsOf({ ...good, solution: { v: [0, -2e7, 0] } })).toContain('solution.v: too large (beyond ±1000000)');
    expect(errorsOf({ ...good, lock: ['P0', 'C'], solution: { r: 9 } })).toContain('solution.r: 9 is outside its range [0, 6]');
    expect(errorsOf({ ...good, solution: { method: 'magic' } })).toContain('solution.method: expected one of algebraic, geometric');
    expect(errorsOf({ ...good, solution: {} })).toContain('solution: names no input');
  });
  it('collects every problem, each with its place, and caps the list', () => {
    const errors = errorsOf({ id: 1, prompt: 2, goals: Array(8).fill({ readout: 3 }), hints: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13], lock: [14] });
    expect(errors.length).toBe(21);
    expect(errors[20]).toMatch(/^and \d+ more problems$/);
  });
});

describe('refused after checking against the demo (the demo runs only on its own and validated states)', () => {
  it('unknown readout names list the readouts', () => {
    const { demo, states } = spied();
    const r = parseTaskSpec({ ...good, goals: [{ readout: 'delta', equals: 0 }] }, demo);
    expect(r.kind === 'invalid' && r.errors[0]).toMatch(/^goals\[0\]\.readout: “delta” is not a readout of ray-sphere \(its readouts: A, A•v, \|v\|², \|A\|²−r², Δ, /);
    expect(states.length).toBeGreaterThan(0);
    expect(states.every((s) => Object.keys(s).length === raySphere.inputs.length)).toBe(true);
  });
  it('goals that compare a tuple like a number or the other way round', () => {
    const errs = (goal: unknown) => {
      const r = parseTaskSpec({ id: 'a', prompt: 'p', goals: [goal] }, pointsVectors);
      return r.kind === 'invalid' ? r.errors : [];
    };
    expect(errs({ readout: 'v', equals: 2 })[0]).toMatch(/^goals\[0\]: v is a tuple: compare it with a tuple/);
    expect(errs({ readout: 'v', min: 2 })[0]).toMatch(/^goals\[0\]: v is a tuple/);
    expect(errs({ readout: '|v|', equals: [2, 3] })).toEqual(['goals[0].equals: |v| is a number, not a tuple']);
    expect(errs({ readout: '|v|', of: 'length', equals: 2 })).toEqual(['goals[0].of: |v| is a number, not a tuple']);
    expect(errs({ readout: 'v', equals: [2, 3, 0] })).toEqual(['goals[0].equals: v has 2 entries, not 3']);
    expect(errs({ readout: 'v', of: 'z', min: 0 })).toEqual(['goals[0].of: v has no z (it has 2 entries)']);
    expect(errs({ readout: 'v', of: 'y', min: 0 })).toEqual([]);
    expect(errs({ readout: 'v', equals: [2, 3] })).toEqual([]);
  });
  it('a solution that does not solve the task, or changes a locked input', () => {
    const r = parseTaskSpec({ ...good, solution: { v: [2, 0, 0] } }, raySphere);
    expect(r.kind === 'invalid' && r.errors).toEqual(['solution: does not solve the task: Δ = 64: the ray still cuts the sphere twice']);
    const locked = parseTaskSpec({ ...good, solution: { v: [0, -2, 0], r: 4 } }, raySphere);
    expect(locked.kind === 'invalid' && locked.errors).toEqual(['solution.r: r is locked: the solution cannot change it']);
  });
});

describe('never throws', () => {
  it('on hostile objects: getters that throw, proxies, class instances', () => {
    const trap = { ...good };
    Object.defineProperty(trap, 'prompt', { enumerable: true, get() { throw new Error('boom'); } });
    expect(parseTaskSpec(trap, raySphere)).toEqual({ kind: 'invalid', errors: ['the task spec could not be read (expected plain JSON data)'] });
    const proxy = new Proxy({}, { ownKeys() { throw new Error('boom'); } });
    expect(parseTaskSpec(proxy, raySphere).kind).toBe('invalid');
    expect(parseTaskSpec(new Date(), raySphere)).toEqual({ kind: 'invalid', errors: ['expected an object, got an object'] });
    expect(parseTaskSpec({ ...good, goals: [new Map()] }, raySphere).kind).toBe('invalid');
  });
  it('on any JSON value', () => {
    for (const v of [undefined, 0, true, [], {}, { goals: [null] }, { id: 'a', prompt: 'b', goals: [[]] }]) {
      expect(parseTaskSpec(v, raySphere).kind).toBe('invalid');
    }
  });
});
