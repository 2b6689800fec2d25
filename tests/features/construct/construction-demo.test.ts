// A construction as a demo: its readouts are the evaluation's values, and a drag of a handle
// (apply, then evaluate) gives what the demo computes from the state the shell would hold
// after the same drag (a point input's new position, a vector input's tip minus its base).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { constructionFromDemo, demosWithConstructions, evaluate, isDerived, type Construction } from '../../../src/construct';
import type { Vec3 } from '../../../src/core/types';
import type { DemoDefinition, DemoState, InputSpec } from '../../../src/demos/types';
import { defaultState } from '../../../src/demos/state';
import { constructionDemo, constructionState, readoutOf, type ConstructionRun } from '../../../src/features/construct/construction-demo';
import { handlesOf, type Handle } from '../../../src/features/construct/handles';
import { build, constructionArb, MIXED, MIXED_2D } from './fixture';

/** What evaluate() gives, as readouts. */
function expectedReadouts(c: Construction) {
  const e = evaluate(c);
  return Object.fromEntries(c.objects.map((o) => {
    const r = e.get(o.id)!;
    return [o.id, r.kind === 'ok' ? readoutOf(r.type, r.value, c.dimension) : null];
  }));
}

function run(demo: DemoDefinition<ConstructionRun>, state: DemoState) {
  const r = demo.compute(state);
  return { run: r, readouts: demo.readouts(state, r) };
}

/** The state the shell holds after dragging the input of `h` to `to` (math coordinates, 3 entries). */
function dragged(demo: DemoDefinition<ConstructionRun>, state: DemoState, h: Handle, to: Vec3): DemoState {
  const input = demo.inputs.find((i) => i.name === h.name)!;
  const dim = demo.dim;
  const cut = (v: readonly number[]) => v.slice(0, dim);
  if (input.kind === 'point') return { ...state, [h.name]: cut(to) };
  if (input.kind !== 'vector') throw new Error(`${h.name} is a ${input.kind} input`);
  const from = input.from === undefined ? [0, 0, 0] : typeof input.from === 'string' ? state[input.from] as number[] : input.from;
  return { ...state, [h.name]: cut(to.map((x, i) => x - (from[i] ?? 0))) };
}

function checkDrags(c: Construction, moves: readonly { which: number; to: Vec3 }[]): void {
  const demo = constructionDemo(c);
  const state = defaultState(demo);
  const handles = handlesOf(evaluate(c));
  for (const { which, to } of moves) {
    if (handles.length === 0) return;
    const h = handles[which % handles.length];
    const next = h.apply(c, to);
    const { readouts, run: r } = run(demo, dragged(demo, state, h, to));
    if (next === c) {
      // Refused by the format: the demo keeps the value too, and says so.
      expect(r.refused.map((x) => x.id)).toContain(h.objectId);
      expect(readouts).toEqual(expectedReadouts(c));
    } else expect(readouts, h.name).toEqual(expectedReadouts(next));
  }
}

describe('readoutOf', () => {
  it('numbers as they are, everything else as one flat tuple (2D: two coordinates per point)', () => {
    expect(readoutOf('scalar', 2.5)).toBe(2.5);
    expect(readoutOf('vector', [1, 2, 0], 2)).toEqual([1, 2]);
    expect(readoutOf('segment', { origin: [1, 2, 3], direction: [4, 5, 6] })).toEqual([1, 2, 3, 4, 5, 6]);
    expect(readoutOf('plane', { normal: [0, 0, 2], d: 4 })).toEqual([0, 0, 2, 4]);
    expect(readoutOf('sphere', { center: [1, 1, 0], radius: 3 }, 2)).toEqual([1, 1, 3]);
    expect(readoutOf('polygon', [[0, 0, 0], [1, 0, 0], [0, 1, 0]], 2)).toEqual([0, 0, 1, 0, 0, 1]);
  });
});

describe('constructionDemo over the demos’ constructions', () => {
  for (const id of demosWithConstructions()) {
    const parsed = constructionFromDemo(id);
    if (parsed.kind !== 'ok') throw new Error(parsed.errors[0].text);
    const c = parsed.construction;
    const demo = constructionDemo(c);

    it(`${id}: in the converted state, its readouts are evaluate()'s values`, () => {
      const state = defaultState(demo);
      expect(state).toEqual(constructionState(evaluate(c)));
      expect(run(demo, state).readouts).toEqual(expectedReadouts(c));
    });

    it(`${id}: dragging each handle (apply, then evaluate) gives what the demo computes from the dragged state`, () => {
      const handles = handlesOf(evaluate(c));
      checkDrags(c, handles.map((_, which) => ({ which, to: [0.5 + which, -1.25, 2] as Vec3 })));
    });
  }
});

