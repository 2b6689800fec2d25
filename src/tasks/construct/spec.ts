/**
 * `parseConstructTaskSpec`: a construction task from outside, checked before anything runs —
 * unknown keys, an unknown tool, a start or a reference that is not a valid construction (over
 * 500 objects, a cycle…), a reference whose answer does not evaluate, an answer id that is not
 * in the reference, ranges that are not finite or not on a free given point, vector or number,
 * a solution that does not solve the task — each refused with a message naming the place.
 * Never throws. A valid spec comes back deeply frozen, compiled once (a WeakMap keeps it).
 */
import {
  evaluate, isDerived, matchModesFor, OPS, opRow, parseConstruction, type Construction, type MatchMode,
} from '../../construct';
import type { CompiledConstructTask, ConstructRange, ConstructTaskSpec, MovingObject } from './task';
import { runTrials } from './trials';
import { deepFreeze, describeValue, ID_PATTERN, isPlainObject, quote } from '../spec-common';
import { FORBIDDEN_KEYS, MAX_ATTEMPTS, MAX_HINTS, MAX_NAME, MAX_PROMPT, MAX_TEXT, NUMBER_LIMIT } from '../limits';

/** The outcome of {@link parseConstructTaskSpec}. */
export type ParsedConstructTaskSpec =
  | { readonly kind: 'ok'; readonly spec: ConstructTaskSpec }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

/** The most trials a spec may ask for. */
export const MAX_TRIALS = 200;
/** The default number of trials, seed and tolerance. */
export const DEFAULT_TRIALS = 24;
export const DEFAULT_SEED = 1;
export const DEFAULT_CONSTRUCT_TOL = 1e-6;
/** How far a given point, vector or number moves from its start value when the spec gives no ranges. */
export const DEFAULT_SPREAD = 3;

const KEYS = ['kind', 'id', 'prompt', 'start', 'locked', 'reference', 'answer', 'tools', 'forbid', 'ranges', 'trials', 'seed', 'tol', 'match', 'hints', 'solution', 'attempts'];
const compiled = new WeakMap<object, CompiledConstructTask>();

type Obj = Record<string, unknown>;

/** The compiled form of a spec this module validated (or undefined). */
export function compiledConstructTask(spec: unknown): CompiledConstructTask | undefined {
  return typeof spec === 'object' && spec !== null ? compiled.get(spec) : undefined;
}

function text(v: unknown, path: string, max: number, errors: string[]): void {
  if (typeof v !== 'string' || v.length === 0 || v.length > max) errors.push(`${path}: expected text of 1 to ${max} characters, got ${describeValue(v)}`);
}

function opNames(v: unknown, path: string, errors: string[]): string[] {
  if (!Array.isArray(v)) {
    errors.push(`${path}: expected a list of op names, got ${describeValue(v)}`);
    return [];
  }
  const out: string[] = [];
  v.forEach((t, i) => {
    if (typeof t === 'string' && opRow(t)) out.push(t);
    else errors.push(`${path}[${i}]: ${typeof t === 'string' ? `${quote(t)} is not a tool (an op of the construction model)` : `expected an op name, got ${describeValue(t)}`}`);
  });
  return out;
}

/** Start + extra objects as a construction, or the parse errors prefixed with `path`. */
function extended(start: Obj, extra: unknown, path: string, errors: string[]): Construction | null {
  if (!Array.isArray(extra)) {
    errors.push(`${path}: expected a list of objects (added to the start), got ${describeValue(extra)}`);
    return null;
  }
  const objects = Array.isArray(start.objects) ? [...start.objects, ...extra] : extra;
  const r = parseConstruction({ ...start, objects });
  if (r.kind === 'ok') return r.construction;
  const n = Array.isArray(start.objects) ? start.objects.length : 0;
  for (const e of r.errors) errors.push(`${path}: ${e.text.replace(/^objects\[(\d+)\]/, (all, i) => (Number(i) >= n ? `[${Number(i) - n}]` : `start.objects[${i}]`))}`);
  return null;
}

function bound(v: unknown, n: number, path: string, errors: string[]): number[] | null {
  const xs = typeof v === 'number' ? Array(n).fill(v) : Array.isArray(v) && (v.length === n || (n === 3 && v.length === 2)) ? [...v] : null;
  if (!xs) {
    errors.push(`${path}: expected a number${n > 1 ? ` or ${n} numbers` : ''}, got ${describeValue(v)}`);
    return null;
  }
  if (xs.length === 2) xs.push(0);
  if (!xs.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= NUMBER_LIMIT)) {
    errors.push(`${path}: every number must be finite and within ±${NUMBER_LIMIT}, got ${JSON.stringify(v)}`);
    return null;
  }
  return xs;
}

