// Constructions in links, options and messages, in Node: `#construct=` read by the lab's and the
// embed's links (the code carried as text, never read by the shell), written instead of
// demo=&state= for a demo that links itself, the `construction` mount option, and the
// vector-lab:get-construction / set-construction messages checked field by field. And the
// action table a mode overrides (Construct mode's undo / redo).
import { describe, expect, it } from 'vitest';
import { ActionTable, type ActionHost } from '../../src/shell/lab/actions';
import { linkTarget } from '../../src/shell/links/address-bar';
import { formatLink } from '../../src/shell/links/format-link';
import { formatHash, parseHash } from '../../src/shell/links/hash';
import { parseLink } from '../../src/shell/links/parse-link';
import { normalizeOptions } from '../../src/surfaces/create-lab';
import { parseParentMessage } from '../../src/surfaces/embed/messages';
import { demos } from '../../src/demos/registry';

const WORLD = { handedness: 'right', up: 'y' } as const;

describe('#construct= links', () => {
  it('are read as text by the lab page and embed.html, with the camera and world options', () => {
    expect(parseHash('#construct=1abc-_&world=left').construct).toBe('1abc-_');
    expect(parseHash('#construct=').construct).toBe('');
    expect(parseHash('#demo=plane')).not.toHaveProperty('construct');
    const p = parseLink('#construct=1xyz&camera=1,2,3,0,0,0&panel=none', 'embed');
    expect(p).toMatchObject({ construct: '1xyz', camera: { position: [1, 2, 3], target: [0, 0, 0] }, layout: { panel: false }, problems: [] });
    expect(parseLink('#construct=1xyz', 'lab').problems).toEqual([]);
    expect(linkTarget('#construct=1xyz&world=left&bogus=1', demos)).toMatchObject({ kind: 'construct', code: '1xyz', world: { handedness: 'left' }, notice: 'Ignored the unknown option “bogus”.' });
    expect(linkTarget('#construct=', demos)).toMatchObject({ kind: 'construct', code: '' });
  });

  it('are written for a demo that links itself, instead of demo= and state=', () => {
    expect(formatHash('construct', { u: [1, 2, 3] }, WORLD, 'construct=1abc')).toBe('#construct=1abc');
    expect(formatHash('construct', { u: [1, 2, 3] }, { handedness: 'left', up: 'z' }, 'construct=1abc')).toBe('#construct=1abc&world=left&up=z');
    expect(formatLink({ demo: 'construct', state: {}, world: WORLD, subject: 'construct=1abc', camera: { position: [1, 2, 3], target: [0, 0, 0] }, layout: { panel: false } }))
      .toBe('#construct=1abc&panel=none&camera=1,2,3,0,0,0');
    expect(formatHash('plane', { a: 1 }, WORLD)).toBe('#demo=plane&state=%7B%22a%22%3A1%7D');
  });
});

describe('the construction mount option', () => {
  it('takes JSON text, an object or a code; refuses other values with a notice; needs no demo', () => {
    expect(normalizeOptions({ construction: '{"version": 1}' }).construction).toBe('{"version": 1}');
    expect(normalizeOptions({ construction: { version: 1 } }).construction).toEqual({ version: 1 });
    const n = normalizeOptions({ construction: 42 });
    expect(n.construction).toBeUndefined();
    expect(n.notes.join(' ')).toContain('construction=42 (expected a construction\'s JSON or a link\'s code)');
    expect(normalizeOptions({ construction: [1] }).notes.join(' ')).toContain('construction=a list');
    expect(normalizeOptions({ construction: '   ' })).not.toHaveProperty('construction');
  });
});

describe('vector-lab:get-construction and vector-lab:set-construction', () => {
  it('are read when well formed', () => {
    expect(parseParentMessage({ type: 'vector-lab:get-construction', requestId: 7 })).toEqual({ type: 'vector-lab:get-construction', requestId: 7 });
    expect(parseParentMessage({ type: 'vector-lab:set-construction', construction: { version: 1 }, requestId: 'a' }))
      .toEqual({ type: 'vector-lab:set-construction', construction: { version: 1 }, requestId: 'a' });
    expect(parseParentMessage({ type: 'vector-lab:set-construction', construction: '1abc' })).toEqual({ type: 'vector-lab:set-construction', construction: '1abc' });
  });
  it('are ignored when malformed: a list, a class instance, a huge text, a stray key, a construction on another type', () => {
    for (const bad of [
      { type: 'vector-lab:set-construction', construction: [1, 2] },
      { type: 'vector-lab:set-construction', construction: new Date() },
      { type: 'vector-lab:set-construction', construction: 'x'.repeat(500_001) },
      { type: 'vector-lab:set-construction' },
      { type: 'vector-lab:set-construction', construction: {}, state: {} },
      { type: 'vector-lab:get-construction', construction: {} },
      { type: 'vector-lab:set-state', state: {}, construction: {} },
      { type: 'vector-lab:get-construction', requestId: { evil: true } },
    ]) expect(parseParentMessage(bad), JSON.stringify(bad).slice(0, 80)).toBeNull();
  });
});

describe('an action a mode overrides', () => {
  const host = (canUndo: boolean) => {
    const ran: string[] = [];
    const h: ActionHost = {
      session: { current: {}, canUndo, canRedo: false }, options: { readonly: false },
      undo: () => (ran.push('lab undo'), true), redo: () => (ran.push('lab redo'), true),
      view: { fit: () => undefined }, edits: { preset: () => undefined, reset: () => undefined },
    };
    return { h, ran };
  };

  it('runs the mode’s own action while it says it can, and the lab’s again once the override ends', () => {
    const { h, ran } = host(false);
    const table = new ActionTable(h);
    expect(table.run('undo')).toBe(false);
    let can = false;
    const off = table.override('undo', () => void ran.push('mode undo'), () => can);
    expect(table.isOverridden('undo')).toBe(true);
    expect(table.overridden('undo')).toBe(false);
    expect(table.run('undo')).toBe(false);
    can = true;
    expect(table.overridden('undo')).toBe(true);
    expect(table.run('undo')).toBe(true);
    expect(table.overridden('redo')).toBeUndefined();
    off();
    expect(table.isOverridden('undo')).toBe(false);
    expect(table.run('undo')).toBe(false); // the lab's: nothing to undo
    expect(ran).toEqual(['mode undo']);
  });

  it('an override without a condition always runs; an older override’s end leaves a newer one', () => {
    const { h, ran } = host(true);
    const table = new ActionTable(h);
    const first = table.override('redo', () => void ran.push('first'));
    table.override('redo', () => void ran.push('second'));
    first();
    expect(table.run('redo')).toBe(true);
    expect(table.run('undo')).toBe(true);
    expect(ran).toEqual(['second', 'lab undo']);
  });
});
