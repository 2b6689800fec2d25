/**
 * The op table: every operation a derived object can name, one row each (the rows live with
 * their family: arithmetic.ts, builders.ts, projections.ts, distances.ts, intersections.ts).
 * Adding an operation is one row there plus its tests; nothing else changes.
 */
import type { ObjectType } from '../types';
import { ARITHMETIC_OPS } from './arithmetic';
import { BUILDER_OPS } from './builders';
import type { ArgType, OpRow } from './define';
import { DISTANCE_OPS } from './distances';
import { INTERSECTION_OPS } from './intersections';
import { PROJECTION_OPS } from './projections';

/** Every row, in menu order. */
export const OPS: readonly OpRow[] = Object.freeze([...BUILDER_OPS, ...ARITHMETIC_OPS, ...PROJECTION_OPS, ...DISTANCE_OPS, ...INTERSECTION_OPS]);

const BY_NAME: ReadonlyMap<string, OpRow> = new Map(OPS.map((r) => [r.name, r]));
if (BY_NAME.size !== OPS.length) throw new Error('construct op table: two rows share a name');

/** The row named `name`, or undefined. */
export function opRow(name: string): OpRow | undefined {
  return typeof name === 'string' ? BY_NAME.get(name) : undefined;
}

/** True when an object of type `type` may fill a slot of type `slot`. */
export function accepts(slot: ArgType, type: ObjectType): boolean {
  if (slot === 'vec') return type === 'point' || type === 'vector';
  if (slot === 'linear') return type === 'line' || type === 'ray' || type === 'segment';
  return slot === type;
}

/** A slot's type in words, for messages ("a point or a vector"). */
export function slotWords(slot: ArgType): string {
  if (slot === 'vec') return 'a point or a vector';
  if (slot === 'linear') return 'a line, ray or segment';
  return /^[aeiou]/.test(slot) ? `an ${slot}` : `a ${slot}`;
}

/** The slot of argument `i` (the last one repeats in a variadic row). */
export function slotOf(row: OpRow, i: number): ArgType {
  return row.args[Math.min(i, row.args.length - 1)].type;
}

/** The argument counts a row takes: [min, max]. */
export function arity(row: OpRow): readonly [number, number] {
  return row.variadic ? [row.variadic.min, row.variadic.max] : [row.args.length, row.args.length];
}

/**
 * The rows that take objects of these types, in this order, as their arguments, in a
 * construction of this dimension: the tools a UI offers for a selection (a point and a plane
 * selected: foot-on-plane, signed-distance, side…).
 */
export function opsFor(types: readonly ObjectType[], dimension: 2 | 3): readonly OpRow[] {
  return OPS.filter((row) => {
    const [min, max] = arity(row);
    return row.dimensions.includes(dimension) && types.length >= min && types.length <= max && types.every((t, i) => accepts(slotOf(row, i), t));
  });
}
