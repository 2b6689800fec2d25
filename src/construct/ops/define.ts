/**
 * The shape of one row of the op table (table.ts): what an operation takes and gives, the core
 * function it calls, its formula in TeX (symbols, and the same with the live numbers), and the
 * words for each reason the core can give for no result. `defineOp` types a row's `compute` and
 * `tex` by its argument list, so a row reads its arguments as the values they are.
 */
import type { Built, Line, Vec3 } from '../../core/types';
import type { ObjectType, Value, ValueOf } from '../types';

/**
 * What an argument slot accepts: one object type, `vec` (a point or a vector, read as its
 * coordinates: `N • P`), or `linear` (a line, ray or segment, read as its whole line).
 */
export type ArgType = ObjectType | 'vec' | 'linear';

/** One argument: its name in the formula and the words ("u", "N") and what it accepts. */
export interface OpArg {
  readonly name: string;
  readonly type: ArgType;
}

/** The families of the op menu. */
export type OpGroup = 'build' | 'arithmetic' | 'measure' | 'projection' | 'reflection' | 'distance' | 'intersection' | 'orientation';

/** A row's computed result: a value, or a reason (the core's) why there is none. */
export type OpOutcome<T = Value> =
  | { readonly kind: 'ok'; readonly value: T }
  | { readonly kind: 'fail'; readonly reason: string; readonly detail?: string };

/** One operation of the construction model. */
export interface OpRow {
  /** The name a derived object's `op` gives ("cross"). */
  readonly name: string;
  /** What it builds, in words, for the op menu ("cross product u × v"). */
  readonly title: string;
  readonly group: OpGroup;
  readonly args: readonly OpArg[];
  /** The last argument repeats between min and max times in all (the polygon's vertices). */
  readonly variadic?: { readonly min: number; readonly max: number };
  readonly result: ObjectType;
  /** The src/core functions it calls (none for a plain accessor such as a plane's normal). */
  readonly core: readonly string[];
  /** The construction dimensions it is offered in (3 only for cross products, planes…). */
  readonly dimensions: readonly (2 | 3)[];
  /** The value from the arguments' values, by the core; never throws for finite inputs of the right types (the evaluator still guards). */
  compute(args: readonly Value[]): OpOutcome;
  /** The formula in symbols, from the arguments' names as TeX ("u \\times v"). */
  symbol(names: readonly string[]): string;
  /** The same formula with the arguments' current values ("\\langle 3, 1, 0 \\rangle \\times …"). */
  tex(args: readonly Value[]): string;
  /** Words for each reason `compute` can fail with; `{name}` stands for that argument's id. */
  readonly reasons: Readonly<Record<string, string>>;
}

type ArgValue<A> = A extends 'vec' ? Vec3 : A extends 'linear' ? Line<Vec3> : A extends ObjectType ? ValueOf[A] : never;

/** The values of an argument list, typed slot by slot. */
export type ArgValues<A extends readonly OpArg[]> = { readonly [K in keyof A]: A[K] extends OpArg ? ArgValue<A[K]['type']> : never };

/** A row as written in the table files: like {@link OpRow}, typed by its arguments. */
export interface OpSpec<A extends readonly OpArg[], R extends ObjectType> {
  readonly name: string;
  readonly title: string;
  readonly group: OpGroup;
  readonly args: A;
  readonly variadic?: { readonly min: number; readonly max: number };
  readonly result: R;
  readonly core: readonly string[];
  readonly dimensions?: readonly (2 | 3)[];
  compute(args: ArgValues<A>): OpOutcome<ValueOf[R]>;
  symbol(names: readonly string[]): string;
  tex(args: ArgValues<A>): string;
  readonly reasons?: Readonly<Record<string, string>>;
}

const BOTH: readonly (2 | 3)[] = [2, 3];

/** A row of the table, from its typed spec (dimensions default to both). */
export function defineOp<const A extends readonly OpArg[], R extends ObjectType>(spec: OpSpec<A, R>): OpRow {
  return Object.freeze({
    ...spec,
    dimensions: spec.dimensions ?? BOTH,
    reasons: spec.reasons ?? {},
    compute: spec.compute as unknown as OpRow['compute'],
    tex: spec.tex as unknown as OpRow['tex'],
  });
}

/** A value. */
export function ok<T>(value: T): OpOutcome<T> {
  return { kind: 'ok', value };
}

/** No value, for `reason` (the core's message as the detail). */
export function fail(reason: string, detail?: string): OpOutcome<never> {
  return detail === undefined ? { kind: 'fail', reason } : { kind: 'fail', reason, detail };
}

/** A core builder's result as an outcome. */
export function built<T>(b: Built<T, string>): OpOutcome<T> {
  return b.kind === 'ok' ? ok(b.value) : fail(b.reason, b.message);
}

/** A core intersection's result as an outcome, its hit mapped by `pick`. */
export function hit<R extends { readonly kind: string }, T>(r: R, pick: (h: Extract<R, { readonly kind: 'hit' }>) => T): OpOutcome<T> {
  if (r.kind === 'hit') return ok(pick(r as Extract<R, { readonly kind: 'hit' }>));
  const m = r as unknown as { readonly reason: string; readonly message: string };
  return fail(m.reason, m.message);
}
