/**
 * The precision lens of the ray-polygon demo (SPEC topic 22): the polygon's plane
 * `t = (D − N • P0) / (N • v)` (topic 21), then the half-plane tests of the point (topic 15),
 * three ways — the notes' formulas in float64 and float32, and the core — against the exact t and
 * the exact signs; verdicts for a false miss (a point just inside an edge found outside), a false
 * hit, a hit behind the origin, a ray wrongly called parallel.
 */
import type { Ray, Vec3 } from '../core/types';
import {
  exactDecimal, exactFanNormal, exactRayPolygon, qDot, qToDouble, qVec3, qVIsZero,
  type ExactContainment, type ExactPlane, type ExactRayPolygonResult,
} from '../core/exact';
import { pointInConvexPolygon, polygonNormal, type Containment } from '../core/polygons';
import { planeFromPointNormal } from '../core/planes';
import { intersectRayPlane, type RayPlaneResult } from '../core/intersections/ray-plane';
import { intersectRayPolygon, type RayPolygonResult } from '../core/intersections/ray-polygon';
import { numberText } from '../core/display';
import { dot3, F32, F64, load, sign, type Arith } from './arith';
import { exactView, findingOf, report, who, type MethodFinding } from './measure';
import { edgeName, edgeTable, fanNormal, firstWrongEdge, floatEdgeTests, withinEdgeTolerance, type FloatEdgeTest } from './polygon-tests';
import { crossingOf, exactPlaneAnswer, planeDistance, planeOutcomeOf, planeVerdict, textbookRayPlane, withinParallelTolerance, type PlaneOutcome } from './ray-plane';
import type { LensReport, LensVerdict, MethodId } from './types';

/** What the ray-polygon lens measures: the ray and a planar convex polygon. */
export interface RayPolygonLensInput {
  readonly ray: Ray;
  /** The polygon's vertices, in order. */
  readonly vertices: readonly Vec3[];
  /** The core's option: a ray lying in the polygon's plane is intersected with its edges. */
  readonly reportInPlane: boolean;
}

/** A method's answer: its plane step, and (when the plane is hit) its edge tests. */
export interface PolygonOutcome {
  readonly plane: PlaneOutcome;
  readonly tests: readonly FloatEdgeTest[] | null;
  /** Inside every edge (null without a plane point). */
  readonly inside: boolean | null;
  /** A hit of a ray lying in the plane (edge method), core only. */
  readonly inPlaneHit?: { readonly t: number; readonly point: Vec3 };
}

/** The notes' ray–polygon (SPEC topic 22) in the format of `ar`: plane through p₀ with the fan-sum N, then the edge tests. */
export function textbookRayPolygon(ar: Arith, ray: Ray, vertices: readonly Vec3[]): PolygonOutcome {
  const pts = vertices.map((p) => load(ar, p));
  const N = fanNormal(ar, pts);
  const plane = textbookRayPlane(ar, ray, N, dot3(ar, N, pts[0]));
  if (plane.kind !== 'hit') return { plane, tests: null, inside: null };
  const tests = floatEdgeTests(ar, plane.point, pts, N);
  return { plane, tests, inside: tests.every((t) => t.passes) };
}

/** The core's results: the intersection, its plane step and the edge tests of the point it found. */
interface CoreRayPolygon {
  readonly result: RayPolygonResult;
  /** Null when the polygon has no plane. */
  readonly plane: RayPlaneResult | null;
  readonly tests: Containment | null;
}

