// The pure parts of embedding, sharing and exporting, in Node: link options (camera, layout,
// unknown keys), link formatting, the iframe snippet's escaping, postMessage validation,
// state files, mount option checks and the value limits of states from outside.
import { describe, expect, it } from 'vitest';
import { escapeAttribute, formatCamera, formatLink, iframeSnippet, linkUrl } from '../../src/shell/links/format-link';
import { parseCamera, parseLink, parseOrigin } from '../../src/shell/links/parse-link';
import { parseParentMessage } from '../../src/surfaces/embed/messages';
import { normalizeOptions } from '../../src/surfaces/create-lab';
import { validatePartial } from '../../src/shell/state/state';
import type { DemoDefinition } from '../../src/demos/types';
import { fileName, makeStateFile, parseStateFile } from '../../src/shell/links/files';

describe('cameras in links', () => {
  it('reads six numbers or { position, target }, and refuses everything else with a reason', () => {
    expect(parseCamera('1,2,3,0,0.5,-1')).toEqual({ ok: true, value: { position: [1, 2, 3], target: [0, 0.5, -1] } });
    expect(parseCamera({ position: [1, 2, 3], target: [0, 0, 0] })).toEqual({ ok: true, value: { position: [1, 2, 3], target: [0, 0, 0] } });
    for (const bad of ['1,2,3', '1,2,3,4,5,6,7', '1,2,x,0,0,0', 'NaN,0,0,0,0,0', '1e999,0,0,0,0,0', '1e7,0,0,0,0,0', '1,1,1,1,1,1', '', '0x10,0,0,0,0,0',
      { position: [1, 2], target: [0, 0, 0] }, { position: [1, 2, NaN], target: [0, 0, 0] }, null, 5, [1, 2, 3, 4, 5, 6]]) {
      expect(parseCamera(bad).ok, JSON.stringify(bad)).toBe(false);
    }
  });

  it('formats with 4 decimals and round-trips', () => {
    const c = { position: [1.234567, -0.00001, 10] as const, target: [0, 0, -2.5] as const };
    expect(formatCamera(c)).toBe('1.2346,0,10,0,0,-2.5');
    expect(parseCamera(formatCamera(c))).toEqual({ ok: true, value: { position: [1.2346, 0, 10], target: [0, 0, -2.5] } });
  });
});

describe('parseLink', () => {
  it('reads the lab link: demo, state, world, camera; embed options are unknown keys there', () => {
    const h = formatLink({ demo: 'ray-sphere', state: { r: 2 }, world: { handedness: 'left', up: 'y' }, camera: { position: [1, 2, 3], target: [0, 0, 0] } });
    expect(h).toBe('#demo=ray-sphere&state=%7B%22r%22%3A2%7D&world=left&camera=1,2,3,0,0,0');
    const p = parseLink(h, 'lab');
    expect(p).toMatchObject({ demo: 'ray-sphere', state: { r: 2 }, world: { handedness: 'left' }, camera: { position: [1, 2, 3], target: [0, 0, 0] }, problems: [] });
    expect(parseLink(`${h}&panel=none&foo=1`, 'lab').problems).toEqual(['the unknown option “panel”', 'the unknown option “foo”']);
  });

  it('reads the embed options, with defaults and a reason for each bad value', () => {
    const h = formatLink({ demo: 'x', state: {}, world: { handedness: 'right', up: 'y' }, layout: { panel: false, controls: false, readonly: true } });
    expect(h).toBe('#demo=x&state=%7B%7D&panel=none&controls=none&readonly');
    expect(parseLink(h, 'embed').layout).toEqual({ panel: false, controls: false, readonly: true, preserveDrawingBuffer: false });
    expect(parseLink('#demo=x', 'embed').layout).toEqual({ panel: true, controls: true, readonly: false, preserveDrawingBuffer: false });
    expect(parseLink('#demo=x&readonly=false&panel=formula', 'embed').layout).toEqual({ panel: true, controls: true, readonly: false, preserveDrawingBuffer: false });
    const bad = parseLink('#demo=x&panel=<b>&readonly=maybe&origin=javascript:alert(1)&camera=1&%E0%A4%A=2', 'embed');
    expect(bad.layout).toEqual({ panel: true, controls: true, readonly: false, preserveDrawingBuffer: false });
    expect(bad.origin).toBeUndefined();
    expect(bad.camera).toBeUndefined();
    expect(bad.problems).toHaveLength(5);
    expect(bad.problems.join(' ')).toContain('panel=<b>');
  });

  it('keeps the drawing buffer only when a link asks (a page that reads the canvas itself)', () => {
    const h = formatLink({ demo: 'x', state: {}, world: { handedness: 'right', up: 'y' }, layout: { preserveDrawingBuffer: true } });
    expect(h).toBe('#demo=x&state=%7B%7D&preserve-drawing-buffer');
    expect(parseLink(h, 'embed').layout.preserveDrawingBuffer).toBe(true);
    expect(parseLink('#demo=x&preserve-drawing-buffer=false', 'embed').layout.preserveDrawingBuffer).toBe(false);
    expect(parseLink('#demo=x&preserve-drawing-buffer=later', 'embed').problems.join(' ')).toContain('preserve-drawing-buffer=later');
    expect(parseLink('#demo=x&preserve-drawing-buffer', 'lab').problems).toEqual(['the unknown option “preserve-drawing-buffer”']);
  });

  it('accepts an origin only in its exact form', () => {
    expect(parseOrigin('https://course.example.org')).toBe('https://course.example.org');
    expect(parseOrigin('http://127.0.0.1:8080')).toBe('http://127.0.0.1:8080');
    for (const bad of ['https://a.org/path', 'javascript:alert(1)', 'file:///x', '*', 'null', 'https://a.org?x']) expect(parseOrigin(bad), bad).toBeNull();
  });

  it('never throws on junk', () => {
    for (const junk of ['#', '#&&&', '#=', '#demo', '#demo=&state=', '#%', '#state=%7B&camera=,,,,,', `#${'a='.repeat(5000)}`]) {
      expect(() => parseLink(junk, 'embed')).not.toThrow();
    }
  });
});

