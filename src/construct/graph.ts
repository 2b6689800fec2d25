/**
 * The dependency graph of a construction: objects by position, each derived object's argument
 * positions and op row, a topological order, and for each object the objects downstream of it
 * (cached), which is what an incremental update re-evaluates. A graph depends only on the
 * structure (ids, ops, args), not on free values, so a construction whose values were moved
 * shares its predecessor's graph (see {@link shareGraph}).
 */
import { opRow } from './ops/table';
import type { OpRow } from './ops/define';
import { isDerived, type Construction, type ObjectType } from './types';

/** The compiled structure of a (valid) construction. */
export interface Graph {
  /** Ids by position (the order of `construction.objects`). */
  readonly ids: readonly string[];
  readonly index: ReadonlyMap<string, number>;
  /** Each object's type (a derived one's is its op's result). */
  readonly types: readonly ObjectType[];
  /** Each derived object's row and argument positions (null for a free object). */
  readonly rows: readonly (OpRow | null)[];
  readonly args: readonly (readonly number[] | null)[];
  /** Every position, arguments before their users. */
  readonly order: readonly number[];
  /** Position → its place in `order`. */
  readonly rank: Int32Array;
  /** Direct users of each position. */
  readonly users: readonly (readonly number[])[];
  /** The positions downstream of `pos` (transitively), in topological order; cached. */
  downstream(pos: number): readonly number[];
}

/**
 * A topological order of n nodes with the given arguments, or a cycle (positions, in order
 * along it) when there is one. Kahn's algorithm; a node left over has a left-over argument, so
 * walking left-over arguments from it must come back to a node already seen.
 */
export function topologicalOrder(n: number, argsOf: (i: number) => readonly number[]): { order: number[] } | { cycle: number[] } {
  const pending = new Int32Array(n);
  const users: number[][] = Array.from({ length: n }, () => []);
  for (let i = 0; i < n; i++) {
    const a = argsOf(i);
    pending[i] = a.length;
    for (const j of a) users[j].push(i);
  }
  const order: number[] = [];
  for (let i = 0; i < n; i++) if (pending[i] === 0) order.push(i);
  for (let k = 0; k < order.length; k++) for (const u of users[order[k]]) if (--pending[u] === 0) order.push(u);
  if (order.length === n) return { order };
  let at = pending.findIndex((p) => p > 0);
  const seen = new Map<number, number>();
  const path: number[] = [];
  while (!seen.has(at)) {
    seen.set(at, path.length);
    path.push(at);
    at = argsOf(at).find((j) => pending[j] > 0)!;
  }
  return { cycle: path.slice(seen.get(at)) };
}

const graphs = new WeakMap<Construction, Graph>();

/** The graph of a construction returned by this module (parse, edits): compiled once, cached. */
export function graphOf(c: Construction): Graph {
  let g = graphs.get(c);
  if (!g) {
    g = compile(c);
    graphs.set(c, g);
  }
  return g;
}

/** Records that `next` has the same structure as `prev` (only free values differ): they share one graph. */
export function shareGraph(prev: Construction, next: Construction): void {
  graphs.set(next, graphOf(prev));
}

function compile(c: Construction): Graph {
  const ids = c.objects.map((o) => o.id);
  const index = new Map(ids.map((id, i) => [id, i]));
  const rows = c.objects.map((o) => (isDerived(o) ? opRow(o.op) ?? null : null));
  const args = c.objects.map((o) => (isDerived(o) ? o.args.map((a) => index.get(a)!) : null));
  const types = c.objects.map((o, i) => (isDerived(o) ? rows[i]!.result : o.type));
  const sorted = topologicalOrder(ids.length, (i) => args[i] ?? []);
  if (!('order' in sorted)) throw new Error('construction graph: a cycle (the construction was not validated)');
  const order = sorted.order;
  const rank = new Int32Array(ids.length);
  order.forEach((pos, k) => (rank[pos] = k));
  const users: number[][] = ids.map(() => []);
  args.forEach((a, i) => a?.forEach((j) => { if (!users[j].includes(i)) users[j].push(i); }));
  const cache = new Map<number, readonly number[]>();
  const downstream = (pos: number): readonly number[] => {
    let d = cache.get(pos);
    if (!d) {
      const seen = new Set<number>();
      const todo = [...users[pos]];
      while (todo.length) {
        const u = todo.pop()!;
        if (seen.has(u)) continue;
        seen.add(u);
        todo.push(...users[u]);
      }
      d = Object.freeze([...seen].sort((a, b) => rank[a] - rank[b]));
      cache.set(pos, d);
    }
    return d;
  };
  return { ids, index, types, rows, args, order, rank, users, downstream };
}
