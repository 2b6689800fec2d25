/**
 * The precision lens of the point-in-polygon demo (SPEC topic 15): the half-plane test value
 * `n(k) • p − n(k) • P(k)` of the edge nearest p, three ways — the notes' formula (two dot
 * products compared) in float64 and float32, and the core (difference first, `n(k) • (p − P(k))`,
 * with its own inside decision and 1e-12 tolerance) — against the exact value; every edge's
 * sign; verdicts for a wrong side (inside called outside or back) and a wrong sign.
 */
import type { Built, Vec2, Vec3 } from '../core/types';
import { dot, sub } from '../core/vectors';
import { exactDecimal, exactHalfSpaceSigns, qToDouble, type ExactContainment, type ExactHalfSpaceTest, type ExactNormalRule } from '../core/exact';
import { edgeOutwardNormals, pointInConvexPolygon, pointInConvexPolygonNotes, type Containment } from '../core/polygons';
import { minusSign, numberText } from '../core/display';
import { F32, F64, load, type Arith } from './arith';
import { exactView, report, who, type MethodFinding } from './measure';
import { edgeTable, fanNormal, firstEdgesNormal, floatEdgeTests, withinEdgeTolerance, type FloatEdgeTest } from './polygon-tests';
import type { LensReport, LensVerdict, MethodId } from './types';
import { edgeMapCentre, ulpMap, type UlpMap } from './ulp-map';

/** What the point-in-polygon lens measures: p, the convex polygon, and how N is found. */
export interface PointInPolygonLensInput {
  readonly p: Vec2;
  readonly polygon: readonly Vec2[];
  /** The notes' N = e(0) × e(1) (`'first-edges'`) or the fan sum (`'fan'`): the textbook formula, the core and the exact test all use it. */
  readonly normal: ExactNormalRule;
}

/**
 * The notes' tests of p against the polygon (SPEC topic 15) in the format of `ar`, with the
 * demo's choice of N: `'first-edges'` the notes' e(0) × e(1) (the demo's default), `'fan'` the fan sum.
 */
export function textbookPointInPolygon(ar: Arith, p: Vec2, polygon: readonly Vec2[], normal: ExactNormalRule = 'first-edges'): FloatEdgeTest[] {
  const pts = polygon.map((q) => load(ar, q));
  return floatEdgeTests(ar, load(ar, p), pts, normal === 'fan' ? fanNormal(ar, pts) : firstEdgesNormal(ar, pts));
}

/** The core's edge normals and test, with the same N (the point-in-polygon demo's calls for its two choices). */
function coreTest({ p, polygon, normal }: PointInPolygonLensInput): { n: Built<Vec2[], string>; test: Containment } {
  if (normal === 'fan') return { n: edgeOutwardNormals(polygon), test: pointInConvexPolygon(p, polygon) };
  const notes = pointInConvexPolygonNotes(p, polygon);
  return { n: notes.n, test: notes.test };
}

/** The edge whose line p is nearest on the inner side, or farthest outside: max of `side / |n(i)|` (exact, rounded for the choice). */
function decisiveEdge(tests: readonly ExactHalfSpaceTest[]): number {
  let best = 0, bestD = -Infinity;
  tests.forEach((t, i) => {
    const n = t.normal.map(qToDouble);
    const len = Math.hypot(n[0], n[1], n[2]);
    const d = len > 0 ? qToDouble(t.side) / len : -Infinity;
    if (d > bestD) { best = i; bestD = d; }
  });
  return best;
}

function lift(p: Vec2): Vec3 {
  return [p[0], p[1], 0];
}

function insideWords(c: Extract<ExactContainment, { kind: 'inside' | 'outside' }>): string {
  if (c.kind === 'outside') return 'outside';
  return c.onBoundary ? 'exactly on an edge (which counts as inside)' : 'inside';
}

/** What is qualitatively wrong with a method's decisions, or null. */
export function pointVerdict(
  method: MethodId, passes: readonly boolean[], signs: readonly (-1 | 0 | 1)[] | null, exact: Extract<ExactContainment, { kind: 'inside' | 'outside' }>,
  p: Vec2, polygon: readonly Vec2[],
): LensVerdict | null {
  const name = who(method);
  const inside = passes.every(Boolean);
  const wrong = exact.tests.findIndex((e, i) => e.passes !== passes[i]);
  if (inside !== (exact.kind === 'inside')) {
    const i = Math.max(0, wrong);
    const e = exact.tests[i];
    const tolerance = method === 'stable' && withinEdgeTolerance(e, lift(p), lift(polygon[i]));
    const says = inside ? `inside (edge ${i}'s test passes)` : `outside (edge ${i}'s test fails)`;
    const within = tolerance ? ` — within its tolerance (1e−12 relative) of edge ${i}` : '';
    return {
      method, kind: 'wrong-side', cause: tolerance ? 'tolerance' : 'rounding',
      message: `${name} says p is ${says}${within}, but exactly p is ${insideWords(exact)}: n(${i}) • p − n(${i}) • P${i} = ${exactDecimal(e.side, 4)}.`,
    };
  }
  const flipped = signs ? exact.tests.findIndex((e, i) => e.sign !== signs[i]) : wrong;
  if (flipped < 0) return null;
  const e = exact.tests[flipped];
  const got = signs ? (signs[flipped] > 0 ? 'positive (outside)' : signs[flipped] < 0 ? 'negative (inside)' : '0 (on the edge)') : e.passes ? 'a failing test' : 'a passing test';
  return {
    method, kind: 'wrong-sign', cause: method === 'stable' && withinEdgeTolerance(e, lift(p), lift(polygon[flipped])) ? 'tolerance' : 'rounding',
    message: `${name} gets edge ${flipped} wrong: its n(${flipped}) • p − n(${flipped}) • P${flipped} came out ${got}, but exactly it is ${exactDecimal(e.side, 4)}; p's side of the polygon is still right.`,
  };
}