describe('snippets', () => {
  it('escapes what goes into attributes', () => {
    expect(escapeAttribute(`a"b'c<d>&e`)).toBe('a&quot;b&#39;c&lt;d&gt;&amp;e');
    const s = iframeSnippet('https://x.org/embed.html#demo=a&state=%7B%7D', 'A "quoted" <title>');
    expect(s).toBe('<iframe src="https://x.org/embed.html#demo=a&amp;state=%7B%7D" title="A &quot;quoted&quot; &lt;title&gt;" width="100%" height="480" '
      + 'style="border: 0; max-width: 960px" loading="lazy" allow="clipboard-write"></iframe>');
    expect(linkUrl('https://x.org/lab/#demo=old', '#demo=new')).toBe('https://x.org/lab/#demo=new');
  });
});

describe('postMessage validation', () => {
  it('accepts the two request shapes', () => {
    expect(parseParentMessage({ type: 'vector-lab:get-state' })).toEqual({ type: 'vector-lab:get-state' });
    expect(parseParentMessage({ type: 'vector-lab:get-state', requestId: 'a' })).toEqual({ type: 'vector-lab:get-state', requestId: 'a' });
    expect(parseParentMessage({ type: 'vector-lab:set-state', state: { r: 1 }, requestId: 3 })).toEqual({ type: 'vector-lab:set-state', state: { r: 1 }, requestId: 3 });
  });

  it('ignores everything else', () => {
    const bad: unknown[] = [
      undefined, null, 'vector-lab:get-state', 1, [], [{ type: 'vector-lab:get-state' }], new Date(), new Map(),
      { type: 'vector-lab:eval', code: 'x' }, { type: 'vector-lab:get-state', x: 1 }, { type: 'vector-lab:get-state', state: {} },
      { type: 'vector-lab:set-state' }, { type: 'vector-lab:set-state', state: null }, { type: 'vector-lab:set-state', state: [1] },
      { type: 'vector-lab:set-state', state: 'r=1' }, { type: 'vector-lab:set-state', state: new Date() },
      { type: 'vector-lab:set-state', state: {}, requestId: {} }, { type: 'vector-lab:set-state', state: {}, requestId: NaN },
      { type: 'vector-lab:set-state', state: {}, requestId: 'x'.repeat(201) },
      { type: 'vector-lab:set-state', state: Object.fromEntries(Array.from({ length: 300 }, (_, i) => [`k${i}`, 1])) },
      { type: 'VECTOR-LAB:GET-STATE' }, { type: 1 }, Object.create({ type: 'vector-lab:get-state' }),
    ];
    for (const m of bad) expect(parseParentMessage(m)).toBeNull();
    const throwing = { get type() { throw new Error('boom'); } };
    expect(parseParentMessage(throwing)).toBeNull();
  });
});

