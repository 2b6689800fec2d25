// Undo / redo of constructions: steps, the merge of one drag's moves into one step, the limit,
// and (property) agreement with a plain model of the two stacks.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { setValue, type Construction } from '../../../src/construct';
import { canRedo, canUndo, commit, createHistory, redo, redoLabel, seal, undo, undoLabel } from '../../../src/features/construct/history';
import { build, ok } from './fixture';

const c0 = build([{ id: 'P', type: 'point', value: [0, 0, 0] }]);
const at = (x: number): Construction => ok(setValue(c0, 'P', [x, 0, 0]));

describe('history', () => {
  it('commit, undo, redo; a commit after an undo drops the redo entries', () => {
    let h = createHistory(c0);
    expect(canUndo(h)).toBe(false);
    const c1 = at(1), c2 = at(2), c3 = at(3);
    h = commit(h, c1, { label: 'move P' });
    h = commit(h, c2, { label: 'move P again' });
    expect(undoLabel(h)).toBe('move P again');
    h = undo(h);
    expect(h.present.construction).toBe(c1);
    expect(redoLabel(h)).toBe('move P again');
    h = redo(h);
    expect(h.present.construction).toBe(c2);
    h = commit(undo(h), c3);
    expect(canRedo(h)).toBe(false);
    expect(undo(h).present.construction).toBe(c1);
    expect(undo(undo(undo(h))).present.construction).toBe(c0);
    expect(undo(createHistory(c0))).toEqual(createHistory(c0));
  });

  it('the moves of one drag (one merge key) are one step; another key, a seal or an undo ends it (an undo or redo with nothing to do changes nothing)', () => {
    let h = createHistory(c0);
    for (let x = 1; x <= 5; x++) h = commit(h, at(x), { merge: 'drag-1', label: 'move P' });
    expect(h.past).toHaveLength(1);
    expect(h.present.label).toBe('move P');
    expect(undo(h).present.construction).toBe(c0);
    h = commit(h, at(6), { merge: 'drag-2' });
    expect(h.past).toHaveLength(2);
    h = commit(seal(h), at(7), { merge: 'drag-2' });
    expect(h.past).toHaveLength(3);
    const back = commit(undo(h), at(8), { merge: 'drag-2' });
    expect(back.past).toHaveLength(3);
  });

  it('committing the present changes nothing; the limit drops the oldest steps', () => {
    let h = createHistory(c0, 3);
    expect(commit(h, c0)).toEqual(h);
    for (let x = 1; x <= 5; x++) h = commit(h, at(x));
    expect(h.past.map((e) => e.construction.objects[0])).toEqual([2, 3, 4].map((x) => at(x).objects[0]));
    expect(h.past).toHaveLength(3);
    expect(() => createHistory(c0, 0)).toThrow(/limit must be a positive integer/);
  });

  it('property: agrees with a model of two stacks', () => {
    const op = fc.oneof(
      fc.record({ kind: fc.constant('commit' as const), x: fc.integer({ min: 1, max: 1000 }), merge: fc.option(fc.constantFrom('a', 'b'), { nil: undefined }) }),
      fc.record({ kind: fc.constantFrom('undo' as const, 'redo' as const, 'seal' as const) }),
    );
    fc.assert(fc.property(fc.array(op, { maxLength: 60 }), (ops) => {
      let h = createHistory(c0, 10);
      let past: Construction[] = [], present = c0, future: Construction[] = [];
      let merging: string | null = null;
      for (const o of ops) {
        if (o.kind === 'commit') {
          const c = at(o.x);
          h = commit(h, c, o.merge === undefined ? {} : { merge: o.merge });
          if (o.merge !== undefined && o.merge === merging) present = c;
          else {
            past = [...past, present].slice(-10);
            present = c;
            merging = o.merge ?? null;
          }
          future = [];
        } else if (o.kind === 'undo') {
          h = undo(h);
          if (past.length) { future = [present, ...future]; present = past.at(-1)!; past = past.slice(0, -1); merging = null; }
        } else if (o.kind === 'redo') {
          h = redo(h);
          if (future.length) { past = [...past, present]; present = future[0]; future = future.slice(1); merging = null; }
        } else {
          h = seal(h);
          merging = null;
        }
        expect(h.present.construction).toBe(present);
        expect(h.past.map((e) => e.construction)).toEqual(past);
        expect(h.future.map((e) => e.construction)).toEqual(future);
      }
    }), { numRuns: 200 });
  });
});
