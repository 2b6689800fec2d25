/**
 * Lines and rays (SPEC topic 9): `P = origin + t · direction`, any dimension. A line allows
 * every t; a ray only `t ≥ 0`. The direction is never assumed to be a unit vector.
 */
import type { Line, Vec, Built } from './types';
import { assertSameDim, assertVec, assertFinite } from './validate';
import { degenerate } from './vectors';

/**
 * The line through p and q: origin p, direction `v = q − p` (SPEC topic 9), so `t = 0` gives p
 * and `t = 1` gives q. Example: through `<2, 1, 3>` and `<4, 0, 5>`, `v = <2, −1, 2>`.
 * Coincident points define no line: `reason: 'coincident'`.
 */
export function lineThrough<V extends Vec>(p: V, q: V): Built<Line<V>, 'coincident'> {
  assertSameDim('lineThrough', 'p', p, 'q', q);
  const direction = q.map((x, i) => x - p[i]) as unknown as V;
  if (direction.every((x) => x === 0)) {
    return degenerate('coincident', 'the two points coincide, so they do not determine a line');
  }
  return { kind: 'ok', value: { origin: p, direction } };
}

/**
 * The point at parameter t: `origin + t · direction` (SPEC topic 9). For the notes' line through
 * `<2, 1, 3>` and `<4, 0, 5>`, t = 2 gives `<6, −1, 7>` (the notes misprint `<4, −1, 7>`).
 */
export function pointAt<V extends Vec>(line: Line<V>, t: number): V {
  assertVec('pointAt', 'line.origin', line?.origin);
  assertVec('pointAt', 'line.direction', line.direction, line.origin.length);
  assertFinite('pointAt', 't', t);
  return line.origin.map((x, i) => x + t * line.direction[i]) as unknown as V;
}