/** The lens of a point and a convex polygon. */
export function pointInPolygonLens(input: PointInPolygonLensInput): LensReport {
  const { p, polygon: P, normal: rule } = input;
  const d = coreTest(input);
  const exact = exactHalfSpaceSigns(p, P, { normal: rule });
  const quantityOf = (k: number | string) => `n(${k}) • p − n(${k}) • P${k}, the half-plane test of edge ${k}, the edge nearest p (> 0: outside it)`;
  const quantity = quantityOf('k');
  if (exact.kind === 'degenerate' || d.test.kind === 'degenerate' || d.n.kind !== 'ok') {
    const none = (method: MethodId): MethodFinding => ({ method, answer: 'no polygon (zero area)', value: null, point: null, pointDistance: null, verdict: null });
    return report({ demo: 'point-in-polygon', quantity, pointDistanceLabel: null, exact: exactView(exact.kind === 'degenerate' ? exact.message : 'no polygon', null, null) }, [none('textbook'), none('float32'), none('stable')], null);
  }
  const k = decisiveEdge(exact.tests);
  const tb64 = textbookPointInPolygon(F64, p, P, rule);
  const tb32 = textbookPointInPolygon(F32, p, P, rule);
  const core = d.test.tests;
  const normals = d.n.value;
  const stableSide = dot(normals[k], sub(p, P[k]));
  const words = (inside: boolean) => (inside ? 'inside' : 'outside');
  const floatFinding = (method: MethodId, tests: readonly FloatEdgeTest[], ar: Arith): MethodFinding => ({
    method,
    // Every digit of the two dot products: rounding them for display would hide the very error the lens shows (99 ≤ 99).
    answer: `${words(tests.every((t) => t.passes))} (edge ${k}: ${minusSign(String(tests[k].value))} ${tests[k].passes ? '≤' : '>'} ${minusSign(String(tests[k].limit))})`,
    value: ar.round(tests[k].value - tests[k].limit),
    point: null,
    pointDistance: null,
    verdict: pointVerdict(method, tests.map((t) => t.passes), tests.map((t) => t.sign), exact, p, P),
  });
  return report(
    {
      demo: 'point-in-polygon',
      quantity: quantityOf(k),
      pointDistanceLabel: null,
      exact: exactView(`${insideWords(exact)} (edge ${k}: ${exactDecimal(exact.tests[k].side, 12)})`, exact.tests[k].side, null),
      edges: edgeTable(exact.tests, tb64, tb32, core),
    },
    [
      floatFinding('textbook', tb64, F64),
      floatFinding('float32', tb32, F32),
      {
        method: 'stable',
        answer: `${words(d.test.kind === 'inside')} (edge ${k}: n(${k}) • (p − P${k}) = ${minusSign(String(stableSide))})`,
        value: stableSide,
        point: null,
        pointDistance: null,
        verdict: pointVerdict('stable', core.map((t) => t.passes), null, exact, p, P),
      },
    ],
    exact.tests[k].side,
  );
}

/** Options of {@link pointInPolygonUlpMapOf}. */
export interface PolygonUlpMapOptions {
  /** The edge (default: the one nearest p, as the lens's main result). */
  readonly edge?: number;
  /** The notes' half-plane test (default) or Kettner's orientation test with the edge's ends. */
  readonly test?: 'half-plane' | 'orientation';
  /** Cells per side (default 256). */
  readonly size?: number;
}

/**
 * The ulp map of a point-in-polygon lens input: the grid of adjacent doubles around the point of an
 * edge nearest p, each cell's naive and exact sign (see ulpMap). Null when the polygon has no area.
 */
export function pointInPolygonUlpMapOf(input: PointInPolygonLensInput, options: PolygonUlpMapOptions = {}): (UlpMap & { readonly edge: number }) | null {
  const { p, polygon: P, normal: rule } = input;
  const exact = exactHalfSpaceSigns(p, P, { normal: rule });
  if (exact.kind === 'degenerate') return null;
  const edge = options.edge ?? decisiveEdge(exact.tests);
  const a = P[edge], b = P[(edge + 1) % P.length];
  const centre = edgeMapCentre(a, b, p);
  const map = options.test === 'orientation'
    ? ulpMap({ test: 'orientation', q: a, r: b, centre, size: options.size })
    : ulpMap({ test: 'half-plane', polygon: P, edge, centre, size: options.size, normal: rule });
  return { ...map, edge };
}
