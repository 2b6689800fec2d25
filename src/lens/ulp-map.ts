/**
 * The ulp map (Kettner et al., "Classroom examples of robustness problems in geometric
 * computations", 2004/2008): the grid of adjacent doubles around a point near a line — nextafter
 * steps in x and in y — and, for each cell, the sign a naive floating-point test gives, the exact
 * sign, and whether they differ. Two tests:
 *
 * - `'orientation'`: Kettner's `orient(p, q, r) = (q_x − p_x)(r_y − p_y) − (q_y − p_y)(r_x − p_x)`
 *   (> 0: p, q, r counter-clockwise), p the cell;
 * - `'half-plane'`: the notes' test of edge i of a convex polygon (SPEC topic 15),
 *   `n(i) • p − n(i) • p(i)` with `n(i) = e(i) × N` computed in doubles (> 0: p outside edge i).
 *
 * Performance: both are affine in p, `α + β p_x + γ p_y` with exact α, β, γ, and the columns'
 * x are increasing, so along a row the exact value `β x_i + (α + γ y_j)` is monotone in i: its
 * sign changes at most once, found by a binary search over the 256 column terms. A 256 × 256 map
 * costs about 256 × 9 BigInt comparisons for the exact signs, not 65,536 exact evaluations.
 * Pure, with typed arrays: the UI can run it in a worker and transfer the buffers.
 */
import type { Vec2 } from '../core/types';
import {
  exactFanNormal, type ExactNormalRule, qAdd, qCompare, qCross, qDot, qFromDouble, qMul, qNeg, qSign, qSub, qVec3, qVSub, stepFloat, type Rational,
} from '../core/exact';
import { cross3, dot3, F64, sign } from './arith';
import { fanNormal, firstEdgesNormal } from './polygon-tests';

/** Kettner's naive orientation test (the point p first). */
export interface OrientationMapInput {
  readonly test: 'orientation';
  readonly q: Vec2;
  readonly r: Vec2;
}

/** The notes' half-plane test of one edge of a convex polygon (counter-clockwise or not: N decides). */
export interface HalfPlaneMapInput {
  readonly test: 'half-plane';
  readonly polygon: readonly Vec2[];
  readonly edge: number;
  /** Which N: the notes' e(0) × e(1) (`'first-edges'`, default, the demo's default) or the fan sum. */
  readonly normal?: ExactNormalRule;
}

/** Where the grid lies: `centre` is the double at cell (offset, offset); cells are adjacent doubles. */
export interface UlpGrid {
  readonly centre: Vec2;
  /** Cells per side (default 256). */
  readonly size?: number;
  /** The centre's column and row (default size / 2; 0 puts it in the lower-left corner, as in Kettner et al.'s pictures). */
  readonly offset?: number;
}

/** What {@link ulpMap} maps: a test and its grid. */
export type UlpMapInput = (OrientationMapInput | HalfPlaneMapInput) & UlpGrid;

/** The map: cell (i, j) is the point (xs[i], ys[j]), stored at index j · size + i (row 0 is the lowest y). */
export interface UlpMap {
  readonly size: number;
  readonly xs: Float64Array;
  readonly ys: Float64Array;
  /** The naive test's sign per cell: 1, 0 or −1. */
  readonly naive: Int8Array;
  /** The exact sign per cell. */
  readonly exact: Int8Array;
  /** 1 where the two differ. */
  readonly differs: Uint8Array;
  /** How many cells differ, and that count over size². */
  readonly wrong: number;
  readonly wrongFraction: number;
}

/** The naive float test and its exact affine form `α + β x + γ y`. */
interface Test {
  naive(x: number, y: number): number;
  readonly alpha: Rational;
  readonly beta: Rational;
  readonly gamma: Rational;
}

function orientationTest(q: Vec2, r: Vec2): Test {
  const [qx, qy] = q, [rx, ry] = r;
  const Qx = qFromDouble(qx), Qy = qFromDouble(qy), Rx = qFromDouble(rx), Ry = qFromDouble(ry);
  return {
    naive: (px, py) => (qx - px) * (ry - py) - (qy - py) * (rx - px),
    // (q − p) × (r − p) = (q_x r_y − q_y r_x) + p_x (q_y − r_y) + p_y (r_x − q_x)
    alpha: qSub(qMul(Qx, Ry), qMul(Qy, Rx)),
    beta: qSub(Qy, Ry),
    gamma: qSub(Rx, Qx),
  };
}

