// The editing operations: pure (the old construction never changes), checked like a parsed
// file, and setValue keeps the graph so a drag re-evaluates only the dependents.
import { describe, expect, it } from 'vitest';
import {
  addDerived, addFree, dependentsOf, emptyConstruction, evaluate, freshId, reevaluate, removeWithDependents, renameObject, replaceObject,
  serialize, setAnswer, setCamera, setDisplay, setValue, type Construction, type EditResult,
} from '../../src/construct';

function ok(r: EditResult): Construction {
  if (r.kind !== 'ok') throw new Error(r.errors.map((e) => e.text).join('\n'));
  return r.construction;
}
const errorOf = (r: EditResult) => (r.kind === 'invalid' ? r.errors.map((e) => e.text).join('; ') : 'accepted');

function base(): Construction {
  let c = emptyConstruction();
  c = ok(addFree(c, { id: 'P', type: 'point', value: [1, 0, 0] }));
  c = ok(addFree(c, { id: 'u', type: 'vector', value: [0, 2, 0], tail: 'P' }));
  c = ok(addDerived(c, { id: 'Q', op: 'translate', args: ['P', 'u'] }));
  c = ok(addDerived(c, { id: 'lu', op: 'length', args: ['u'] }));
  c = ok(addDerived(c, { id: 'd', op: 'vector-between', args: ['P', 'Q'] }));
  return ok(setAnswer(c, 'd'));
}

describe('adding objects', () => {
  it('free and derived objects, with their argument types checked', () => {
    const c = base();
    expect(c.objects.map((o) => o.id)).toEqual(['P', 'u', 'Q', 'lu', 'd']);
    expect(errorOf(addDerived(c, { id: 'n', op: 'normalize', args: ['P'] }))).toBe("objects[5].args[0] “n”: normalize's v must be a vector; “P” is a point");
    expect(errorOf(addDerived(c, { id: 'n', op: 'length', args: ['nope'] }))).toMatch(/“nope” is not an object/);
    expect(errorOf(addFree(c, { id: 'P', type: 'point', value: [0, 0, 0] }))).toMatch(/ids must be unique/);
    expect(errorOf(addFree(c, { id: 'n', op: 'length', args: ['u'] }))).toMatch(/not an op/);
    expect(errorOf(addDerived(c, { id: 'n', type: 'point', value: [0, 0, 0] }))).toMatch(/names an op/);
  });
  it('a rewiring that would make a cycle is refused', () => {
    expect(errorOf(replaceObject(base(), 'u', { id: 'u', op: 'vector-between', args: ['P', 'Q'] }))).toMatch(/a cycle: /);
  });
  it('the old construction is unchanged, and frozen', () => {
    const c = base();
    const before = JSON.stringify(c);
    addFree(c, { id: 'k', type: 'scalar', value: 1 });
    expect(JSON.stringify(c)).toBe(before);
    expect(Object.isFrozen(c.objects)).toBe(true);
  });
});

describe('setValue (a drag)', () => {
  it('moves a free object in any value form; the graph is kept, so only dependents re-evaluate', () => {
    const c = base();
    const e0 = evaluate(c);
    const next = ok(setValue(c, 'u', [0, 0, 3]));
    const e1 = reevaluate(e0, next, ['u']);
    expect(e1.reevaluated).toBe(3);
    expect(e1.get('Q')).toEqual({ kind: 'ok', type: 'point', value: [1, 0, 3] });
    expect(e1.get('lu')).toEqual({ kind: 'ok', type: 'scalar', value: 3 });
  });
  it('refuses a derived object, a bad value, a scalar out of its range', () => {
    let c = base();
    expect(errorOf(setValue(c, 'Q', [0, 0, 0]))).toBe('“Q”: is computed by translate: only a free object has a value to set');
    expect(errorOf(setValue(c, 'P', [0, NaN, 0]))).toBe('“P”: y: NaN is not a finite number');
    expect(errorOf(setValue(c, 'zz', 1))).toBe('“zz”: no such object');
    c = ok(addFree(c, { id: 'k', type: 'scalar', value: 1, min: 0, max: 2 }));
    expect(errorOf(setValue(c, 'k', 3))).toBe('“k”: 3 is outside its range [0, 2]');
    expect(ok(setValue(c, 'k', 2)).objects.at(-1)).toMatchObject({ value: 2, min: 0, max: 2 });
  });
  it('in 2D keeps z at 0', () => {
    const c = ok(addFree(emptyConstruction(2), { id: 'P', type: 'point', value: [1, 1] }));
    expect(errorOf(setValue(c, 'P', [1, 1, 1]))).toMatch(/every z is 0/);
    expect(ok(setValue(c, 'P', [2, 3])).objects[0]).toMatchObject({ value: [2, 3, 0] });
  });
});

describe('rename, display fields, answer, camera', () => {
  it('renames the id and every reference (arguments, tail, answer)', () => {
    const c = ok(renameObject(base(), 'P', 'A'));
    expect(serialize(c)).toMatchObject({
      answer: 'd',
      objects: [{ id: 'A' }, { id: 'u', tail: 'A' }, { id: 'Q', args: ['A', 'u'] }, { id: 'lu' }, { id: 'd', args: ['A', 'Q'] }],
    });
    expect(ok(renameObject(base(), 'd', 'e')).answer).toBe('e');
    expect(errorOf(renameObject(base(), 'P', 'u'))).toMatch(/that id is taken/);
    expect(errorOf(renameObject(base(), 'P', 'a b'))).toMatch(/is not an id/);
  });
  it('sets and clears label, colour and hidden', () => {
    const c = ok(setDisplay(base(), 'Q', { label: 'P + u', color: 'result', hidden: true }));
    expect(c.objects[2]).toEqual({ id: 'Q', op: 'translate', args: ['P', 'u'], label: 'P + u', color: 'result', hidden: true });
    expect(ok(setDisplay(c, 'Q', { label: null, hidden: false })).objects[2]).toEqual({ id: 'Q', op: 'translate', args: ['P', 'u'], color: 'result' });
    expect(errorOf(setDisplay(c, 'Q', { color: 'not a colour' }))).toMatch(/color/);
  });
  it('answer and camera', () => {
    expect(ok(setAnswer(base(), null)).answer).toBeUndefined();
    expect(errorOf(setAnswer(base(), 'x'))).toMatch(/no such object/);
    expect(ok(setCamera(base(), { position: [1, 2, 3] })).camera).toEqual({ position: [1, 2, 3] });
  });
});

describe('delete: the dependents first', () => {
  it('dependentsOf lists what depends on an object, in evaluation order', () => {
    expect(dependentsOf(base(), 'P')).toEqual(['Q', 'd']);
    expect(dependentsOf(base(), 'u')).toEqual(['Q', 'lu', 'd']);
    expect(dependentsOf(base(), 'd')).toEqual([]);
  });
  it('removeWithDependents takes them along; a vector loses the tail of a removed point; the answer is unmarked', () => {
    const { construction, removed } = removeWithDependents(base(), 'P');
    expect(removed).toEqual(['P', 'Q', 'd']);
    expect(construction.objects.map((o) => o.id)).toEqual(['u', 'lu']);
    expect(construction.objects[0]).not.toHaveProperty('tail');
    expect(construction.answer).toBeUndefined();
    expect(removeWithDependents(base(), 'nope').removed).toEqual([]);
  });
});

describe('freshId', () => {
  it('the prefix, else the first free number', () => {
    expect(freshId(base(), 'R')).toBe('R');
    expect(freshId(base(), 'P')).toBe('P1');
  });
});
