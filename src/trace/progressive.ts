/**
 * The progressive tracer: a tracer pool driven by the pass planner and the cost model. Each
 * change of the scene starts a gated render of planned passes (passes.ts): a first pass sized to
 * the budget, later ones with shadows, reflections and the full resolution. Every band done
 * teaches the cost model (cost.ts) what a pixel of its kind costs here, so the next plan fits
 * the machine as it is now (a busy core, a slower phone). The page says when it has drawn a
 * pass ({@link ProgressiveTracer.shown}); the next pass starts then — or after
 * {@link GATE_TIMEOUT_MS} when no frame comes (a hidden page), so the full image always arrives.
 */
import { INITIAL_COSTS, recordBand, recordPass, type CostModel } from './cost';
import { planPasses, type PassSpec } from './passes';
import type { TracerPool, TraceProgress } from './pool';
import type { TracedImage, TraceOptions, TraceScene } from './types';

/** The first pass's budget (ms, predicted wall time on all workers) — most of the 50 ms from a move to its first picture, the rest being the frame that shows it. */
export const FIRST_PASS_BUDGET_MS = 12;

/** How long a finished pass waits for the page to draw it before the next starts anyway (ms). */
export const GATE_TIMEOUT_MS = 250;

export interface ProgressiveTracer {
  /** Starts the passes of a new scene (superseding the running render): the full image, or null when superseded. */
  render(scene: TraceScene, options: TraceOptions, width: number, height: number): Promise<TracedImage | null>;
  /** The plan of the render last started (empty before any). */
  readonly plan: readonly PassSpec[];
  /** The generation of the render last started (the pool's). */
  readonly generation: number;
  /** The page drew pass `pass` of `generation` complete: the next pass may start. */
  shown(generation: number, pass: number): void;
  /** What tracing costs here, as measured so far. */
  readonly costs: CostModel;
}

export interface ProgressiveOptions {
  readonly budgetMs?: number;
  /** The timer of the gate's fallback (tests pass their own). */
  readonly setTimeout?: (f: () => void, ms: number) => unknown;
}

/** Wraps `pool` (it keeps owning its workers; dispose the pool to end them). */
export function createProgressiveTracer(pool: TracerPool, options: ProgressiveOptions = {}): ProgressiveTracer {
  const budgetMs = options.budgetMs ?? FIRST_PASS_BUDGET_MS;
  const later = options.setTimeout ?? ((f: () => void, ms: number) => setTimeout(f, ms));
  let costs = INITIAL_COSTS;
  let plan: readonly PassSpec[] = [];

  pool.onProgress((p: TraceProgress) => {
    costs = recordBand(costs, p.options, p.band.h * p.image.width, p.band.ms);
    if (p.done !== p.total) return;
    costs = recordPass(costs, p.passMs, p.passTracedMs, pool.workerCount);
    if (!p.final) later(() => pool.proceed(p.generation, p.pass), GATE_TIMEOUT_MS);
  });

  return {
    render(scene, opts, width, height) {
      plan = planPasses({ width, height, options: opts, costs, workers: pool.workerCount, budgetMs });
      return pool.render({ scene, options: opts, width, height, passes: plan, gated: true });
    },
    get plan() { return plan; },
    get generation() { return pool.generation; },
    shown(generation, pass) {
      pool.proceed(generation, pass);
    },
    get costs() { return costs; },
  };
}
