// checkTask: the state is validated and merged over the task's start as the lab does,
// locked inputs keep their start values, the readouts are the demo's own; misuse throws.
import { describe, expect, it } from 'vitest';
import raySphere from '../../src/demos/ray-sphere';
import { defaultState } from '../../src/demos/state';
import {
  builtInConstructTask, checkConstructionTask, checkTask, CONSTRUCT_TASK_DEMO, constructTaskStart, parseTaskSpec, taskSolutionState, taskStartState, taskState,
  type TaskSpec,
} from '../../src/tasks';
import { checkBookkeeping } from '../../src/tasks/check';

const graze: TaskSpec = {
  id: 'graze', prompt: 'Drag v until the ray just grazes the sphere.',
  goals: [{ readout: 'Δ', equals: 0, tol: 0.5, feedback: { high: 'the ray still cuts the sphere twice' } }, { readout: 't', min: 0 }],
  lock: ['P0', 'C', 'r'], solution: { v: [0, -2, 0] }, attempts: 3,
};

describe('checkTask', () => {
  it('passes the solution, fails the defaults, with the result a host receives', () => {
    const ok = checkTask(graze, 'ray-sphere', { v: [0, -2, 0] });
    expect(ok).toMatchObject({ demo: 'ray-sphere', taskId: 'graze', passed: true, score: 1, maxScore: 1, attempts: 1, attemptsLeft: 2, hintsShown: 0, solutionShown: false, problems: [] });
    expect(ok.message).toBe('Solved: every goal holds.');
    expect(ok.goals.map((g) => [g.passed, g.value])).toEqual([[true, 0], [true, 1.5]]);
    expect(ok.state).toEqual({ ...defaultState(raySphere), v: [0, -2, 0] });
    const no = checkTask(graze, 'ray-sphere', {});
    expect(no).toMatchObject({ passed: false, score: 0, message: 'Not yet: 1 of 2 goals holds.' });
    expect(no.goals[0]).toEqual({ readout: 'Δ', passed: false, value: 64, message: 'Δ = 64: the ray still cuts the sphere twice' });
  });
  it('agrees with the demo\u2019s own readouts for the same state', () => {
    const state = { ...defaultState(raySphere), v: [0.1, -2, 0.3] };
    const readouts = raySphere.readouts(state, raySphere.compute(state));
    expect(checkTask(graze, 'ray-sphere', state).goals[0].value).toBe(readouts['Δ']);
  });
  it('locked inputs keep their start values whatever the submitted state says', () => {
    // Moving C onto the line would make the ray graze too: refused.
    const r = checkTask(graze, 'ray-sphere', { v: [2, 0, 0], C: [1, 8, 0], r: 3 });
    expect(r.state.C).toEqual([1, 0, 0]);
    expect(r.state.r).toBe(5);
    expect(r.problems).toEqual(['C: locked, kept at its task value', 'r: locked, kept at its task value']);
    expect(r.passed).toBe(false);
    // Sending the locked value itself is not a problem.
    expect(checkTask(graze, 'ray-sphere', { v: [0, -2, 0], r: 5 }).problems).toEqual([]);
  });
  it('bad state values are ignored (listed in problems), scalars clamped, like a link\u2019s state', () => {
    const r = checkTask({ ...graze, lock: ['P0', 'C'] }, 'ray-sphere', { v: [0, Number.NaN, 0], r: 99, zzz: 1, __proto__x: 2 });
    expect(r.state.v).toEqual([2, 0, 0]);
    expect(r.state.r).toBe(6);
    expect(r.problems).toEqual([
      'v: ignored (expected finite numbers)', 'zzz: ignored (no such input)', '__proto__x: ignored (no such input)',
      'r: clamped to 6, its range is [0, 6]',
    ]);
    for (const bad of [null, 'x', [1, 2], 42]) {
      const res = checkTask(graze, 'ray-sphere', bad);
      expect(res.passed).toBe(false);
      expect(res.problems).toEqual(['(state): ignored (expected an object of input values)']);
    }
    const proto = checkTask(graze, 'ray-sphere', JSON.parse('{"__proto__": {"v": [0, -2, 0]}}'));
    expect(proto.passed).toBe(false);
    expect(proto.problems).toEqual(['__proto__: ignored (no such input)']);
  });
  it('the start state is the spec\u2019s start over the defaults; the solution goes over it', () => {
    const spec: TaskSpec = { ...graze, start: { P0: [-3, 3, 0], r: 4 } };
    expect(taskStartState(spec, raySphere)).toMatchObject({ P0: [-3, 3, 0], r: 4, v: [2, 0, 0] });
    expect(taskSolutionState(spec, raySphere)).toMatchObject({ P0: [-3, 3, 0], r: 4, v: [0, -2, 0] });
    expect(taskSolutionState({ ...graze, solution: undefined }, raySphere)).toBeNull();
    expect(checkTask(spec, 'ray-sphere', { v: [0, -2, 0] }).passed).toBe(true);
    expect(taskState(spec, raySphere, { P0: [0, 0, 0] }).state.P0).toEqual([-3, 3, 0]);
  });
  it('a built-in task by id, a parsed spec and the same plain object give the same result', () => {
    const state = { v: [0, -2, 0] };
    const parsed = parseTaskSpec(graze, raySphere);
    expect(parsed.kind).toBe('ok');
    if (parsed.kind !== 'ok') return;
    const a = checkTask(parsed.spec, 'ray-sphere', state);
    expect(checkTask(graze, 'ray-sphere', state)).toEqual(a);
    expect(checkTask('graze', 'ray-sphere', state).passed).toBe(true);
  });
  it('attempt bookkeeping comes from the options', () => {
    const r = checkTask(graze, 'ray-sphere', {}, { attempt: 3, hintsShown: 1, solutionShown: true });
    expect(r).toMatchObject({ attempts: 3, attemptsLeft: 0, hintsShown: 1, solutionShown: true });
    expect(checkTask({ ...graze, attempts: undefined }, 'ray-sphere', {}).attemptsLeft).toBeNull();
  });
  it('misuse throws, naming the function and the argument', () => {
    expect(() => checkTask(graze, 'no-such-demo', {})).toThrow(/^checkTask: demoId "no-such-demo" is not a demo of the lab/);
    expect(() => checkTask('nope', 'ray-sphere', {})).toThrow(/^checkTask: "nope" is not a task of ray-sphere \(its tasks: graze, miss, inside\)/);
    expect(() => checkTask({ ...graze, goals: [{ readout: 'delta', min: 0 }] }, 'ray-sphere', {})).toThrow(/^checkTask: invalid task spec for ray-sphere: goals\[0\]\.readout: “delta” is not a readout/);
  });
});

