/**
 * `parseConstruction`: a construction from outside (JSON text or parsed JSON) checked before
 * anything is evaluated. It never throws: every problem comes back naming the object (its
 * position and id) and what is wrong — an unknown op, a wrong argument type, a missing or
 * duplicate id, a cycle, a number that is not finite, more than 500 objects, a bad version, a
 * z ≠ 0 in 2D, an id that is not short plain text. Nothing in it runs: ids and labels are text,
 * no expression is evaluated. The construction it returns is deeply frozen.
 */
import { graphOf, topologicalOrder } from './graph';
import { ID_PATTERN, MAX_OBJECTS, MAX_TEXT } from './limits';
import { accepts, arity, opRow, slotOf, slotWords } from './ops/table';
import { checkKeys, own, Problems, quote, readCamera, readDisplay, type ConstructionError } from './parse-common';
import { OBJECT_TYPES, type ConstructObject, type Construction, type ObjectType } from './types';
import { isPlainObject, kindOf, readFreeValue, readNumber } from './values';

export type { ConstructionError } from './parse-common';

/** The outcome of {@link parseConstruction}. */
export type ParsedConstruction =
  | { readonly kind: 'ok'; readonly construction: Construction }
  | { readonly kind: 'invalid'; readonly errors: readonly ConstructionError[] };

const TOP_KEYS = ['version', 'dimension', 'objects', 'camera', 'answer'];
const DISPLAY_KEYS = ['label', 'color', 'hidden'];
const FREE_KEYS = ['id', 'type', 'value', ...DISPLAY_KEYS];
const DERIVED_KEYS = ['id', 'op', 'args', 'type', ...DISPLAY_KEYS];

interface Entry {
  readonly path: string;
  readonly raw: Record<string, unknown>;
  readonly id: string;
  /** The object's type (a derived one's: its op's result), when known. */
  readonly type?: ObjectType;
}

function readScalarRange(raw: Record<string, unknown>, value: number, e: Entry, p: Problems, out: Record<string, unknown>): void {
  const nums: Record<string, number> = {};
  for (const k of ['min', 'max', 'step']) {
    const v = own(raw, k);
    if (v === undefined) continue;
    const n = readNumber(v);
    if (!n.ok) p.add(`${e.path}.${k}`, n.message, e.id);
    else nums[k] = n.value;
  }
  if (nums.min !== undefined && nums.max !== undefined && nums.min > nums.max) p.add(e.path, `min ${nums.min} is above max ${nums.max}`, e.id);
  else if ((nums.min !== undefined && value < nums.min) || (nums.max !== undefined && value > nums.max)) p.add(`${e.path}.value`, `${value} is outside its range [${nums.min ?? '−∞'}, ${nums.max ?? '∞'}]`, e.id);
  if (nums.step !== undefined && nums.step <= 0) p.add(`${e.path}.step`, `expected a number > 0, got ${nums.step}`, e.id);
  Object.assign(out, nums);
}

function readFree(e: Entry, dimension: 2 | 3, types: ReadonlyMap<string, ObjectType | undefined>, p: Problems): ConstructObject | null {
  const { raw, path, id } = e;
  const type = e.type!;
  checkKeys(raw, type === 'scalar' ? [...FREE_KEYS, 'min', 'max', 'step'] : type === 'vector' ? [...FREE_KEYS, 'tail'] : FREE_KEYS, path, p, id);
  const v = readFreeValue(type, own(raw, 'value'), dimension);
  if (!v.ok) {
    p.add(`${path}.value`, v.message, id);
    return null;
  }
  const out: Record<string, unknown> = { id, type, value: v.value };
  if (type === 'scalar') readScalarRange(raw, v.value as number, e, p, out);
  const tail = own(raw, 'tail');
  if (type === 'vector' && tail !== undefined) {
    if (typeof tail !== 'string' || !types.has(tail)) p.add(`${path}.tail`, `expected the id of a point of this construction, got ${typeof tail === 'string' ? quote(tail) : kindOf(tail)}`, id);
    else if (types.get(tail) !== undefined && types.get(tail) !== 'point') p.add(`${path}.tail`, `${quote(tail)} is a ${types.get(tail)}, not a point`, id);
    else out.tail = tail;
  }
  return Object.freeze({ ...out, ...readDisplay(raw, path, id, p) }) as unknown as ConstructObject;
}

