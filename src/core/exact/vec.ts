/**
 * Exact vectors: tuples of {@link Rational}, with the few operations the exact reference needs
 * (difference, sum, scaling, dot and cross products, SPEC topics 4, 5, 7). 2D inputs are lifted to
 * z = 0 like the core's (topic 15).
 */
import type { Vec, Vec3 } from '../types';
import { assertVec } from '../validate';
import { qFromDouble, qIsZero, qMul, qAdd, qSub, Q_ZERO, type Rational } from './rational';
import { qToDouble } from './float';
import { surdSqrt, type Surd } from './surd';

/** An exact 3D vector or point. */
export type QVec3 = readonly [Rational, Rational, Rational];

/**
 * The exact value of a 2D or 3D tuple of doubles, lifted to z = 0 when 2D. Throws (naming `fn`
 * and `name`) for a tuple of another length or with NaN / ±Infinity.
 */
export function qVec3(v: Vec, fn = 'qVec3', name = 'v'): QVec3 {
  assertVec(fn, name, v);
  if (v.length !== 2 && v.length !== 3) throw new TypeError(`${fn}: ${name} must have 2 or 3 components, got ${v.length}`);
  return [qFromDouble(v[0]), qFromDouble(v[1]), v.length === 3 ? qFromDouble(v[2]) : Q_ZERO];
}

/** a − b. */
export function qVSub(a: QVec3, b: QVec3): QVec3 {
  return [qSub(a[0], b[0]), qSub(a[1], b[1]), qSub(a[2], b[2])];
}

/** a + b. */
export function qVAdd(a: QVec3, b: QVec3): QVec3 {
  return [qAdd(a[0], b[0]), qAdd(a[1], b[1]), qAdd(a[2], b[2])];
}

/** k a. */
export function qVScale(a: QVec3, k: Rational): QVec3 {
  return [qMul(a[0], k), qMul(a[1], k), qMul(a[2], k)];
}

/** a • b (SPEC topic 5). */
export function qDot(a: QVec3, b: QVec3): Rational {
  return qAdd(qAdd(qMul(a[0], b[0]), qMul(a[1], b[1])), qMul(a[2], b[2]));
}

/** a × b (SPEC topic 7; right-handed components). */
export function qCross(a: QVec3, b: QVec3): QVec3 {
  return [
    qSub(qMul(a[1], b[2]), qMul(a[2], b[1])),
    qSub(qMul(a[2], b[0]), qMul(a[0], b[2])),
    qSub(qMul(a[0], b[1]), qMul(a[1], b[0])),
  ];
}

/** True when every component is exactly 0. */
export function qVIsZero(a: QVec3): boolean {
  return qIsZero(a[0]) && qIsZero(a[1]) && qIsZero(a[2]);
}

/** `origin + t direction`, exactly. */
export function qPointAt(origin: QVec3, direction: QVec3, t: Rational): QVec3 {
  return qVAdd(origin, qVScale(direction, t));
}

/** Each component correctly rounded to a double. */
export function qVecToDoubles(a: QVec3): Vec3 {
  return [qToDouble(a[0]), qToDouble(a[1]), qToDouble(a[2])];
}

/** The distance `|a − b|` between two exact points, as a surd `√((a − b) • (a − b))`. */
export function qDistance(a: QVec3, b: QVec3): Surd {
  const w = qVSub(a, b);
  return surdSqrt(qDot(w, w));
}
