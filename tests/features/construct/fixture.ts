// Shared by the Construct mode tests (not a test file): constructions to work on, and an
// arbitrary (fast-check) of valid constructions with free objects of every kind and derived ones.
import fc from 'fast-check';
import { OPS, accepts, arity, parseConstruction, slotOf, type Construction, type EditResult, type ObjectType } from '../../../src/construct';

/** The construction of these objects, which must parse. */
export function build(objects: readonly object[], dimension: 2 | 3 = 3, extra: object = {}): Construction {
  const r = parseConstruction({ version: 1, dimension, objects, ...extra });
  if (r.kind !== 'ok') throw new Error(r.errors.map((e) => e.text).join('\n'));
  return r.construction;
}

/** The construction of an edit that must succeed. */
export function ok(r: EditResult): Construction {
  if (r.kind !== 'ok') throw new Error(r.errors.map((e) => e.text).join('\n'));
  return r.construction;
}

/** Free objects of every type with a handle (3D), and derived objects over them. */
export const MIXED = [
  { id: 'P', type: 'point', value: [1, 2, 3] },
  { id: 'Q', type: 'point', value: [4, 0, -1], color: 'input2' },
  { id: 'u', type: 'vector', value: [3, 1, 0] },
  { id: 'v', type: 'vector', value: [1, 2, 2], tail: 'P' },
  { id: 'k', type: 'scalar', value: 2.5, min: 0, max: 5, step: 0.5 },
  { id: 'm', type: 'scalar', value: -4 },
  { id: 'l', type: 'line', value: { origin: [0, 0, 0], direction: [1, 1, 0] } },
  { id: 'r', type: 'ray', value: { origin: [0.2, 0.1, 5], direction: [0, 0, -1] } },
  { id: 'g', type: 'segment', value: { origin: [0, 0, 0], direction: [2, 0, 0] }, color: '#ff8800' },
  { id: 'π', type: 'plane', value: { normal: [0, 0, 1], d: 1 } },
  { id: 'S', type: 'sphere', value: { center: [0, 0, 0], radius: 2 } },
  { id: 'T', type: 'polygon', value: [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]] },
  { id: 'n', op: 'cross', args: ['u', 'v'], label: 'u × v' },
  { id: 'd', op: 'distance-point-plane', args: ['P', 'π'] },
  { id: 'F', op: 'foot-on-plane', args: ['P', 'π'] },
  { id: 'H', op: 'intersect-ray-sphere', args: ['r', 'S'] },
  { id: 'w', op: 'vector-between', args: ['P', 'Q'] },
  { id: 'ku', op: 'scale', args: ['u', 'k'] },
  { id: 'hidden', op: 'sum', args: ['u', 'ku'], hidden: true },
  { id: 'none', op: 'normalize', args: ['z'] },
  { id: 'z', type: 'vector', value: [0, 0, 0] },
] as const;

/** The 2D counterpart (no planes): free objects of every 2D type and a few derived ones. */
export const MIXED_2D = [
  { id: 'P', type: 'point', value: [1, 2] },
  { id: 'Q', type: 'point', value: [4, 0] },
  { id: 'u', type: 'vector', value: [3, 1], tail: 'Q' },
  { id: 'k', type: 'scalar', value: 1.5 },
  { id: 'l', type: 'line', value: { origin: [0, 0], direction: [1, 1] } },
  { id: 'g', type: 'segment', value: { points: [[0, 1], [2, 1]] } },
  { id: 'S', type: 'sphere', value: { center: [0, 0], radius: 2 } },
  { id: 'T', type: 'polygon', value: [[-1, -1], [1, -1], [1, 1], [-1, 1]] },
  { id: 'X', op: 'intersect-lines', args: ['l', 'g'] },
  { id: 'F', op: 'foot-on-line', args: ['P', 'l'] },
  { id: 'ku', op: 'scale', args: ['u', 'k'] },
  { id: 'D', op: 'distance-point-line', args: ['Q', 'l'] },
] as const;

const coord = fc.integer({ min: -40, max: 40 }).map((n) => n / 4);
const tuple = (dim: 2 | 3) => (dim === 2 ? fc.tuple(coord, coord).map(([x, y]) => [x, y, 0]) : fc.tuple(coord, coord, coord));
const nonZero = (dim: 2 | 3) => tuple(dim).filter((v) => v.some((x) => x !== 0));

/** A free object's JSON of `type` (a value the format accepts), or null for a type left out. */
function freeArb(type: ObjectType, dim: 2 | 3): fc.Arbitrary<Record<string, unknown>> | null {
  switch (type) {
    case 'scalar': return coord.map((value) => ({ type, value }));
    case 'point': return tuple(dim).map((value) => ({ type, value }));
    case 'vector': return tuple(dim).map((value) => ({ type, value }));
    case 'line': case 'ray': case 'segment': return fc.tuple(tuple(dim), nonZero(dim)).map(([origin, direction]) => ({ type, value: { origin, direction } }));
    case 'plane': return dim === 2 ? null : fc.tuple(nonZero(3), coord).map(([normal, d]) => ({ type, value: { normal, d } }));
    case 'sphere': return fc.tuple(tuple(dim), fc.integer({ min: 0, max: 20 }).map((r) => r / 4)).map(([center, radius]) => ({ type, value: { center, radius } }));
    case 'polygon': return fc.tuple(coord, coord, fc.integer({ min: 1, max: 12 }).map((s) => s / 4)).map(([x, y, s]) => ({ type, value: [[x, y, 0], [x + s, y, 0], [x + s, y + s, 0], [x, y + s, 0]] }));
  }
}

