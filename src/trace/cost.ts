/**
 * What tracing costs on this machine, measured as it goes: ms per pixel for each kind of pass
 * (which effects it traces), from the bands the workers report (each worker times its own
 * renderRegion call, so a band's figure leaves out queueing and messages, but not the time the
 * worker's core spent on other threads — which is what the next pass will meet too). The pass
 * planner (passes.ts) predicts a pass's time from it. Plain data, updated by pure functions.
 */
import type { TraceOptions } from './types';

/** ms per pixel per worker of each pass kind (see {@link costKey}), smoothed; and the per-pass overhead. */
export interface CostModel {
  readonly perPixel: Readonly<Record<string, number>>;
  /** ms a pass costs beyond its bands' tracing (messages, compiling the scene), smoothed. */
  readonly overheadMs: number;
}

/**
 * The first guess, before anything was measured: 1e-4 ms per ray and pixel — one thread of a
 * laptop traces primary rays with direct light at about 10 M pixels/s, and the demo's default
 * (shadows to 2 lights, 2 bounces: about 5 rays a pixel) at about 2 M. Measurements replace it
 * after the first bands.
 */
const GUESS_MS_PER_RAY_PIXEL = 1e-4;

/** How much a new sample counts (an exponential moving average: recent bands matter most). */
const WEIGHT = 0.3;

/** The model before any measurement. */
export const INITIAL_COSTS: CostModel = { perPixel: {}, overheadMs: 3 };

/** The kind of a pass for the cost model: the effects it traces (the scene and the size aside). */
export function costKey(options: TraceOptions): string {
  return `${options.shadows ? 's' : '-'}${Math.max(0, Math.min(4, Math.floor(options.depth)))}`;
}

/**
 * A rough ray count per pixel of a pass kind, for a kind never measured: the primary ray, a
 * shadow ray to each of 2 lights, and about half the pixels reflecting once per bounce.
 */
function guessRaysPerPixel(options: TraceOptions): number {
  const depth = Math.max(0, Math.min(4, Math.floor(options.depth)));
  const perLevel = 1 + (options.shadows ? 2 : 0);
  let rays = 0;
  for (let d = 0, share = 1; d <= depth; d++, share *= 0.5) rays += share * perLevel;
  return rays;
}

/** ms per pixel per worker of a pass kind: measured, or guessed from the measured kinds (or the first guess). */
export function msPerPixel(model: CostModel, options: TraceOptions): number {
  const key = costKey(options);
  const known = model.perPixel[key];
  if (known !== undefined) return known;
  // Scale a measured kind by the ratio of the guessed ray counts (a ray costs about the same).
  const rays = guessRaysPerPixel(options);
  const measured = Object.entries(model.perPixel)[0];
  if (!measured) return GUESS_MS_PER_RAY_PIXEL * rays;
  const [k, v] = measured;
  return (v * rays) / guessRaysPerPixel({ shadows: k[0] === 's', depth: Number(k.slice(1)), offsetOrigins: true });
}

/**
 * The model after a band of `pixels` pixels of kind `options` took `ms` in a worker. With
 * `fastDown` (for a figure that should say what the thread does at its best) a cheaper sample
 * replaces the figure at once — a cost that was high while the JIT had not yet optimized the
 * tracer should not linger — and a dearer one counts a third as much as usual, since a thread
 * descheduled for a moment only ever makes a sample dearer.
 */
export function recordBand(model: CostModel, options: TraceOptions, pixels: number, ms: number, fastDown = false): CostModel {
  if (!(pixels > 0) || !(ms >= 0) || !Number.isFinite(ms)) return model;
  const key = costKey(options);
  const sample = ms / pixels;
  const old = model.perPixel[key];
  const next = old === undefined || (fastDown && sample < old) ? sample : old + (fastDown ? WEIGHT / 3 : WEIGHT) * (sample - old);
  return { ...model, perPixel: { ...model.perPixel, [key]: next } };
}

/**
 * The model after a whole pass: it took `wallMs` from its first band sent to its last band in,
 * while its bands' tracing, spread over `workers`, accounts for `tracedMs / workers`; what is left
 * is the pass's overhead.
 */
export function recordPass(model: CostModel, wallMs: number, tracedMs: number, workers: number): CostModel {
  if (!Number.isFinite(wallMs) || !Number.isFinite(tracedMs) || workers < 1) return model;
  const sample = Math.max(0, wallMs - tracedMs / workers);
  return { ...model, overheadMs: model.overheadMs + WEIGHT * (sample - model.overheadMs) };
}

/** The predicted wall time (ms) of a pass of `pixels` pixels of kind `options` on `workers` workers. */
export function predictPassMs(model: CostModel, options: TraceOptions, pixels: number, workers: number): number {
  return model.overheadMs + (pixels * msPerPixel(model, options)) / Math.max(1, workers);
}
