/**
 * The browser bench's tracer part: on the built lab in Chromium, the ray-tracer demo's traced
 * image (the tracer pool's Web Workers, the traced-image panel) after a drag.
 *
 * - Each of DRAGS drags is a real pointer drag of the red sphere's centre (page.mouse: down on its
 *   handle, one move, up), waiting for the full image before the next. Measured from the
 *   pointermove that changed the scene (its event time stamp) to the animation frame that first
 *   draws a picture of the new scene (the first pass, whatever its resolution), and to the frame
 *   that draws the complete 640 × 480 image (shadows to both lights, two bounces: the demo's
 *   defaults). Goals: first picture ≤ 50 ms at the median and ≤ 100 ms at p95; full image ≤ 1 s
 *   at the median.
 * - Then a continuous drag, one move per animation frame for about a second: how many of its
 *   states got a picture on screen before the next state superseded them, how old the scene of
 *   each picture drawn was (from its move), and the main thread's longest pointermove handler
 *   (the page must not stall while the workers trace).
 *
 * `npm run bench -- tracer-browser` runs this part alone (it is also part of "browser");
 * `BENCH_BASELINE_DIST=<a built dist/>` measures that build too, drag by drag in turn.
 * Everything runs on the machine's cores together with the page and the software GPU: compare
 * figures within one run, and read them with the load average printed next to them.
 */
import { loadavg } from 'node:os';
import type { Page } from 'playwright-core';
import { buildSite, chromiumPath, launchChromium, q, serve } from './browser-env';
import { printTable, type BenchFigures, type BenchSection } from './harness';

const DRAGS = Number(process.env.BENCH_TRACER_DRAGS ?? 24);
const WARMUP_DRAGS = 4;
const LIVE_MOVES = 60;
export const FIRST_PICTURE_GOAL_MS = 50;
export const FIRST_PICTURE_P95_GOAL_MS = 100;
export const FULL_GOAL_MS = 1000;

/** One render's timings as the panel reports them (older builds call the first pass "coarse"). */
interface Timing {
  startedAt: number;
  firstShownMs?: number | null;
  coarseShownMs?: number | null;
  fullShownMs: number | null;
  firstPass?: { width: number; height: number } | null;
  rays: number;
  raysPerSecond: number;
  superseded: boolean;
}

/** The figures of the tracer part (for the bench's --json, under `tracer`). */
export interface TracerBrowserFigures extends BenchFigures {
  readonly dragFirstPictureMedianMs: number;
  readonly dragFirstPictureP95Ms: number;
  readonly dragFirstPictureMaxMs: number;
  /** Of the first picture's time: from the move to the update that starts the render (the page's input latency), and from there to the picture drawn (the tracer's part). */
  readonly dragInputLagMedianMs: number;
  readonly dragUpdateToFirstPictureMedianMs: number;
  readonly dragUpdateToFirstPictureP95Ms: number;
  readonly fullImageMedianMs: number;
  readonly fullImageMaxMs: number;
  readonly raysPerSecond: number;
  readonly workers: number;
  readonly liveStatesShown: number;
  readonly liveStates: number;
  readonly livePictureAgeMedianMs: number;
  readonly livePictureAgeP95Ms: number;
  readonly liveHandlerMaxMs: number;
}

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
}

const firstShown = (r: Timing): number | null => r.firstShownMs ?? r.coarseShownMs ?? null;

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

/** The full image of the current scene, and two frames more (so its draw is recorded). */
async function settled(page: Page): Promise<void> {
  await page.evaluate(() => window.vectorLab.tracedImage().then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));
}

/** One drag (down, one move of `dx` px, up), then the full image: ms from the move to the first picture and the full one. */
async function oneDrag(page: Page, dx: number): Promise<{ first: number; lag: number; full: number; raysPerSecond: number; firstPass: string }> {
  const h = await handle(page);
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await recorder(page);
  await page.mouse.move(h.x + dx, h.y);
  await settled(page);
  await page.mouse.up();
  const { moves } = await recorder(page);
  const { renders } = await timings(page);
  const r = renders[renders.length - 1];
  const move = moves[moves.length - 1];
  const shown = firstShown(r);
  if (shown === null || r.fullShownMs === null || move === undefined) throw new Error('bench tracer: a render was not shown');
  const lag = r.startedAt - move; // from the pointer event to the render's start (the demo's update)
  return { first: lag + shown, lag, full: lag + r.fullShownMs, raysPerSecond: r.raysPerSecond, firstPass: r.firstPass ? `${r.firstPass.width} × ${r.firstPass.height}` : '320 × 240' };
}