/** The moving given objects: the spec's ranges, or the defaults around the start values. */
function movingObjects(start: Construction, ranges: unknown, errors: string[]): MovingObject[] {
  const frees = start.objects.filter((o) => !isDerived(o)) as readonly { id: string; type: string; value: unknown; min?: number; max?: number }[];
  const flat = start.dimension === 2;
  const box = (o: { id: string; type: string }, lo: number[], hi: number[]): MovingObject => {
    if (flat && o.type !== 'scalar') {
      lo[2] = 0;
      hi[2] = 0;
    }
    return { id: o.id, type: o.type as MovingObject['type'], min: lo, max: hi };
  };
  if (ranges === undefined) {
    return frees.filter((o) => ['scalar', 'point', 'vector'].includes(o.type)).map((o) => {
      if (o.type === 'scalar') {
        const x = o.value as number;
        return box(o, [o.min ?? x - DEFAULT_SPREAD], [o.max ?? x + DEFAULT_SPREAD]);
      }
      const v = o.value as number[];
      return box(o, v.map((x) => x - DEFAULT_SPREAD), v.map((x) => x + DEFAULT_SPREAD));
    });
  }
  if (!isPlainObject(ranges)) {
    errors.push(`ranges: expected an object (id → { min, max }), got ${describeValue(ranges)}`);
    return [];
  }
  const out: MovingObject[] = [];
  for (const [id, r] of Object.entries(ranges)) {
    const path = `ranges.${id.slice(0, 30)}`;
    const o = frees.find((f) => f.id === id);
    if (FORBIDDEN_KEYS.has(id) || !o) {
      errors.push(`${path}: ${quote(id)} is not a free object of the start`);
      continue;
    }
    if (!['scalar', 'point', 'vector'].includes(o.type)) {
      errors.push(`${path}: ${quote(id)} is a ${o.type}; only points, vectors and numbers move (build it from points to move it)`);
      continue;
    }
    if (!isPlainObject(r) || Object.keys(r).some((k) => k !== 'min' && k !== 'max')) {
      errors.push(`${path}: expected { min, max }, got ${describeValue(r)}`);
      continue;
    }
    const n = o.type === 'scalar' ? 1 : 3;
    const lo = bound((r as unknown as ConstructRange).min, n, `${path}.min`, errors);
    const hi = bound((r as unknown as ConstructRange).max, n, `${path}.max`, errors);
    if (!lo || !hi) continue;
    if (lo.some((x, i) => x > hi[i])) errors.push(`${path}: min is above max`);
    else if (o.type === 'scalar' && ((o.min !== undefined && lo[0] < o.min) || (o.max !== undefined && hi[0] > o.max))) errors.push(`${path}: outside the slider range of ${quote(id)} [${o.min ?? '−∞'}, ${o.max ?? '∞'}]`);
    else out.push(box(o, lo, hi));
  }
  return out;
}

function numberIn(v: unknown, path: string, ok: (x: number) => boolean, want: string, errors: string[]): void {
  if (v !== undefined && (typeof v !== 'number' || !Number.isFinite(v) || !ok(v))) errors.push(`${path}: expected ${want}, got ${describeValue(v)}`);
}

