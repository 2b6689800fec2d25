/**
 * The browser bench's tracer part (issue 8): on the built lab in Chromium, the ray-tracer demo's
 * traced image (the tracer pool's Web Workers, src/features/tracer/traced-image-panel.ts) after a drag.
 *
 * - Each of DRAGS drags is a real pointer drag of the red sphere's centre (page.mouse: down on its
 *   handle, one move, up), waiting for the full image before the next. Measured from the
 *   pointermove that changed the scene (its event time stamp) to the frame that first shows the
 *   complete 320 × 240 coarse pass, and to the frame that shows the complete 640 × 480 image
 *   (shadows to both lights, two bounces: the demo's defaults). Goals: median ≤ 50 ms and ≤ 1 s.
 * - Then a continuous drag, one move per animation frame for about a second: how many of its
 *   states got their coarse frame on screen before the next state superseded them, and the
 *   main thread's longest pointermove handler (the page must not stall while the workers trace).
 *
 * Everything runs on the machine's cores together with the page and the software GPU: compare
 * figures within one run, and read them with the load average printed next to them.
 */
import type { Page } from 'playwright-core';
import { printTable } from './harness';

const DRAGS = 15;
const WARMUP_DRAGS = 4;
const LIVE_MOVES = 60;
export const COARSE_GOAL_MS = 50;
export const FULL_GOAL_MS = 1000;

interface Timing {
  startedAt: number;
  coarseShownMs: number | null;
  fullShownMs: number | null;
  coarseMs: number | null;
  fullMs: number | null;
  rays: number;
  raysPerSecond: number;
  superseded: boolean;
}

/** The figures of the tracer part (for the bench's --json, under `tracer.browser`). */
export interface TracerBrowserFigures {
  readonly coarseMs: number;
  readonly fullMs: number;
  readonly coarseMsMax: number;
  readonly fullMsMax: number;
  readonly raysPerSecond: number;
  readonly workers: number;
  readonly liveCoarseFrames: number;
  readonly liveStates: number;
  readonly liveHandlerMaxMs: number;
}

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
}

/** Installs the recorder of pointermove times and handler durations (once per page). */
async function instrument(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __tracerBench?: { moves: number[]; handlers: number[]; t: number } };
    if (w.__tracerBench) return;
    const b = { moves: [] as number[], handlers: [] as number[], t: 0 };
    w.__tracerBench = b;
    window.addEventListener('pointermove', (e) => { b.moves.push(e.timeStamp); b.t = performance.now(); }, { capture: true });
    window.addEventListener('pointermove', () => { if (b.t) b.handlers.push(performance.now() - b.t); b.t = 0; });
  });
}

async function recorder(page: Page): Promise<{ moves: number[]; handlers: number[] }> {
  return page.evaluate(() => {
    const b = (window as unknown as { __tracerBench: { moves: number[]; handlers: number[] } }).__tracerBench;
    const out = { moves: [...b.moves], handlers: [...b.handlers] };
    b.moves.length = 0;
    b.handlers.length = 0;
    return out;
  });
}

async function timings(page: Page): Promise<{ renders: Timing[]; workers: number }> {
  return (await page.evaluate(() => window.vectorLab.debug.tracer()))! as { renders: Timing[]; workers: number };
}

/** The red sphere's handle on screen. */
async function handle(page: Page): Promise<{ x: number; y: number }> {
  const h = (await page.evaluate(() => window.vectorLab.handles())).find((x) => x.name === 'C1');
  if (!h?.visible) throw new Error('bench tracer: the red sphere’s handle C1 is not on screen');
  return h;
}

/** One drag (down, one move of `dx` px, up), then the full image: ms from the move to the coarse and full frames. */
async function oneDrag(page: Page, dx: number): Promise<{ coarse: number; full: number; raysPerSecond: number }> {
  const h = await handle(page);
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await recorder(page);
  await page.mouse.move(h.x + dx, h.y);
  await page.evaluate(() => window.vectorLab.tracedImage().then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));
  await page.mouse.up();
  const { moves } = await recorder(page);
  const { renders } = await timings(page);
  const r = renders[renders.length - 1];
  const move = moves[moves.length - 1];
  if (r.coarseShownMs === null || r.fullShownMs === null || move === undefined) throw new Error('bench tracer: a render was not shown');
  const lag = r.startedAt - move; // from the pointer event to the render's start (the demo's update)
  return { coarse: lag + r.coarseShownMs, full: lag + r.fullShownMs, raysPerSecond: r.raysPerSecond };
}

