/**
 * Scalar arithmetic that can fail: the ratio of two numbers (SPEC topic 6 divides a dot product
 * by |A|²; a construction builds such steps one at a time).
 */
import type { Built } from './types';
import { assertFinite } from './validate';
import { degenerate } from './vectors';

/**
 * `a / b`. Dividing by zero is no number: `reason: 'zero-divisor'`; so is a quotient beyond the
 * floating-point range (`1e300 / 1e-300`), with its own message, since a caller cannot use
 * ±Infinity as a value.
 */
export function ratio(a: number, b: number): Built<number, 'zero-divisor'> {
  assertFinite('ratio', 'a', a);
  assertFinite('ratio', 'b', b);
  if (b === 0) return degenerate('zero-divisor', 'the divisor is zero, so the ratio is undefined');
  const q = a / b;
  if (!Number.isFinite(q)) return degenerate('zero-divisor', 'the divisor is so small that the ratio lies beyond the floating-point range');
  return { kind: 'ok', value: q + 0 };
}
