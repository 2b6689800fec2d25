/**
 * Ray–sphere intersection, algebraic (SPEC topic 18) and geometric (SPEC topic 19).
 *
 * Both follow Haines et al., "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing
 * Gems, ch. 7): the discriminant is computed from the distance between the centre and the line,
 * `|A − R|²`, instead of `b² − ac`, which cancels catastrophically when the sphere is far away;
 * and the nearer root comes from the product of the roots, `c / far`, instead of a difference of
 * nearly equal numbers. Inputs are first scaled by powers of two (exact) so that squares cannot
 * overflow. A unit sphere 1e7 away is hit to within a few ulps.
 */
import type { Miss, Ray, Sphere, Vec3 } from '../types';
import { assertFinite, assertVec3 } from '../validate';
import { assertRay, isFinitePoint, length3, miss, rangeScale, rayPoint, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE, type Hit, type RayPoint } from './results';

/** A ray–sphere hit: the smallest `t ≥ 0`, the other root, and whether P0 is inside the sphere. */
export interface RaySphereHit extends Hit {
  /** The other root (t ≤ other.t when P0 is outside; negative when P0 is inside). */
  readonly other: RayPoint;
  /** True when the ray starts inside the sphere (then t is the far root). */
  readonly inside: boolean;
}

/** Why a ray misses a sphere. */
export type RaySphereMiss = Miss<'no-real-roots' | 'behind-origin' | 'degenerate'>;

export type RaySphereResult = RaySphereHit | RaySphereMiss;

function assertSphere(fn: string, sphere: Sphere): void {
  if (!sphere || typeof sphere !== 'object') throw new TypeError(`${fn}: sphere must be { center, radius }`);
  assertVec3(fn, 'sphere.center', sphere.center);
  assertFinite(fn, 'sphere.radius', sphere.radius);
  if (sphere.radius < 0) throw new RangeError(`${fn}: sphere.radius must be ≥ 0, got ${sphere.radius}`);
}

/**
 * @internal Roots of `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0`, A = C − P0, by the quadratic's
 * coefficients (topic 18), stably. Returns the two roots in increasing order, or null when the
 * discriminant is negative.
 */
export function sphereQuadraticRoots(a: Vec3, v: Vec3, r: number): [number, number] | null {
  // Exact power-of-two scaling: A and r by ka, v by kv; then t = t_s · kv / ka.
  const ea = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2]), r);
  const ev = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  const ka = rangeScale(ea);
  const kv = rangeScale(ev);
  const ax = a[0] * ka, ay = a[1] * ka, az = a[2] * ka, rs = r * ka;
  const vx = v[0] * kv, vy = v[1] * kv, vz = v[2] * kv;
  const qa = vx * vx + vy * vy + vz * vz; // |v|²
  const qb = ax * vx + ay * vy + az * vz; // A • v (the notes' "b", without the factor −2)
  const la = Math.sqrt(ax * ax + ay * ay + az * az);
  const qc = (la - rs) * (la + rs); // |A|² − r², factored so it does not cancel near the surface
  // Discriminant / |v|² = r² − |A − (b/a) v|²  (Haines et al., eq. 7.5).
  const k = qb / qa;
  const dx = ax - k * vx, dy = ay - k * vy, dz = az - k * vz;
  const dist = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (dist > rs) return null;
  const disc = qa * (rs - dist) * (rs + dist);
  const big = qb + (qb >= 0 ? 1 : -1) * Math.sqrt(disc); // no cancellation: same signs added
  let t0: number, t1: number;
  if (big === 0) {
    t0 = 0; t1 = 0; // tangent at the origin
  } else {
    t0 = big / qa;
    t1 = qc / big;
  }
  // Undo the scaling one factor at a time (fix: the single factor kv / ka could overflow to
  // Infinity, turning a root of 0 — P0 on the surface — into NaN).
  const r0 = (t0 * kv) / ka, r1 = (t1 * kv) / ka;
  return r0 <= r1 ? [r0, r1] : [r1, r0];
}

/** @internal Picks the smallest t ≥ 0 of two sorted roots and builds the result. */
export function rootsToResult(ray: Ray, roots: readonly [number, number] | null, what: string): RaySphereResult {
  if (roots === null) return miss('no-real-roots', `the ray's line passes outside the ${what} (negative discriminant)`);
  const [t0, t1] = roots;
  if (t1 < 0) return miss('behind-origin', `the ${what} lies behind the ray's origin (both roots are negative)`);
  if (!Number.isFinite(t0) || !Number.isFinite(t1)) return miss('degenerate', OVERFLOW_MESSAGE);
  const inside = t0 < 0;
  // `+ 0` turns a root of −0 (P0 on the surface) into 0, so a hit never reports t = −0.
  const t = (inside ? t1 : t0) + 0;
  const o = (inside ? t0 : t1) + 0;
  const point = rayPoint(ray, t);
  const otherPoint = rayPoint(ray, o);
  // Fix: finite roots could still give an infinite point (a sphere reaching past ±1.8e308).
  if (!isFinitePoint(point) || !isFinitePoint(otherPoint)) return miss('degenerate', POINT_OVERFLOW_MESSAGE);
  return { kind: 'hit', t, point, other: { t: o, point: otherPoint }, inside };
}

