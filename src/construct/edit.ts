/**
 * Editing a construction: pure functions that return a new construction (or what was wrong),
 * never changing the old one — so undo / redo is a list of snapshots. Structural edits (add,
 * replace, rename, remove, display fields) are checked like a parsed file; moving a free
 * object (`setValue`, what a drag calls) checks only the new value and keeps the dependency
 * graph, so `reevaluate` recomputes just what depends on it.
 */
import { graphOf, shareGraph } from './graph';
import { parseConstruction, type ConstructionError } from './parse';
import { serialize } from './serialize';
import { isDerived, type Camera, type ConstructObject, type Construction, type Display } from './types';
import { readFreeValue } from './values';

/** The outcome of an edit: the new construction, or the problems (as parseConstruction names them). */
export type EditResult =
  | { readonly kind: 'ok'; readonly construction: Construction }
  | { readonly kind: 'invalid'; readonly errors: readonly ConstructionError[] };

type Json = Record<string, unknown>;

function refuse(message: string, id?: string): EditResult {
  const text = id === undefined ? message : `“${id}”: ${message}`;
  return { kind: 'invalid', errors: [id === undefined ? { path: '', message, text } : { path: '', id, message, text }] };
}

/** The construction from JSON parts, checked. */
function rebuild(c: Construction, objects: readonly unknown[], top: Json = {}): EditResult {
  const json: Json = { ...serialize(c), objects, ...top };
  for (const k of Object.keys(top)) if (top[k] === undefined) delete json[k];
  const r = parseConstruction(json);
  return r.kind === 'ok' ? r : { kind: 'invalid', errors: r.errors };
}

function objectsJson(c: Construction): Json[] {
  return serialize(c).objects as Json[];
}

function position(c: Construction, id: string): number {
  return graphOf(c).index.get(id) ?? -1;
}

/** An empty construction (3D unless said). */
export function emptyConstruction(dimension: 2 | 3 = 3): Construction {
  const r = parseConstruction({ version: 1, dimension, objects: [] });
  if (r.kind !== 'ok') throw new Error('emptyConstruction: unreachable');
  return r.construction;
}

/** Adds a free object (`{ id, type, value, … }`, any of the format's value forms). */
export function addFree(c: Construction, object: Json): EditResult {
  if (object?.op !== undefined) return refuse('a free object has a type and a value, not an op', String(object.id));
  return rebuild(c, [...objectsJson(c), object]);
}

/** Adds a derived object (`{ id, op, args, … }`): argument types are checked, cycles refused. */
export function addDerived(c: Construction, object: Json): EditResult {
  if (object?.op === undefined) return refuse('a derived object names an op', String(object?.id));
  return rebuild(c, [...objectsJson(c), object]);
}

/** Replaces the object `id` with another (any kind; the same or a new id — references are not renamed). */
export function replaceObject(c: Construction, id: string, object: Json): EditResult {
  const i = position(c, id);
  if (i < 0) return refuse('no such object', id);
  const objs = objectsJson(c);
  objs[i] = object;
  return rebuild(c, objs);
}

/**
 * Moves a free object: its new value (any of the format's forms for its type; a scalar within
 * its range). The result shares the dependency graph, for `reevaluate(evaluation, next, [id])`.
 */
export function setValue(c: Construction, id: string, value: unknown): EditResult {
  const i = position(c, id);
  if (i < 0) return refuse('no such object', id);
  const o = c.objects[i];
  if (isDerived(o)) return refuse(`is computed by ${o.op}: only a free object has a value to set`, id);
  const v = readFreeValue(o.type, value, c.dimension);
  if (!v.ok) return refuse(v.message, id);
  if (o.type === 'scalar') {
    const x = v.value as number;
    if ((o.min !== undefined && x < o.min) || (o.max !== undefined && x > o.max)) return refuse(`${x} is outside its range [${o.min ?? '−∞'}, ${o.max ?? '∞'}]`, id);
  }
  const objects = c.objects.slice();
  objects[i] = Object.freeze({ ...o, value: v.value }) as ConstructObject;
  const next: Construction = Object.freeze({ ...c, objects: Object.freeze(objects) });
  shareGraph(c, next);
  return { kind: 'ok', construction: next };
}