/** Reads a construction task spec; never throws. */
export function parseConstructTaskSpec(input: unknown): ParsedConstructTaskSpec {
  const errors: string[] = [];
  if (!isPlainObject(input)) return { kind: 'invalid', errors: [`expected a task object, got ${describeValue(input)}`] };
  for (const k of Object.keys(input)) if (FORBIDDEN_KEYS.has(k) || !KEYS.includes(k)) errors.push(`${quote(k)}: unknown key (expected one of ${KEYS.join(', ')})`);
  if (input.kind !== 'construct') errors.push(`kind: expected "construct", got ${describeValue(input.kind)}`);
  if (typeof input.id !== 'string' || input.id.length > MAX_NAME || !ID_PATTERN.test(input.id)) errors.push(`id: expected letters, digits, -, _ or . (at most ${MAX_NAME}), got ${describeValue(input.id)}`);
  text(input.prompt, 'prompt', MAX_PROMPT, errors);
  if (input.hints !== undefined) {
    if (!Array.isArray(input.hints) || input.hints.length > MAX_HINTS) errors.push(`hints: expected a list of at most ${MAX_HINTS} texts, got ${describeValue(input.hints)}`);
    else input.hints.forEach((h, i) => text(h, `hints[${i}]`, MAX_TEXT, errors));
  }
  numberIn(input.trials, 'trials', (x) => Number.isInteger(x) && x >= 1 && x <= MAX_TRIALS, `a whole number from 1 to ${MAX_TRIALS}`, errors);
  numberIn(input.seed, 'seed', (x) => Number.isInteger(x) && x >= 0 && x < 2 ** 32, 'a whole number from 0 to 2³² − 1', errors);
  numberIn(input.tol, 'tol', (x) => x > 0 && x <= 1, 'a number above 0, at most 1', errors);
  numberIn(input.attempts, 'attempts', (x) => Number.isInteger(x) && x >= 1 && x <= MAX_ATTEMPTS, `a whole number from 1 to ${MAX_ATTEMPTS}`, errors);
  const tools = input.tools === undefined ? OPS.map((r) => r.name) : opNames(input.tools, 'tools', errors);
  const forbid = input.forbid === undefined ? [] : opNames(input.forbid, 'forbid', errors);
  const startParsed = isPlainObject(input.start) ? parseConstruction(input.start) : null;
  if (!startParsed) errors.push(`start: expected a construction, got ${describeValue(input.start)}`);
  else if (startParsed.kind === 'invalid') for (const e of startParsed.errors) errors.push(`start: ${e.text}`);
  const start = startParsed?.kind === 'ok' ? startParsed.construction : null;
  const locked = new Set<string>();
  if (input.locked !== undefined) {
    if (!Array.isArray(input.locked)) errors.push(`locked: expected a list of ids, got ${describeValue(input.locked)}`);
    else for (const id of input.locked) {
      if (typeof id === 'string' && start?.objects.some((o) => o.id === id)) locked.add(id);
      else if (start) errors.push(`locked: ${typeof id === 'string' ? quote(id) : describeValue(id)} is not an object of the start`);
    }
  }
  if (!start) return { kind: 'invalid', errors };
  const reference = extended(input.start as Obj, input.reference, 'reference', errors);
  const moving = movingObjects(start, input.ranges, errors);
  let answerType = null;
  if (reference) {
    const i = typeof input.answer === 'string' ? reference.objects.findIndex((o) => o.id === input.answer) : -1;
    if (i < 0) errors.push(`answer: ${typeof input.answer === 'string' ? `${quote(input.answer)} is not an object of the reference` : `expected an id of the reference, got ${describeValue(input.answer)}`}`);
    else {
      const r = evaluate(reference).get(input.answer as string)!;
      if (r.kind !== 'ok') errors.push(`reference: its answer ${quote(input.answer as string)} does not evaluate at the start: ${r.message}`);
      answerType = r.type;
    }
  }
  const match = (input.match ?? 'value') as MatchMode;
  if (answerType && !matchModesFor(answerType).includes(match)) errors.push(`match: ${describeValue(input.match)} does not compare a ${answerType} (use ${matchModesFor(answerType).join(' or ')})`);
  const solution = input.solution === undefined ? null : extended(input.start as Obj, input.solution, 'solution', errors);
  if (errors.length > 0 || !reference || !answerType) return { kind: 'invalid', errors };
  // Every part was checked to be plain JSON data above, so the copy through JSON is exact.
  const spec = deepFreeze(JSON.parse(JSON.stringify(input))) as ConstructTaskSpec;
  const task: CompiledConstructTask = {
    spec, start, reference, solution, locked, moving, answerType, match,
    allowed: new Set(tools.filter((t) => !forbid.includes(t))),
    trials: (input.trials as number | undefined) ?? DEFAULT_TRIALS,
    seed: (input.seed as number | undefined) ?? DEFAULT_SEED,
    tol: (input.tol as number | undefined) ?? DEFAULT_CONSTRUCT_TOL,
  };
  if (solution) {
    const bad = solution.objects.filter((o) => isDerived(o) && !start.objects.some((s) => s.id === o.id) && !task.allowed.has(o.op));
    if (bad.length > 0) errors.push(`solution: uses ${bad.map((o) => (o as { op: string }).op).join(', ')}, which the task does not allow`);
    else if (!solution.objects.some((o) => o.id === spec.answer)) errors.push(`solution: has no object ${quote(spec.answer)} (the answer)`);
    else {
      const t = runTrials(task, solution, spec.answer);
      if (t.kind === 'refused') errors.push(`solution: cannot be checked: at position ${t.position}, ${t.message}`);
      else if (t.counterexample) errors.push(`solution: does not solve the task: at position ${t.counterexample.position} its answer differs from the reference`);
    }
    if (errors.length > 0) return { kind: 'invalid', errors };
  }
  compiled.set(spec, task);
  return { kind: 'ok', spec };
}
