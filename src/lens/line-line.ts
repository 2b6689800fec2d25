/**
 * The precision lens of the line-line demo (SPEC topic 23): t on the first line,
 * `t = (n1 • P1 − n1 • P0) / (n1 • v0)` with `N = v0 × v1`, `n1 = v1 × N`, three ways — the notes'
 * formula in float64 and float32, and the core (unit directions, coplanarity and parallelism
 * within its 1e-12 tolerance) — against the exact rational t (for skew lines: the foot of the
 * common perpendicular, which the same formula gives); the crossing point's distance from the
 * exact one; verdicts for a false miss, a false hit (lines exactly skew or parallel), a crossing
 * behind a ray's origin.
 */
import type { Line, Vec3 } from '../core/types';
import { exactClosestPoints, exactDecimal, qDistance, qVec3, surdToDouble, type ExactLinesResult, type QVec3 } from '../core/exact';
import { intersectLines } from '../core/intersections/line-line';
import { numberText } from '../core/display';
import { addScaled3, cross3, dot3, F32, F64, load, type Arith } from './arith';
import { exactView, findingOf, report, who, type MethodFinding } from './measure';
import type { LensReport, LensVerdict, MethodId } from './types';

/** A method's answer: t, s and the point (also behind an origin; the textbook's also for skew lines), or why not. */
export type LinesOutcome =
  | Crossing<'hit'> | Crossing<'behind-origin'>
  | { readonly kind: 'skew-only'; readonly distance: number }
  | NoCrossing<'parallel'> | NoCrossing<'coincident'> | NoCrossing<'degenerate'>;

/** Parameters and point of a crossing (or of the closest points). */
interface Crossing<K extends string> {
  readonly kind: K;
  readonly t: number;
  readonly s: number;
  readonly point: Vec3;
}

/** No crossing, and why. */
interface NoCrossing<K extends string> {
  readonly kind: K;
  readonly why: string;
}

/** Which of the two are rays. */
interface Rays {
  readonly firstIsRay: boolean;
  readonly secondIsRay: boolean;
}

/** What the line-line lens measures: `P0 + t v0` and `P1 + s v1`, each a line or a ray (t ≥ 0, s ≥ 0). */
export interface LineLineLensInput extends Rays {
  readonly first: Line<Vec3>;
  readonly second: Line<Vec3>;
}

/**
 * The notes' formula (SPEC topic 23) verbatim in the format of `ar`: `N = v0 × v1`,
 * `n1 = v1 × N`, `t = (n1 • P1 − n1 • P0) / (n1 • v0)`, `n0 = v0 × N`,
 * `s = (n0 • P0 − n0 • P1) / (n0 • v1)`; `n1 • v0 = 0` is parallel. It has no skew test (the notes
 * assume the lines share a plane): for skew lines it gives the closest points.
 */
function textbookLines(ar: Arith, first: Line<Vec3>, second: Line<Vec3>, rays: Rays): LinesOutcome {
  const r = ar.round;
  const p0 = load(ar, first.origin), v0 = load(ar, first.direction), p1 = load(ar, second.origin), v1 = load(ar, second.direction);
  if (v0.every((x) => x === 0) || v1.every((x) => x === 0)) return { kind: 'degenerate', why: 'a direction is 0' };
  const N = cross3(ar, v0, v1);
  const n1 = cross3(ar, v1, N);
  const n0 = cross3(ar, v0, N);
  const den = dot3(ar, n1, v0);
  const denS = dot3(ar, n0, v1);
  if (den === 0 || denS === 0) return { kind: 'parallel', why: 'n1 • v0 came out 0' };
  const t = r(r(dot3(ar, n1, p1) - dot3(ar, n1, p0)) / den);
  const s = r(r(dot3(ar, n0, p0) - dot3(ar, n0, p1)) / denS);
  if (!Number.isFinite(t) || !Number.isFinite(s)) return { kind: 'degenerate', why: 't or s overflowed' };
  const point = addScaled3(ar, p0, v0, t);
  return (rays.firstIsRay && t < 0) || (rays.secondIsRay && s < 0) ? { kind: 'behind-origin', t, s, point } : { kind: 'hit', t, s, point };
}

/** The core's answer: the line-line demo's call. */
function stableOutcome({ first, second, firstIsRay, secondIsRay }: LineLineLensInput): LinesOutcome {
  const res = intersectLines(first, second, { firstIsRay, secondIsRay });
  if (res.kind === 'hit') return { kind: 'hit', t: res.t, s: res.s, point: res.point };
  if (res.reason === 'behind-origin') {
    const o = first.origin, v = first.direction, t = res.t;
    return { kind: 'behind-origin', t, s: res.s, point: [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]] };
  }
  if (res.reason === 'skew') return { kind: 'skew-only', distance: res.distance };
  if (res.reason === 'parallel') return { kind: 'parallel', why: res.message };
  return res.reason === 'coincident' ? { kind: 'coincident', why: res.message } : { kind: 'degenerate', why: res.message };
}

