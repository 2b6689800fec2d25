/**
 * The precision lens of the ray-sphere demo (SPEC topics 18, 19): t of the hit three ways — the
 * notes' quadratic `t = ((A • v) ∓ √((A • v)² − |v|² (|A|² − r²))) / |v|²` (or, with the demo's
 * geometric method, `t = (s ∓ √(r² − q²)) / |v|` with `q² = |A|² − |R|²`) in float64 and float32,
 * and the core's stable forms — against the exact root; the hit point's distance from the true
 * sphere; and verdicts for a false miss (a grazing ray whose discriminant rounds below 0), a false
 * hit, a hit behind the origin, or the wrong root.
 */
import type { Ray, Sphere, Vec3 } from '../core/types';
import {
  exactDecimal, exactRaySphere, exactSphereSurfaceDistance, qFromDouble, surdAddRational, surdScale, surdToDouble,
  type ExactRaySphereResult, type Surd,
} from '../core/exact';
import { intersectRaySphere, intersectRaySphereGeometric } from '../core/intersections/ray-sphere';
import { numberText } from '../core/display';
import { addScaled3, dot3, F32, F64, load, scale3, sub3, type Arith } from './arith';
import { exactView, findingOf, report, who, type MethodFinding } from './measure';
import type { LensReport, LensVerdict, MethodId } from './types';

/** What the ray-sphere lens measures: the ray, the sphere, and which of the notes' methods (the core runs the same one). */
export interface RaySphereLensInput {
  readonly ray: Ray;
  readonly sphere: Sphere;
  /** The quadratic (SPEC topic 18) or the geometric method (topic 19). */
  readonly method: 'algebraic' | 'geometric';
}

/** A method's answer: the smallest root t ≥ 0 (and which root it is), or why it has none. */
export type SphereOutcome =
  | { readonly kind: 'hit'; readonly t: number; readonly root: 'near' | 'far'; readonly point: Vec3 }
  | { readonly kind: 'miss'; readonly reason: 'no-real-roots' | 'behind-origin' | 'degenerate'; readonly why: string };

/** The smallest of two sorted roots that is ≥ 0, as an outcome. */
function pick(ar: Arith, o: Vec3, v: Vec3, near: number, far: number): SphereOutcome {
  if (!Number.isFinite(near) || !Number.isFinite(far)) return { kind: 'miss', reason: 'degenerate', why: 'its numbers overflowed' };
  if (far < 0) return { kind: 'miss', reason: 'behind-origin', why: `both roots came out negative (${numberText(near)}, ${numberText(far)})` };
  const t = near >= 0 ? near : far;
  return { kind: 'hit', t, root: near >= 0 ? 'near' : 'far', point: addScaled3(ar, o, v, t) };
}

/**
 * The notes' quadratic (SPEC topic 18) verbatim in the format of `ar`: `a = |v|²`, `b = A • v`,
 * `c = |A|² − r²`, `Δ = b² − a c`, `t = (b ∓ √Δ) / a`, each operation rounded.
 */
export function textbookQuadratic(ar: Arith, ray: Ray, sphere: Sphere): SphereOutcome {
  const r = ar.round;
  const o = load(ar, ray.origin), v = load(ar, ray.direction), c = load(ar, sphere.center), rad = r(sphere.radius);
  const A = sub3(ar, c, o);
  const a = dot3(ar, v, v);
  const b = dot3(ar, A, v);
  const cc = r(dot3(ar, A, A) - r(rad * rad));
  const disc = r(r(b * b) - r(a * cc));
  if (a === 0) return { kind: 'miss', reason: 'degenerate', why: 'v = 0' };
  if (disc < 0) return { kind: 'miss', reason: 'no-real-roots', why: `its discriminant Δ = (A • v)² − |v|² (|A|² − r²) came out ${numberText(disc)} < 0` };
  const sq = r(Math.sqrt(disc));
  return pick(ar, o, v, r(r(b - sq) / a), r(r(b + sq) / a));
}

/**
 * The notes' geometric method (SPEC topic 19, with the signed s) in the format of `ar`:
 * `R = ((A • v) / |v|²) v`, `q² = |A|² − |R|²`, stop if `q² > r²`, `h = √(r² − q²)`,
 * `s = (A • v) / |v|`, `t = (s ∓ h) / |v|`.
 */
export function textbookGeometric(ar: Arith, ray: Ray, sphere: Sphere): SphereOutcome {
  const r = ar.round;
  const o = load(ar, ray.origin), v = load(ar, ray.direction), c = load(ar, sphere.center), rad = r(sphere.radius);
  const A = sub3(ar, c, o);
  const vv = dot3(ar, v, v);
  if (vv === 0) return { kind: 'miss', reason: 'degenerate', why: 'v = 0' };
  const Av = dot3(ar, A, v);
  const R = scale3(ar, v, r(Av / vv));
  const q2 = r(dot3(ar, A, A) - dot3(ar, R, R));
  const r2 = r(rad * rad);
  if (q2 > r2) return { kind: 'miss', reason: 'no-real-roots', why: `its q² = |A|² − |R|² came out ${numberText(q2)} > r² = ${numberText(r2)}` };
  const h = r(Math.sqrt(r(r2 - q2)));
  const lv = r(Math.sqrt(vv));
  const s = r(Av / lv);
  return pick(ar, o, v, r(r(s - h) / lv), r(r(s + h) / lv));
}