/** Renames an object: its id and every reference to it (arguments, a vector's tail, the answer). */
export function renameObject(c: Construction, id: string, newId: string): EditResult {
  if (position(c, id) < 0) return refuse('no such object', id);
  if (newId === id) return { kind: 'ok', construction: c };
  if (position(c, newId) >= 0) return refuse(`cannot be renamed to “${newId}”: that id is taken`, id);
  const objs = objectsJson(c).map((o) => {
    const out: Json = { ...o, id: o.id === id ? newId : o.id };
    if (Array.isArray(o.args)) out.args = (o.args as string[]).map((a) => (a === id ? newId : a));
    if (o.tail === id) out.tail = newId;
    return out;
  });
  return rebuild(c, objs, c.answer === id ? { answer: newId } : {});
}

/** Sets (or, with null, clears) display fields: label, colour, hidden. */
export function setDisplay(c: Construction, id: string, display: { readonly [K in keyof Display]?: Display[K] | null }): EditResult {
  const i = position(c, id);
  if (i < 0) return refuse('no such object', id);
  const objs = objectsJson(c);
  const o = { ...objs[i] };
  for (const k of ['label', 'color', 'hidden'] as const) {
    if (!(k in display)) continue;
    if (display[k] === null || display[k] === undefined || display[k] === false) delete o[k];
    else o[k] = display[k];
  }
  objs[i] = o;
  return rebuild(c, objs);
}

/** Every object that depends on `id` (transitively), in evaluation order: what deleting it takes along. */
export function dependentsOf(c: Construction, id: string): readonly string[] {
  const g = graphOf(c);
  const i = g.index.get(id);
  return i === undefined ? [] : g.downstream(i).map((p) => g.ids[p]);
}

/**
 * Removes `id` and every object that depends on it (list them first with {@link dependentsOf}).
 * A vector drawn from a removed point loses its tail; an answer removed is unmarked.
 */
export function removeWithDependents(c: Construction, id: string): { readonly construction: Construction; readonly removed: readonly string[] } {
  if (position(c, id) < 0) return { construction: c, removed: [] };
  const removed = new Set([id, ...dependentsOf(c, id)]);
  const objs = objectsJson(c).filter((o) => !removed.has(o.id as string)).map((o) => {
    if (typeof o.tail === 'string' && removed.has(o.tail)) {
      const { tail: _drop, ...rest } = o;
      return rest;
    }
    return o;
  });
  const r = rebuild(c, objs, c.answer !== undefined && removed.has(c.answer) ? { answer: undefined } : {});
  if (r.kind !== 'ok') throw new Error(`removeWithDependents: unreachable (${r.errors[0]?.text})`);
  return { construction: r.construction, removed: [...removed] };
}

/** Marks the object `id` as the answer (null: none). */
export function setAnswer(c: Construction, id: string | null): EditResult {
  if (id !== null && position(c, id) < 0) return refuse('no such object', id);
  return rebuild(c, objectsJson(c), { answer: id ?? undefined });
}

/** Sets (null: clears) the saved camera. */
export function setCamera(c: Construction, camera: Camera | null): EditResult {
  return rebuild(c, objectsJson(c), { camera: camera ?? undefined });
}

/** An id not yet used: `prefix` itself, or prefix followed by the first free number (P1, P2…). */
export function freshId(c: Construction, prefix: string): string {
  const g = graphOf(c);
  if (!g.index.has(prefix)) return prefix;
  for (let n = 1; ; n++) if (!g.index.has(`${prefix}${n}`)) return `${prefix}${n}`;
}