/** Measures the tracer part on a page of the built lab (already open); prints its table and returns its figures. */
export async function measureTracer(page: Page): Promise<TracerBrowserFigures> {
  await page.evaluate(async () => {
    window.vectorLab.show('ray-tracer');
    await window.vectorLab.idle();
    await window.vectorLab.tracedImage();
  });
  await instrument(page);
  // Warm-up (the workers' JIT tiers, the first frames), unrecorded; then back to the defaults.
  for (let i = 0; i < WARMUP_DRAGS; i++) await oneDrag(page, i % 2 ? -12 : 12);
  await page.evaluate(async () => {
    window.vectorLab.show('ray-tracer');
    await window.vectorLab.tracedImage();
  });
  const drags: { coarse: number; full: number; raysPerSecond: number }[] = [];
  for (let i = 0; i < DRAGS; i++) drags.push(await oneDrag(page, i % 2 ? -10 : 10));

  // A continuous drag, one move per animation frame.
  const h = await handle(page);
  const t0 = await page.evaluate(() => performance.now());
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await recorder(page);
  for (let i = 1; i <= LIVE_MOVES; i++) {
    const a = (i / LIVE_MOVES) * Math.PI * 2;
    await page.mouse.move(h.x + 30 * Math.sin(a), h.y - 18 * (1 - Math.cos(a)));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
  }
  await page.mouse.up();
  const live = await recorder(page);
  await page.evaluate(() => window.vectorLab.tracedImage());
  const t = await timings(page);
  const liveRenders = t.renders.filter((r) => r.startedAt >= t0);
  const liveCoarseFrames = liveRenders.filter((r) => r.coarseShownMs !== null).length;

  const coarse = drags.map((d) => d.coarse), full = drags.map((d) => d.full);
  const figures: TracerBrowserFigures = {
    coarseMs: Number(median(coarse).toFixed(1)),
    fullMs: Number(median(full).toFixed(1)),
    coarseMsMax: Number(Math.max(...coarse).toFixed(1)),
    fullMsMax: Number(Math.max(...full).toFixed(1)),
    raysPerSecond: Math.round(median(drags.map((d) => d.raysPerSecond))),
    workers: t.workers,
    liveCoarseFrames,
    liveStates: liveRenders.length,
    liveHandlerMaxMs: Number(Math.max(0, ...live.handlers).toFixed(2)),
  };
  const verdict = (x: number, goal: number) => (x <= goal ? 'met' : 'NOT MET');
  printTable(['tracer (ray-tracer demo, drag of C1)', 'median', 'min', 'max', 'goal'], [
    ['drag → coarse 320 × 240 frame shown (ms)', figures.coarseMs.toFixed(1), Math.min(...coarse).toFixed(1), figures.coarseMsMax.toFixed(1), `≤ ${COARSE_GOAL_MS}: ${verdict(figures.coarseMs, COARSE_GOAL_MS)}`],
    ['drag → full 640 × 480 frame shown (ms)', figures.fullMs.toFixed(1), Math.min(...full).toFixed(1), figures.fullMsMax.toFixed(1), `≤ ${FULL_GOAL_MS}: ${verdict(figures.fullMs, FULL_GOAL_MS)}`],
    ['rays/s over all workers (full render)', (figures.raysPerSecond / 1e6).toFixed(2) + ' M', '', '', ''],
  ]);
  console.log(`${DRAGS} drags (after ${WARMUP_DRAGS} warm-up ones), each waited out; ${figures.workers} workers; the full image traces shadow rays to 2 lights and 2 bounces.`);
  console.log(`continuous drag (${live.moves.length} moves, one per frame): ${liveCoarseFrames} of ${liveRenders.length} states got their coarse frame on screen; longest pointermove handler ${figures.liveHandlerMaxMs} ms (the tracing is in the workers).`);
  return figures;
}
