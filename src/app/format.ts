/** Number formatting for readouts, field errors and screen-reader announcements. */
import { cleanNumber, scaleOf } from '../demos/format';
import type { Readout } from '../demos/types';

/** Up to 4 decimals, trailing zeros trimmed, no "-0", no rounding noise (relative to `scale`); NaN and ±∞ spelled out. */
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

export function formatTuple(v: readonly number[]): string {
  const s = scaleOf(v);
  return `(${v.map((x) => formatNumber(x, 4, s)).join(', ')})`;
}

export function formatReadout(r: Readout | undefined): string {
  if (r === null || r === undefined) return '— (not defined)';
  if (typeof r === 'number') return formatNumber(r);
  return formatTuple(r);
}
