// task=<id or URI-encoded JSON>: a built-in id or a JSON spec, never a throw.
import { describe, expect, it } from 'vitest';
import { hashParams } from '../../src/shell/links/hash';
import { builtInConstructTask, MAX_SPEC_TEXT, parseConstructTaskParam, parseTaskParam } from '../../src/tasks';
import { readSpecText } from '../../src/tasks/param';

const spec = { id: 'mine', prompt: 'Make u and v perpendicular.', goals: [{ readout: 'u•v', equals: 0, tol: 0.1 }], lock: ['u'] };

describe('parseTaskParam', () => {
  it('a built-in id', () => {
    const r = parseTaskParam('perpendicular', 'dot-product');
    expect(r.kind === 'ok' && [r.builtIn, r.spec.id, r.spec.lock]).toEqual([true, 'perpendicular', ['u']]);
    expect(parseTaskParam(' graze ', 'ray-sphere').kind).toBe('ok');
  });
  it('a JSON spec, as text or still URI-encoded, and as a link\u2019s hash delivers it', () => {
    const json = JSON.stringify(spec);
    const a = parseTaskParam(json, 'dot-product');
    expect(a.kind === 'ok' && [a.builtIn, a.spec]).toEqual([false, spec]);
    expect(parseTaskParam(encodeURIComponent(json), 'dot-product')).toEqual(a);
    const { params } = hashParams(`#demo=dot-product&task=${encodeURIComponent(json)}`);
    expect(parseTaskParam(params.get('task'), 'dot-product')).toEqual(a);
  });
  it('unknown ids, unknown demos, bad JSON, bad encodings, too long, not text: invalid with one message', () => {
    expect(parseTaskParam('graze', 'dot-product')).toEqual({ kind: 'invalid', errors: ['task: “graze” is not a task of dot-product (its tasks: perpendicular, obtuse, sixty; or give a JSON spec)'] });
    expect(parseTaskParam('', 'dot-product').kind).toBe('invalid');
    expect(parseTaskParam('graze', 'nope')).toEqual({ kind: 'invalid', errors: ['task: “nope” is not a demo of the lab'] });
    const bad = parseTaskParam('{"id": "a",', 'dot-product');
    expect(bad.kind === 'invalid' && bad.errors[0]).toMatch(/^task: not valid JSON \(/);
    expect(parseTaskParam('%7B%E0%A4%A', 'dot-product')).toEqual({ kind: 'invalid', errors: ['task: not correctly URI-encoded'] });
    expect(parseTaskParam(`{"id":"${'x'.repeat(MAX_SPEC_TEXT)}"}`, 'dot-product')).toEqual({ kind: 'invalid', errors: [`task: too long (${MAX_SPEC_TEXT + 9} characters, at most ${MAX_SPEC_TEXT})`] });
    expect(parseTaskParam(42, 'dot-product')).toEqual({ kind: 'invalid', errors: ['task: expected a task id or a JSON spec'] });
  });
  it('a JSON spec is checked like any other: prototype keys and unknown readouts are refused', () => {
    const proto = parseTaskParam('{"__proto__": {"id": "x"}, "id": "a", "prompt": "p", "goals": [{"readout": "u•v", "min": 0}]}', 'dot-product');
    expect(proto).toEqual({ kind: 'invalid', errors: ['the key “__proto__” is not allowed'] });
    const unknown = parseTaskParam(JSON.stringify({ ...spec, goals: [{ readout: 'Δ', min: 0 }] }), 'dot-product');
    expect(unknown.kind === 'invalid' && unknown.errors[0]).toMatch(/^goals\[0\]\.readout: “Δ” is not a readout of dot-product/);
  });
});

describe('readSpecText', () => {
  it('an id trimmed; JSON parsed, as text or still URI-encoded; the problems without a prefix', () => {
    expect(readSpecText('  graze ', 100)).toEqual({ kind: 'id', id: 'graze' });
    expect(readSpecText(' {"a": 1}', 100)).toEqual({ kind: 'json', json: { a: 1 } });
    expect(readSpecText(encodeURIComponent('{"a": [2]}'), 100)).toEqual({ kind: 'json', json: { a: [2] } });
    expect(readSpecText('%7b%E0%A4%A', 100)).toEqual({ kind: 'invalid', message: 'not correctly URI-encoded' });
    expect(readSpecText(` ${'x'.repeat(11)} `, 10)).toEqual({ kind: 'invalid', message: 'too long (11 characters, at most 10)' });
    const bad = readSpecText('{"a":', 100);
    expect(bad.kind === 'invalid' && bad.message).toMatch(/^not valid JSON \(.+\)$/);
  });

  it('a demo task\u2019s parameter prefixes them with "task: ", a construction task\u2019s keeps them bare', () => {
    expect(parseTaskParam('%7B%E0', 'dot-product')).toEqual({ kind: 'invalid', errors: ['task: not correctly URI-encoded'] });
    expect(parseConstructTaskParam('%7B%E0')).toEqual({ kind: 'invalid', errors: ['not correctly URI-encoded'] });
    const bad = parseConstructTaskParam('{"kind":');
    expect(bad.kind === 'invalid' && bad.errors[0]).toMatch(/^not valid JSON \(/);
    const built = parseConstructTaskParam(encodeURIComponent(JSON.stringify(builtInConstructTask('projection-dot-scale'))));
    expect(built.kind === 'ok' && [built.builtIn, built.spec.id]).toEqual([false, 'projection-dot-scale']);
    expect(parseConstructTaskParam(' projection-dot-scale ')).toMatchObject({ kind: 'ok', builtIn: true });
  });
});
