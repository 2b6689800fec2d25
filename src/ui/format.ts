/**
 * Numbers in the shell's plain text: the readouts table, field messages and screen-reader
 * announcements. Built on src/demos/format.ts's {@link cleanNumber} and {@link scaleOf} (the one
 * display rule): no rounding noise relative to the quantities a value came from, a real minus
 * sign (−), NaN and ±∞ spelled out. Display only: the readouts API keeps the raw numbers.
 */
import { cleanNumber, scaleOf } from '../demos/format';
import type { Readout } from '../demos/types';

/** Up to `decimals` decimals, trailing zeros trimmed, no "−0", no rounding noise relative to `scale`. */
export function formatNumber(x: number, decimals = 4, scale = 1): string {
  if (Number.isNaN(x)) return 'NaN';
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  x = cleanNumber(x, scale);
  if (Math.abs(x) >= 1e6 || (x !== 0 && Math.abs(x) < 1e-4)) return x.toExponential(3).replace(/-/g, '−');
  let s = x.toFixed(decimals);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s.replace(/-/g, '−');
}

/** A tuple `(x, y, z)`, each entry cleaned relative to the tuple's own magnitude (at least `scale`). */
export function formatTuple(v: readonly number[], scale = 1): string {
  const s = scaleOf(v, scale);
  return `(${v.map((x) => formatNumber(x, 4, s)).join(', ')})`;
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
  if (typeof r === 'number') return formatNumber(r, 4, scale);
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
  for (let i = 0; i < n; i++) rows.push(r.slice(i * n, i * n + n).map((x) => formatNumber(x, 4, s)));
  return rows;
}
