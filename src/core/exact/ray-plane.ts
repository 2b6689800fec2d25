/**
 * Exact ray–plane intersection (SPEC topic 21) for double inputs: plane `N • P = D`, ray
 * `P0 + t v`, `t = (D − N • P0) / (N • v)` as an exact rational. Every case is decided exactly:
 * `N • v = 0` is parallel (in the plane when also `N • P0 = D`), `t < 0` is behind the origin;
 * there is no tolerance (the core's intersectRayPlane has one: 1e-12 relative).
 */
import type { Miss, Plane, Ray, Vec3 } from '../types';
import { assertLine, assertPlane, assertVec3 } from '../validate';
import { qDiv, qFromDouble, qSign, qSub, type Rational } from './rational';
import { surdSqrt, surdScale, type Surd } from './surd';
import { qDot, qPointAt, qVec3, qVIsZero, type QVec3 } from './vec';

/** An exact plane `normal • P = d`: from a double Plane, or through a point (then d = N • Q exactly). */
export interface ExactPlane {
  readonly normal: QVec3;
  readonly d: Rational;
}

/** A hit, or a plane behind the origin: t exactly and the point `P0 + t v` exactly. */
export interface ExactRayPlaneCrossing<K extends 'hit' | 'miss'> {
  readonly kind: K;
  readonly t: Rational;
  readonly point: QVec3;
  /** `N • v`, exactly (never 0 here). */
  readonly Nv: Rational;
  /** `D − N • P0`, exactly: the signed gap from P0 to the plane, times |N|. */
  readonly gap: Rational;
}

/** The exact answer of {@link exactRayPlane}: a crossing (in front of P0, or behind it with t < 0), or why there is none. */
export type ExactRayPlaneResult =
  | ExactRayPlaneCrossing<'hit'>
  | (ExactRayPlaneCrossing<'miss'> & { readonly reason: 'behind-origin'; readonly message: string })
  | (Miss<'parallel' | 'in-plane' | 'degenerate'> & { readonly Nv: Rational | null; readonly gap: Rational | null });

/** The exact plane of a double {@link Plane} `N • P = d`. */
export function exactPlane(plane: Plane): ExactPlane {
  assertPlane('exactPlane', 'plane', plane);
  return { normal: qVec3(plane.normal), d: qFromDouble(plane.d) };
}

/** The exact plane through the point q with normal n: `n • P = n • q`, with `n • q` exact (not rounded as a double D would be). */
export function exactPlaneThrough(q: Vec3, n: Vec3): ExactPlane {
  assertVec3('exactPlaneThrough', 'q', q);
  assertVec3('exactPlaneThrough', 'n', n);
  const normal = qVec3(n);
  return { normal, d: qDot(normal, qVec3(q)) };
}

/**
 * Ray–plane intersection, exactly (SPEC topic 21): `t = (D − N • P0) / (N • v)`. Misses as in the
 * core: `'parallel'` (N • v = 0 and N • P0 ≠ D), `'in-plane'` (N • v = 0 and N • P0 = D),
 * `'behind-origin'` (t < 0, with t and the point), `'degenerate'` (N = 0 or v = 0) — decided exactly.
 * A P0 on the plane hits at t = 0.
 */
export function exactRayPlane(ray: Ray, plane: Plane | ExactPlane): ExactRayPlaneResult {
  assertLine('exactRayPlane', 'ray', ray);
  const pl = typeof (plane as Plane).d === 'number' ? exactPlane(plane as Plane) : (plane as ExactPlane);
  const o = qVec3(ray.origin);
  const v = qVec3(ray.direction);
  if (qVIsZero(pl.normal)) return { kind: 'miss', reason: 'degenerate', message: 'the plane normal N is the zero vector, so there is no plane', Nv: null, gap: null };
  if (qVIsZero(v)) return { kind: 'miss', reason: 'degenerate', message: 'the ray direction v is the zero vector', Nv: null, gap: null };
  const Nv = qDot(pl.normal, v);
  const gap = qSub(pl.d, qDot(pl.normal, o));
  if (qSign(Nv) === 0) {
    return qSign(gap) === 0
      ? { kind: 'miss', reason: 'in-plane', message: 'the ray lies in the plane: N • v = 0 and N • P0 = D exactly', Nv, gap }
      : { kind: 'miss', reason: 'parallel', message: 'the ray is parallel to the plane: N • v = 0 exactly, and P0 is not on it', Nv, gap };
  }
  const t = qDiv(gap, Nv);
  const point = qPointAt(o, v, t);
  if (qSign(t) < 0) return { kind: 'miss', reason: 'behind-origin', message: 'the plane is behind the ray origin (t < 0 exactly)', t, point, Nv, gap };
  return { kind: 'hit', t, point, Nv, gap };
}

/**
 * The signed distance of the point p from the plane, `(N • p − D) / |N|` (positive on the side N
 * points to), as an exact surd `((N • p − D) / |N|²) √(|N|²)`. Throws a RangeError for N = 0.
 */
export function exactPlaneDistance(p: Vec3 | QVec3, plane: Plane | ExactPlane): Surd {
  const pl = typeof (plane as Plane).d === 'number' ? exactPlane(plane as Plane) : (plane as ExactPlane);
  if (qVIsZero(pl.normal)) throw new RangeError('exactPlaneDistance: the plane normal is the zero vector');
  const q = typeof p[0] === 'number' ? qVec3(p as Vec3, 'exactPlaneDistance', 'p') : (p as QVec3);
  const nn = qDot(pl.normal, pl.normal);
  return surdScale(surdSqrt(nn), qDiv(qSub(qDot(pl.normal, q), pl.d), nn));
}
