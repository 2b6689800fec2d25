// Construction tasks: checkConstructionTask compares the student's answer with the hidden
// reference at the submitted position and at seeded positions of the given objects; the spec
// parser refuses bad specs with the problem named; every built-in's solution passes.
import { describe, expect, it } from 'vitest';
import { closestPointOnLine } from '../../../src/core';
import type { Vec3 } from '../../../src/core';
import { evaluate, parseConstruction, serialize } from '../../../src/construct';
import {
  buildXapiStatement, builtInConstructTask, checkConstructionTask, CONSTRUCT_TASKS, constructTaskSolution, constructTaskStart,
  parseConstructTaskSpec, seededRandom, type ConstructTaskSpec,
} from '../../../src/tasks';

type Obj = Record<string, unknown>;
const op = (id: string, name: string, ...args: string[]) => ({ id, op: name, args });

/** The task's start with `extra` objects added, and `answer` marked. */
function submission(task: string | ConstructTaskSpec, extra: Obj[], answer?: string, edit: (objs: Obj[]) => Obj[] = (o) => o): Obj {
  const start = serialize(constructTaskStart(task));
  return { ...start, objects: edit([...(start.objects as Obj[]), ...extra]), ...(answer ? { answer } : {}) };
}

const PROJECTION_SOLUTION = [op('uv', 'dot', 'u', 'v'), op('uu', 'dot', 'u', 'u'), op('k', 'ratio', 'uv', 'uu'), op('p', 'scale', 'u', 'k')];

