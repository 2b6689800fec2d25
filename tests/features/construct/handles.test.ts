// Drag handles of free objects: what each type offers, and `apply`, which moves one handle
// through setValue (only that object's value changes; the graph is kept; refused moves change
// nothing; 2D stays in z = 0).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { evaluate, reevaluate, setValue, type Construction } from '../../../src/construct';
import type { Vec3 } from '../../../src/core/types';
import { handlesOf, slidersOf, type Handle } from '../../../src/features/construct/handles';
import { build, constructionArb, MIXED, MIXED_2D, ok } from './fixture';

const c = build(MIXED);
const handles = handlesOf(evaluate(c));
const named = (name: string, hs: readonly Handle[] = handles) => {
  const h = hs.find((x) => x.name === name);
  if (!h) throw new Error(`no handle ${name}`);
  return h;
};
const valueOf = (k: Construction, id: string) => (k.objects.find((o) => o.id === id) as { value: unknown }).value;
const coord = fc.integer({ min: -40, max: 40 }).map((n) => n / 4);
const place = fc.tuple(coord, coord, coord) as fc.Arbitrary<Vec3>;

describe('handlesOf', () => {
  it('offers the free objects’ handles in order; derived objects and scalars have none', () => {
    expect(handles.map((h) => h.name)).toEqual([
      'P', 'Q', 'u', 'v', 'l.start', 'l.end', 'r.start', 'r.end', 'g.start', 'g.end', 'π.point', 'π.normal',
      'S.center', 'S.surface', 'T.1', 'T.2', 'T.3', 'T.4', 'z',
    ]);
    expect(new Set(handles.map((h) => h.name)).size).toBe(handles.length);
  });

  it('places them: a vector at its tail + value, a line at its two points, a plane at a point and its normal’s tip, a sphere at its centre and surface', () => {
    expect(named('v')).toMatchObject({ kind: 'tip', position: [2, 4, 5], value: [1, 2, 2], base: [1, 2, 3], baseHandle: 'P' });
    expect(named('u')).toMatchObject({ kind: 'tip', position: [3, 1, 0], base: [0, 0, 0] });
    expect(named('u')).not.toHaveProperty('baseHandle');
    expect(named('g.end')).toMatchObject({ kind: 'point', position: [2, 0, 0] });
    expect(named('π.point')).toMatchObject({ kind: 'point', position: [0, 0, 1] });
    expect(named('π.normal')).toMatchObject({ kind: 'tip', position: [0, 0, 2], value: [0, 0, 1], baseHandle: 'π.point' });
    expect(named('S.surface')).toMatchObject({ kind: 'tip', position: [2, 0, 0], value: [2, 0, 0], baseHandle: 'S.center' });
    expect(named('g.end').description).toBe('end of segment g');
  });

  it('marks the handles of a hidden object', () => {
    const k = build([{ id: 'A', type: 'point', value: [0, 0, 0], hidden: true }, { id: 'B', type: 'point', value: [1, 0, 0] }]);
    expect(handlesOf(evaluate(k)).map((h) => [h.name, h.hidden])).toEqual([['A', true], ['B', false]]);
  });

  it('sliders for free scalars: their own range, or one around the value', () => {
    expect(slidersOf(c)).toEqual([
      { id: 'k', description: 'number k', value: 2.5, min: 0, max: 5, step: 0.5 },
      { id: 'm', description: 'number m', value: -4, min: -10, max: 10, step: 0.1 },
    ]);
  });
});

