// The pure parts of posing tasks in a page, in Node: task= / persist= / lti= in links,
// the persist key and the stored attempt (bad data ignored), the task part of links and embed
// code, mount options, the vector-lab:check message and the vector-lab:task message (with its
// xAPI statement), task parameters resolved against a demo, and the frame's content height.
import { describe, expect, it } from 'vitest';
import { contentHeight, MIN_FIGURE } from '../../../src/surfaces/embed/frame-size';
import { formatLink } from '../../../src/shell/links/format-link';
import { parseLink, parsePersistKey, taskHashPart } from '../../../src/shell/links/parse-link';
import { parseParentMessage, taskMessage } from '../../../src/surfaces/embed/messages';
import { normalizeOptions } from '../../../src/surfaces/create-lab';
import { resolveTaskParam } from '../../../src/features/tasks/task-control';
import { formatPersisted, parsePersisted, PERSIST_NAMESPACE, storageKey } from '../../../src/features/tasks/task-persist';
import { linkTarget } from '../../../src/shell/links/address-bar';
import { demos, findDemo } from '../../../src/demos/registry';
import { checkTask } from '../../../src/tasks/index';
import type { TaskResultJSON } from '../../../src/surfaces/types';

const raySphere = findDemo('ray-sphere')!;
const SPEC = { id: 'mine', prompt: 'Shrink the sphere to radius 3.', goals: [{ readout: '|A|²−r²', equals: 25 }], lock: ['P0'] };

describe('task=, persist= and lti= in links', () => {
  it('reads them in an embed link, URI-encoded JSON included', () => {
    const json = JSON.stringify(SPEC);
    const p = parseLink(`#demo=ray-sphere&task=${encodeURIComponent(json)}&persist=lesson3:q1&lti=1`, 'embed');
    expect(p).toMatchObject({ demo: 'ray-sphere', task: json, persist: 'lesson3:q1', lti: true, problems: [] });
    expect(parseLink('#demo=ray-sphere&task=graze', 'embed')).toMatchObject({ task: 'graze', lti: false, problems: [] });
    expect(parseLink('#demo=ray-sphere&lti', 'embed').lti).toBe(true);
    expect(parseLink('#demo=ray-sphere&lti=0', 'embed').lti).toBe(false);
  });

  it('the lab page takes task= (a link reopens the task) but not the embed-only persist= and lti=', () => {
    const p = parseLink('#demo=ray-sphere&task=miss&persist=k&lti=1', 'lab');
    expect(p.task).toBe('miss');
    expect(p.persist).toBeUndefined();
    expect(p.lti).toBe(false);
    expect(p.problems).toEqual(['the unknown option “persist”', 'the unknown option “lti”']);
    expect(linkTarget('#demo=ray-sphere&task=miss', demos)).toMatchObject({ kind: 'demo', id: 'ray-sphere', task: 'miss' });
    expect(linkTarget('#demo=ray-sphere', demos)).not.toHaveProperty('task');
  });

  it('says what it ignored: an empty task, a bad persist key, a bad lti flag', () => {
    const p = parseLink('#demo=x&task=&persist=a%20b&lti=maybe', 'embed');
    expect(p.task).toBeUndefined();
    expect(p.persist).toBeUndefined();
    expect(p.lti).toBe(false);
    expect(p.problems).toEqual([
      'an empty task (expected task=<id> or task=<JSON spec>)',
      'persist=a b (use 1 to 64 letters, digits, ".", "_", "-" or ":")',
      'lti=maybe (expected lti=0 or lti=1)',
    ]);
  });

  it('persist keys are short and plain', () => {
    expect(parsePersistKey(' lesson3-q1 ')).toEqual({ ok: true, value: 'lesson3-q1' });
    expect(parsePersistKey('a'.repeat(64)).ok).toBe(true);
    for (const bad of ['', 'a'.repeat(65), '-x', 'a b', 'a/b', '<script>', '__proto__ ', 5, null, {}]) {
      expect(parsePersistKey(bad).ok, String(bad)).toBe(false);
    }
  });

  it('links and embed code carry the task, URI-encoded, after the other options', () => {
    expect(taskHashPart(null)).toBe('');
    expect(taskHashPart('graze')).toBe('&task=graze');
    const json = JSON.stringify(SPEC);
    const h = formatLink({ demo: 'ray-sphere', state: { r: 3 }, world: { handedness: 'right', up: 'y' }, layout: { panel: false }, task: json });
    expect(h).toBe(`#demo=ray-sphere&state=%7B%22r%22%3A3%7D&panel=none&task=${encodeURIComponent(json)}`);
    expect(parseLink(h, 'embed')).toMatchObject({ task: json, state: { r: 3 }, layout: { panel: false } });
  });
});