function halfPlaneTest(polygon: readonly Vec2[], edge: number, rule: ExactNormalRule): Test {
  const k = polygon.length;
  if (!Number.isInteger(edge) || edge < 0 || edge >= k) throw new RangeError(`ulpMap: edge must be an index of the polygon (0 … ${k - 1}), got ${edge}`);
  // In doubles, as the notes' formula computes it.
  const pts = polygon.map((p) => [p[0], p[1], 0] as const);
  const N = rule === 'fan' ? fanNormal(F64, pts) : firstEdgesNormal(F64, pts);
  const a = pts[edge], b = pts[(edge + 1) % k];
  const n = cross3(F64, [b[0] - a[0], b[1] - a[1], 0], N);
  const limit = dot3(F64, n, a);
  // Exactly: side = n(i) • (p − p(i)) with the exact n(i).
  const qp = polygon.map((p) => qVec3(p));
  const eN = rule === 'fan' ? exactFanNormal(qp) : qCross(qVSub(qp[1], qp[0]), qVSub(qp[2], qp[1]));
  const en = qCross(qVSub(qp[(edge + 1) % k], qp[edge]), eN);
  return {
    naive: (x, y) => (n[0] * x + n[1] * y + n[2] * 0) - limit,
    alpha: qNeg(qDot(en, qp[edge])),
    beta: en[0],
    gamma: en[1],
  };
}

/** The values of `size` adjacent doubles with `v` at index `offset`. */
function adjacent(v: number, size: number, offset: number): Float64Array {
  const out = new Float64Array(size);
  for (let i = 0; i < size; i++) out[i] = stepFloat(v, i - offset);
  return out;
}

/**
 * The exact signs of `col[i] + row` for all i, col monotone in i (increasing when `up`), written
 * into `out` from `start`: −1 … −1, at most one 0, 1 … 1 (or the reverse).
 */
function monotoneSigns(col: readonly Rational[], row: Rational, up: boolean, out: Int8Array, start: number): void {
  const n = col.length;
  const minusRow = qNeg(row);
  // The first index whose value is ≥ 0 (increasing) or ≤ 0 (decreasing): cmp(col[i], −row).
  const past = (i: number) => {
    const c = qCompare(col[i], minusRow);
    return up ? c >= 0 : c <= 0;
  };
  let lo = 0, hi = n;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (past(mid)) hi = mid;
    else lo = mid + 1;
  }
  const before: -1 | 1 = up ? -1 : 1;
  for (let i = 0; i < n; i++) {
    if (i < lo) out[start + i] = before;
    else if (i === lo && qCompare(col[i], minusRow) === 0) out[start + i] = 0;
    else out[start + i] = -before as -1 | 1;
  }
}

/**
 * The ulp map of a naive test around `centre` (see the module comment). Throws a RangeError for a
 * size outside 1 … 1024 or a bad edge index; for non-finite inputs (misuse) the exact side throws.
 */
export function ulpMap(input: UlpMapInput): UlpMap {
  const size = input.size ?? 256;
  if (!Number.isInteger(size) || size < 1 || size > 1024) throw new RangeError(`ulpMap: size must be an integer in 1 … 1024, got ${size}`);
  const offset = input.offset ?? Math.floor(size / 2);
  const test = input.test === 'orientation' ? orientationTest(input.q, input.r) : halfPlaneTest(input.polygon, input.edge, input.normal ?? 'first-edges');
  const xs = adjacent(input.centre[0], size, offset);
  const ys = adjacent(input.centre[1], size, offset);
  // Exact: sign(col[i] + row[j]) with col[i] = β x_i (monotone in i) and row[j] = α + γ y_j.
  const col = Array.from(xs, (x) => qMul(test.beta, qFromDouble(x)));
  const up = qSign(test.beta) >= 0;
  const naive = new Int8Array(size * size);
  const exact = new Int8Array(size * size);
  const differs = new Uint8Array(size * size);
  let wrong = 0;
  for (let j = 0; j < size; j++) {
    const y = ys[j];
    monotoneSigns(col, qAdd(test.alpha, qMul(test.gamma, qFromDouble(y))), up, exact, j * size);
    for (let i = 0; i < size; i++) {
      const c = j * size + i;
      const s = sign(test.naive(xs[i], y));
      naive[c] = s;
      if (s !== exact[c]) {
        differs[c] = 1;
        wrong++;
      }
    }
  }
  return { size, xs, ys, naive, exact, differs, wrong, wrongFraction: wrong / (size * size) };
}

/** The point of cell (i, j): where a click on the map moves the demo's point. */
export function ulpMapCell(map: UlpMap, i: number, j: number): Vec2 {
  return [map.xs[i], map.ys[j]];
}

/**
 * A grid centre on the segment a → b: the point of the segment nearest `near` (its midpoint
 * when `near` is omitted or the segment has no length), rounded to doubles — so within an ulp of
 * the edge's line, where the naive tests go wrong.
 */
export function edgeMapCentre(a: Vec2, b: Vec2, near?: Vec2): Vec2 {
  const ex = b[0] - a[0], ey = b[1] - a[1];
  const ee = ex * ex + ey * ey;
  let t = 0.5;
  if (near && ee > 0) t = Math.min(1, Math.max(0, ((near[0] - a[0]) * ex + (near[1] - a[1]) * ey) / ee));
  return [a[0] + t * ex, a[1] + t * ey];
}