describe('state files', () => {
  it('round-trips and refuses other files with a reason', () => {
    const f = makeStateFile('ray-sphere', { r: 2 }, { handedness: 'left', up: 'z' }, null);
    expect(parseStateFile(JSON.stringify(f))).toEqual({ ok: true, file: { demo: 'ray-sphere', state: { r: 2 }, world: { handedness: 'left', up: 'z' }, camera: undefined } });
    expect(parseStateFile('{').ok).toBe(false);
    expect(parseStateFile('[]').ok).toBe(false);
    expect(parseStateFile('{"format":"x"}').ok).toBe(false);
    expect(parseStateFile(JSON.stringify({ ...f, version: 2 }))).toEqual({ ok: false, reason: 'the file was written by a newer version of the lab' });
    expect(parseStateFile(JSON.stringify({ ...f, demo: 3 })).ok).toBe(false);
    expect(parseStateFile(' '.repeat(1_000_001)).ok).toBe(false);
    expect(fileName('ray-sphere', '.png')).toBe('ray-sphere.png');
    expect(fileName('../<x>', '.json')).toBe('x.json');
  });
});

describe('mount options', () => {
  it('keeps the good options and says what it ignored', () => {
    expect(normalizeOptions({ demo: 'a', state: '{"r":2}', panel: 'none', controls: false, readonly: true, world: 'left', up: 'z', camera: '1,2,3,0,0,0' }))
      .toEqual({ demo: 'a', state: { r: 2 }, layout: { panel: false, controls: false, readonly: true, preserveDrawingBuffer: false }, world: { handedness: 'left', up: 'z' }, camera: { position: [1, 2, 3], target: [0, 0, 0] }, notes: [] });
    const n = normalizeOptions({ demo: 5, state: '{', panel: 'x', readonly: 'yes', world: 'up', up: 1, camera: 'a', extra: 1 });
    expect(n.demo).toBeNull();
    expect(n.state).toBeUndefined();
    expect(n.layout).toEqual({ panel: true, controls: true, readonly: false, preserveDrawingBuffer: false });
    expect(n.notes[0]).toMatch(/^Ignored the unknown option “extra”, demo=5 .*panel=“x”.*readonly=“yes”.*the camera .*world=“up”.*up=1/);
    expect(n.notes[1]).toMatch(/not valid JSON/);
    for (const junk of [null, undefined, 3, 'ray-sphere', []]) expect(normalizeOptions(junk).demo).toBeNull();
  });

  it('says that a demo, its state and (without a task) a persist key beside a construction are not used', () => {
    const c = { version: 1, dimension: 3, objects: [] };
    const n = normalizeOptions({ construction: c, demo: 'ray-sphere', state: { r: 2 }, persist: 'k' });
    expect([n.demo, n.state, n.construction]).toEqual([null, undefined, c]);
    expect(n.notes).toEqual(['Ignored demo=“ray-sphere”, the state, persist (a construction is shown instead).']);
    expect(normalizeOptions({ construction: c, task: 'plane-normal', persist: 'k' }).notes).toEqual([]);
    expect(normalizeOptions({ construction: c }).notes).toEqual([]);
  });
});

describe('values from outside', () => {
  const demo: DemoDefinition<null> = {
    id: 't', title: 't', part: 1, topics: [], explanation: '', dim: 2,
    inputs: [
      { kind: 'point', name: 'A', description: 'a', default: [1, 2] },
      { kind: 'scalar', name: 'k', description: 'k', default: 1, min: 0, max: 2, step: 0.1 },
    ],
    compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}), describe: () => 'a test demo',
  };
  it('refuses huge numbers and reports clamped scalars', () => {
    const r = validatePartial(demo, { A: [1e7, 0], k: 1e300 });
    expect(r.values).toEqual({});
    expect(r.rejected.map((x) => x.reason)).toEqual(['too large (beyond ±1000000)', 'too large (beyond ±1000000)']);
    const c = validatePartial(demo, { A: [1e6, -1e6], k: 5 });
    expect(c.values).toEqual({ A: [1e6, -1e6], k: 2 });
    expect(c.clamped).toEqual([{ name: 'k', reason: 'clamped to 2, its range is [0, 2]' }]);
  });
});
