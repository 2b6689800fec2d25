/**
 * Evaluation: every object's value, or why it has none, in topological order — and the
 * incremental update a drag calls on every move: given the free objects that changed, only the
 * objects downstream of them are computed again. An undefined result propagates: each object
 * downstream says it is undefined because of the root object, in the op table's words for the
 * root's reason (the core's own message kept as `detail`).
 */
import { graphOf, type Graph } from './graph';
import type { OpRow } from './ops/define';
import type { Construction, ObjectResult, ObjectType, UndefinedResult, Value } from './types';
import { isFiniteValue } from './values';

/** Words for the reasons the evaluator itself gives (any op). */
const OVERFLOW_WORDS = 'a value lies beyond the floating-point range';

/** The values of a construction: immutable; `reevaluate` gives the next one. */
export class Evaluation {
  /** @internal */
  constructor(
    readonly construction: Construction,
    /** @internal */ readonly graph: Graph,
    /** @internal */ readonly byPosition: readonly ObjectResult[],
    /** How many derived objects this evaluation computed (all of them for a full evaluation). */
    readonly reevaluated: number,
  ) {
    Object.freeze(this);
  }

  /** The result of the object `id`, or undefined when there is no such object. */
  get(id: string): ObjectResult | undefined {
    const i = this.graph.index.get(id);
    return i === undefined ? undefined : this.byPosition[i];
  }

  /** Every object's result, by id, in the construction's order. */
  get results(): ReadonlyMap<string, ObjectResult> {
    return new Map(this.graph.ids.map((id, i) => [id, this.byPosition[i]]));
  }

  /** Every object's result as a plain object (for JSON). */
  toJSON(): Record<string, ObjectResult> {
    return Object.fromEntries(this.graph.ids.map((id, i) => [id, this.byPosition[i]]));
  }
}

/** Fills `{name}` in a row's words with the ids of the object's arguments. */
function wordsFor(row: OpRow, reason: string, argIds: readonly string[], detail: string | undefined): string {
  const words = row.reasons[reason] ?? (reason === 'overflow' ? OVERFLOW_WORDS : detail ?? `no ${row.result} (${reason})`);
  return words.replace(/\{([^}]+)\}/g, (all, name: string) => {
    const i = row.args.findIndex((a) => a.name === name);
    return i >= 0 && i < argIds.length ? argIds[i] : all;
  });
}

function rootFailure(id: string, type: ObjectType, row: OpRow, argIds: readonly string[], reason: string, detail?: string): UndefinedResult {
  const words = wordsFor(row, reason, argIds, detail);
  return detail === undefined
    ? { kind: 'undefined', type, root: id, reason, words, message: words }
    : { kind: 'undefined', type, root: id, reason, words, message: words, detail };
}

function propagated(type: ObjectType, cause: UndefinedResult): UndefinedResult {
  const message = `undefined because ${cause.root} is undefined: ${cause.words}`;
  return cause.detail === undefined
    ? { kind: 'undefined', type, root: cause.root, reason: cause.reason, words: cause.words, message }
    : { kind: 'undefined', type, root: cause.root, reason: cause.reason, words: cause.words, message, detail: cause.detail };
}

/** The result of the derived object at `pos`, from its arguments' results. */
function computeAt(c: Construction, g: Graph, results: readonly ObjectResult[], pos: number): ObjectResult {
  const row = g.rows[pos]!;
  const argPos = g.args[pos]!;
  const type = row.result;
  const values: Value[] = new Array(argPos.length);
  for (let k = 0; k < argPos.length; k++) {
    const r = results[argPos[k]];
    if (r.kind !== 'ok') return propagated(type, r);
    values[k] = r.value;
  }
  const id = g.ids[pos];
  const argIds = () => (c.objects[pos] as { args: readonly string[] }).args;
  try {
    const out = row.compute(values);
    if (out.kind === 'fail') return rootFailure(id, type, row, argIds(), out.reason, out.detail);
    if (!isFiniteValue(type, out.value)) return rootFailure(id, type, row, argIds(), 'overflow');
    return { kind: 'ok', type, value: out.value };
  } catch (e) {
    // The core throws only for misuse; with validated, finite arguments that means an
    // intermediate value left the floating-point range.
    return rootFailure(id, type, row, argIds(), 'overflow', e instanceof Error ? e.message : undefined);
  }
}

function freeResult(c: Construction, pos: number, type: ObjectType): ObjectResult {
  return { kind: 'ok', type, value: (c.objects[pos] as { value: Value }).value };
}

/**
 * Every object's value or undefined reason. `c` must come from this module (parse, an edit,
 * a conversion): it is valid, so evaluation never throws.
 */
export function evaluate(c: Construction): Evaluation {
  const g = graphOf(c);
  const results: ObjectResult[] = new Array(g.ids.length);
  let count = 0;
  for (const pos of g.order) {
    if (g.rows[pos]) {
      results[pos] = computeAt(c, g, results, pos);
      count++;
    } else results[pos] = freeResult(c, pos, g.types[pos]);
  }
  return new Evaluation(c, g, Object.freeze(results), count);
}

/**
 * The evaluation of `next`, which differs from `prev.construction` only in the values of the
 * free objects `changed` (e.g. a construction from `setValue`): only the objects downstream of
 * them are computed again (`reevaluated` says how many). When `next` has another structure
 * (objects added, removed, rewired), it is a full evaluation.
 */
export function reevaluate(prev: Evaluation, next: Construction, changed: Iterable<string>): Evaluation {
  const g = graphOf(next);
  if (g !== prev.graph) return evaluate(next);
  const results = prev.byPosition.slice();
  const seeds: number[] = [];
  for (const id of changed) {
    const pos = g.index.get(id);
    if (pos === undefined) continue;
    seeds.push(pos);
    if (!g.rows[pos]) results[pos] = freeResult(next, pos, g.types[pos]);
  }
  let affected: readonly number[];
  if (seeds.length === 1) affected = g.rows[seeds[0]] ? [seeds[0], ...g.downstream(seeds[0])] : g.downstream(seeds[0]);
  else {
    const all = new Set<number>();
    for (const s of seeds) {
      if (g.rows[s]) all.add(s);
      for (const d of g.downstream(s)) all.add(d);
    }
    affected = [...all].sort((a, b) => g.rank[a] - g.rank[b]);
  }
  for (const pos of affected) results[pos] = computeAt(next, g, results, pos);
  return new Evaluation(next, g, Object.freeze(results), affected.length);
}
