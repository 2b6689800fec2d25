/**
 * Turning a method's value and the exact value into the lens's numbers (ulps, bits lost,
 * relative error; see types.ts for how they are counted), shared by every demo's lens.
 */
import type { Vec3 } from '../core/types';
import {
  bitsLost, exactDecimal, exactRound, FLOAT32, FLOAT64, isSurd, qVecToDoubles, relativeError, surdEnclosure, ulpsFromRounded,
  type ExactReal, type QVec3, type Rational,
} from '../core/exact';
import type { LensExact, LensMethod, LensReadouts, LensReport, LensVerdict, MethodId } from './types';

/** The methods' labels, in the lens's order. */
export const METHOD_LABELS: Readonly<Record<MethodId, string>> = {
  textbook: 'textbook formula, float64',
  float32: 'textbook formula, float32 (GPU)',
  stable: 'stable form (our core), float64',
};

/** Digits of the exact value's decimal string. */
const DECIMAL_DIGITS = 30;

/** What a method found, before its error is measured. */
export interface MethodFinding {
  readonly method: MethodId;
  readonly answer: string;
  readonly value: number | null;
  readonly point: Vec3 | null;
  readonly pointDistance: number | null;
  readonly verdict: LensVerdict | null;
}

/** The exact main result prepared once for measuring several methods: rounded to both formats, and as a rational (a surd's 256-bit enclosure). */
export interface ExactTarget {
  readonly float64: number;
  readonly float32: number;
  readonly rational: Rational;
}

/** Prepares an exact value for {@link measureMethod}. */
export function exactTarget(exact: ExactReal): ExactTarget {
  return {
    float64: exactRound(exact, FLOAT64),
    float32: exactRound(exact, FLOAT32),
    rational: isSurd(exact) ? surdEnclosure(exact).lo : exact,
  };
}

/**
 * A method's finding from its answer: `at` (its t and point, or null when it has none), the
 * point's distance from the true object by `distance` (when the point is finite), and its verdict.
 */
export function findingOf(
  method: MethodId, answer: string, at: { readonly t: number; readonly point: Vec3 } | null,
  distance: (p: Vec3) => number | null, verdict: LensVerdict | null,
): MethodFinding {
  return {
    method,
    answer,
    value: at ? at.t : null,
    point: at ? at.point : null,
    pointDistance: at && at.point.every(Number.isFinite) ? distance(at.point) : null,
    verdict,
  };
}

/** A method's finding measured against the exact main result (null when there is none). */
export function measureMethod(f: MethodFinding, exact: ExactTarget | null): LensMethod {
  const format = f.method === 'float32' ? FLOAT32 : FLOAT64;
  const comparable = exact !== null && f.value !== null && Number.isFinite(f.value);
  const ulps = comparable ? ulpsFromRounded(f.value!, exact[format.name], format) : null;
  return {
    method: f.method,
    label: METHOD_LABELS[f.method],
    format: format.name,
    answer: f.answer,
    value: f.value,
    point: f.point,
    ulps,
    ulps64: comparable ? ulpsFromRounded(f.value!, exact.float64, FLOAT64) : null,
    bitsLost: ulps === null ? null : bitsLost(ulps),
    relativeError: comparable ? relativeError(f.value!, exact.rational) : null,
    pointDistance: f.pointDistance,
    verdict: f.verdict,
  };
}

/** The exact answer for the report. */
export function exactView(answer: string, value: ExactReal | null, point: QVec3 | null): LensExact {
  return {
    answer,
    value: value === null ? null : exactRound(value),
    decimal: value === null ? null : exactDecimal(value, DECIMAL_DIGITS),
    point: point === null ? null : qVecToDoubles(point),
  };
}

/** The readouts (`ulps textbook`, `ulps float32`, `ulps stable`, and the bits lost). */
export function readoutsOf(methods: readonly LensMethod[]): LensReadouts {
  const [t, f, s] = methods;
  return {
    'ulps textbook': t.ulps,
    'ulps float32': f.ulps,
    'ulps stable': s.ulps,
    'bits lost textbook': t.bitsLost,
    'bits lost float32': f.bitsLost,
    'bits lost stable': s.bitsLost,
  };
}

/** Assembles a report from the three findings (textbook, float32, stable, in that order). */
export function report(
  base: Pick<LensReport, 'demo' | 'quantity' | 'pointDistanceLabel' | 'exact' | 'edges'>,
  findings: readonly [MethodFinding, MethodFinding, MethodFinding],
  exact: ExactReal | null,
): LensReport {
  const target = exact === null ? null : exactTarget(exact);
  const methods = findings.map((f) => measureMethod(f, target)) as unknown as [LensMethod, LensMethod, LensMethod];
  return {
    ...base,
    methods,
    readouts: readoutsOf(methods),
    verdicts: methods.flatMap((m) => (m.verdict ? [m.verdict] : [])),
  };
}

/** "The textbook formula (float32)" etc., to start a verdict's sentence. */
export function who(method: MethodId): string {
  return method === 'textbook' ? 'The textbook formula (float64)' : method === 'float32' ? 'The textbook formula in float32' : 'Our core';
}
