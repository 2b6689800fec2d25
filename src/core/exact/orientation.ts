/**
 * Exact orientation determinants (SPEC topics 1 and 3): the value and the sign of
 * `det [u; v]`, `det [u; v; w]` and of the orientation tests built on them, for double inputs.
 *
 * Sign convention (the core's, src/core/orientation.ts): `det [u; v] > 0` when v is
 * counter-clockwise from u; `orient2d(a, b, c) = det [b − a; c − a] > 0` when a, b, c turn
 * counter-clockwise (c left of the directed line a → b); `det [u; v; w] = u • (v × w) > 0` when
 * (u, v, w) is right-handed, and `orient3d(a, b, c, d) = det [b − a; c − a; d − a]`.
 * The values are exact rationals; the signs are exact.
 */
import type { Vec, Vec3 } from '../types';
import { assertVec } from '../validate';
import { qFromDouble, qMul, qSign, qSub, type Rational } from './rational';
import { qCross, qDot, qVec3, qVSub } from './vec';

/** `det [u; v] = u₁ v₂ − u₂ v₁` for 2D vectors, exactly. */
export function det2Exact(u: Vec, v: Vec): Rational {
  const a = qVec3(u, 'det2Exact', 'u');
  const b = qVec3(v, 'det2Exact', 'v');
  return qSub(qMul(a[0], b[1]), qMul(a[1], b[0]));
}

/** `det [u; v; w] = u • (v × w)` for 3D vectors, exactly. */
export function det3Exact(u: Vec3, v: Vec3, w: Vec3): Rational {
  return qDot(qVec3(u, 'det3Exact', 'u'), qCross(qVec3(v, 'det3Exact', 'v'), qVec3(w, 'det3Exact', 'w')));
}

/** `orient2d(a, b, c) = det [b − a; c − a] = (b₁ − a₁)(c₂ − a₂) − (b₂ − a₂)(c₁ − a₁)`, exactly (2D points). */
export function orient2dExact(a: Vec, b: Vec, c: Vec): Rational {
  assertVec('orient2dExact', 'a', a, 2);
  assertVec('orient2dExact', 'b', b, 2);
  assertVec('orient2dExact', 'c', c, 2);
  const ax = qFromDouble(a[0]), ay = qFromDouble(a[1]);
  const ux = qSub(qFromDouble(b[0]), ax), uy = qSub(qFromDouble(b[1]), ay);
  const vx = qSub(qFromDouble(c[0]), ax), vy = qSub(qFromDouble(c[1]), ay);
  return qSub(qMul(ux, vy), qMul(uy, vx));
}

/** Shewchuk's bound for the floating-point orient2d: `(3 + 16ε) ε` with ε = 2^-53 ("Adaptive Precision Floating-Point Arithmetic", 1997). */
const ORIENT2D_BOUND = (3 + 16 * 2 ** -53) * 2 ** -53;
/** Below this, products may have underflowed and the bound no longer holds: decide exactly. */
const FILTER_FLOOR = 2 ** -960;

/**
 * The sign of {@link orient2dExact}: 1 counter-clockwise, −1 clockwise, 0 collinear — exact.
 * Performance: the floating-point determinant decides when it exceeds Shewchuk's error bound
 * (then its sign is provably right); only near-collinear points (and NaN, which the exact path
 * rejects) take the BigInt path.
 */
export function orient2dSign(a: Vec, b: Vec, c: Vec): -1 | 0 | 1 {
  const left = (a[0] - c[0]) * (b[1] - c[1]);
  const right = (a[1] - c[1]) * (b[0] - c[0]);
  const det = left - right;
  const sum = Math.abs(left) + Math.abs(right);
  if (sum >= FILTER_FLOOR && sum < Infinity && Math.abs(det) > ORIENT2D_BOUND * sum) return det > 0 ? 1 : -1;
  return qSign(orient2dExact(a, b, c));
}

/** `orient3d(a, b, c, d) = det [b − a; c − a; d − a]`, exactly (3D points). */
export function orient3dExact(a: Vec3, b: Vec3, c: Vec3, d: Vec3): Rational {
  const p = qVec3(a, 'orient3dExact', 'a');
  return qDot(qVSub(qVec3(b, 'orient3dExact', 'b'), p), qCross(qVSub(qVec3(c, 'orient3dExact', 'c'), p), qVSub(qVec3(d, 'orient3dExact', 'd'), p)));
}

/** The sign of {@link orient3dExact}: 1 when (b − a, c − a, d − a) is right-handed, −1 left-handed, 0 coplanar — exact. */
export function orient3dSign(a: Vec3, b: Vec3, c: Vec3, d: Vec3): -1 | 0 | 1 {
  return qSign(orient3dExact(a, b, c, d));
}
