// evaluate / reevaluate: topological order, undefined results that name their root cause, and
// the incremental update (only what depends on a moved object), equal to a full evaluation.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { evaluate, parseConstruction, reevaluate, setValue, type Construction } from '../../src/construct';

function parse(objects: unknown[], dimension: 2 | 3 = 3): Construction {
  const r = parseConstruction({ version: 1, dimension, objects });
  if (r.kind !== 'ok') throw new Error(r.errors.map((e) => e.text).join('\n'));
  return r.construction;
}

function moved(c: Construction, id: string, value: unknown): Construction {
  const r = setValue(c, id, value);
  if (r.kind !== 'ok') throw new Error(r.errors[0].text);
  return r.construction;
}

describe('evaluate', () => {
  it('objects may come before their arguments: the graph is evaluated in topological order', () => {
    const c = parse([{ id: 'n', op: 'cross', args: ['u', 'v'] }, { id: 'u', type: 'vector', value: [1, 0, 0] }, { id: 'v', type: 'vector', value: [0, 1, 0] }]);
    expect(evaluate(c).get('n')).toEqual({ kind: 'ok', type: 'vector', value: [0, 0, 1] });
    expect(evaluate(c).reevaluated).toBe(1);
  });

  it('an undefined result propagates: every dependent names the root object and its reason, in the core\'s words', () => {
    const c = parse([
      { id: 'u', type: 'vector', value: [1, 2, 0] },
      { id: 'v', type: 'vector', value: [2, 4, 0] },
      { id: 'n', op: 'cross', args: ['u', 'v'] },
      { id: 'nh', op: 'normalize', args: ['n'] },
      { id: 'len', op: 'length', args: ['nh'] },
      { id: 'P', type: 'point', value: [0, 0, 0] },
      { id: 'π', op: 'plane', args: ['P', 'nh'] },
      { id: 'ok', op: 'length', args: ['u'] },
    ]);
    const e = evaluate(c);
    expect(e.get('n')!.kind).toBe('ok');
    const root = e.get('nh')!;
    expect(root).toMatchObject({ kind: 'undefined', type: 'vector', root: 'nh', reason: 'zero-vector', message: 'n is the zero vector: it has no direction, so no unit vector' });
    expect(root.kind === 'undefined' && root.detail).toBe('the zero vector has no direction, so it has no unit vector');
    for (const id of ['len', 'π']) {
      expect(e.get(id)).toMatchObject({ kind: 'undefined', root: 'nh', reason: 'zero-vector', message: 'undefined because nh is undefined: n is the zero vector: it has no direction, so no unit vector' });
    }
    expect(e.get('len')!.type).toBe('scalar');
    expect(e.get('π')!.type).toBe('plane');
    expect(e.get('ok')).toEqual({ kind: 'ok', type: 'scalar', value: Math.hypot(1, 2) });
  });

  it('an intermediate overflow is undefined ("overflow"), never a throw or a NaN', () => {
    const c = parse([
      { id: 'u', type: 'vector', value: [1e15, 1e15, 1e15] },
      { id: 'k', type: 'scalar', value: 1e15 },
      { id: 'a', op: 'scale', args: ['u', 'k'] },
      { id: 'aa', op: 'dot', args: ['a', 'a'] },
      { id: 'b', op: 'scale', args: ['a', 'aa'] },
      { id: 'bb', op: 'dot', args: ['b', 'b'] },
      { id: 'e', op: 'scale', args: ['b', 'bb'] },
      { id: 'f', op: 'scale', args: ['e', 'bb'] },
      { id: 'g', op: 'length', args: ['f'] },
    ]);
    const e = evaluate(c);
    expect(e.get('e')!.kind).toBe('ok');
    expect(e.get('f')).toMatchObject({ kind: 'undefined', root: 'f', reason: 'overflow', message: 'a value lies beyond the floating-point range' });
    expect(e.get('g')).toMatchObject({ kind: 'undefined', root: 'f', reason: 'overflow' });
  });

  it('toJSON and results give every object, in order', () => {
    const c = parse([{ id: 'u', type: 'vector', value: [3, 4, 0] }, { id: 'l', op: 'length', args: ['u'] }]);
    const e = evaluate(c);
    expect(Object.keys(e.toJSON())).toEqual(['u', 'l']);
    expect([...e.results.keys()]).toEqual(['u', 'l']);
    expect(JSON.parse(JSON.stringify(e)).l).toEqual({ kind: 'ok', type: 'scalar', value: 5 });
  });
});