describe('task parameters against a demo', () => {
  it('a built-in id keeps its id as link form; a spec (text or object) its canonical JSON', () => {
    const id = resolveTaskParam('graze', raySphere);
    expect(id).toMatchObject({ kind: 'ok', param: 'graze', spec: { id: 'graze' } });
    const text = resolveTaskParam(JSON.stringify(SPEC), raySphere);
    const object = resolveTaskParam(SPEC, raySphere);
    expect(text.kind === 'ok' && object.kind === 'ok' && text.param === object.param).toBe(true);
    expect(text.kind === 'ok' && JSON.parse(text.param)).toEqual(SPEC);
  });

  it('refuses with the reasons, without the "task:" prefix the link parser adds', () => {
    expect(resolveTaskParam('nope', raySphere)).toEqual({ kind: 'invalid', errors: ['“nope” is not a task of ray-sphere (its tasks: graze, miss, inside; or give a JSON spec)'] });
    const bad = resolveTaskParam({ id: 'x', prompt: 'p', goals: [{ readout: 'radius', equals: 3 }] }, raySphere);
    expect(bad.kind).toBe('invalid');
    expect(bad.kind === 'invalid' && bad.errors[0]).toMatch(/^goals\[0\]\.readout: “radius” is not a readout of ray-sphere/);
    for (const junk of [5, null, [], true]) expect(resolveTaskParam(junk, raySphere)).toEqual({ kind: 'invalid', errors: ['expected a task id, a JSON spec or a spec object'] });
    expect(resolveTaskParam('{broken', raySphere).kind).toBe('invalid');
  });
});

describe('mount options: task and persist', () => {
  it('keeps a task id, JSON text or object, and a persist key', () => {
    expect(normalizeOptions({ demo: 'ray-sphere', task: 'graze', persist: 'k1' })).toMatchObject({ task: 'graze', persist: 'k1', notes: [] });
    expect(normalizeOptions({ demo: 'ray-sphere', task: SPEC }).task).toBe(SPEC);
    expect(normalizeOptions({ demo: 'ray-sphere', task: '  ' }).task).toBeUndefined();
  });

  it('says what it ignored', () => {
    const n = normalizeOptions({ demo: 'ray-sphere', task: 5, persist: 'a b' });
    expect(n.task).toBeUndefined();
    expect(n.persist).toBeUndefined();
    expect(n.notes).toEqual(['Ignored task=5 (expected a task id, a JSON spec or a spec object), persist=“a b” (use 1 to 64 letters, digits, ".", "_", "-" or ":").']);
  });
});