/** Opens the demo, waits for its image, and warms up (the workers' JIT tiers, the first frames, the cost model), unrecorded. */
async function prepare(page: Page): Promise<void> {
  await page.evaluate(async () => {
    window.vectorLab.show('ray-tracer');
    await window.vectorLab.idle();
    await window.vectorLab.tracedImage();
  });
  await instrument(page);
  for (let i = 0; i < WARMUP_DRAGS; i++) await oneDrag(page, i % 2 ? -12 : 12);
  await page.evaluate(async () => {
    window.vectorLab.show('ray-tracer');
    await window.vectorLab.tracedImage();
  });
}

/** A continuous drag, one move per animation frame: the states that got a picture, their pictures' age, the longest handler. */
async function continuousDrag(page: Page): Promise<{ shown: number; states: number; ages: number[]; handlerMaxMs: number; moves: number }> {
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
  await settled(page);
  const t = await timings(page);
  const renders = t.renders.filter((r) => r.startedAt >= t0);
  const shown = renders.filter((r) => firstShown(r) !== null);
  // (The last state is the one the drag ends on: not superseded, so not counted in the ages.)
  return { shown: shown.length, states: renders.length, ages: shown.slice(0, -1).map((r) => firstShown(r)!), handlerMaxMs: Math.max(0, ...live.handlers), moves: live.moves.length };
}

/**
 * Measures the tracer part on pages of the built lab (already open; a second one is a baseline
 * build, measured in the same run, drag by drag in turn); prints the table and returns each
 * page's figures.
 */
