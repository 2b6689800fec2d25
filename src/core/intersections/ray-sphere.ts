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
import { assertFinite, assertLine, assertVec3 } from '../validate';
import {
  HIT, MISS_BEHIND, MISS_NO_ROOTS, MISS_POINT_OVERFLOW, MISS_T_OVERFLOW, MISS_TOO_FLAT, MISS_ZERO_DIRECTION, RAY_DIRECTION, RAY_ORIGIN, stageRay,
} from '../kernels/scalar';
import { CHECK_ROOTS, QUADRIC_LENGTH, QUADRIC_RAYS_OUT_LENGTH, pickRoot, prepareSphere, sphereRoots } from '../kernels/sphere';
import { quadricRays } from '../kernels/quadric-rays';
import { isRayShape, isVec3Shape, length3, miss, missTable, rangeScale, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE, type Hit, type RayPoint } from './results';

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

/** @internal Throws unless `sphere` is `{ center: finite 3-tuple, radius: finite ≥ 0 }`. */
export function assertSphere(fn: string, sphere: Sphere): void {
  if (!sphere || typeof sphere !== 'object') throw new TypeError(`${fn}: sphere must be { center, radius }`);
  assertVec3(fn, 'sphere.center', sphere.center);
  assertFinite(fn, 'sphere.radius', sphere.radius);
  if (sphere.radius < 0) throw new RangeError(`${fn}: sphere.radius must be ≥ 0, got ${sphere.radius}`);
}

/**
 * @internal The misses of the quadric kernels for a shape named `what` ('sphere', 'ellipsoid'),
 * indexed by −(miss code): built once, frozen (they carry no numbers).
 */
export function quadraticMisses(what: string): readonly RaySphereMiss[] {
  return missTable<RaySphereMiss['reason']>([
    [MISS_NO_ROOTS, 'no-real-roots', `the ray's line passes outside the ${what} (negative discriminant)`],
    [MISS_BEHIND, 'behind-origin', `the ${what} lies behind the ray's origin (both roots are negative)`],
    [MISS_ZERO_DIRECTION, 'degenerate', 'the ray direction v is the zero vector'],
    [MISS_TOO_FLAT, 'degenerate', 'the ellipsoid is too flat for the floating-point range (v M or P0 M overflows)'],
    [MISS_T_OVERFLOW, 'degenerate', OVERFLOW_MESSAGE],
    [MISS_POINT_OVERFLOW, 'degenerate', POINT_OVERFLOW_MESSAGE],
  ]);
}

const SPHERE_MISSES = quadraticMisses('sphere');

/** @internal The quadric kernel's prepared shape and output for the per-call functions. */
export const QUADRIC = new Float64Array(QUADRIC_LENGTH);
/** @internal */
export const QUADRIC_OUT = new Float64Array(QUADRIC_RAYS_OUT_LENGTH);
const T_OUT = new Float64Array(1);

/** @internal The quadric kernel on the staged ray (stageRay) and a prepared shape: its code. */
export function quadricCode(q: Float64Array): number {
  quadricRays(q, RAY_ORIGIN, RAY_DIRECTION, 0, 1, T_OUT, QUADRIC_OUT);
  return QUADRIC_OUT[3];
}

/** @internal The hit a quadric kernel found (in {@link QUADRIC_OUT}), with both points on the ray. */
export function quadraticHit(ray: Ray): RaySphereHit {
  const o = ray.origin, v = ray.direction;
  const t = QUADRIC_OUT[0], other = QUADRIC_OUT[1];
  return {
    kind: 'hit',
    t,
    point: [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]],
    other: { t: other, point: [o[0] + other * v[0], o[1] + other * v[1], o[2] + other * v[2]] },
    inside: QUADRIC_OUT[2] === 1,
  };
}

/**
 * Ray–sphere intersection by the quadratic (SPEC topic 18). With `A = C − P0`:
 * `|v|² t² − 2 (A • v) t + (|A|² − r²) = 0`,
 * `t = ((A • v) ± sqrt((A • v)² − |v|² (|A|² − r²))) / |v|²`, solved in the numerically stable
 * form (see the module comment; the arithmetic is kernels/sphere.ts, shared with
 * intersectRaysSphere). Returns the smallest `t ≥ 0` (the far root when P0 is inside).
 * Misses: `'no-real-roots'` (negative discriminant), `'behind-origin'` (both roots negative),
 * `'degenerate'` (v = 0). v need not be a unit vector.
 */
export function intersectRaySphere(ray: Ray, sphere: Sphere): RaySphereResult {
  // Compute first (performance): with the shapes right, the kernel's ordinary range implies
  // finite inputs (kernels/sphere.ts, sphereRoots); anything else — extremes, misuse — takes
  // intersectRaySphereChecked, with the naming checks and the same kernel as the batch.
  if (isRayShape(ray) && isSphereShape(sphere)) {
    const o = ray.origin, v = ray.direction, c = sphere.center, r = sphere.radius;
    const ox = o[0], oy = o[1], oz = o[2];
    const code = sphereRoots(c[0] - ox, c[1] - oy, c[2] - oz, v[0], v[1], v[2], r, r * r, QUADRIC_OUT);
    if (code === HIT && Math.abs(ox) + Math.abs(oy) + Math.abs(oz) < 1e300) return quadraticHit(ray);
    if (code > CHECK_ROOTS && code !== HIT) return SPHERE_MISSES[-code];
  }
  return intersectRaySphereChecked(ray, sphere);
}

/** {@link intersectRaySphere} with the naming checks, through the batch kernel (cold). */
function intersectRaySphereChecked(ray: Ray, sphere: Sphere): RaySphereResult {
  assertLine('intersectRaySphere', 'ray', ray);
  assertSphere('intersectRaySphere', sphere);
  stageRay(ray.origin, ray.direction);
  const code = quadricCode(prepareSphere(sphere, QUADRIC));
  return code === HIT ? quadraticHit(ray) : SPHERE_MISSES[-code];
}

/** True when `sphere` is `{ center: 3 numbers, radius: a number ≥ 0 }` (finite or not: see above). */
function isSphereShape(sphere: unknown): boolean {
  if (typeof sphere !== 'object' || sphere === null) return false;
  const s = sphere as { center?: unknown; radius?: unknown };
  const r = s.radius;
  return isVec3Shape(s.center) && typeof r === 'number' && r >= 0;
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
  assertLine('intersectRaySphereGeometric', 'ray', ray);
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
  // h is taken on the scaled inputs because sqrt((r − q)(r + q)) unscaled overflows to Infinity
  // for r ≳ 1e154 (a finite hit would be reported as "t overflows") and underflows to 0 for
  // r ≲ 1e-154 (the chord would collapse).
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
  const code = pickRoot(lo, hi, o[0], o[1], o[2], v[0], v[1], v[2], QUADRIC_OUT);
  const result = code === HIT ? quadraticHit(ray) : SPHERE_MISSES[-code];
  return { ...result, steps } as RaySphereGeometricResult;
}