describe('checkBookkeeping', () => {
  it('the score, the attempt (at least 1, whole), the checks left, hints and solution shown', () => {
    expect(checkBookkeeping(true, 3, { attempt: 2, hintsShown: 1, solutionShown: true })).toEqual({
      passed: true, score: 1, maxScore: 1, attempts: 2, attemptsLeft: 1, hintsShown: 1, solutionShown: true,
    });
    expect(checkBookkeeping(false, undefined)).toEqual({
      passed: false, score: 0, maxScore: 1, attempts: 1, attemptsLeft: null, hintsShown: 0, solutionShown: false,
    });
    expect(checkBookkeeping(false, 2, { attempt: 5.7 })).toMatchObject({ attempts: 5, attemptsLeft: 0 });
  });

  it('a demo task and a construction task fill the fields alike', () => {
    const options = { attempt: 2, hintsShown: 1 };
    const fields = (r: object) => Object.fromEntries(Object.entries(r).filter(([k]) => ['score', 'maxScore', 'attempts', 'attemptsLeft', 'hintsShown', 'solutionShown'].includes(k)));
    const construct = checkConstructionTask({ ...builtInConstructTask('projection-dot-scale')!, attempts: 3 }, constructTaskStart('projection-dot-scale'), options);
    expect(fields(construct)).toEqual(fields(checkTask(graze, 'ray-sphere', {}, options)));
    expect(construct.demo).toBe(CONSTRUCT_TASK_DEMO);
  });
});
