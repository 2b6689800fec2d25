/**
 * Numbers in the shell's plain text: the readouts table, field messages and screen-reader
 * announcements, by the lab's one display rule (src/core/display.ts, the rule of the formula and
 * the labels too): 3 decimals, no rounding noise relative to the quantities a value came from, a
 * real minus sign (−), NaN and ±∞ spelled out. Display only: the readouts API keeps the raw numbers.
 */
import { numberText, scaleOf } from '../../core/display';
import type { Readout } from '../../demos/types';

/** `x` by the display rule, noise cleaned relative to `scale`: "1.414", "−2", "3.5e−7". */
export function formatNumber(x: number, scale = 1): string {
  return numberText(x, scale);
}

/** A tuple `(x, y, z)`, each entry cleaned relative to the tuple's own magnitude (at least `scale`). */
export function formatTuple(v: readonly number[], scale = 1): string {
  const s = scaleOf(v, scale);
  return `(${v.map((x) => formatNumber(x, s)).join(', ')})`;
}

/** The magnitude of a demo state (its largest |number|, at least 1): the scale of its readouts. */
export function stateScale(state: Readonly<Record<string, unknown>>): number {
  let m = 1;
  for (const v of Object.values(state)) {
    if (typeof v === 'number') m = scaleOf([v], m);
    else if (Array.isArray(v)) m = scaleOf(v.filter((x): x is number => typeof x === 'number'), m);
  }
  return m;
}

/**
 * A readout as text: a number cleaned relative to `scale` (the state's magnitude), a tuple
 * relative to its own magnitude, null as "— (not defined)".
 */
export function formatReadout(r: Readout | undefined, scale = 1): string {
  if (r === null || r === undefined) return '— (not defined)';
  if (typeof r === 'number') return formatNumber(r, scale);
  return formatTuple(r);
}

/**
 * The rows of a square matrix given flat, row by row (9 or 16 numbers), each entry as text
 * cleaned relative to the whole matrix' magnitude; null when `r` is not such a list.
 */
export function matrixRows(r: Readout | undefined): string[][] | null {
  if (!Array.isArray(r)) return null;
  const n = Math.round(Math.sqrt(r.length));
  if (n < 2 || n * n !== r.length) return null;
  const s = scaleOf(r);
  const rows: string[][] = [];
  for (let i = 0; i < n; i++) rows.push(r.slice(i * n, i * n + n).map((x) => formatNumber(x, s)));
  return rows;
}