describe('the stored attempt (persist=)', () => {
  const attempt = { demo: 'ray-sphere', task: 'graze', state: { r: 5, v: [0, -2, 0] }, session: { demo: 'ray-sphere', taskId: 'graze', status: 'open', attempts: 1, hintsShown: 0, solutionShown: false, score: 0 } };

  it('is namespaced by the key, the demo and the task, and reads back', () => {
    expect(storageKey('lesson3', 'ray-sphere', 'graze')).toBe(`${PERSIST_NAMESPACE}lesson3:ray-sphere:graze`);
    expect(storageKey('lesson3', 'ray-sphere', null)).toBe(`${PERSIST_NAMESPACE}lesson3:ray-sphere:-`);
    expect(parsePersisted(formatPersisted(attempt), 'ray-sphere', 'graze')).toEqual(attempt);
  });

  it('ignores anything else: another demo or task, another version, broken or huge text, wrong shapes', () => {
    const text = formatPersisted(attempt);
    expect(parsePersisted(text, 'dot-product', 'graze')).toBeNull();
    expect(parsePersisted(text, 'ray-sphere', 'miss')).toBeNull();
    expect(parsePersisted(text, 'ray-sphere', null)).toBeNull();
    for (const bad of [null, '', '{', '[]', 'null', '5', JSON.stringify({ ...JSON.parse(text), v: 2 }), `{"v":1,"demo":"ray-sphere","task":"graze","state":"${'x'.repeat(60_000)}"}`]) {
      expect(parsePersisted(bad, 'ray-sphere', 'graze'), String(bad).slice(0, 20)).toBeNull();
    }
    // A state or session of the wrong shape is dropped, the rest kept (the lab validates what is left).
    expect(parsePersisted('{"v":1,"demo":"ray-sphere","task":"graze","state":[1],"session":"x"}', 'ray-sphere', 'graze'))
      .toEqual({ demo: 'ray-sphere', task: 'graze', state: undefined, session: null });
    expect(parsePersisted('{"v":1,"demo":"ray-sphere","task":"graze","__proto__":{"polluted":1}}', 'ray-sphere', 'graze')).not.toBeNull();
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});

describe('messages about tasks', () => {
  it('accepts vector-lab:check, with or without a request id, and nothing more on it', () => {
    expect(parseParentMessage({ type: 'vector-lab:check' })).toEqual({ type: 'vector-lab:check' });
    expect(parseParentMessage({ type: 'vector-lab:check', requestId: 'submit' })).toEqual({ type: 'vector-lab:check', requestId: 'submit' });
    for (const bad of [{ type: 'vector-lab:check', state: {} }, { type: 'vector-lab:check', requestId: {} }, { type: 'vector-lab:check', answer: 1 }, { type: 'vector-lab:task' }]) {
      expect(parseParentMessage(bad)).toBeNull();
    }
  });

  it('vector-lab:task is the result, why it was sent, and the xAPI statement of that result', async () => {
    const result = JSON.parse(JSON.stringify(checkTask('graze', 'ray-sphere', { v: [0, -2, 0] }, { attempt: 2 }))) as TaskResultJSON;
    const m = await taskMessage(result, 'check', 'Drag v until the ray just grazes the sphere.');
    expect(m).toMatchObject({ type: 'vector-lab:task', reason: 'check', demo: 'ray-sphere', taskId: 'graze', passed: true, score: 1, attempts: 2 });
    expect(m.xapi).toMatchObject({
      verb: { id: 'http://adlnet.gov/expapi/verbs/completed' },
      object: { id: 'urn:vector-lab:task:ray-sphere:graze', definition: { description: { en: 'Drag v until the ray just grazes the sphere.' } } },
      result: { success: true, score: { scaled: 1 } },
    });
    expect(JSON.parse(JSON.stringify(m))).toEqual(m); // plain data: it survives postMessage's structured clone as JSON would
  });
});

describe('the frame content height', () => {
  it('is the bars plus the figure as the frame first showed it, at least MIN_FIGURE', () => {
    const first = contentHeight(100, null, 460);
    expect(first).toEqual({ height: 460, figure: 360 });
    // A hint makes the bar 40 px taller: the content grows by 40, the figure keeps its height.
    expect(contentHeight(140.4, first.figure, 460)).toEqual({ height: 500, figure: 360 });
    // Even after the host grew the frame.
    expect(contentHeight(140.4, first.figure, 500)).toEqual({ height: 500, figure: 360 });
    // At first the content height is the frame's own, whatever the fractions of the bar.
    expect(contentHeight(100.5, null, 480).height).toBe(480);
    expect(contentHeight(99.4999, null, 480).height).toBe(480);
    // A very short frame: the figure is given its minimum.
    expect(contentHeight(150, null, 300)).toEqual({ height: 150 + MIN_FIGURE, figure: MIN_FIGURE });
  });
});