function readDerived(e: Entry, dimension: 2 | 3, types: ReadonlyMap<string, ObjectType | undefined>, p: Problems): ConstructObject | null {
  const { raw, path, id } = e;
  checkKeys(raw, DERIVED_KEYS, path, p, id);
  const row = opRow(own(raw, 'op') as string);
  if (!row) {
    const op = own(raw, 'op');
    p.add(`${path}.op`, typeof op === 'string' ? `unknown op ${quote(op)}` : `expected the name of an op, got ${kindOf(op)}`, id);
    return null;
  }
  if (!row.dimensions.includes(dimension)) p.add(`${path}.op`, `${row.name} (${row.title}) is 3D only, and this construction is 2D`, id);
  const declared = own(raw, 'type');
  if (declared !== undefined && declared !== row.result) p.add(`${path}.type`, `${row.name} gives a ${row.result}, not ${typeof declared === 'string' ? quote(declared) : kindOf(declared)}`, id);
  const args = own(raw, 'args');
  if (!Array.isArray(args)) {
    p.add(`${path}.args`, `expected a list of ids, got ${kindOf(args)}`, id);
    return null;
  }
  const [min, max] = arity(row);
  if (args.length < min || args.length > max) {
    const n = min === max ? `${min}` : `${min} to ${max}`;
    p.add(`${path}.args`, `${row.name} takes ${n} argument${max === 1 ? '' : 's'} (${row.args.map((a) => a.name).join(', ')}${row.variadic ? ', …' : ''}), got ${args.length}`, id);
    return null;
  }
  let ok = true;
  args.forEach((a, i) => {
    const where = `${path}.args[${i}]`;
    if (typeof a !== 'string') {
      p.add(where, `expected an id, got ${kindOf(a)}`, id);
      ok = false;
    } else if (!types.has(a)) {
      p.add(where, `${quote(a)} is not an object of this construction`, id);
      ok = false;
    } else {
      const t = types.get(a);
      const slot = slotOf(row, i);
      if (t !== undefined && !accepts(slot, t)) {
        p.add(where, `${row.name}'s ${row.args[Math.min(i, row.args.length - 1)].name} must be ${slotWords(slot)}; ${quote(a)} is a ${t}`, id);
        ok = false;
      }
    }
  });
  if (!ok) return null;
  return Object.freeze({ id, op: row.name, args: Object.freeze([...args] as string[]), ...readDisplay(raw, path, id, p) });
}

/** The objects' entries (ids checked, types found), first pass. */
function entriesOf(objects: readonly unknown[], p: Problems): Entry[] {
  const entries: Entry[] = [];
  const seen = new Set<string>();
  objects.forEach((raw, i) => {
    const path = `objects[${i}]`;
    if (!isPlainObject(raw)) {
      p.add(path, `expected an object, got ${kindOf(raw)}`);
      return;
    }
    const id = own(raw, 'id');
    if (typeof id !== 'string' || !ID_PATTERN.test(id)) {
      p.add(`${path}.id`, typeof id === 'string' ? `${quote(id)} is not an id: a letter, then up to 23 letters, digits, _ or ′ (plain text)` : `expected an id, got ${kindOf(id)}`);
      return;
    }
    if (seen.has(id)) {
      p.add(`${path}.id`, `${quote(id)} is used by an earlier object: ids must be unique`, id);
      return;
    }
    seen.add(id);
    const op = own(raw, 'op');
    const type = own(raw, 'type');
    if (op !== undefined) entries.push({ path, raw, id, type: opRow(op as string)?.result });
    else if (typeof type === 'string' && (OBJECT_TYPES as readonly string[]).includes(type)) entries.push({ path, raw, id, type: type as ObjectType });
    else {
      p.add(path, type === undefined ? 'neither an op (a derived object) nor a type (a free object)' : `unknown type ${typeof type === 'string' ? quote(type) : kindOf(type)} (the types: ${OBJECT_TYPES.join(', ')})`, id);
      entries.push({ path, raw, id });
    }
  });
  return entries;
}

