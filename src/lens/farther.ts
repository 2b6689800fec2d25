/**
 * The lens's "farther" control, its pure part: the steps k = 0 … 9 (the demo's object moved
 * 10^k times farther from P0 along the ray) and the error series of each method against k, made
 * from the lens reports at each k (pure data for the plot). What moves, per demo, is a move of
 * the demo's own inputs, so it lives with the demos' side of the lens (src/features/lens/lens-states.ts,
 * `fartherState`).
 */
import type { LensDemoId, LensReport, MethodId, VerdictKind } from './types';

/** The k of the control: 0 … 9. */
export const FARTHER_STEPS: readonly number[] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9];

/** One series per method: a value per k, null where the method (or the exact answer) has none. */
export type PerMethod<T> = Readonly<Record<MethodId, readonly T[]>>;

/** The error of each method against k, for the plot. */
export interface FartherSeries {
  readonly demo: LensDemoId;
  readonly k: readonly number[];
  /** 10^k. */
  readonly factor: readonly number[];
  readonly ulps: PerMethod<number | null>;
  readonly bitsLost: PerMethod<number | null>;
  readonly relativeError: PerMethod<number | null>;
  /** The verdict kind per k (a false miss at k = 8, …), or null. */
  readonly verdicts: PerMethod<VerdictKind | null>;
}

/** The series from the lens report at each k (`reports[i]` for `ks[i]`; a RangeError when their counts differ). */
export function fartherSeriesOf(demo: LensDemoId, ks: readonly number[], reports: readonly LensReport[]): FartherSeries {
  if (reports.length !== ks.length) throw new RangeError(`fartherSeriesOf: one report per k, got ${reports.length} reports for ${ks.length} steps`);
  const per = <T>(pick: (m: LensReport['methods'][number]) => T): PerMethod<T> => ({
    textbook: reports.map((r) => pick(r.methods[0])),
    float32: reports.map((r) => pick(r.methods[1])),
    stable: reports.map((r) => pick(r.methods[2])),
  });
  return {
    demo,
    k: ks,
    factor: ks.map((k) => 10 ** k),
    ulps: per((m) => m.ulps),
    bitsLost: per((m) => m.bitsLost),
    relativeError: per((m) => m.relativeError),
    verdicts: per((m) => m.verdict?.kind ?? null),
  };
}