export async function measureTracerPages(pages: readonly Page[], labels: readonly string[] = []): Promise<TracerBrowserFigures[]> {
  for (const p of pages) await prepare(p);
  const load0 = loadavg();
  const drags: Awaited<ReturnType<typeof oneDrag>>[][] = pages.map(() => []);
  for (let i = 0; i < DRAGS; i++) {
    // Alternate which page goes first, so a burst of load on the machine hits both alike.
    const order = i % 2 ? [...pages.keys()].reverse() : [...pages.keys()];
    for (const k of order) drags[k].push(await oneDrag(pages[k], i % 2 ? -10 : 10));
  }
  const lives: Awaited<ReturnType<typeof continuousDrag>>[] = [];
  for (const p of pages) lives.push(await continuousDrag(p));
  const load1 = loadavg();
  const workers = await Promise.all(pages.map(async (p) => (await timings(p)).workers));
  const r1 = (x: number) => Number(x.toFixed(1));
  const verdict = (x: number, goal: number) => (x <= goal ? 'met' : 'NOT MET');
  const figures = pages.map((_, k): TracerBrowserFigures => {
    const first = drags[k].map((d) => d.first), full = drags[k].map((d) => d.full), live = lives[k];
    return {
      dragFirstPictureMedianMs: r1(median(first)),
      dragFirstPictureP95Ms: r1(q(first, 0.95)),
      dragFirstPictureMaxMs: r1(Math.max(...first)),
      dragInputLagMedianMs: r1(median(drags[k].map((d) => d.lag))),
      dragUpdateToFirstPictureMedianMs: r1(median(drags[k].map((d) => d.first - d.lag))),
      dragUpdateToFirstPictureP95Ms: r1(q(drags[k].map((d) => d.first - d.lag), 0.95)),
      fullImageMedianMs: r1(median(full)),
      fullImageMaxMs: r1(Math.max(...full)),
      raysPerSecond: Math.round(median(drags[k].map((d) => d.raysPerSecond))),
      workers: workers[k],
      liveStatesShown: live.shown,
      liveStates: live.states,
      livePictureAgeMedianMs: r1(median(live.ages)),
      livePictureAgeP95Ms: r1(q(live.ages, 0.95)),
      liveHandlerMaxMs: r1(live.handlerMaxMs),
    };
  });
  const rows: string[][] = [];
  pages.forEach((_, k) => {
    const f = figures[k], first = drags[k].map((d) => d.first), full = drags[k].map((d) => d.full);
    const tag = labels[k] ? `${labels[k]}: ` : '';
    const passes = [...new Set(drags[k].map((d) => d.firstPass))].join(', ');
    rows.push(
      [`${tag}drag → first picture drawn (ms; ${passes})`, f.dragFirstPictureMedianMs.toFixed(1), f.dragFirstPictureP95Ms.toFixed(1), Math.min(...first).toFixed(1), f.dragFirstPictureMaxMs.toFixed(1),
        `median ≤ ${FIRST_PICTURE_GOAL_MS}: ${verdict(f.dragFirstPictureMedianMs, FIRST_PICTURE_GOAL_MS)}; p95 ≤ ${FIRST_PICTURE_P95_GOAL_MS}: ${verdict(f.dragFirstPictureP95Ms, FIRST_PICTURE_P95_GOAL_MS)}`],
      [`${tag}  of which: move → update (input latency); update → first picture`, `${f.dragInputLagMedianMs} ; ${f.dragUpdateToFirstPictureMedianMs}`, `— ; ${f.dragUpdateToFirstPictureP95Ms}`, '', '', ''],
      [`${tag}drag → full 640 × 480 image drawn (ms)`, f.fullImageMedianMs.toFixed(1), q(full, 0.95).toFixed(1), Math.min(...full).toFixed(1), f.fullImageMaxMs.toFixed(1), `median ≤ ${FULL_GOAL_MS}: ${verdict(f.fullImageMedianMs, FULL_GOAL_MS)}`],
      [`${tag}continuous drag: states with a picture; picture age (ms)`, `${f.liveStatesShown} / ${f.liveStates}`, `${f.livePictureAgeMedianMs} / ${f.livePictureAgeP95Ms}`, '', '', `longest handler ${f.liveHandlerMaxMs} ms`],
    );
  });
  printTable(['tracer (ray-tracer demo, drag of C1)', 'median', 'p95', 'min', 'max', 'goal'], rows);
  console.log(`${DRAGS} drags (after ${WARMUP_DRAGS} warm-up ones), each waited out; ${workers.join(' / ')} workers; the full image traces shadow rays to 2 lights and 2 bounces; `
    + `then a continuous drag of ${LIVE_MOVES} moves, one per frame (picture age: from a superseded state's update to its picture drawn, median / p95). `
    + `Load average ${load0.map((x) => x.toFixed(1)).join(' / ')} before, ${load1.map((x) => x.toFixed(1)).join(' / ')} after.`);
  return figures;
}

/** Measures the tracer part on one page of the built lab (already open). */
export async function measureTracer(page: Page): Promise<TracerBrowserFigures> {
  return (await measureTracerPages([page]))[0];
}

/** `npm run bench -- tracer-browser`: the tracer part alone, on a 1280 × 800 page of the built lab. */
export const tracerBrowserSection: BenchSection = {
  name: 'tracer-browser',
  title: 'Browser tracer: the ray-tracer demo\'s traced image after real drags (Web Workers)',
  async run({ root }) {
    const executablePath = chromiumPath();
    if (!executablePath) {
      console.log('skipped: no Chromium at /usr/bin/chromium (set CHROMIUM_PATH)');
      return;
    }
    const server = await serve(await buildSite(root));
    const baseDir = process.env.BENCH_BASELINE_DIST;
    const baseServer = baseDir ? await serve(baseDir) : null;
    const browser = await launchChromium(executablePath);
    try {
      const open = async (url: string) => {
        const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
        const page = await context.newPage();
        await page.goto(`${url}#demo=ray-tracer`);
        await page.waitForFunction(() => typeof window.vectorLab === 'object');
        await page.evaluate(() => window.vectorLab.idle());
        return page;
      };
      const pages = [await open(server.url), ...(baseServer ? [await open(baseServer.url)] : [])];
      const figures = await measureTracerPages(pages, baseServer ? ['this build', `baseline ${baseDir}`] : []);
      return { tracer: { ...figures[0], ...(figures[1] ? { baseline: figures[1] } : {}) } };
    } finally {
      await browser.close();
      await server.close();
      await baseServer?.close();
    }
  },
};