describe('constructionDemo over any construction', () => {
  const c = build(MIXED);
  const demo = constructionDemo(c);

  it('declares an input per handle and slider: points, vectors drawn from their bases, scalars with their ranges', () => {
    const by = new Map<string, InputSpec>(demo.inputs.map((i) => [i.name, i]));
    expect(new Set(by.keys()).size).toBe(demo.inputs.length);
    expect(by.get('P')).toMatchObject({ kind: 'point', default: [1, 2, 3], color: 'input' });
    expect(by.get('v')).toMatchObject({ kind: 'vector', default: [1, 2, 2], from: 'P' });
    expect(by.get('u')).not.toHaveProperty('from');
    expect(by.get('π.normal')).toMatchObject({ kind: 'vector', from: 'π.point' });
    expect(by.get('S.surface')).toMatchObject({ kind: 'vector', default: [2, 0, 0], from: 'S.center' });
    expect(by.get('k')).toMatchObject({ kind: 'scalar', default: 2.5, min: 0, max: 5, step: 0.5 });
    expect(by.has('n')).toBe(false);
    expect(demo.dim).toBe(3);
  });

  it('a hidden free object’s inputs are inactive (no handle; the field stays); a derived tail is a fixed base', () => {
    const k = constructionDemo(build([
      { id: 'A', type: 'point', value: [0, 0, 0], hidden: true }, { id: 'w', type: 'vector', value: [1, 0, 0] },
      { id: 'T', op: 'translate', args: ['A', 'w'] }, { id: 'x', type: 'vector', value: [0, 1, 0], tail: 'T' },
    ]));
    const a = k.inputs.find((i) => i.name === 'A')!;
    expect(a.inactive?.({})).toBe(true);
    expect(k.inputs.find((i) => i.name === 'w')!.inactive).toBeUndefined();
    expect(k.inputs.find((i) => i.name === 'x')).toMatchObject({ kind: 'vector', from: [1, 0, 0] });
  });

  it('formula: one line per derived object; an undefined one says why, and the message names its root', () => {
    const state = defaultState(demo);
    const r = demo.compute(state);
    const f = demo.formula(state, r);
    expect(f.lines).toHaveLength(c.objects.filter(isDerived).length);
    expect(f.lines[0]).toMatchObject({ symbolic: 'n = u \\times v' });
    expect(f.lines.at(-1)!.result).toMatch(/^\\text\{.*zero vector/);
    expect(f.tone).toBe('warn');
    expect(f.message).toMatch(/^none is undefined: /);
  });

  it('a refused state (a segment’s two points together) keeps the value and says so; a malformed state is ignored', () => {
    const state = { ...defaultState(demo), 'g.end': [0, 0, 0], P: 'nonsense', k: 99 } as unknown as DemoState;
    const r = demo.compute(state);
    expect(r.refused.map((x) => x.id)).toEqual(['k', 'g']);
    expect(demo.readouts(state, r)).toEqual(expectedReadouts(c));
    expect(demo.formula(state, r).message).toMatch(/g stays where it was: the two points coincide/);
  });

  it('computes incrementally: a move re-evaluates only what depends on it', () => {
    const state = defaultState(demo);
    demo.compute(state);
    const r = demo.compute({ ...state, u: [0, 1, 0] });
    expect(r.evaluation.reevaluated).toBe(3); // n, ku, hidden
    expect(demo.readouts(state, r).n).toEqual([2, 0, -1]);
  });

  it('describe: the construction in words, with its values and why an object is undefined', () => {
    const state = defaultState(demo);
    const text = demo.describe(state, demo.compute(state));
    expect(text).toMatch(/^A 3D construction of 21 objects: 13 free, 8 derived\. P = \(1, 2, 3\); Q = \(4, 0, −1\); u = ⟨3, 1, 0⟩/);
    expect(text).toMatch(/and 13 more\. none is undefined: z is the zero vector/);
  });

  it('draws its drawables', () => {
    const state = defaultState(demo);
    const ds = demo.draw(state, demo.compute(state));
    expect(ds.map((d) => d.key)).toContain('construct:n');
  });

  it('2D: tuples of two numbers, readouts too', () => {
    const two = constructionDemo(build(MIXED_2D, 2));
    const state = defaultState(two);
    expect(two.dim).toBe(2);
    expect(state.P).toEqual([1, 2]);
    expect(two.readouts(state, two.compute(state)).X).toEqual([1, 1]);
  });

  it('property: drags of random handles give the same as apply + evaluate (2D and 3D)', () => {
    const x = fc.integer({ min: -20, max: 20 }).map((n) => n / 4);
    const move = fc.record({ which: fc.nat(), to: fc.tuple(x, x, x) as fc.Arbitrary<Vec3> });
    for (const dim of [2, 3] as const) {
      fc.assert(fc.property(constructionArb(dim), fc.array(move, { minLength: 1, maxLength: 4 }), (k, moves) => checkDrags(k, moves)), { numRuns: 80 });
    }
  });

  it('never throws for odd states', () => {
    expect(() => demo.compute({})).not.toThrow();
    expect(() => demo.compute({ P: [NaN, 1, 2], 'π.normal': [0, 0, 0], 'T.1': [9, 9, 9] })).not.toThrow();
  });
});
