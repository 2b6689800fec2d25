/**
 * The precision lens of the ray-plane demo (SPEC topic 21): `t = (D − N • P0) / (N • v)` with
 * `D = N • Q`, three ways — the notes' formula in float64 and float32, and the core (which scales
 * to unit vectors and calls a ray parallel within its 1e-12 tolerance) — against the exact
 * rational t; the hit point's distance from the true plane; verdicts for a false miss (a ray
 * called parallel, or a t of the wrong sign), a false hit, a hit behind the origin.
 */
import type { Ray, Vec3 } from '../core/types';
import { RELATIVE_TOLERANCE } from '../core/tolerance';
import {
  exactDecimal, exactPlaneDistance, exactPlaneThrough, exactRayPlane, qToDouble, surdToDouble,
  type ExactPlane, type ExactRayPlaneResult, type Rational,
} from '../core/exact';
import { planeFromPointNormal } from '../core/planes';
import { intersectRayPlane } from '../core/intersections/ray-plane';
import { numberText } from '../core/display';
import { addScaled3, dot3, F32, F64, load, type Arith } from './arith';
import { exactView, findingOf, report, who, type MethodFinding } from './measure';
import type { LensReport, LensVerdict, MethodId } from './types';

/** What the ray-plane lens measures: the ray, and the plane through a point Q with normal N (`D = N • Q`). */
export interface RayPlaneLensInput {
  readonly ray: Ray;
  /** Q. */
  readonly point: Vec3;
  /** N, as given (not normalized). */
  readonly normal: Vec3;
}

/** A method's answer to "where does the ray meet the plane": t (also when negative) or why not. */
export type PlaneOutcome =
  | { readonly kind: 'hit'; readonly t: number; readonly point: Vec3 }
  | { readonly kind: 'behind-origin'; readonly t: number; readonly point: Vec3 }
  | { readonly kind: 'parallel'; readonly why: string }
  | { readonly kind: 'in-plane'; readonly why: string }
  | { readonly kind: 'degenerate'; readonly why: string };

/**
 * The notes' ray–plane step (SPEC topic 21) in the format of `ar`, each operation rounded:
 * `t = (D − N • P0) / (N • v)`; `N • v = 0` exactly is parallel (in the plane when also
 * `D − N • P0 = 0`). Also the plane step of ray-polygon (topic 22).
 */
export function textbookRayPlane(ar: Arith, ray: Ray, normal: Vec3, D: number): PlaneOutcome {
  const r = ar.round;
  const o = load(ar, ray.origin), v = load(ar, ray.direction);
  if (normal.every((x) => x === 0) || v.every((x) => x === 0)) return { kind: 'degenerate', why: 'N = 0 or v = 0' };
  const Nv = dot3(ar, normal, v);
  const gap = r(D - dot3(ar, normal, o));
  if (Nv === 0) {
    return gap === 0
      ? { kind: 'in-plane', why: 'N • v and D − N • P0 came out 0: the formula divides 0 by 0' }
      : { kind: 'parallel', why: `N • v came out 0 (D − N • P0 = ${numberText(gap)})` };
  }
  const t = r(gap / Nv);
  if (!Number.isFinite(t)) return { kind: 'degenerate', why: 't overflowed' };
  const point = addScaled3(ar, o, v, t);
  return t < 0 ? { kind: 'behind-origin', t, point } : { kind: 'hit', t, point };
}

/** The textbook plane in the format of `ar`: N as given, `D = N • Q`. */
export function textbookPlane(ar: Arith, q: Vec3, n: Vec3): { normal: Vec3; D: number } {
  const normal = load(ar, n);
  return { normal, D: dot3(ar, normal, load(ar, q)) };
}

/** The core's ray–plane result (or its plane step) as an outcome. */
export function planeOutcomeOf(res: { kind: 'hit'; t: number; point: Vec3 } | { kind: 'miss'; reason: string; message: string; t?: number }, ray: Ray): PlaneOutcome {
  if (res.kind === 'hit') return { kind: 'hit', t: res.t, point: res.point };
  if (res.reason === 'behind-origin' && res.t !== undefined) {
    const t = res.t;
    return { kind: 'behind-origin', t, point: [ray.origin[0] + t * ray.direction[0], ray.origin[1] + t * ray.direction[1], ray.origin[2] + t * ray.direction[2]] };
  }
  if (res.reason === 'parallel') return { kind: 'parallel', why: res.message };
  return res.reason === 'in-plane' ? { kind: 'in-plane', why: res.message } : { kind: 'degenerate', why: res.message };
}

/** True when the exact N • v is within the core's parallel tolerance (|N̂ • v̂| ≤ 1e-12): then its tolerance, not rounding, decided. */
export function withinParallelTolerance(Nv: Rational | null, normal: readonly number[], v: readonly number[]): boolean {
  if (Nv === null) return false;
  return Math.abs(qToDouble(Nv)) <= RELATIVE_TOLERANCE * Math.hypot(...normal) * Math.hypot(...v);
}

/**
 * What is qualitatively wrong with a method's plane outcome (SPEC topic 21), or null. `what`
 * names the object ("the plane", "the polygon's plane").
 */
