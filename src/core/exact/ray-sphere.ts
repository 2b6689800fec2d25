/**
 * Exact ray–sphere intersection (SPEC topic 18) for double inputs.
 *
 * With `A = C − P0`, the quadratic `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0` has exact rational
 * coefficients `a = |v|²`, `b = A • v`, `c = |A|² − r²` and quarter discriminant `Δ = b² − a c`,
 * so whether the ray's line meets the sphere (Δ > 0), touches it (Δ = 0, tangent) or misses it
 * (Δ < 0) is decided exactly. The roots `t = (b ∓ √Δ) / a` are {@link Surd}s: their signs — "behind
 * the origin", "P0 inside" — are decided exactly too (the same choice as the core: the smallest
 * t ≥ 0, the far root when P0 is inside), and their values are enclosed to 256 bits or rounded
 * correctly to a double ({@link surdToDouble}).
 */
import type { Miss, Ray, Sphere, Vec3 } from '../types';
import { assertFinite, assertLine, assertVec3 } from '../validate';
import { qDiv, qFromDouble, qMul, qNeg, qSign, qSub, Q_ONE, type Rational } from './rational';
import { surdSign, type Surd } from './surd';
import { qDot, qVec3, qVIsZero, qVSub, type QVec3 } from './vec';

/** The quadratic's exact coefficients (the notes' form, without the factor −2 on b). */
export interface SphereQuadratic {
  /** `A = C − P0`. */
  readonly A: QVec3;
  /** `a = |v|²`. */
  readonly a: Rational;
  /** `b = A • v`. */
  readonly b: Rational;
  /** `c = |A|² − r²`: negative when P0 is inside the sphere, 0 on it. */
  readonly c: Rational;
  /** `Δ = b² − a c` (a quarter of the textbook discriminant). */
  readonly disc: Rational;
}

/** Both roots, `near = (b − √Δ) / a ≤ far = (b + √Δ) / a`. */
export interface ExactSphereRoots {
  readonly near: Surd;
  readonly far: Surd;
}

/** An exact hit: t (the smallest root ≥ 0) and the other root, as surds. */
export interface ExactRaySphereHit {
  readonly kind: 'hit';
  readonly t: Surd;
  readonly other: Surd;
  /** The near root is negative (P0 inside, or on the surface heading out): t is the far root. As in the core. */
  readonly inside: boolean;
  /** Δ = 0: the ray's line touches the sphere (t = other). */
  readonly tangent: boolean;
  readonly quadratic: SphereQuadratic;
  readonly roots: ExactSphereRoots;
}

/** An exact miss, with the quadratic (null only for v = 0) and the roots when they are real. */
export type ExactRaySphereMiss = Miss<'no-real-roots' | 'behind-origin' | 'degenerate'> & {
  readonly quadratic: SphereQuadratic | null;
  readonly roots: ExactSphereRoots | null;
};

/** The exact answer of {@link exactRaySphere}. */
export type ExactRaySphereResult = ExactRaySphereHit | ExactRaySphereMiss;

/** Throws (naming `fn` and the field) unless the sphere has a finite centre and a finite radius ≥ 0. */
function assertSphere(fn: string, sphere: Sphere): void {
  assertVec3(fn, 'sphere.center', sphere?.center);
  assertFinite(fn, 'sphere.radius', sphere.radius);
  if (!(sphere.radius >= 0)) throw new RangeError(`${fn}: sphere.radius must be ≥ 0, got ${sphere.radius}`);
}

/** The exact coefficients of the ray–sphere quadratic (SPEC topic 18). */
export function sphereQuadratic(ray: Ray, sphere: Sphere): SphereQuadratic {
  const A = qVSub(qVec3(sphere.center), qVec3(ray.origin));
  const v = qVec3(ray.direction);
  const r = qFromDouble(sphere.radius);
  const a = qDot(v, v);
  const b = qDot(A, v);
  const c = qSub(qDot(A, A), qMul(r, r));
  return { A, a, b, c, disc: qSub(qMul(b, b), qMul(a, c)) };
}

/**
 * Ray–sphere intersection, exactly (SPEC topic 18): the smallest root t ≥ 0 of
 * `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0` (the far root when P0 is inside), as a surd
 * `(b ∓ √Δ) / a`. Misses as in the core's intersectRaySphere: `'no-real-roots'` (Δ < 0 exactly),
 * `'behind-origin'` (both roots < 0 exactly), `'degenerate'` (v = 0). A tangent ray (Δ = 0) hits.
 * Throws for misuse (NaN, ±Infinity, a negative radius).
 */
export function exactRaySphere(ray: Ray, sphere: Sphere): ExactRaySphereResult {
  const fn = 'exactRaySphere';
  assertLine(fn, 'ray', ray);
  assertSphere(fn, sphere);
  if (qVIsZero(qVec3(ray.direction))) {
    return { kind: 'miss', reason: 'degenerate', message: 'the ray direction v is the zero vector', quadratic: null, roots: null };
  }
  const quadratic = sphereQuadratic(ray, sphere);
  const { a, b, disc } = quadratic;
  if (qSign(disc) < 0) {
    return { kind: 'miss', reason: 'no-real-roots', message: "the ray's line passes outside the sphere (Δ < 0 exactly)", quadratic, roots: null };
  }
  const mid = qDiv(b, a);
  const half = qDiv(Q_ONE, a);
  const roots: ExactSphereRoots = { near: { p: mid, q: qNeg(half), r: disc }, far: { p: mid, q: half, r: disc } };
  if (surdSign(roots.far) < 0) {
    return { kind: 'miss', reason: 'behind-origin', message: "the sphere lies behind the ray's origin (both roots are negative)", quadratic, roots };
  }
  const inside = surdSign(roots.near) < 0;
  return {
    kind: 'hit',
    t: inside ? roots.far : roots.near,
    other: inside ? roots.near : roots.far,
    inside,
    tangent: qSign(disc) === 0,
    quadratic,
    roots,
  };
}

/**
 * How far the point p lies from the sphere's surface, `|p − C| − r` (negative inside), as an
 * exact surd: its sign is exact, and {@link surdToDouble} rounds it correctly (it is evaluated as
 * `(|p − C|² − r²) / (|p − C| + r)` near the surface, without cancellation).
 */
export function exactSphereSurfaceDistance(p: Vec3, sphere: Sphere): Surd {
  assertVec3('exactSphereSurfaceDistance', 'p', p);
  assertSphere('exactSphereSurfaceDistance', sphere);
  const w = qVSub(qVec3(p), qVec3(sphere.center));
  return { p: qNeg(qFromDouble(sphere.radius)), q: Q_ONE, r: qDot(w, w) };
}
