/**
 * The pass planner of the progressive tracer: after the scene changes, which passes to trace, in
 * order, each replacing the last on screen — as interactive renderers do. The first pass traces
 * primary rays with direct light only (no shadow rays, no reflections) at whatever resolution
 * its predicted time fits in the budget (cost.ts measures the cost per pixel as it goes);
 * shadows, reflections and the full resolution come in the later passes. The last pass is
 * always the full image with the asked-for options, so what is on screen once the scene stops
 * does not depend on what came before. Pure: the same inputs give the same plan.
 */
import { msPerPixel, predictPassMs, type CostModel } from './cost';
import type { TraceOptions } from './types';

/** One pass: an image of width × height (the full image scaled down, or itself), traced with `options` in bands of `rows` rows. */
export interface PassSpec {
  readonly width: number;
  readonly height: number;
  readonly options: TraceOptions;
  /** Rows per band (the unit of work a worker takes; small, so that a stale band ends soon). */
  readonly rows: number;
  /** The last pass: the full image with the asked-for options. */
  readonly final: boolean;
}

export interface PlanInput {
  /** The full image's size. */
  readonly width: number;
  readonly height: number;
  /** The options of the full image (the demo's). */
  readonly options: TraceOptions;
  readonly costs: CostModel;
  readonly workers: number;
  /** The first pass's predicted time (ms, wall, all workers) must fit in this. */
  readonly budgetMs: number;
  /** Pixels of a picture already drawn before these passes (an instant pass): a first pass must have more, or it is left out. */
  readonly above?: number;
}

/** What an instant pass is planned from: the full image, its options, and what tracing costs on the page's own thread. */
export interface InstantInput {
  readonly width: number;
  readonly height: number;
  readonly options: TraceOptions;
  /** ms per pixel on this thread (one thread: no overhead, no sharing). */
  readonly costs: CostModel;
  readonly budgetMs: number;
  /** The smallest size, whatever it costs (a probe that measures the cost again). */
  readonly smallest?: boolean;
}

/** The reductions of the full image the passes may use (640 × 480 → 480 × 360, 400 × 300, 320 × 240, … 80 × 60). */
export const SCALES: readonly number[] = [1, 4 / 3, 1.6, 2, 2.5, 3.2, 4, 5, 6.4, 8];

/**
 * The sizes of an instant pass (traced on the page's own thread within the update, so that a
 * picture of the new scene is in the very frame that shows the scene moved): 80 × 60, 64 × 48.
 */
export const INSTANT_SCALES: readonly number[] = [8, 10];

/** A band's target time in a worker (ms): a stale band keeps its worker at most about this long. */
export const BAND_MS = 6;

/** At most this many bands per pass (on a slow machine bands grow rather than multiply: each costs a message and a copy). */
export const MAX_BANDS = 48;

/** Each later pass is predicted to cost at least this many times the one before (fewer, bigger steps). */
const REFINE_STEP = 4;

/** At most this many passes. */
const MAX_PASSES = 4;

/** The options of a first pass: primary rays and direct light (every light seen), no reflections. */
export function previewOptions(options: TraceOptions): TraceOptions {
  return { depth: 0, shadows: false, offsetOrigins: options.offsetOrigins };
}

/** The size of the full image reduced by `scale` (at least 1 × 1). */
export function scaledSize(width: number, height: number, scale: number): { width: number; height: number } {
  return { width: Math.max(1, Math.round(width / scale)), height: Math.max(1, Math.round(height / scale)) };
}

/**
 * Rows per band for a pass: about {@link BAND_MS} of one worker's time, at least two bands per
 * worker (so that the workers share the pass evenly) and at most {@link MAX_BANDS} bands.
 */
export function bandRows(width: number, height: number, options: TraceOptions, costs: CostModel, workers: number): number {
  const perRow = width * msPerPixel(costs, options);
  const byTime = perRow > 0 ? Math.floor(BAND_MS / perRow) : height;
  const byShare = Math.ceil(height / (2 * Math.max(1, workers)));
  return Math.max(1, Math.ceil(height / MAX_BANDS), Math.min(height, byTime, byShare));
}

/**
 * The instant pass, if one fits in `budgetMs` on the page's own thread: direct light at the
 * largest of {@link INSTANT_SCALES} predicted to fit, else null (a slow device leaves it to the
 * workers). One band: it is traced in one call.
 */
export function planInstantPass(input: InstantInput): PassSpec | null {
  const { width, height, options, costs, budgetMs } = input;
  const preview = previewOptions(options);
  for (const scale of input.smallest ? INSTANT_SCALES.slice(-1) : INSTANT_SCALES) {
    const s = scaledSize(width, height, scale);
    if (s.width * s.height * msPerPixel(costs, preview) <= budgetMs) return { ...s, options: preview, rows: s.height, final: false };
  }
  return null;
}

/** The passes to trace after a change of the scene, first to last (see the module comment). */
export function planPasses(input: PlanInput): PassSpec[] {
  const { width, height, options, costs, workers, budgetMs, above = 0 } = input;
  for (const [name, v] of [['width', width], ['height', height], ['workers', workers]] as const) {
    if (!Number.isInteger(v) || v < 1) throw new RangeError(`planPasses: ${name} must be a positive integer, got ${v}`);
  }
  if (!(budgetMs > 0)) throw new RangeError(`planPasses: budgetMs must be positive, got ${budgetMs}`);
  const pass = (scale: number, o: TraceOptions, final = false): PassSpec => {
    const s = final ? { width, height } : scaledSize(width, height, scale);
    return { ...s, options: o, rows: bandRows(s.width, s.height, o, costs, workers), final };
  };
  const predict = (p: PassSpec) => predictPassMs(costs, p.options, p.width * p.height, workers);
  const final = pass(1, options, true);
  const finalMs = predict(final);
  if (finalMs <= budgetMs) return [final];

  // The first pass: direct light at the largest size that fits in the budget (or the smallest
  // size) — left out when it would be no larger than the picture already drawn.
  const preview = previewOptions(options);
  const fit = SCALES.map((s) => pass(s, preview)).find((p) => predict(p) <= budgetMs) ?? pass(SCALES[SCALES.length - 1], preview);
  const first = fit.width * fit.height > above ? fit : null;
  const plan = first ? [first] : [];
  // Between it and the full image, the full options at growing sizes (never smaller than the
  // first) when the full image is far off.
  const floorPixels = Math.max(above, first ? first.width * first.height : 0);
  let lastMs = first ? predict(first) : budgetMs;
  for (const s of [...SCALES].reverse()) {
    if (s === 1 || plan.length >= MAX_PASSES - 1) continue;
    const p = pass(s, options);
    const ms = predict(p);
    if (p.width * p.height > floorPixels && ms >= REFINE_STEP * lastMs && ms * REFINE_STEP <= finalMs) {
      plan.push(p);
      lastMs = ms;
    }
  }
  plan.push(final);
  return plan;
}
