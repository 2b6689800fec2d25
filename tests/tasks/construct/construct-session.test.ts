// Posing a construction task (src/tasks/construct: param.ts, session.ts, opening.ts), in Node: a
// task parameter read as a built-in id, JSON text or an object; the session machine of demo tasks
// run on constructions (checks counted, refused, the solution shown, a saved session restored);
// the rules Construct mode keeps to; the construction a task opens with; a counterexample's scene.
import { describe, expect, it } from 'vitest';
import { evaluate, parseConstruction, serialize } from '../../../src/construct';
import {
  builtInConstructTask, checkConstructionTask, checkConstructSession, constructSessionSolution, constructTaskOpening, constructTaskRules,
  constructTaskStart, CONSTRUCT_TASK_DEMO, differenceScene, parseConstructTaskParam, restoreConstructSession, saveTaskSession,
  startConstructSession, tryAgain,
} from '../../../src/tasks';

type Obj = Record<string, unknown>;
const op = (id: string, name: string, ...args: string[]) => ({ id, op: name, args });
const TASK = 'projection-dot-scale';
const RIGHT = [op('uv', 'dot', 'u', 'v'), op('uu', 'dot', 'u', 'u'), op('k', 'ratio', 'uv', 'uu'), op('w', 'scale', 'u', 'k')];
/** The start with `extra` added and `answer` marked. */
const built = (extra: Obj[], answer?: string): Obj => {
  const s = serialize(constructTaskStart(TASK));
  return { ...s, objects: [...(s.objects as Obj[]), ...extra], ...(answer ? { answer } : {}) };
};

