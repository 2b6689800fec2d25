// The lab's state and history (src/shell/state/session.ts): one undo entry per gesture or edit, and
// planar inputs kept in z = 0 whatever the edit.
import { describe, expect, it } from 'vitest';
import type { DemoDefinition } from '../../../src/demos/types';
import { DemoSession } from '../../../src/shell/state/session';
import { defaultState, enforcePlanar } from '../../../src/shell/state/state';

// describe() is required of demos on newer branches; spread in, it fits either contract.
const text = { describe: () => 'a test demo' };
const demo: DemoDefinition<null> = {
  ...text,
  id: 'flat', title: 'Flat', part: 1, topics: [3], explanation: '', dim: 3,
  inputs: [
    { name: 'mode', description: 'mode', kind: 'choice', default: '2D', options: [{ value: '2D', label: '2D' }, { value: '3D', label: '3D' }] },
    { name: 'u', description: 'u', kind: 'vector', default: [1, 2, 0], planar: (s) => s.mode !== '3D' },
    { name: 'p', description: 'p', kind: 'point', default: [0, 0, 1] },
  ],
  compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}),
};

describe('DemoSession', () => {
  it('a discrete edit is one undo entry; undo and redo walk it', () => {
    const s = new DemoSession();
    s.open(demo, defaultState(demo));
    expect(s.edit({ p: [1, 1, 1] }, false).changed).toBe(true);
    expect(s.canUndo).toBe(true);
    expect(s.undo()).toBe(true);
    expect(s.state.p).toEqual([0, 0, 1]);
    expect(s.redo()).toBe(true);
    expect(s.state.p).toEqual([1, 1, 1]);
    expect(s.edit({ p: [1, 1, 1] }, false).changed, 'no change, no entry').toBe(false);
  });

  it('a locked input keeps its value whoever edits it: refused (and said), the other values applied', () => {
    const s = new DemoSession();
    s.open(demo, defaultState(demo));
    const before = s.state.p;
    s.lock(new Set(['p']));
    const r = s.edit({ p: [9, 9, 9], u: [4, 5, 0] }, false);
    expect(r).toEqual({ changed: true, refused: ['p'] });
    expect(s.state.p).toEqual(before);
    expect(s.state.u).toEqual([4, 5, 0]);
    // Its own value again is no refusal (a whole state sent back with the locked value in it).
    expect(s.edit({ p: before, u: [4, 5, 0] }, false)).toEqual({ changed: false, refused: [] });
    // A gesture cannot move it either, and the locks go with the demo.
    s.edit({ p: [7, 7, 7] }, true);
    expect(s.state.p).toEqual(before);
    s.open(demo, defaultState(demo));
    expect(s.locked.size).toBe(0);
  });

  it('a gesture of continuous edits is one entry; a cancelled gesture puts the start back', () => {
    const s = new DemoSession();
    s.open(demo, defaultState(demo));
    s.beginGesture();
    s.edit({ p: [1, 0, 1] }, true);
    s.edit({ p: [2, 0, 1] }, true);
    expect(s.commit()).toBe(true);
    expect(s.undo()).toBe(true);
    expect(s.state.p).toEqual([0, 0, 1]);
    expect(s.undo()).toBe(false);
    s.beginGesture();
    s.edit({ p: [5, 5, 5] }, true);
    expect(s.cancelGesture()).toBe(true);
    expect(s.state.p).toEqual([0, 0, 1]);
  });

  it('keeps a planar input in z = 0: on open, on an edit, and when an edit makes it planar', () => {
    const s = new DemoSession();
    s.open(demo, { ...defaultState(demo), u: [1, 2, 3] });
    expect(s.state.u).toEqual([1, 2, 0]);
    s.edit({ u: [4, 5, 6] }, false);
    expect(s.state.u).toEqual([4, 5, 0]);
    s.edit({ mode: '3D', u: [4, 5, 6] }, false);
    expect(s.state.u).toEqual([4, 5, 6]);
    s.edit({ mode: '2D' }, false);
    expect(s.state.u).toEqual([4, 5, 0]);
    expect(s.state.p, 'other inputs keep their z').toEqual([0, 0, 1]);
  });
});

describe('enforcePlanar', () => {
  it('returns the same object when nothing changes, and a throwing predicate counts as not planar', () => {
    const state = defaultState(demo);
    expect(enforcePlanar(demo, state)).toBe(state);
    const throwing: DemoDefinition<null> = { ...demo, inputs: [{ name: 'u', description: 'u', kind: 'vector', default: [1, 2, 3], planar: () => { throw new Error('x'); } }] };
    expect(enforcePlanar(throwing, { u: [1, 2, 3] })).toEqual({ u: [1, 2, 3] });
  });
});