/** The core's calls, as the ray-polygon demo makes them. */
function coreRayPolygon({ ray, vertices, reportInPlane }: RayPolygonLensInput): CoreRayPolygon {
  const n = polygonNormal(vertices);
  // As in the demo: a normal that is not finite (a polygon below the floating-point range) counts as no polygon.
  const broken = n.kind === 'ok' && !n.value.every(Number.isFinite);
  const result: RayPolygonResult = broken
    ? { kind: 'miss', reason: 'degenerate', message: 'the polygon is too small for the floating-point range: its normal cannot be computed' }
    : intersectRayPolygon(ray, vertices, { reportInPlane });
  const built = n.kind === 'ok' && !broken ? planeFromPointNormal(vertices[0], n.value) : null;
  const plane = built?.kind === 'ok' ? intersectRayPlane(ray, built.value) : null;
  // The hit point when there is one (the core decides relative to the polygon, so it can differ
  // from the plane point in the last bits), else the plane point that missed.
  const at = result.kind === 'hit' ? result.point : plane?.kind === 'hit' ? plane.point : null;
  return { result, plane, tests: at ? pointInConvexPolygon(at, vertices) : null };
}

/** The core's answer as an outcome. */
function stableOutcome(d: CoreRayPolygon, ray: Ray): PolygonOutcome {
  const onPlane: PlaneOutcome = d.plane ? planeOutcomeOf(d.plane, ray) : { kind: 'degenerate', why: d.result.kind === 'miss' ? d.result.message : 'no plane' };
  // A hit reports the polygon's own t (computed relative to its first vertex), which can differ
  // in the last bits from the t of the ray–plane step.
  const hit = d.result.kind === 'hit' && !d.result.inPlane ? d.result : null;
  const plane: PlaneOutcome = hit && onPlane.kind === 'hit' ? { kind: 'hit', t: hit.t, point: hit.point } : onPlane;
  const tests = d.tests && d.tests.kind !== 'degenerate' && plane.kind === 'hit'
    // The core reports n(i) • P and n(i) • p(i) as the notes write them; it decides with `passes`.
    ? d.tests.tests.map((t) => ({ value: t.value, limit: t.limit, sign: sign(t.value - t.limit), passes: t.passes }))
    : null;
  const res = d.result;
  const inPlaneHit = res.kind === 'hit' && res.inPlane ? { t: res.t, point: res.point } : undefined;
  return { plane, tests, inside: plane.kind === 'hit' ? res.kind === 'hit' : null, inPlaneHit };
}

function insideText(c: ExactContainment | null): string {
  return c && c.kind !== 'degenerate' && c.onBoundary ? 'exactly on its boundary (which counts as inside)' : 'inside';
}

/** What is qualitatively wrong with a method's outcome, or null. */
export function polygonVerdict(method: MethodId, m: PolygonOutcome, exact: ExactRayPolygonResult, ray: Ray, vertices: readonly Vec3[], plane: ExactPlane | null): LensVerdict | null {
  const ep = exact.plane;
  if (!ep) return null;
  const name = who(method);
  const exactInside = exact.kind === 'hit';
  if (ep.kind === 'hit' && m.plane.kind === 'hit' && m.inside !== null && exact.tests && exact.tests.kind !== 'degenerate') {
    if (m.inside === exactInside) return null;
    const passes = m.tests ? m.tests.map((t) => t.passes) : [];
    const i = Math.max(0, firstWrongEdge(exact.tests.tests, passes));
    const e = exact.tests.tests[i];
    const tolerance = method === 'stable' && withinEdgeTolerance(e, m.plane.point, vertices[i]);
    const cause: LensVerdict['cause'] = tolerance ? 'tolerance' : 'rounding';
    if (exactInside) {
      const why = m.tests ? ` (${edgeName(i, 'P')} fails: ${numberText(m.tests[i].value)} > ${numberText(m.tests[i].limit)})` : '';
      return { method, kind: 'false-miss', cause, message: `${name} finds the plane point outside the polygon${why}, but exactly it is ${insideText(exact.tests)}: the ray hits the polygon.` };
    }
    const why = tolerance ? ` (within its tolerance of edge ${i})` : '';
    return { method, kind: 'false-hit', cause, message: `${name} finds the plane point inside the polygon${why}, but exactly it is outside edge ${i} (n(${i}) • P − n(${i}) • p(${i}) = ${exactDecimal(e.side, 4)} > 0): the ray misses.` };
  }
  const tolerance = method === 'stable' && plane !== null && withinParallelTolerance(ep.Nv, plane.normal.map(qToDouble), ray.direction);
  return planeVerdict(method, m.plane, ep, "the polygon's plane", tolerance);
}

