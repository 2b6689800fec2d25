// The picture of a construction: one drawable per shown, defined object, keyed by its id,
// labelled and coloured by its role; 2D constructions in z = 0.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { evaluate, setDisplay, setValue } from '../../../src/construct';
import { constructionDrawables, drawableKey, objectIdOfKey, type ConstructDrawable } from '../../../src/features/construct/drawables';
import { build, constructionArb, MIXED, MIXED_2D, ok } from './fixture';

const byId = (ds: readonly ConstructDrawable[]) => new Map(ds.map((d) => [d.objectId, d]));

/** Every coordinate tuple a drawable holds. */
function tuplesOf(d: ConstructDrawable): (readonly number[])[] {
  return Object.values(d).flatMap((v) => (Array.isArray(v) ? (typeof v[0] === 'number' ? [v] : v.filter(Array.isArray)) : []));
}

describe('constructionDrawables', () => {
  const c = build(MIXED);
  const e = evaluate(c);
  const drawn = constructionDrawables(e);
  const d = byId(drawn);

  it('draws each shown, defined object once, keyed by its id; hidden and undefined ones are left out', () => {
    expect(d.has('hidden')).toBe(false);
    expect(e.get('none')!.kind).toBe('undefined');
    expect(d.has('none')).toBe(false);
    // z is the zero vector: nothing to draw; free scalars (sliders) have no place.
    expect([...d.keys()].sort()).toEqual(['F', 'H', 'P', 'Q', 'S', 'T', 'd', 'g', 'ku', 'l', 'n', 'r', 'u', 'v', 'w', 'π'].sort());
    for (const x of drawn) expect(objectIdOfKey(x.key!)).toBe(x.objectId);
    expect(new Set(drawn.map((x) => x.key)).size).toBe(drawn.length);
  });

  it('a vector made of vectors drawn from one point starts at that point (u × v of two vectors from P), else at the origin', () => {
    const shared = byId(constructionDrawables(evaluate(build([
      { id: 'P', type: 'point', value: [1, 2, 3] },
      { id: 'a', type: 'vector', value: [1, 0, 0], tail: 'P' },
      { id: 'b', type: 'vector', value: [0, 1, 0], tail: 'P' },
      { id: 'c', type: 'vector', value: [0, 0, 1] },
      { id: 'k', type: 'scalar', value: 2 },
      { id: 'n', op: 'cross', args: ['a', 'b'] },
      { id: 'm', op: 'scale', args: ['n', 'k'] },
      { id: 'o', op: 'cross', args: ['a', 'c'] },
    ]))));
    expect(shared.get('n')).toMatchObject({ kind: 'arrow', from: [1, 2, 3], to: [1, 2, 4] });
    expect(shared.get('m')).toMatchObject({ kind: 'arrow', from: [1, 2, 3], to: [1, 2, 5] });
    expect(shared.get('o')).toMatchObject({ kind: 'arrow', from: [0, 0, 0] });
  });

  it('draws each type as its shape', () => {
    expect(d.get('P')).toMatchObject({ kind: 'point', at: [1, 2, 3], label: 'P', color: 'input' });
    expect(d.get('u')).toMatchObject({ kind: 'arrow', from: [0, 0, 0], to: [3, 1, 0] });
    expect(d.get('v')).toMatchObject({ kind: 'arrow', from: [1, 2, 3], to: [2, 4, 5] });
    expect(d.get('w')).toMatchObject({ kind: 'arrow', from: [1, 2, 3], to: [4, 0, -1], color: 'result' });
    expect(d.get('l')).toMatchObject({ kind: 'line', origin: [0, 0, 0], direction: [1, 1, 0] });
    expect(d.get('l')).not.toHaveProperty('ray');
    expect(d.get('r')).toMatchObject({ kind: 'line', ray: true });
    expect(d.get('g')).toMatchObject({ kind: 'segment', from: [0, 0, 0], to: [2, 0, 0] });
    expect(d.get('S')).toMatchObject({ kind: 'sphere', center: [0, 0, 0], radius: 2, color: 'surface' });
    expect(d.get('T')).toMatchObject({ kind: 'polygon', vertices: MIXED[11].value });
    expect(d.get('π')).toMatchObject({ kind: 'plane', normal: [0, 0, 1], d: 1 });
  });

  it('labels with the label or id, a scalar with its value at the place of what it measures', () => {
    expect(d.get('n')!.label).toBe('u × v');
    const dist = d.get('d')!;
    expect(dist.kind).toBe('label');
    if (dist.kind !== 'label') return;
    expect(dist.text).toBe('d = 2');
    // Between P (1, 2, 3) and the plane's point nearest the origin (0, 0, 1).
    expect(dist.at).toEqual([0.5, 1, 2]);
  });

  it('colours: free inputs, derived results, intersection points as hits, surfaces, own colours', () => {
    expect(d.get('Q')!.color).toBe('input2');
    expect(d.get('n')!.color).toBe('result');
    expect(d.get('F')!.color).toBe('result');
    expect(d.get('H')!.color).toBe('hit');
    expect(d.get('π')!.color).toBe('surface');
    expect(d.get('g')).toMatchObject({ color: 'input', hex: '#ff8800' });
    expect(d.get('P')).not.toHaveProperty('hex');
  });

  it('sizes a plane around its points: P, and the foot F of P built on it', () => {
    const plane = d.get('π')!;
    if (plane.kind !== 'plane') throw new Error('not a plane');
    expect(plane.center).toEqual([1, 2, 1]);
    expect(plane.size).toBeGreaterThanOrEqual(4);
  });

  it('keeps every key when a value moves (the scene reconciles by key)', () => {
    const moved = constructionDrawables(evaluate(ok(setValue(c, 'u', [0, 4, 1]))));
    expect(moved.map((x) => x.key)).toEqual(drawn.map((x) => x.key));
    const hidden = constructionDrawables(evaluate(ok(setDisplay(c, 'u', { hidden: true }))));
    expect(hidden.map((x) => x.key)).toEqual(drawn.map((x) => x.key).filter((k) => k !== drawableKey('u')));
  });

  it('2D: the fixture in z = 0', () => {
    const two = constructionDrawables(evaluate(build(MIXED_2D, 2)));
    expect(two.length).toBeGreaterThan(8);
    for (const x of two) for (const t of tuplesOf(x)) expect(t[2], `${x.key}`).toBe(0);
  });

  it('property: any construction gives unique keys, only defined shown objects, finite numbers; 2D in z = 0', () => {
    for (const dim of [2, 3] as const) {
      fc.assert(fc.property(constructionArb(dim), (k) => {
        const ev = evaluate(k);
        const ds = constructionDrawables(ev);
        expect(new Set(ds.map((x) => x.key)).size).toBe(ds.length);
        for (const x of ds) {
          const o = k.objects.find((y) => y.id === x.objectId)!;
          expect(o.hidden).toBeFalsy();
          expect(ev.get(o.id)!.kind).toBe('ok');
          for (const t of tuplesOf(x)) {
            expect(t.every(Number.isFinite)).toBe(true);
            // −0 is z = 0 too (a point scaled by a negative number: fast-check found it about one run in 75).
            if (dim === 2) expect(t[2] === 0, `${x.key} z = ${t[2]}`).toBe(true);
          }
        }
      }), { numRuns: 60 });
    }
  });
});