describe('reevaluate', () => {
  const c = parse([
    { id: 'P', type: 'point', value: [1, 0, 0] },
    { id: 'Q', type: 'point', value: [0, 1, 0] },
    { id: 'k', type: 'scalar', value: 2 },
    { id: 'v', op: 'vector-between', args: ['P', 'Q'] },
    { id: 'kv', op: 'scale', args: ['v', 'k'] },
    { id: 'lq', op: 'length', args: ['Q'] },
    { id: 'w', op: 'translate', args: ['P', 'kv'] },
  ]);

  it('moving P recomputes only its dependents (v, kv, w), not lq', () => {
    const e0 = evaluate(c);
    const next = moved(c, 'P', [5, 5, 5]);
    const e1 = reevaluate(e0, next, ['P']);
    expect(e1.reevaluated).toBe(3);
    expect(e1.get('lq')).toBe(e0.get('lq'));
    expect(e1.toJSON()).toEqual(evaluate(next).toJSON());
  });

  it('moving k recomputes kv and w; several moved objects at once recompute the union once', () => {
    const e0 = evaluate(c);
    expect(reevaluate(e0, moved(c, 'k', 3), ['k']).reevaluated).toBe(2);
    const both = moved(moved(c, 'k', 3), 'Q', [0, 0, 1]);
    const e2 = reevaluate(e0, both, ['k', 'Q']);
    expect(e2.reevaluated).toBe(4);
    expect(e2.toJSON()).toEqual(evaluate(both).toJSON());
  });

  it('the old evaluation and construction are unchanged (immutable snapshots)', () => {
    const e0 = evaluate(c);
    const before = JSON.stringify(e0);
    reevaluate(e0, moved(c, 'P', [9, 9, 9]), ['P']);
    expect(JSON.stringify(e0)).toBe(before);
    expect((c.objects[0] as { value: unknown }).value).toEqual([1, 0, 0]);
    expect(Object.isFrozen(e0)).toBe(true);
  });

  it('a structural change falls back to a full evaluation', () => {
    const other = parse([{ id: 'P', type: 'point', value: [1, 0, 0] }, { id: 'l', op: 'length', args: ['P'] }]);
    const e = reevaluate(evaluate(c), other, ['P']);
    expect(e.reevaluated).toBe(1);
    expect(e.get('l')!.kind).toBe('ok');
  });

  it('property: after random moves, the incremental evaluation equals a full one', () => {
    const big = parse([
      { id: 'A', type: 'point', value: [1, 0, 0] },
      { id: 'B', type: 'point', value: [0, 1, 0] },
      { id: 'C', type: 'point', value: [0, 0, 1] },
      { id: 'u', type: 'vector', value: [1, 1, 0] },
      { id: 'r', type: 'scalar', value: 1 },
      { id: 'π', op: 'plane-through', args: ['A', 'B', 'C'] },
      { id: 'N', op: 'normal', args: ['π'] },
      { id: 'ray', op: 'ray', args: ['A', 'u'] },
      { id: 'S', op: 'sphere', args: ['C', 'r'] },
      { id: 'h', op: 'intersect-ray-sphere', args: ['ray', 'S'] },
      { id: 'ht', op: 'intersect-ray-plane-t', args: ['ray', 'π'] },
      { id: 'f', op: 'foot-on-plane', args: ['B', 'π'] },
      { id: 'n2', op: 'normalize', args: ['N'] },
      { id: 'p', op: 'project', args: ['u', 'N'] },
      { id: 'd', op: 'distance-point-plane', args: ['h', 'π'] },
      { id: 'side', op: 'side', args: ['h', 'π'] },
    ]);
    const coord = fc.integer({ min: -3, max: 3 });
    const move = fc.oneof(
      fc.record({ id: fc.constantFrom('A', 'B', 'C', 'u'), value: fc.tuple(coord, coord, coord) }),
      fc.record({ id: fc.constant('r'), value: fc.integer({ min: 0, max: 3 }) }),
    );
    fc.assert(fc.property(fc.array(fc.array(move, { minLength: 1, maxLength: 3 }), { minLength: 1, maxLength: 8 }), (frames) => {
      let cur = big;
      let e = evaluate(big);
      for (const frame of frames) {
        for (const m of frame) cur = moved(cur, m.id, m.value);
        e = reevaluate(e, cur, frame.map((m) => m.id));
        expect(e.toJSON()).toEqual(evaluate(cur).toJSON());
      }
    }), { seed: 7301, numRuns: 200 });
  });
});