function describe(m: PolygonOutcome): string {
  if (m.inPlaneHit) return `hit at t = ${numberText(m.inPlaneHit.t)} (in the plane: edge method)`;
  const p = m.plane;
  if (p.kind === 'hit') return m.inside ? `hit at t = ${numberText(p.t)}` : `miss: the plane point (t = ${numberText(p.t)}) is outside`;
  if (p.kind === 'behind-origin') return `miss: the plane is behind P0 (t = ${numberText(p.t)})`;
  if (p.kind === 'in-plane') return 'no answer: the ray lies in the plane (0 / 0)';
  return p.kind === 'parallel' ? 'miss: parallel to the plane' : `no answer: ${p.why}`;
}

function finding(method: MethodId, m: PolygonOutcome, exact: ExactRayPolygonResult, ray: Ray, vertices: readonly Vec3[], plane: ExactPlane | null): MethodFinding {
  const at = m.inPlaneHit ?? crossingOf(m.plane);
  return findingOf(method, describe(m), at, planeDistance(plane), polygonVerdict(method, m, exact, ray, vertices, plane));
}

/** The polygon's exact plane: the fan-sum N through p₀, or null when N = 0 exactly. */
function polygonPlane(vertices: readonly Vec3[]): ExactPlane | null {
  const pts = vertices.map((p) => qVec3(p));
  const normal = exactFanNormal(pts);
  return qVIsZero(normal) ? null : { normal, d: qDot(normal, pts[0]) };
}

/** The lens of a ray and a convex polygon. */
export function rayPolygonLens(input: RayPolygonLensInput): LensReport {
  const { ray, vertices } = input;
  const d = coreRayPolygon(input);
  const exact = exactRayPolygon(ray, vertices, { reportInPlane: input.reportInPlane });
  const ep = exact.plane;
  const value = exact.kind === 'hit' ? exact.t : ep && 't' in ep ? ep.t : null;
  const point = exact.kind === 'hit' ? exact.point : ep && 'point' in ep ? ep.point : null;
  const c = exact.tests;
  const exactPlane = polygonPlane(vertices);
  let answer: string;
  if (exact.kind === 'hit') answer = `hit at t = ${exactDecimal(exact.t, 12)}${exact.inPlane ? ' (in the plane: edge method)' : ''}`;
  else if (exact.reason === 'outside' && ep && 't' in ep) answer = `miss: the plane point (t = ${exactDecimal(ep.t, 12)}) is outside, exactly`;
  else answer = ep ? exactPlaneAnswer(ep, "the polygon's plane") : exact.message;
  const tb64 = textbookRayPolygon(F64, ray, vertices);
  const tb32 = textbookRayPolygon(F32, ray, vertices);
  const stable = stableOutcome(d, ray);
  const edges = c && c.kind !== 'degenerate' && tb64.tests && tb32.tests && stable.tests && ep?.kind === 'hit'
    ? edgeTable(c.tests, tb64.tests, tb32.tests, d.tests && d.tests.kind !== 'degenerate' ? d.tests.tests : [])
    : undefined;
  return report(
    {
      demo: 'ray-polygon',
      quantity: "t, the ray parameter where the ray meets the polygon's plane (the hit, when inside)",
      pointDistanceLabel: "the point's signed distance from the polygon's true plane (world units)",
      exact: exactView(answer, value, point),
      edges,
    },
    [
      finding('textbook', tb64, exact, ray, vertices, exactPlane),
      finding('float32', tb32, exact, ray, vertices, exactPlane),
      finding('stable', stable, exact, ray, vertices, exactPlane),
    ],
    value,
  );
}