/**
 * Ray–sphere intersection by the quadratic (SPEC topic 18). With `A = C − P0`:
 * `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0`,
 * `t = ((A • v) ± sqrt((A • v)² − |v|² (|A|² − r²))) / |v|²`, solved in the numerically stable
 * form (see the module comment). Returns the smallest `t ≥ 0` (the far root when P0 is inside).
 * Misses: `'no-real-roots'` (negative discriminant), `'behind-origin'` (both roots negative),
 * `'degenerate'` (v = 0). v need not be a unit vector.
 */
export function intersectRaySphere(ray: Ray, sphere: Sphere): RaySphereResult {
  assertRay('intersectRaySphere', ray);
  assertSphere('intersectRaySphere', sphere);
  const v = ray.direction;
  if (v[0] === 0 && v[1] === 0 && v[2] === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  const c = sphere.center;
  const o = ray.origin;
  const a: Vec3 = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
  return rootsToResult(ray, sphereQuadraticRoots(a, v, sphere.radius), 'sphere');
}

/** The geometric method's intermediate values, in world units (SPEC topic 19). */
export interface GeometricSteps {
  /** `A = C − P0`. */
  readonly A: Vec3;
  /** `R = ((A • v) / |v|²) v`, the projection of A on v. */
  readonly R: Vec3;
  /** The signed length of R along v: `s = (A • v) / |v|` (the notes' `|R|`, with its sign). */
  readonly s: number;
  /** The distance from C to the ray's line: `q = sqrt(|A|² − |R|²)`, computed as `|A − R|`. */
  readonly q: number;
  /** Half the chord: `h = sqrt(r² − q²)`; absent when q > r (the early exit). */
  readonly h?: number;
}

export type RaySphereGeometricResult =
  | (RaySphereHit & { readonly steps: GeometricSteps })
  | (RaySphereMiss & { readonly steps?: GeometricSteps });

/** Options of {@link intersectRaySphereGeometric}. */
export interface GeometricOptions {
  /**
   * `true` (the default) uses the signed length s. `false` reproduces the notes' misprint —
   * `|R|` unsigned — for teaching: a ray pointing away from the sphere is then wrongly
   * reported as hitting it (SPEC topic 19, pitfall).
   */
  readonly signedProjection?: boolean;
}

/**
 * Ray–sphere intersection by the geometric method (SPEC topic 19): `A = C − P0`;
 * `R = ((A • v) / |v|²) v`; `q² = |A|² − |R|²`; if `q > r` there is no intersection (early
 * exit); `h = sqrt(r² − q²)`; the hits lie at distances `s ∓ h` from P0, `t = (s ∓ h) / |v|`,
 * with s the **signed** length `(A • v) / |v|`. Agrees with {@link intersectRaySphere} to
 * rounding, and returns its intermediate values in `steps`.
 */
export function intersectRaySphereGeometric(ray: Ray, sphere: Sphere, options: GeometricOptions = {}): RaySphereGeometricResult {
  assertRay('intersectRaySphereGeometric', ray);
  assertSphere('intersectRaySphereGeometric', sphere);
  const v = ray.direction;
  const lv = length3(v);
  if (lv === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  const o = ray.origin;
  const c = sphere.center;
  const A: Vec3 = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
  const r = sphere.radius;
  // Unit direction u = v / |v|: s = A • u, R = s u, q = |A − R| (no cancellation, Haines et al.).
  const u: Vec3 = [v[0] / lv, v[1] / lv, v[2] / lv];
  const signedS = A[0] * u[0] + A[1] * u[1] + A[2] * u[2];
  const R: Vec3 = [signedS * u[0], signedS * u[1], signedS * u[2]];
  const q = length3([A[0] - R[0], A[1] - R[1], A[2] - R[2]]);
  const s = options.signedProjection === false ? Math.abs(signedS) : signedS;
  if (q > r) {
    return { ...miss('no-real-roots', `the ray's line passes at distance q = ${q.toPrecision(4)} from the centre, more than r: no intersection`), steps: { A, R, s, q } };
  }
  // Products below are taken on inputs scaled by an exact power of two k (|A|, r ≲ 1), so they
  // cannot overflow, nor underflow while r is within ~1e-150 of the scene's size.
  const e = Math.max(Math.abs(A[0]), Math.abs(A[1]), Math.abs(A[2]), r);
  const k = rangeScale(e);
  // Fix: h = sqrt((r − q)(r + q)) unscaled overflowed to Infinity for r ≳ 1e154 (a finite hit was
  // reported as "t overflows") and underflowed to 0 for r ≲ 1e-154 (the chord collapsed).
  const h = Math.sqrt((r * k - q * k) * (r * k + q * k)) / k;
  const steps: GeometricSteps = { A, R, s, q, h };
  // Distances along u: s − h and s + h. The one of larger magnitude is added without
  // cancellation; the other comes from their product |A|² − r².
  const far = (s + (s >= 0 ? h : -h)) * k;
  const la = length3(A) * k;
  const prod = (la - r * k) * (la + r * k);
  const near = far === 0 ? 0 : prod / far;
  const lo = Math.min(near, far) / k / lv;
  const hi = Math.max(near, far) / k / lv;
  const result = rootsToResult(ray, [lo, hi], 'sphere');
  return { ...result, steps } as RaySphereGeometricResult;
}