describe('parseConstructTaskParam', () => {
  it('reads a built-in id, JSON text (URI-encoded too) and a spec object', () => {
    const spec = builtInConstructTask(TASK)!;
    expect(parseConstructTaskParam(` ${TASK} `)).toEqual({ kind: 'ok', spec, builtIn: true });
    const text = JSON.stringify({ ...spec, id: 'mine' });
    expect(parseConstructTaskParam(text)).toMatchObject({ kind: 'ok', builtIn: false, spec: { id: 'mine' } });
    expect(parseConstructTaskParam(encodeURIComponent(text))).toMatchObject({ kind: 'ok', spec: { id: 'mine' } });
    expect(parseConstructTaskParam({ ...spec, id: 'obj' })).toMatchObject({ kind: 'ok', spec: { id: 'obj' } });
    expect(CONSTRUCT_TASK_DEMO).toBe('construct');
  });
  it('refuses an unknown id, broken JSON, too much text, a bad spec (every problem named, at most 20 and a count)', () => {
    expect(parseConstructTaskParam('graze')).toEqual({ kind: 'invalid', errors: [expect.stringMatching(/^“graze” is not a construction task \(the built-in ones: projection-dot-scale, plane-normal, /)] });
    expect(parseConstructTaskParam('{"kind": ')).toMatchObject({ kind: 'invalid', errors: [expect.stringMatching(/^not valid JSON/)] });
    expect(parseConstructTaskParam(`{${' '.repeat(200_001)}}`)).toMatchObject({ errors: [expect.stringMatching(/^too long/)] });
    expect(parseConstructTaskParam(42)).toMatchObject({ kind: 'invalid' });
    const bad = parseConstructTaskParam({ ...builtInConstructTask(TASK)!, tools: Array.from({ length: 30 }, (_, i) => `t${i}`) });
    expect(bad.kind === 'invalid' && bad.errors).toHaveLength(21);
    expect(bad.kind === 'invalid' && bad.errors[20]).toBe('and 10 more problems');
    // Hostile text stays data: an id with markup is refused, a prompt with markup is just text.
    expect(parseConstructTaskParam({ ...builtInConstructTask(TASK)!, id: '<img src=x onerror=alert(1)>' }).kind).toBe('invalid');
    const markup = parseConstructTaskParam({ ...builtInConstructTask(TASK)!, prompt: '<b>bold</b>' });
    expect(markup.kind === 'ok' && markup.spec.prompt).toBe('<b>bold</b>');
    expect(parseConstructTaskParam('{"__proto__": {"x": 1}, "kind": "construct"}').kind).toBe('invalid');
  });
});

describe('the session of a construction task', () => {
  it('checks count and run out as for a demo task; the result is checkConstructionTask’s', () => {
    const spec = { ...builtInConstructTask(TASK)!, id: 'two-checks', attempts: 2 };
    const s0 = startConstructSession(spec);
    expect(s0).toMatchObject({ demo: 'construct', status: 'open', attempts: 0, score: 0, last: null });
    const r1 = checkConstructSession(s0, built([{ id: 'w', type: 'vector', value: [1.5, 0.5, 0] }], 'w'));
    if (r1.kind !== 'checked') throw new Error('refused');
    expect(r1.result).toEqual(checkConstructionTask(spec, built([{ id: 'w', type: 'vector', value: [1.5, 0.5, 0] }], 'w')));
    expect(r1.result.counterexample).not.toBeNull();
    expect(r1.session).toMatchObject({ status: 'open', attempts: 1 });
    const r2 = checkConstructSession(r1.session, built([], undefined));
    expect(r2.kind === 'checked' && r2.session.status).toBe('out-of-attempts');
    expect(checkConstructSession(r2.session, built(RIGHT, 'w'))).toMatchObject({ kind: 'refused', reason: 'no-attempts-left' });
  });
  it('a right construction solves it (refused afterwards); Show solution gives the solution construction', () => {
    const s = checkConstructSession(startConstructSession(TASK), built(RIGHT, 'w'));
    if (s.kind !== 'checked') throw new Error('refused');
    expect(s.result).toMatchObject({ passed: true, score: 1, maxScore: 1, attempts: 1 });
    expect(checkConstructSession(s.session, built(RIGHT, 'w'))).toMatchObject({ kind: 'refused', reason: 'solved' });
    const shown = constructSessionSolution(tryAgain(s.session));
    expect(shown.session).toMatchObject({ status: 'revealed', solutionShown: true });
    expect(shown.construction!.answer).toBe('p');
    expect(checkConstructionTask(TASK, serialize(shown.construction!)).passed).toBe(true);
  });
  it('a saved session is restored for the same task only', () => {
    const s = checkConstructSession(startConstructSession(TASK), built(RIGHT, 'w'));
    if (s.kind !== 'checked') throw new Error('refused');
    const saved = JSON.parse(JSON.stringify(saveTaskSession(s.session)));
    expect(saved).toEqual({ demo: 'construct', taskId: TASK, status: 'solved', attempts: 1, hintsShown: 0, solutionShown: false, score: 1 });
    expect(restoreConstructSession(saved, TASK)).toMatchObject({ status: 'solved', attempts: 1, score: 1 });
    expect(restoreConstructSession(saved, 'plane-normal')).toMatchObject({ status: 'open', attempts: 0 });
    expect(restoreConstructSession({ ...saved, attempts: -1 }, TASK)).toMatchObject({ status: 'open', attempts: 0 });
  });
});

describe('what Construct mode keeps to, and what a task opens with', () => {
  it('the rules: the given objects, the locked ones, the ops allowed, the answer’s type', () => {
    expect(constructTaskRules(TASK)).toEqual({ given: ['u', 'v'], locked: ['u', 'v'], tools: ['dot', 'ratio', 'scale'], answerType: 'vector' });
    const r = constructTaskRules('reflect-ray-plane');
    expect(r.given).toEqual(['P0', 'v', 'r', 'a', 'N', 'π']);
    expect(r.locked).toEqual(['r', 'π']);
    expect(r.tools).not.toContain('reflect-ray-plane');
    expect(r.tools).toContain('reflect');
  });
  it('opens with the start, or a kept construction with the locked objects put back; one that lost a given object starts afresh', () => {
    expect(constructTaskOpening(TASK).construction).toBe(constructTaskStart(TASK));
    const moved = built(RIGHT, 'w');
    (moved.objects as Obj[])[0] = { ...(moved.objects as Obj[])[0], value: [9, 9, 9] };
    const kept = constructTaskOpening(TASK, moved);
    expect([kept.problems, kept.lockedKept]).toEqual([[], ['u']]);
    expect(serialize(kept.construction)).toMatchObject({ answer: 'w', objects: [{ id: 'u', value: [3, 1, 0] }, { id: 'v' }, { id: 'uv' }, {}, {}, {}] });
    const lost = constructTaskOpening(TASK, { version: 1, dimension: 3, objects: [] });
    expect(lost.construction).toBe(constructTaskStart(TASK));
    expect(lost.problems).toEqual(['the given object u is missing: the task starts afresh']);
    expect(constructTaskOpening(TASK, '{"version":').problems[0]).toMatch(/^the construction could not be read/);
  });
});

describe('a counterexample’s scene', () => {
  it('the student’s construction where it differs, the answer labelled “yours”, the reference’s value beside it as “expected”', () => {
    const typed = built([{ id: 'w', type: 'vector', value: [1.5, 0.5, 0], hidden: true }], 'w');
    const r = checkConstructionTask(TASK, typed);
    const c = r.counterexample!;
    const scene = differenceScene(TASK, c, 'w');
    expect(scene.expected).toBe('expected');
    const e = evaluate(scene.construction);
    expect(e.get('expected')).toMatchObject({ kind: 'ok', type: 'vector', value: (c.reference as { value: unknown }).value });
    const mine = scene.construction.objects.find((o) => o.id === 'w')!;
    expect(mine.label).toBe('w (yours)');
    expect(mine.hidden).toBeFalsy();
    expect(scene.construction.objects.find((o) => o.id === 'expected')).toMatchObject({ label: 'expected', color: 'hit' });
    expect(e.get('u')).toMatchObject({ value: c.given.u });
    expect(scene.where).toMatch(/^Moved position 1 of 24: u = ⟨.*⟩, v = ⟨.*⟩\.$/);
    expect(scene.values).toMatch(/^Yours: w = ⟨1\.5, 0\.5, 0⟩\. Expected: ⟨.*⟩\.$/);
    // It is a construction like any other: it loads back as it is.
    expect(parseConstruction(serialize(scene.construction)).kind).toBe('ok');
  });
  it('where the reference is undefined there is no expected object, and the words say why', () => {
    const spec = {
      ...builtInConstructTask('ray-sphere-t')!, id: 'behind',
      ranges: { v: { min: [-2, -0.1, -0.1], max: [2, 0.1, 0.1] }, P0: { min: [-6, 0, 0], max: [-4, 0.2, 0] } },
    };
    const s = serialize(constructTaskStart(spec));
    const line = [op('Lr', 'line', 'P0', 'v'), op('H', 'intersect-line-sphere', 'Lr', 'S'), op('w', 'vector-between', 'P0', 'H'), op('wv', 'dot', 'w', 'v'), op('vv', 'dot', 'v', 'v'), op('t', 'ratio', 'wv', 'vv')];
    const r = checkConstructionTask(spec, { ...s, objects: [...(s.objects as Obj[]), ...line], answer: 't' });
    const scene = differenceScene(spec, r.counterexample!, 't');
    expect(scene.expected).toBeNull();
    expect(scene.values).toMatch(/^Yours: t = −?[\d.]+\. Expected: undefined \(.+\)\.$/);
  });
});