export function planeVerdict(method: MethodId, m: PlaneOutcome, exact: ExactRayPlaneResult, what: string, tolerance: boolean): LensVerdict | null {
  const name = who(method);
  const cause: LensVerdict['cause'] = method === 'stable' && tolerance ? 'tolerance' : 'rounding';
  const v = (kind: LensVerdict['kind'], message: string): LensVerdict => ({ method, kind, cause, message });
  const exactT = 't' in exact ? exactDecimal(exact.t, 12) : '';
  const ek = exact.kind === 'hit' ? 'hit' : exact.reason;
  if (ek === 'degenerate' || (m.kind === 'degenerate' && ek !== 'hit')) return null;
  if (ek === 'hit') {
    if (m.kind === 'hit') return null;
    if (m.kind === 'behind-origin') return v('false-miss', `${name} finds t = ${numberText(m.t)} < 0 (${what} behind P0), but exactly t = ${exactT} ≥ 0: the ray hits it.`);
    const because = cause === 'tolerance' ? `calls the ray parallel to ${what} (|N̂ • v̂| is within its tolerance of 1e−12)` : `reports no crossing (${whyOf(m)})`;
    return v('false-miss', `${name} ${because}, but exactly N • v ≠ 0 and the ray meets ${what} at t = ${exactT}.`);
  }
  if (ek === 'behind-origin') {
    return m.kind === 'hit' ? v('behind-origin', `${name} reports a hit at t = ${numberText(m.t)} ≥ 0, but exactly t = ${exactT} < 0: ${what} is behind P0.`) : null;
  }
  if (ek === 'parallel') {
    if (m.kind === 'hit') return v('false-hit', `${name} reports a hit at t = ${numberText(m.t)}, but exactly N • v = 0: the ray runs parallel to ${what} and never meets it.`);
    return m.kind === 'in-plane' ? v('wrong-side', `${name} says the ray lies in ${what}, but exactly P0 is off it (N • P0 ≠ D): parallel, no hit.`) : null;
  }
  // Exactly in the plane.
  if (m.kind === 'parallel') return v('wrong-side', `${name} says the ray runs beside ${what}, but exactly P0 lies on it (N • P0 = D): the ray lies in ${what}.`);
  if (m.kind === 'hit' || m.kind === 'behind-origin') return v('wrong-side', `${name} finds one crossing at t = ${numberText(m.t)}, but exactly N • v = 0 and N • P0 = D: the whole ray lies in ${what}.`);
  return null;
}

function whyOf(m: PlaneOutcome): string {
  return m.kind === 'hit' || m.kind === 'behind-origin' ? '' : m.why;
}

function describe(m: PlaneOutcome): string {
  if (m.kind === 'hit') return `hit at t = ${numberText(m.t)}`;
  if (m.kind === 'behind-origin') return `miss: t = ${numberText(m.t)} < 0 (behind P0)`;
  return m.kind === 'parallel' ? 'miss: parallel (N • v = 0)' : m.kind === 'in-plane' ? 'the ray lies in the plane' : `no answer: ${m.why}`;
}

/** The exact outcome in words. */
export function exactPlaneAnswer(exact: ExactRayPlaneResult, what: string): string {
  if (exact.kind === 'hit') return `hit at t = ${exactDecimal(exact.t, 12)}`;
  if (exact.reason === 'behind-origin') return `miss: t = ${exactDecimal(exact.t, 12)} < 0 (behind P0)`;
  if (exact.reason === 'parallel') return `miss: parallel to ${what} (N • v = 0 exactly)`;
  return exact.reason === 'in-plane' ? `the ray lies in ${what} (exactly)` : exact.message;
}

/** Distance from the plane's exact plane, for a finding. */
export function planeDistance(plane: ExactPlane | null): (p: Vec3) => number | null {
  return (p) => (plane ? surdToDouble(exactPlaneDistance(p, plane)) : null);
}

/** The t and point of a plane outcome that crosses the plane (in front or behind), or null. */
export function crossingOf(m: PlaneOutcome): { readonly t: number; readonly point: Vec3 } | null {
  return m.kind === 'hit' || m.kind === 'behind-origin' ? m : null;
}

function finding(method: MethodId, m: PlaneOutcome, exact: ExactRayPlaneResult, plane: ExactPlane, tolerance: boolean): MethodFinding {
  return findingOf(method, describe(m), crossingOf(m), planeDistance(plane), planeVerdict(method, m, exact, 'the plane', tolerance));
}

/** The core's answer: the plane through Q, then the ray meets it (the ray-plane demo's two calls). */
function stableOutcome({ ray, point, normal }: RayPlaneLensInput): PlaneOutcome {
  const built = planeFromPointNormal(point, normal);
  return built.kind === 'ok' ? planeOutcomeOf(intersectRayPlane(ray, built.value), ray) : { kind: 'degenerate', why: 'N = 0: no plane' };
}

/** The lens of a ray and the plane through Q with normal N. */
export function rayPlaneLens(input: RayPlaneLensInput): LensReport {
  const { ray, point: Q, normal: N } = input;
  const plane = exactPlaneThrough(Q, N);
  const exact = exactRayPlane(ray, plane);
  const stable = stableOutcome(input);
  const tb = (ar: Arith) => {
    const p = textbookPlane(ar, Q, N);
    return textbookRayPlane(ar, ray, p.normal, p.D);
  };
  const value = 't' in exact ? exact.t : null;
  const tolerance = withinParallelTolerance(exact.Nv, N, ray.direction);
  return report(
    {
      demo: 'ray-plane',
      quantity: 't, the ray parameter where the ray meets the plane (negative: behind P0)',
      pointDistanceLabel: "the point's signed distance from the true plane, (N • P − D) / |N| (world units)",
      exact: exactView(exactPlaneAnswer(exact, 'the plane'), value, 'point' in exact ? exact.point : null),
    },
    [
      finding('textbook', tb(F64), exact, plane, false),
      finding('float32', tb(F32), exact, plane, false),
      finding('stable', stable, exact, plane, tolerance),
    ],
    value,
  );
}