/**
 * A valid construction: 3 to `free` free objects of random types, then up to `derived` derived
 * objects, each a random op row whose argument types the earlier objects have, with random
 * display fields.
 */
export function constructionArb(dim: 2 | 3, free = 8, derived = 12): fc.Arbitrary<Construction> {
  const types: ObjectType[] = ['scalar', 'point', 'vector', 'line', 'ray', 'segment', 'plane', 'sphere', 'polygon'];
  const freeOne = fc.constantFrom(...types.filter((t) => freeArb(t, dim) !== null)).chain((t) => freeArb(t, dim)!);
  const display = fc.record({ label: fc.option(fc.constantFrom('a', 'u × v', 'd = |P|'), { nil: undefined }), color: fc.option(fc.constantFrom('result', 'input3', '#123abc'), { nil: undefined }), hidden: fc.option(fc.constant(true), { nil: undefined }) });
  return fc.tuple(fc.array(fc.tuple(freeOne, display), { minLength: 3, maxLength: free }), fc.array(fc.tuple(fc.nat(), fc.array(fc.nat(), { minLength: 3, maxLength: 3 }), display), { maxLength: derived }))
    .map(([frees, ders]) => {
      const objects: Record<string, unknown>[] = [];
      const typeOf: ObjectType[] = [];
      const clean = (d: object) => Object.fromEntries(Object.entries(d).filter(([, x]) => x !== undefined));
      frees.forEach(([f, d], i) => { objects.push({ id: `f${i}`, ...f, ...clean(d) }); typeOf.push(f.type as ObjectType); });
      ders.forEach(([rowPick, argPicks, d], j) => {
        const rows = OPS.filter((row) => row.dimensions.includes(dim) && !row.variadic);
        const row = rows[rowPick % rows.length];
        const args: string[] = [];
        for (let i = 0; i < arity(row)[0]; i++) {
          const fits = typeOf.map((t, k) => [t, k] as const).filter(([t]) => accepts(slotOf(row, i), t));
          if (fits.length === 0) return;
          args.push(objects[fits[argPicks[i] % fits.length][1]].id as string);
        }
        objects.push({ id: `d${j}`, op: row.name, args, ...clean(d) });
        typeOf.push(row.result);
      });
      return build(objects, dim);
    });
}

/** 50 objects as a user builds them: points, vectors and numbers with labels, a plane, a sphere, and derived objects over them (the share link's size claim: Node and the browser test). */
export const FIFTY_OBJECTS: readonly object[] = (() => {
  const objects: object[] = [];
  for (let i = 0; i < 8; i++) objects.push({ id: `P${i}`, type: 'point', value: [i * 0.5 - 2, (i * 7) % 5 - 1.25, (i % 3) + 0.75], label: `corner ${i}` });
  for (let i = 0; i < 7; i++) objects.push({ id: `v${i}`, type: 'vector', value: [1 + i, -0.5 * i, 2.25], tail: `P${i}` });
  for (let i = 0; i < 4; i++) objects.push({ id: `k${i}`, type: 'scalar', value: 1.5 + i, min: 0, max: 10, step: 0.1, label: `weight ${i}` });
  objects.push({ id: 'π', type: 'plane', value: { normal: [0, 0, 1], d: 1 }, color: 'surface' });
  objects.push({ id: 'S', type: 'sphere', value: { center: [0, 0, 2], radius: 1.75 } });
  for (let i = 0; i < 5; i++) objects.push({ id: `n${i}`, op: 'cross', args: [`v${i}`, `v${i + 1}`], label: `v${i} × v${i + 1}` });
  for (let i = 0; i < 5; i++) objects.push({ id: `d${i}`, op: 'dot', args: [`v${i}`, `n${i}`] });
  for (let i = 0; i < 6; i++) objects.push({ id: `s${i}`, op: 'scale', args: [`v${i}`, `k${i % 4}`], color: 'input3' });
  for (let i = 0; i < 6; i++) objects.push({ id: `F${i}`, op: 'foot-on-plane', args: [`P${i}`, 'π'], label: `foot of corner ${i}` });
  for (let i = 0; i < 5; i++) objects.push({ id: `g${i}`, op: 'segment', args: [`P${i}`, `P${i + 1}`], hidden: i % 2 === 0 });
  objects.push({ id: 'r', op: 'ray', args: ['P0', 'v0'] }, { id: 'H', op: 'intersect-ray-sphere', args: ['r', 'S'], label: 'hit' });
  return objects;
})();