/** Reports a cycle among the objects' arguments (those that name existing objects). */
function findCycle(entries: readonly Entry[], p: Problems): void {
  const index = new Map(entries.map((e, i) => [e.id, i]));
  const argsOf = (i: number): number[] => {
    const a = own(entries[i].raw, 'op') !== undefined ? own(entries[i].raw, 'args') : undefined;
    return Array.isArray(a) ? a.flatMap((x) => (typeof x === 'string' && index.has(x) ? [index.get(x)!] : [])) : [];
  };
  const sorted = topologicalOrder(entries.length, argsOf);
  if ('cycle' in sorted) {
    const ids = sorted.cycle.map((i) => entries[i].id);
    p.add(entries[sorted.cycle[0]].path, `a cycle: ${[...ids, ids[0]].join(' → ')} (an object cannot depend on itself)`, ids[0]);
  }
}

function readJson(input: unknown, p: Problems): unknown {
  if (typeof input !== 'string') return input;
  if (input.length > MAX_TEXT) {
    p.add('', `the text is ${input.length} characters long (the limit is ${MAX_TEXT})`);
    return undefined;
  }
  try {
    return JSON.parse(input);
  } catch (e) {
    p.add('', `not JSON: ${e instanceof Error ? e.message.slice(0, 120) : 'unreadable'}`);
    return undefined;
  }
}

/**
 * Reads a construction (JSON text, or the parsed JSON) and checks it. Never throws; a valid one
 * comes back deeply frozen, in the stored form (see the format's documentation in index.ts).
 */
export function parseConstruction(input: unknown): ParsedConstruction {
  const p = new Problems();
  const json = readJson(input, p);
  if (p.list.length > 0) return { kind: 'invalid', errors: p.done() };
  if (!isPlainObject(json)) return { kind: 'invalid', errors: (p.add('', `expected a construction object, got ${kindOf(json)}`), p.done()) };
  const version = own(json, 'version');
  if (version !== 1) {
    p.add('version', version === undefined ? 'missing: expected 1' : `expected 1, got ${kindOf(version)} (this lab reads version 1)`);
    return { kind: 'invalid', errors: p.done() };
  }
  checkKeys(json, TOP_KEYS, '', p);
  const dim = own(json, 'dimension');
  if (dim !== 2 && dim !== 3) p.add('dimension', `expected 2 or 3, got ${kindOf(dim)}`);
  const dimension: 2 | 3 = dim === 2 ? 2 : 3;
  const objects = own(json, 'objects');
  if (!Array.isArray(objects)) {
    p.add('objects', `expected a list of objects, got ${kindOf(objects)}`);
    return { kind: 'invalid', errors: p.done() };
  }
  if (objects.length > MAX_OBJECTS) {
    p.add('objects', `${objects.length} objects: a construction has at most ${MAX_OBJECTS}`);
    return { kind: 'invalid', errors: p.done() };
  }
  const entries = entriesOf(objects, p);
  const types = new Map(entries.map((e) => [e.id, e.type]));
  const read = entries.map((e) => (e.raw.op !== undefined ? readDerived(e, dimension, types, p) : e.type === undefined ? null : readFree(e, dimension, types, p)));
  const camera = readCamera(own(json, 'camera'), p);
  const answer = own(json, 'answer');
  if (answer !== undefined && (typeof answer !== 'string' || !types.has(answer))) p.add('answer', `expected the id of an object of this construction, got ${typeof answer === 'string' ? quote(answer) : kindOf(answer)}`);
  findCycle(entries, p);
  if (p.list.length > 0) return { kind: 'invalid', errors: p.done() };
  const construction: Construction = Object.freeze({
    version: 1,
    dimension,
    objects: Object.freeze(read as ConstructObject[]),
    ...(camera && Object.keys(camera).length > 0 ? { camera } : {}),
    ...(typeof answer === 'string' ? { answer } : {}),
  });
  graphOf(construction);
  return { kind: 'ok', construction };
}
