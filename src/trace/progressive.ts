/**
 * The progressive tracer: a tracer pool driven by the pass planner and the cost model. Each
 * change of the scene starts a gated render of planned passes (passes.ts): a first pass sized to
 * the budget, later ones with shadows, reflections and the full resolution. Every band done
 * teaches the cost model (cost.ts) what a pixel of its kind costs here, so the next plan fits
 * the machine as it is now (a busy core, a slower phone). The page says when it has drawn a
 * pass ({@link ProgressiveTracer.shown}); the next pass starts then — or after
 * {@link GATE_TIMEOUT_MS} when no frame comes (a hidden page), so the full image always arrives.
 *
 * Before the workers' passes, an instant pass may be traced on the page's own thread, inside the
 * update ({@link ProgressiveTracer.instant}): a tiny direct-light picture that goes on screen in
 * the same frame as the moved 3D view — a worker's picture needs one frame more at least, and a
 * frame is long where the GPU is slow. It is traced only while it is predicted to cost at most
 * {@link INSTANT_BUDGET_MS} on this thread (its own cost model), so a slow device skips it.
 */
import type { CompiledScene } from './compile';
import { costKey, INITIAL_COSTS, recordBand, recordPass, type CostModel } from './cost';
import { planInstantPass, planPasses, previewOptions, type PassSpec } from './passes';
import type { TracerPool, TraceProgress } from './pool';
import { RenderBuffers, renderRegion } from './render';
import type { TracedImage, TraceOptions, TraceScene } from './types';

/**
 * The workers' first pass's budget (ms, predicted wall time on all workers): its picture is then
 * in the frame after the move's (the first picture when there is no instant pass), well within
 * the 50 ms from a move to a picture of it.
 */
export const FIRST_PASS_BUDGET_MS = 12;

/** How long a finished pass waits for the page to draw it before the next starts anyway (ms). */
export const GATE_TIMEOUT_MS = 250;

/** The instant pass's budget on the page's own thread (ms): a small part of a frame's 8 ms. */
export const INSTANT_BUDGET_MS = 0.5;

/**
 * After this many renders without an instant pass, one is traced anyway at the smallest size,
 * so its cost model learns again (a busy moment passes): otherwise one slow measurement would
 * rule it out for good.
 */
export const INSTANT_PROBE_EVERY = 10;

export interface ProgressiveTracer {
  /**
   * Traces the instant pass of a scene on this thread, when one fits in the budget: its image
   * and pass, else null (also before a {@link probe} has measured this thread). Call it before
   * {@link render}, which then plans the workers' passes above it.
   */
  instant(compiled: CompiledScene, options: TraceOptions, width: number, height: number): { readonly image: TracedImage; readonly pass: PassSpec } | null;
  /**
   * Until this thread's cost is measured and an instant pass fits in its budget, traces one at
   * the smallest size to measure it (for an idle moment: the first ones run before the JIT has
   * optimized the tracer on this thread); true when it did.
   */
  probe(compiled: CompiledScene, options: TraceOptions, width: number, height: number): boolean;
  /** Starts the passes of a new scene (superseding the running render): the full image, or null when superseded. */
  render(scene: TraceScene, options: TraceOptions, width: number, height: number): Promise<TracedImage | null>;
  /** The plan of the render last started (empty before any). */
  readonly plan: readonly PassSpec[];
  /** The generation of the render last started (the pool's). */
  readonly generation: number;
  /** The page drew pass `pass` of `generation` complete: the next pass may start. */
  shown(generation: number, pass: number): void;
  /** What tracing costs in the workers, and on this thread, as measured so far. */
  readonly costs: CostModel;
  readonly instantCosts: CostModel;
}

/** How to drive the pool: the budgets (ms) and, for tests, the gate's timer. */
export interface ProgressiveOptions {
  readonly budgetMs?: number;
  /** The instant pass's budget (0: none). */
  readonly instantBudgetMs?: number;
  /** The timer of the gate's fallback (tests pass their own). */
  readonly setTimeout?: (f: () => void, ms: number) => unknown;
}

/** Wraps `pool` (it keeps owning its workers; dispose the pool to end them). */
export function createProgressiveTracer(pool: TracerPool, options: ProgressiveOptions = {}): ProgressiveTracer {
  const budgetMs = options.budgetMs ?? FIRST_PASS_BUDGET_MS;
  const later = options.setTimeout ?? ((f: () => void, ms: number) => setTimeout(f, ms));
  const instantBudgetMs = options.instantBudgetMs ?? INSTANT_BUDGET_MS;
  let costs = INITIAL_COSTS;
  let instantCosts = INITIAL_COSTS;
  let plan: readonly PassSpec[] = [];
  /** Pixels of the instant pass drawn for the next render (0: none). */
  let above = 0;
  /** Renders since the last instant pass. */
  let skipped = 0;
  const buffers = new RenderBuffers();
  const now = () => (globalThis.performance ?? Date).now();
  /** Traces a pass on this thread, and learns what it cost. */
  const traceHere = (compiled: CompiledScene, pass: PassSpec): Uint8ClampedArray => {
    const data = new Uint8ClampedArray(4 * pass.width * pass.height);
    const t0 = now();
    renderRegion(compiled, pass.options, pass.width, pass.height, 0, 0, pass.width, pass.height, data, undefined, buffers);
    instantCosts = recordBand(instantCosts, pass.options, pass.width * pass.height, now() - t0, true);
    return data;
  };

  pool.onProgress((p: TraceProgress) => {
    costs = recordBand(costs, p.options, p.band.h * p.image.width, p.band.ms);
    if (p.done !== p.total) return;
    costs = recordPass(costs, p.passMs, p.passTracedMs, pool.workerCount);
    if (!p.final) later(() => pool.proceed(p.generation, p.pass), GATE_TIMEOUT_MS);
  });

  return {
    instant(compiled, opts, width, height) {
      above = 0;
      // Never traced here yet: the first call would run unoptimized code inside a frame (probe() first).
      if (!(instantBudgetMs > 0) || instantCosts.perPixel[costKey(previewOptions(opts))] === undefined) return null;
      const planned = planInstantPass({ width, height, options: opts, costs: instantCosts, budgetMs: instantBudgetMs });
      const pass = planned ?? (++skipped >= INSTANT_PROBE_EVERY ? planInstantPass({ width, height, options: opts, costs: instantCosts, budgetMs: Infinity, smallest: true }) : null);
      if (!pass) return null;
      skipped = 0;
      above = pass.width * pass.height;
      return { image: { width: pass.width, height: pass.height, data: traceHere(compiled, pass) }, pass };
    },
    probe(compiled, opts, width, height) {
      const measured = instantCosts.perPixel[costKey(previewOptions(opts))] !== undefined;
      if (!(instantBudgetMs > 0) || (measured && planInstantPass({ width, height, options: opts, costs: instantCosts, budgetMs: instantBudgetMs }))) return false;
      traceHere(compiled, planInstantPass({ width, height, options: opts, costs: instantCosts, budgetMs: Infinity, smallest: true })!);
      return true;
    },
    render(scene, opts, width, height) {
      plan = planPasses({ width, height, options: opts, costs, workers: pool.workerCount, budgetMs, above });
      above = 0;
      return pool.render({ scene, options: opts, width, height, passes: plan, gated: true });
    },
    get plan() { return plan; },
    get generation() { return pool.generation; },
    shown(generation, pass) {
      pool.proceed(generation, pass);
    },
    get costs() { return costs; },
    get instantCosts() { return instantCosts; },
  };
}