describe('checkConstructionTask', () => {
  it('a right construction passes at all 25 positions (as submitted and 24 moved)', () => {
    const r = checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', PROJECTION_SOLUTION, 'p'));
    expect(r).toMatchObject({ demo: 'construct', taskId: 'projection-dot-scale', passed: true, score: 1, maxScore: 1, positions: 25, counterexample: null, problems: [] });
    expect(r.goals.map((g) => [g.readout, g.passed])).toEqual([['tools', true], ['answer', true], ['p', true]]);
    expect(r.message).toBe('Solved: right at all 25 positions: as submitted, and with the given objects moved 24 times.');
  });

  it('a point typed in at the right spot fails at the first moved position, with the counterexample', () => {
    const task = 'closest-point-line';
    const start = evaluate(constructTaskStart(task));
    const valueOf = (id: string) => (start.get(id) as unknown as { value: never }).value;
    const foot = closestPointOnLine(valueOf('p') as Vec3, valueOf('l'));
    if (foot.kind !== 'ok') throw new Error();
    const r = checkConstructionTask(task, submission(task, [{ id: 'F', type: 'point', value: foot.value.point }], 'F'));
    expect(r.passed).toBe(false);
    const c = r.counterexample!;
    expect(c.position).toBe(1);
    expect(Object.keys(c.given).sort()).toEqual(['A', 'd', 'p']);
    expect(c.student).toMatchObject({ kind: 'ok', type: 'point', value: foot.value.point });
    const there = closestPointOnLine(c.given.p as Vec3, { origin: c.given.A as Vec3, direction: c.given.d as Vec3 });
    expect(c.reference).toMatchObject({ kind: 'ok', type: 'point' });
    expect((c.reference as { value: Vec3 }).value).toEqual(there.kind === 'ok' && there.value.point);
    expect(r.goals[2].message).toMatch(/^at position 1 \(A = .*\), F = .*, but it should be /);
    // The counterexample's construction loads as is: F stays where it was typed, the given objects have moved.
    const loaded = parseConstruction(JSON.parse(JSON.stringify(c.construction)));
    if (loaded.kind !== 'ok') throw new Error('the counterexample does not load');
    const e = evaluate(loaded.construction);
    expect(e.get('F')).toEqual(c.student);
    expect(e.get('p')).toMatchObject({ value: c.given.p });
  });

  it('a construction right everywhere except where the reference is undefined fails there', () => {
    // t of the first point of the whole line through the ray (not the ray): the same where the
    // ray hits the sphere from outside, but defined (negative) where the sphere is behind P0.
    const spec: ConstructTaskSpec = {
      ...builtInConstructTask('ray-sphere-t')!, id: 'ray-sphere-t-behind',
      ranges: { v: { min: [-2, -0.1, -0.1], max: [2, 0.1, 0.1] }, P0: { min: [-6, 0, 0], max: [-4, 0.2, 0] } },
    };
    const line = [op('Lr', 'line', 'P0', 'v'), op('H', 'intersect-line-sphere', 'Lr', 'S'), op('w', 'vector-between', 'P0', 'H'), op('wv', 'dot', 'w', 'v'), op('vv', 'dot', 'v', 'v'), op('t', 'ratio', 'wv', 'vv')];
    const r = checkConstructionTask(spec, submission(spec, line, 't'));
    expect(r.passed).toBe(false);
    const c = r.counterexample!;
    expect(c.reference).toMatchObject({ kind: 'undefined', reason: 'behind-origin' });
    expect(c.student.kind).toBe('ok');
    expect((c.student as { value: number }).value).toBeLessThan(0);
    expect(r.goals[2].message).toMatch(/but there it should not exist: /);
    // …and the right construction passes the same positions.
    expect(checkConstructionTask(spec, submission(spec, builtInConstructTask('ray-sphere-t')!.solution as Obj[], 't')).passed).toBe(true);
  });

  it('forbidden tools are refused', () => {
    const r = checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', [op('p', 'project', 'v', 'u')], 'p'));
    expect(r).toMatchObject({ passed: false, score: 0, positions: 0, counterexample: null });
    expect(r.goals).toEqual([{ readout: 'tools', passed: false, value: null, message: 'project: not allowed in this task (its tools: dot, ratio, scale)' }]);
    expect(r.message).toBe('Not yet: project: not allowed in this task (its tools: dot, ratio, scale).');
  });

  it('the same seed gives the same verdict; another seed other positions', () => {
    const task = builtInConstructTask('closest-point-line')!;
    const typed = submission(task, [{ id: 'F', type: 'point', value: [1, 1, 1] }], 'F');
    const first = checkConstructionTask(task, typed);
    expect(checkConstructionTask(task, typed)).toEqual(first);
    expect(checkConstructionTask({ ...task, seed: 1 }, typed)).toEqual(first);
    // A point typed in at the foot: right as submitted, wrong at the first moved position — which the seed picks.
    const right = submission(task, task.solution as Obj[], 'F');
    const at = (seed: number) => {
      const sol = constructTaskSolution(task)!;
      const F = (evaluate(sol).get('F') as unknown as { value: Vec3 }).value;
      return checkConstructionTask({ ...task, seed }, submission(task, [{ id: 'F', type: 'point', value: F }], 'F'));
    };
    const [a, b] = [at(1), at(2)];
    expect(a.counterexample!.position).toBe(1);
    expect(b.counterexample!.position).toBe(1);
    expect(a.counterexample!.given).not.toEqual(b.counterexample!.given);
    expect(checkConstructionTask({ ...task, seed: 2 }, right).passed).toBe(true);
  });

  it('the submitted position is checked itself (position 0): with nothing moving, a wrong typed value fails there', () => {
    const spec = { ...builtInConstructTask('closest-point-line')!, id: 'fixed', ranges: {} };
    const r = checkConstructionTask(spec, submission(spec, [{ id: 'F', type: 'point', value: [0, 0, 0] }], 'F'));
    expect(r.counterexample).toMatchObject({ position: 0, given: {} });
    expect(r.goals[2].message).toMatch(/^as you submitted it, F = /);
  });

  it('locked given objects are put back; unlocked ones count as submitted', () => {
    const moved = submission('projection-dot-scale', PROJECTION_SOLUTION, 'p', (objs) => objs.map((o) => (o.id === 'u' ? { ...o, value: [0, 0, 9] } : o)));
    const r = checkConstructionTask('projection-dot-scale', moved);
    expect(r.problems).toEqual(['u: locked, kept at its task value']);
    expect((r.state!.objects as Obj[])[0]).toMatchObject({ id: 'u', value: [3, 1, 0] });
    expect(r.passed).toBe(true);
    const p = submission('distance-point-plane', builtInConstructTask('distance-point-plane')!.solution as Obj[], 'dist', (objs) => objs.map((o) => (o.id === 'a' ? { ...o, value: [5, 5, 5] } : o)));
    const r2 = checkConstructionTask('distance-point-plane', p);
    expect(r2.problems).toEqual([]);
    expect(r2.passed).toBe(true);
  });

  it('a missing, changed or unmarked given object, an answer of the wrong type, an unreadable construction', () => {
    const noU = submission('projection-dot-scale', [], undefined, (objs) => objs.filter((o) => o.id !== 'u'));
    expect(checkConstructionTask('projection-dot-scale', noU).goals[0].message).toBe('the given object u is missing');
    const rewired = submission('ray-sphere-t', [], undefined, (objs) => objs.map((o) => (o.id === 'S' ? { ...o, args: ['P0', 'r'] } : o)));
    expect(checkConstructionTask('ray-sphere-t', rewired).goals[0].message).toBe('the given object S was changed: it must stay sphere(C, r)');
    expect(checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', [op('k', 'dot', 'u', 'v')])).goals[1].message).toBe('no object is marked as the answer');
    expect(checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', [op('k', 'dot', 'u', 'v')], 'k')).goals[1].message).toBe('k is a scalar, but the task asks for a vector');
    const bad = checkConstructionTask('projection-dot-scale', '{"version": 1');
    expect(bad).toMatchObject({ passed: false, state: null, positions: 0 });
    expect(bad.goals[0].message).toMatch(/^the construction cannot be read: not JSON/);
  });

  it('the answer defaults to the object with the reference answer\'s id', () => {
    expect(checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', PROJECTION_SOLUTION)).passed).toBe(true);
  });

  it('the result makes an xAPI statement like a demo task\'s', () => {
    const r = checkConstructionTask('projection-dot-scale', submission('projection-dot-scale', PROJECTION_SOLUTION, 'p'));
    const s = buildXapiStatement(r, { prompt: builtInConstructTask('projection-dot-scale')!.prompt });
    expect(s.object.id).toBe('urn:vector-lab:task:construct:projection-dot-scale');
    expect(s.result).toMatchObject({ success: true, completion: true, score: { scaled: 1 } });
    expect(JSON.parse(s.result.response)).toMatchObject({ version: 1, answer: 'p' });
  });

  it('misuse throws: an unknown built-in, an invalid spec', () => {
    expect(() => checkConstructionTask('nope', {})).toThrow(/checkConstructionTask: "nope" is not a built-in construction task/);
    expect(() => checkConstructionTask({ ...builtInConstructTask('plane-normal')!, tools: ['crosss'] }, {})).toThrow(/tools\[0\]: “crosss” is not a tool/);
  });
});

describe('the built-in construction tasks', () => {
  it('there are at least eight, with ids unique', () => {
    expect(CONSTRUCT_TASKS.length).toBeGreaterThanOrEqual(8);
    expect(new Set(CONSTRUCT_TASKS.map((t) => t.id)).size).toBe(CONSTRUCT_TASKS.length);
  });
  for (const task of CONSTRUCT_TASKS) {
    it(`${task.id}: valid; its solution passes, its start fails; it has a prompt and hints`, () => {
      expect(parseConstructTaskSpec(task)).toMatchObject({ kind: 'ok' });
      expect(task.prompt.length).toBeGreaterThan(20);
      expect(task.hints!.length).toBeGreaterThan(0);
      const solved = checkConstructionTask(task.id, serialize(constructTaskSolution(task.id)!));
      expect(solved.passed, solved.message).toBe(true);
      expect(solved.positions).toBe(25);
      const start = checkConstructionTask(task.id, serialize(constructTaskStart(task.id)));
      expect(start.passed).toBe(false);
    });
  }
});

describe('parseConstructTaskSpec', () => {
  const base = builtInConstructTask('projection-dot-scale')!;
  const errorsOf = (spec: unknown) => {
    const r = parseConstructTaskSpec(spec);
    return r.kind === 'invalid' ? r.errors : [];
  };
  it('an unknown tool', () => {
    expect(errorsOf({ ...base, tools: ['dot', 'proj'] })).toEqual(['tools[1]: “proj” is not a tool (an op of the construction model)']);
    expect(errorsOf({ ...base, forbid: [3] })).toEqual(['forbid[0]: expected an op name, got 3']);
  });
  it('a reference that does not evaluate', () => {
    const spec = { ...base, reference: [{ id: 'z', type: 'vector', value: [0, 0, 0] }, op('p', 'project', 'v', 'z')] };
    expect(errorsOf(spec)).toEqual(['reference: its answer “p” does not evaluate at the start: cannot project onto z: it is the zero vector and has no direction']);
  });
  it('a reference that is no construction: an unknown op, over 500 objects', () => {
    expect(errorsOf({ ...base, reference: [op('p', 'projekt', 'v', 'u')] })).toEqual(['reference: [0].op “p”: unknown op “projekt”']);
    const many = Array.from({ length: 498 }, (_, i) => ({ id: `q${i}`, type: 'scalar', value: i }));
    expect(errorsOf({ ...base, reference: [...many, op('p', 'project', 'v', 'u')] })).toEqual(['reference: objects: 501 objects: a construction has at most 500']);
  });
  it('ranges that are not finite, not on a free given object, inverted', () => {
    expect(errorsOf({ ...base, ranges: { u: { min: [-1, -1, -Infinity], max: 1 } } })).toEqual(['ranges.u.min: every number must be finite and within ±1000000000000000, got [-1,-1,null]']);
    expect(errorsOf({ ...base, ranges: { w: { min: 0, max: 1 } } })).toEqual(['ranges.w: “w” is not a free object of the start']);
    expect(errorsOf({ ...base, ranges: { u: { min: 2, max: 1 } } })).toEqual(['ranges.u: min is above max']);
    expect(errorsOf({ ...base, ranges: { u: { min: NaN, max: 1 } } })).toHaveLength(1);
  });
  it('an answer id that is not in the reference', () => {
    expect(errorsOf({ ...base, answer: 'q' })).toEqual(['answer: “q” is not an object of the reference']);
  });
  it('a solution that does not solve the task, or uses a forbidden tool', () => {
    expect(errorsOf({ ...base, solution: [op('p', 'scale', 'u', 'nope')] })).toEqual(['solution: [0].args[1] “p”: “nope” is not an object of this construction']);
    expect(errorsOf({ ...base, solution: [op('uv', 'dot', 'u', 'v'), op('p', 'scale', 'u', 'uv')] })).toEqual(['solution: does not solve the task: at position 0 its answer differs from the reference']);
    expect(errorsOf({ ...base, solution: [op('p', 'project', 'v', 'u')] })).toEqual(['solution: uses project, which the task does not allow']);
  });
  it('the kind, the id, unknown keys, numbers out of range, a match that does not fit the answer', () => {
    expect(errorsOf({ ...base, kind: 'demo' })).toEqual(['kind: expected "construct", got the text “demo”']);
    expect(errorsOf({ ...base, id: 'a b' })[0]).toMatch(/^id: /);
    expect(errorsOf({ ...base, extra: 1 })[0]).toMatch(/^“extra”: unknown key/);
    expect(errorsOf({ ...base, trials: 0 })).toEqual(['trials: expected a whole number from 1 to 200, got 0']);
    expect(errorsOf({ ...base, tol: -1 })).toEqual(['tol: expected a number above 0, at most 1, got -1']);
    expect(errorsOf({ ...base, match: 'sign' })).toEqual(['match: the text “sign” does not compare a vector (use value or direction or parallel)']);
    expect(errorsOf({ ...base, locked: ['x'] })).toEqual(['locked: “x” is not an object of the start']);
    expect(errorsOf({ ...base, start: { version: 1, dimension: 3, objects: [{ id: 'u', type: 'vector', value: [1, 2] }] } })[0]).toMatch(/^start: objects\[0\]\.value “u”/);
  });
  it('nothing runs: the spec comes back as data, deeply frozen', () => {
    const r = parseConstructTaskSpec(JSON.parse(JSON.stringify(base)));
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    expect(Object.isFrozen(r.spec) && Object.isFrozen(r.spec.reference[0])).toBe(true);
    expect(r.spec).toEqual(base);
  });
});

describe('seededRandom', () => {
  it('is deterministic, in [0, 1), and depends on the seed', () => {
    const a = seededRandom(7), b = seededRandom(7), c = seededRandom(8);
    const xs = Array.from({ length: 1000 }, () => a());
    expect(Array.from({ length: 1000 }, () => b())).toEqual(xs);
    expect(xs.every((x) => x >= 0 && x < 1)).toBe(true);
    expect(c()).not.toBe(xs[0]);
    const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
    expect(Math.abs(mean - 0.5)).toBeLessThan(0.05);
  });
});