/** The core's answer as an outcome: the same call the ray-sphere demo makes for its method. */
function stableOutcome({ ray, sphere, method }: RaySphereLensInput): SphereOutcome {
  const res = method === 'geometric' ? intersectRaySphereGeometric(ray, sphere) : intersectRaySphere(ray, sphere);
  return res.kind === 'hit'
    ? { kind: 'hit', t: res.t, root: res.inside ? 'far' : 'near', point: res.point }
    : { kind: 'miss', reason: res.reason, why: res.message };
}

/** What is qualitatively wrong with a method's outcome, or null. */
export function sphereVerdict(method: MethodId, m: SphereOutcome, exact: ExactRaySphereResult): LensVerdict | null {
  const name = who(method);
  const v = (kind: LensVerdict['kind'], message: string): LensVerdict => ({ method, kind, cause: 'rounding', message });
  if (m.kind === 'miss') {
    if (exact.kind !== 'hit') return null;
    return v('false-miss', `${name} reports no hit (${m.why}), but exactly the ray hits the sphere at t = ${exactDecimal(exact.t, 8)}.`);
  }
  if (exact.kind === 'miss') {
    if (exact.reason === 'behind-origin') return v('behind-origin', `${name} reports a hit at t = ${numberText(m.t)}, but exactly both roots are negative: the sphere is behind P0.`);
    return v('false-hit', `${name} reports a hit at t = ${numberText(m.t)}, but exactly Δ < 0: the ray's line passes outside the sphere.`);
  }
  const exactRoot = exact.inside ? 'far' : 'near';
  if (m.root === exactRoot) return null;
  if (m.root === 'far') {
    return v('wrong-side', `${name} takes the far root t = ${numberText(m.t)}, as if P0 were inside the sphere (its near root came out negative); exactly the near root is ≥ 0 and the ray enters at t = ${exactDecimal(exact.t, 8)}.`);
  }
  return v('behind-origin', `${name} reports the near root t = ${numberText(m.t)} ≥ 0, but exactly that root is negative (P0 is inside the sphere): that hit is behind the origin; the ray exits at t = ${exactDecimal(exact.t, 8)}.`);
}

function describe(m: SphereOutcome): string {
  if (m.kind === 'miss') return m.reason === 'no-real-roots' ? 'miss: no real roots' : m.reason === 'behind-origin' ? 'miss: behind P0' : `no answer: ${m.why}`;
  return `hit at t = ${numberText(m.t)}${m.root === 'far' ? ' (the far root: P0 inside)' : ''}`;
}

function finding(method: MethodId, m: SphereOutcome, exact: ExactRaySphereResult, sphere: Sphere): MethodFinding {
  const distance = (p: Vec3) => surdToDouble(exactSphereSurfaceDistance(p, sphere));
  return findingOf(method, describe(m), m.kind === 'hit' ? m : null, distance, sphereVerdict(method, m, exact));
}

/** The lens of a ray and a sphere, with the notes' method the ray-sphere demo has chosen. */
export function raySphereLens(input: RaySphereLensInput): LensReport {
  const { ray, sphere } = input;
  const outcome = stableOutcome(input);
  const textbook = input.method === 'geometric' ? textbookGeometric : textbookQuadratic;
  const exact = exactRaySphere(ray, sphere);
  const hit = exact.kind === 'hit' ? exact : null;
  let answer: string;
  if (exact.kind === 'hit') answer = `hit at t = ${exactDecimal(exact.t, 12)}${exact.tangent ? ' (tangent: Δ = 0 exactly)' : ''}${exact.inside ? ' (the far root: P0 inside)' : ''}`;
  else if (exact.reason === 'no-real-roots') answer = 'miss: Δ < 0 exactly (no real roots)';
  else answer = exact.reason === 'behind-origin' ? 'miss: both roots < 0 exactly (behind P0)' : exact.message;
  const point = hit ? exactPoint(ray, hit.t) : null;
  return report(
    {
      demo: 'ray-sphere',
      quantity: 't, the ray parameter of the nearest hit (t ≥ 0)',
      pointDistanceLabel: "the hit point's distance from the true sphere, |P − C| − r (world units; > 0 outside)",
      exact: { ...exactView(answer, hit ? hit.t : null, null), point },
    },
    [
      finding('textbook', textbook(F64, ray, sphere), exact, sphere),
      finding('float32', textbook(F32, ray, sphere), exact, sphere),
      finding('stable', outcome, exact, sphere),
    ],
    hit ? hit.t : null,
  );
}

/** The exact hit point `P0 + t v`, each coordinate a surd `(o + v p) + (v q) √r` rounded correctly. */
function exactPoint(ray: Ray, t: Surd): Vec3 {
  const at = (i: number): number => {
    const v = qFromDouble(ray.direction[i]);
    return surdToDouble(surdAddRational(surdScale(t, v), qFromDouble(ray.origin[i])));
  };
  return [at(0), at(1), at(2)];
}