describe('apply', () => {
  it('a point and a vector: the same as setValue', () => {
    expect(named('P').apply(c, [5, 5, 5])).toEqual(ok(setValue(c, 'P', [5, 5, 5])));
    expect(valueOf(named('v').apply(c, [0, 0, 0]), 'v')).toEqual([-1, -2, -3]);
  });

  it('a vector’s tip is measured from where its tail is in the construction it is applied to', () => {
    const moved = named('P').apply(c, [0, 0, 1]);
    expect(valueOf(named('v').apply(moved, [1, 1, 1]), 'v')).toEqual([1, 1, 0]);
  });

  it('a line’s point moves, the other stays; two points together are refused (the construction itself comes back)', () => {
    expect(valueOf(named('g.start').apply(c, [1, 1, 0]), 'g')).toEqual({ origin: [1, 1, 0], direction: [1, -1, 0] });
    expect(valueOf(named('g.end').apply(c, [0, 3, 0]), 'g')).toEqual({ origin: [0, 0, 0], direction: [0, 3, 0] });
    expect(named('g.end').apply(c, [0, 0, 0])).toBe(c);
  });

  it('a plane: its point moves it along, its normal’s tip turns it about the point', () => {
    expect(valueOf(named('π.point').apply(c, [3, 3, 4]), 'π')).toEqual({ normal: [0, 0, 1], d: 4 });
    expect(valueOf(named('π.normal').apply(c, [1, 0, 1]), 'π')).toEqual({ normal: [1, 0, 0], d: 0 });
    expect(named('π.normal').apply(c, [0, 0, 1])).toBe(c);
  });

  it('a sphere: the centre carries it, the surface point sets the radius', () => {
    expect(valueOf(named('S.center').apply(c, [1, 1, 1]), 'S')).toEqual({ center: [1, 1, 1], radius: 2 });
    expect(valueOf(named('S.surface').apply(c, [0, 3, 4]), 'S')).toEqual({ center: [0, 0, 0], radius: 5 });
  });

  it('a polygon vertex moves within the polygon’s plane (3D), so it stays flat', () => {
    expect(valueOf(named('T.2').apply(c, [2, -1, 7]), 'T')).toEqual([[-1, -1, 1], [2, -1, 1], [1, 1, 1], [-1, 1, 1]]);
  });

  it('2D: z is set to 0', () => {
    const two = build(MIXED_2D, 2);
    const hs = handlesOf(evaluate(two));
    expect(valueOf(named('P', hs).apply(two, [1, 1, 9]), 'P')).toEqual([1, 1, 0]);
    expect(valueOf(named('u', hs).apply(two, [5, 5, 9]), 'u')).toEqual([1, 5, 0]);
  });

  it('a handle of an object no longer there, or of another type now, changes nothing', () => {
    const other = build([{ id: 'P', type: 'vector', value: [1, 0, 0] }]);
    expect(named('P').apply(other, [1, 1, 1])).toBe(other);
    expect(named('l.end').apply(other, [1, 1, 1])).toBe(other);
  });

  it('property: a drag changes only its object’s value, keeps the graph, and puts the handle where it was dragged', () => {
    for (const dim of [2, 3] as const) {
      fc.assert(fc.property(constructionArb(dim), fc.nat(), place, (k, which, to) => {
        const e = evaluate(k);
        const hs = handlesOf(e);
        if (hs.length === 0) return;
        const h = hs[which % hs.length];
        const next = h.apply(k, to);
        if (next === k) return; // refused (e.g. the two points of a line together)
        next.objects.forEach((o, i) => { if (o.id !== h.objectId) expect(o).toBe(k.objects[i]); });
        const again = reevaluate(e, next, [h.objectId]);
        expect(again.reevaluated).toBeLessThan(k.objects.length);
        expect(again.toJSON()).toEqual(evaluate(next).toJSON());
        const moved = handlesOf(again).find((x) => x.name === h.name)!;
        const target: Vec3 = dim === 2 ? [to[0], to[1], 0] : to;
        const near = (a: readonly number[], b: readonly number[]) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i], 9));
        const plane = valueOf(next, h.objectId) as { normal: Vec3; d: number };
        const onPlane = (p: Vec3) => expect(plane.normal[0] * p[0] + plane.normal[1] * p[1] + plane.normal[2] * p[2]).toBeCloseTo(plane.d, 9);
        if (h.role === 'point') onPlane(target); // the plane moves across to the place
        else if (h.role === 'normal') { onPlane(h.base!); near(plane.normal, target.map((x, i) => x - h.base![i])); }
        else if (h.role === 'surface') expect(Math.hypot(...moved.value)).toBeCloseTo(Math.hypot(...target.map((x, i) => x - moved.base![i])), 9);
        else if (h.role === 'vertex' && dim === 3) return; // moved within the polygon's plane
        else near(moved.position, target);
      }), { numRuns: 150 });
    }
  });
});
