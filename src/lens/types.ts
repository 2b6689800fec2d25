/**
 * What the precision lens reports for a demo state (pure data, for the lens UI): the demo's main
 * result computed three ways — the notes' textbook formula in float64, the same formula in
 * float32 (Math.fround after every operation and on every input: what a GPU shader gets), and
 * our stable core — next to the exact value (src/core/exact), with each one's error.
 *
 * How errors are counted:
 * - `ulps`: Herbie's count, the number of floats between the result and the exact value rounded
 *   correctly to the result's own format — 0 means correctly rounded. A float32 result is counted
 *   in float32 ulps (one float32 ulp is 2^29 float64 ulps); `ulps64` counts the same result in
 *   float64 ulps, and `relativeError` is |x − X| / |X| as a double.
 * - `bitsLost`: `log₂(ulps + 1)`, of 53 bits for float64 and 24 for float32.
 * - The exact value is the exact answer for the state's doubles (not for decimal inputs): rational
 *   where the answer is rational, a square root enclosed to 256 bits otherwise, rounded correctly.
 */
import type { Vec3 } from '../core/types';

/** The demos the lens knows. */
export type LensDemoId = 'ray-sphere' | 'ray-plane' | 'ray-polygon' | 'point-in-polygon' | 'line-line';

/** The three ways of computing: the notes' formula in float64, in float32, and the core. */
export type MethodId = 'textbook' | 'float32' | 'stable';

/**
 * A qualitatively wrong answer: a miss where the exact answer hits (`false-miss`), a hit where
 * it misses (`false-hit`), a hit that is exactly behind the ray's origin (`behind-origin`), the
 * wrong side of a boundary — P0 inside the sphere or not, the point inside the polygon or not, on
 * the plane or beside it (`wrong-side`) — or the wrong sign of a test (`wrong-sign`).
 */
export type VerdictKind = 'false-miss' | 'false-hit' | 'behind-origin' | 'wrong-side' | 'wrong-sign';

/** A wrong answer of one method, in words the UI can show. */
export interface LensVerdict {
  readonly method: MethodId;
  readonly kind: VerdictKind;
  /** `rounding`: floating-point error; `tolerance`: the core's deliberate 1e-12 relative tolerance decided it. */
  readonly cause: 'rounding' | 'tolerance';
  readonly message: string;
}

/** One method's result and its error against the exact value. */
export interface LensMethod {
  readonly method: MethodId;
  /** "textbook formula, float64", … */
  readonly label: string;
  readonly format: 'float64' | 'float32';
  /** The method's answer in words: "hit at t = 4.5", "miss: Δ < 0 (no real roots)", "inside". */
  readonly answer: string;
  /** The main result as the method computed it (a float32 value for float32), or null when it has none. */
  readonly value: number | null;
  /** Its point (hit point, crossing), when it has one. */
  readonly point: Vec3 | null;
  /** Error in ulps of the method's own format (see the module comment); null without both values. */
  readonly ulps: number | null;
  /** The same error in float64 ulps. */
  readonly ulps64: number | null;
  /** `log₂(ulps + 1)`. */
  readonly bitsLost: number | null;
  /** `|value − exact| / |exact|`. */
  readonly relativeError: number | null;
  /** The signed distance of `point` from the true object (see LensReport.pointDistanceLabel). */
  readonly pointDistance: number | null;
  /** What it got qualitatively wrong, or null. */
  readonly verdict: LensVerdict | null;
}

/** The exact answer. */
export interface LensExact {
  readonly answer: string;
  /** The main result correctly rounded to a double, or null when it does not exist. */
  readonly value: number | null;
  /** The main result to 30 significant digits ("…" when cut), or null. */
  readonly decimal: string | null;
  /** Its point, each coordinate correctly rounded. */
  readonly point: Vec3 | null;
}

/** One edge of a polygon test, each method's sign of `n(i) • p − n(i) • p(i)` (1 outside, 0 on, −1 inside). */
export interface LensEdge {
  readonly index: number;
  readonly exactSign: -1 | 0 | 1;
  readonly textbookSign: -1 | 0 | 1;
  readonly float32Sign: -1 | 0 | 1;
  /** The core's decision (with its tolerance): true when the edge's test passes. */
  readonly stablePasses: boolean;
  /** The exact side value, rounded; and the textbook's float64 value. */
  readonly exactSide: number;
  readonly textbookSide: number;
}

/** The readouts the lens adds to the demo's panel. */
export interface LensReadouts {
  readonly 'ulps textbook': number | null;
  readonly 'ulps float32': number | null;
  readonly 'ulps stable': number | null;
  readonly 'bits lost textbook': number | null;
  readonly 'bits lost float32': number | null;
  readonly 'bits lost stable': number | null;
}

/** The lens for one demo state. */
export interface LensReport {
  readonly demo: LensDemoId;
  /** What the main result is, in words ("t, the ray parameter of the hit"). */
  readonly quantity: string;
  /** What `pointDistance` measures, or null when the demo has no point. */
  readonly pointDistanceLabel: string | null;
  readonly exact: LensExact;
  /** Textbook (float64), float32, stable — in that order. */
  readonly methods: readonly [LensMethod, LensMethod, LensMethod];
  readonly readouts: LensReadouts;
  /** Every method's verdict, in method order. */
  readonly verdicts: readonly LensVerdict[];
  /** Polygon demos: each edge's signs. */
  readonly edges?: readonly LensEdge[];
}