/** What is qualitatively wrong with a method's outcome, or null. */
export function linesVerdict(method: MethodId, m: LinesOutcome, exact: ExactLinesResult): LensVerdict | null {
  const name = who(method);
  // The core decides parallel, coincident and skew with its tolerance; the textbook only rounds.
  const cause: LensVerdict['cause'] = method === 'stable' ? 'tolerance' : 'rounding';
  const v = (kind: LensVerdict['kind'], message: string, c: LensVerdict['cause'] = cause): LensVerdict => ({ method, kind, cause: c, message });
  const ek = exact.kind === 'miss' ? 'behind-origin' : exact.kind;
  const crossing = m.kind === 'hit' || m.kind === 'behind-origin';
  if (ek === 'degenerate' || m.kind === 'degenerate') return null;
  if (ek === 'hit') {
    if (m.kind === 'hit') return null;
    if (m.kind === 'behind-origin') return v('false-miss', `${name} finds the crossing behind a ray's origin (t = ${numberText(m.t)}, s = ${numberText(m.s)}), but exactly it is in front: t = ${'t' in exact ? exactDecimal(exact.t, 12) : ''}.`, 'rounding');
    if (m.kind === 'skew-only') return v('false-miss', `${name} calls the lines skew (${numberText(m.distance)} apart), but exactly they meet, at t = ${'t' in exact ? exactDecimal(exact.t, 12) : ''}.`, 'rounding');
    return v('false-miss', `${name} calls the lines ${m.kind}, but exactly N = v0 × v1 ≠ 0 and they meet at t = ${'t' in exact ? exactDecimal(exact.t, 12) : ''}.`);
  }
  if (ek === 'behind-origin') {
    return m.kind === 'hit' ? v('behind-origin', `${name} reports a crossing at t = ${numberText(m.t)}, s = ${numberText(m.s)}, but exactly it lies behind a ray's origin (t = ${'t' in exact ? exactDecimal(exact.t, 8) : ''}, s = ${'s' in exact ? exactDecimal(exact.s, 8) : ''}).`, 'rounding') : null;
  }
  if (ek === 'skew') {
    // Only the core tests coplanarity: the notes' formula gives the closest points of skew lines.
    return method === 'stable' && m.kind === 'hit' && 'distance' in exact
      ? v('false-hit', `${name} counts the lines as meeting (coplanar within its tolerance), but exactly they are skew, ${exactDecimal(exact.distance, 4)} apart.`)
      : null;
  }
  // Exactly parallel or coincident.
  if (crossing) return v('false-hit', `${name} finds a crossing at t = ${numberText(m.t)}, but exactly N = v0 × v1 = 0: the lines are ${ek}.`, 'rounding');
  if (m.kind !== ek && (m.kind === 'parallel' || m.kind === 'coincident')) return v('wrong-side', `${name} calls the lines ${m.kind}, but exactly they are ${ek}.`);
  return null;
}

function describe(m: LinesOutcome): string {
  if (m.kind === 'hit') return `cross at t = ${numberText(m.t)}, s = ${numberText(m.s)}`;
  if (m.kind === 'behind-origin') return `miss: the crossing (t = ${numberText(m.t)}, s = ${numberText(m.s)}) is behind a ray's origin`;
  if (m.kind === 'skew-only') return `skew, ${numberText(m.distance)} apart (no t)`;
  return `${m.kind}: ${m.why}`;
}

function finding(method: MethodId, m: LinesOutcome, exact: ExactLinesResult, exactPoint: QVec3 | null): MethodFinding {
  const distance = (p: Vec3) => (exactPoint ? surdToDouble(qDistance(qVec3(p), exactPoint)) : null);
  return findingOf(method, describe(m), m.kind === 'hit' || m.kind === 'behind-origin' ? m : null, distance, linesVerdict(method, m, exact));
}

/** The lens of two lines (or rays). */
export function lineLineLens(input: LineLineLensInput): LensReport {
  const { first, second } = input;
  const rays: Rays = { firstIsRay: input.firstIsRay, secondIsRay: input.secondIsRay };
  const exact = exactClosestPoints(first, second, rays);
  const has = 't' in exact;
  let answer: string;
  if (exact.kind === 'hit') answer = `cross at t = ${exactDecimal(exact.t, 12)}, s = ${exactDecimal(exact.s, 12)}`;
  else if (exact.kind === 'skew') answer = `skew, ${exactDecimal(exact.distance, 6)} apart: closest points at t = ${exactDecimal(exact.t, 12)}, s = ${exactDecimal(exact.s, 12)}`;
  else if (exact.kind === 'miss') answer = `miss: the crossing (t = ${exactDecimal(exact.t, 8)}, s = ${exactDecimal(exact.s, 8)}) is behind a ray's origin`;
  else answer = exact.kind === 'degenerate' ? exact.message : `${exact.kind}, ${exactDecimal(exact.distance, 6)} apart`;
  const point = has ? exact.point0 : null;
  return report(
    {
      demo: 'line-line',
      quantity: 't, the parameter of the crossing on the first line (for skew lines: of its closest point)',
      pointDistanceLabel: 'the distance of the point P0 + t v0 from the exact one (world units)',
      exact: exactView(answer, has ? exact.t : null, point),
    },
    [
      finding('textbook', textbookLines(F64, first, second, rays), exact, point),
      finding('float32', textbookLines(F32, first, second, rays), exact, point),
      finding('stable', stableOutcome(input), exact, point),
    ],
    has ? exact.t : null,
  );
}
