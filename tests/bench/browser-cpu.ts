/**
 * The browser bench's CPU part: one drag frame's main-thread CPU time, per demo, from a Chrome
 * trace of the drag (CDP Tracing, categories `toplevel` and `devtools.timeline` only — the
 * heavier disabled-by-default ones roughly double what they measure). A frame's CPU time is the
 * thread time of the renderer main thread's top-level tasks inside one animation frame as the
 * trace marks it (trace-frames.ts): the pointer handler, the animation-frame callbacks (the
 * three.js render included), style, layout, paint and commit. Why CPU time: here the software
 * GPU runs on the same two cores as the page, so the page's thread waits and is descheduled and
 * its wall time runs 2–3× its CPU time; a phone has a GPU of its own.
 *
 * Per demo, at 1280 × 800 with the mouse and at 390 × 844 with touch (CDP Input.dispatchTouchEvent),
 * the same drag as the browser section (MOVES moves along an arc from the demo's first handle; a
 * demo without one gets setState steps, one per animation frame), CPU throttled 4×
 * (Emulation.setCPUThrottlingRate) and not: p50, p95, max and frames over FRAME_BUDGET_MS, the
 * wall time of the same tasks beside, and the 5 event names with the most self time in the
 * frames. Unthrottled at 1280 × 800, the update's CPU time (the pointermove dispatch: compute,
 * scene and panels) beside the lab's own wall-clock update time. And the floor, in the same run:
 * a bare page with the lab's 3D view of the same drawables from the same camera, in the same
 * box, and as many text nodes and fields rewritten per move as the lab rewrote (counted in the
 * warm-up drag), measured the same way: what this machine cannot go below for that demo.
 *
 * On Linux the throttling stops the thread by spinning it in a signal handler (Chromium's
 * ThreadCPUThrottler), so the spin counts as thread time and grows with the machine's load (a
 * spinning thread that is descheduled spins less): the throttled figures are what was asked for
 * and comparable within a run; 4 × the unthrottled CPU time is the steadier estimate of a 4×
 * slower phone.
 *
 * `npm run bench -- cpu` runs this part alone (it is also part of "browser"); BENCH_DEMOS=a,b
 * picks demos; BENCH_CPU_TRACES=<dir> saves every trace there.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join, resolve } from 'node:path';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { buildSite, chromiumPath, ISOLATION_HEADERS, launchChromium, q, selectedDemos, serve, throttle } from './browser-env';
import { printTable, type BenchFigures, type BenchSection } from './harness';
import { dragCpu, END_MARK, STEP_END_MARK, STEP_MARK, type DragCpu, type TraceEvent } from './trace-frames';
import type { FloorSetup } from './floor-scene-page';

/** The goal for one drag frame's main-thread CPU time, CPU throttled 4× (ms): frames over it are counted. */
export const FRAME_BUDGET_MS = 8;
/** The CPU throttling of a mid-range phone. */
export const THROTTLE_RATE = 4;
const MOVES = 60;
const WARMUP_MOVES = 12;
const SIZES = {
  desktop: { viewport: { width: 1280, height: 800 }, touch: false },
  phone: { viewport: { width: 390, height: 844 }, touch: true },
} as const;
type Size = keyof typeof SIZES;
const CATEGORIES = ['toplevel', 'devtools.timeline'];
const FLOOR_PATH = '__bench/floor-scene.html';

/** A page with its DevTools session (tracing, touch input) and its frame id (to find its renderer in the trace). */
interface Tab {
  readonly page: Page;
  readonly cdp: CDPSession;
  readonly frameId: string;
}

/** The figures of one traced drag. */
interface CpuStats extends BenchFigures {
  frames: number;
  p50Ms: number;
  p95Ms: number;
  maxMs: number;
  overBudget: number;
  wallP50Ms: number;
  wallP95Ms: number;
  inputP95Ms: number;
  outsideFramesCpuMs: number;
  top: BenchFigures;
}

function stats(d: DragCpu): CpuStats {
  const cpu = d.frames.map((f) => f.cpuMs), wall = d.frames.map((f) => f.wallMs), input = d.frames.map((f) => f.inputCpuMs);
  const r = (x: number) => Number(x.toFixed(3));
  return {
    frames: cpu.length, p50Ms: r(q(cpu, 0.5)), p95Ms: r(q(cpu, 0.95)), maxMs: r(Math.max(...cpu)), overBudget: cpu.filter((x) => x > FRAME_BUDGET_MS).length,
    wallP50Ms: r(q(wall, 0.5)), wallP95Ms: r(q(wall, 0.95)), inputP95Ms: r(q(input, 0.95)), outsideFramesCpuMs: r(d.outsideFramesCpuMs),
    top: Object.fromEntries(d.names.slice(0, 5).map((n) => [n.name, { selfMs: r(n.selfMs), totalMs: r(n.totalMs) }])),
  };
}

async function openTab(page: Page): Promise<Tab> {
  const cdp = await page.context().newCDPSession(page);
  const { frameTree } = await cdp.send('Page.getFrameTree');
  return { page, cdp, frameId: frameTree.frame.id };
}

let traceCount = 0;
/** Runs `drive` under a trace of the two categories and returns the trace's events. */
async function traced(tab: Tab, name: string, drive: () => Promise<void>): Promise<TraceEvent[]> {
  const events: TraceEvent[] = [];
  const collect = (e: { value: object[] }) => void events.push(...(e.value as TraceEvent[]));
  tab.cdp.on('Tracing.dataCollected', collect);
  const complete = new Promise<void>((r) => tab.cdp.once('Tracing.tracingComplete', () => r()));
  await tab.cdp.send('Tracing.start', { traceConfig: { includedCategories: CATEGORIES, excludedCategories: ['*'] }, transferMode: 'ReportEvents' });
  try {
    await drive();
  } finally {
    await tab.cdp.send('Tracing.end');
    await complete;
    tab.cdp.off('Tracing.dataCollected', collect);
  }
  const dir = process.env.BENCH_CPU_TRACES;
  if (dir) {
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, `${String(++traceCount).padStart(2, '0')}-${name}.json`), JSON.stringify({ traceEvents: events }));
  }
  return events;
}

/** A drag along the browser section's arc from (x, y): the mouse, or one finger (CDP touch events). */
async function drag(tab: Tab, touch: boolean, x: number, y: number, moves: number, radius = 36): Promise<void> {
  const at = (i: number) => {
    const a = (i / moves) * Math.PI * 2;
    return { x: x + radius * Math.sin(a), y: y - radius * (1 - Math.cos(a)) * 0.6 };
  };
  if (touch) {
    await tab.cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
    for (let i = 1; i <= moves; i++) await tab.cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ ...at(i), id: 1 }] });
    await tab.cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    return;
  }
  await tab.page.mouse.move(x, y);
  await tab.page.mouse.down();
  for (let i = 1; i <= moves; i++) {
    const p = at(i);
    await tab.page.mouse.move(p.x, p.y);
  }
  await tab.page.mouse.up();
}

/** setState steps on the demo's first numeric input, one per animation frame, each marked in the trace (trace-frames.ts). */
async function steps(page: Page, n: number): Promise<void> {
  await page.evaluate(async ([count, mark, endMark, dragEnd]) => {
    const api = window.vectorLab;
    const s = api.getState()!;
    const key = Object.keys(s).find((k) => typeof s[k] === 'number' || Array.isArray(s[k]));
    if (!key) throw new Error('bench cpu: the demo has no handle and no numeric input');
    const v0 = s[key] as number | number[];
    for (let i = 1; i <= count; i++) {
      const d = Math.sin((i / count) * Math.PI * 2) * 15;
      console.timeStamp(mark);
      api.setState({ [key]: Array.isArray(v0) ? v0.map((x, j) => (j === 0 ? x + d / 10 : x)) : v0 + d });
      console.timeStamp(endMark);
      await new Promise((r) => requestAnimationFrame(r));
    }
    await new Promise((r) => requestAnimationFrame(r));
    console.timeStamp(dragEnd);
  }, [n, STEP_MARK, STEP_END_MARK, END_MARK] as const);
}

/** Counts, during the drag `run`, the text nodes and the fields the page rewrites per pointer move. */
async function countWrites(page: Page, run: () => Promise<void>): Promise<{ texts: number; fields: number }> {
  await page.evaluate(() => {
    const fields = () => [...document.querySelectorAll<HTMLInputElement | HTMLTextAreaElement>('input, textarea')];
    const c = { moves: 0, texts: 0, fields: 0, last: fields().map((f) => f.value) };
    const observer = new MutationObserver((records) => {
      const changed = new Set<Node>();
      for (const r of records) {
        if (r.type === 'characterData') changed.add(r.target);
        for (const n of r.addedNodes) {
          if (n.nodeType === Node.TEXT_NODE) changed.add(n);
          else for (const w = document.createTreeWalker(n, NodeFilter.SHOW_TEXT); w.nextNode();) changed.add(w.currentNode);
        }
      }
      c.texts += changed.size;
    });
    observer.observe(document.body, { subtree: true, characterData: true, childList: true });
    const onMove = () => {
      c.moves++;
      const now = fields().map((f) => f.value);
      c.fields += now.filter((v, i) => v !== c.last[i]).length;
      c.last = now;
    };
    window.addEventListener('pointermove', onMove, { capture: true });
    (window as unknown as { __writes: () => { moves: number; texts: number; fields: number } }).__writes = () => {
      observer.disconnect();
      window.removeEventListener('pointermove', onMove, { capture: true });
      return { moves: c.moves, texts: c.texts, fields: c.fields };
    };
  });
  await run();
  await page.evaluate(() => window.vectorLab.idle());
  const c = await page.evaluate(() => (window as unknown as { __writes: () => { moves: number; texts: number; fields: number } }).__writes());
  const per = (x: number) => (c.moves > 0 ? Math.round(x / c.moves) : 0);
  return { texts: per(c.texts), fields: per(c.fields) };
}

/** Starts (on) or stops (off: returns them) recording the lab's own update times (ms of compute + draw + formula + readouts + scene sync, wall clock). */
async function recordUpdates(page: Page, on: boolean): Promise<number[]> {
  return page.evaluate((v) => {
    const w = window as unknown as { __updates?: { on: boolean; times: number[] } };
    if (!w.__updates) {
      const u = { on: false, times: [] as number[] };
      w.__updates = u;
      window.vectorLab.on('change', () => {
        if (!u.on) return;
        const t = window.vectorLab.debug.lastUpdate();
        u.times.push(t.demo + t.sync);
      });
    }
    const times = w.__updates.times;
    w.__updates.on = v;
    w.__updates.times = [];
    return times;
  }, on);
}

async function showDemo(page: Page, id: string): Promise<void> {
  await page.evaluate((i) => {
    window.vectorLab.show(i);
    return window.vectorLab.idle();
  }, id);
}

/** The demo's first handle on screen, or null (the drag is then setState steps). */
async function firstHandle(page: Page): Promise<{ x: number; y: number } | null> {
  return (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.visible) ?? null;
}

/** One demo on the lab page at `rate`: a warm-up drag (counting what it rewrites), back to the defaults, then the traced drag. */
async function measureLab(tab: Tab, id: string, touch: boolean, rate: number): Promise<{ d: DragCpu; writes: { texts: number; fields: number }; updateWall: number[] }> {
  const { page } = tab;
  await throttle(page, rate);
  await showDemo(page, id);
  const h = await firstHandle(page);
  const run = (moves: number, radius?: number) => (h ? drag(tab, touch, h.x, h.y, moves, radius) : steps(page, moves));
  const writes = await countWrites(page, () => run(WARMUP_MOVES, 20));
  await showDemo(page, id);
  await recordUpdates(page, true);
  const events = await traced(tab, `${id}-${touch ? 'touch' : 'mouse'}-${rate}x`, async () => {
    await run(MOVES);
    await page.evaluate(() => window.vectorLab.idle());
  });
  const updateWall = await recordUpdates(page, false);
  await throttle(page, 1);
  return { d: dragCpu(events, tab.frameId), writes, updateWall };
}

/** The bundled floor page (floor-scene-page.ts), built once per run. */
let floorScript: Promise<string> | null = null;
function floorBundle(root: string): Promise<string> {
  floorScript ??= import('esbuild').then(async ({ build }) => {
    const out = await build({
      entryPoints: [resolve(root, 'tests', 'bench', 'floor-scene-page.ts')], bundle: true, format: 'iife', write: false,
      platform: 'browser', target: 'es2022', minify: true, logLevel: 'warning', define: { 'process.env.NODE_ENV': '"production"' },
    });
    return out.outputFiles[0].text;
  });
  return floorScript;
}

/** The floor for one demo: the bare page set up from the lab's picture, dragged like the lab at `rate`. */
async function measureFloor(tab: Tab, url: string, s: FloorSetup, at: { x: number; y: number }, touch: boolean, rate: number, id: string): Promise<DragCpu> {
  const { page } = tab;
  await page.goto(url);
  await page.evaluate((setup) => (window as unknown as { __floorScene: { setup(x: unknown): Promise<void> } }).__floorScene.setup(setup), s as unknown as Record<string, unknown>);
  await throttle(page, rate);
  const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await drag(tab, touch, at.x, at.y, WARMUP_MOVES, 20);
  await frames();
  const events = await traced(tab, `${id}-floor-${touch ? 'touch' : 'mouse'}-${rate}x`, async () => {
    await drag(tab, touch, at.x, at.y, MOVES);
    await frames();
  });
  await throttle(page, 1);
  return dragCpu(events, (await openTab(page)).frameId);
}

/** One demo at one size: the lab and its floor, throttled and not, and what the lab rewrote per move. */
interface SizeCpu extends BenchFigures {
  throttled: CpuStats;
  unthrottled: CpuStats;
  floor: { throttled: CpuStats; unthrottled: CpuStats };
  writes: { texts: number; fields: number };
}

interface DemoCpu {
  desktop: SizeCpu;
  phone: SizeCpu;
  /** Unthrottled at 1280 × 800: the pointermove dispatch's CPU time, and the lab's own wall-clock update time. */
  update: { cpuP95Ms: number; labWallP95Ms: number };
}

/** The floor page's HTML: the bundled floor-scene-page.ts. */
async function floorHtml(root: string): Promise<string> {
  const script = await floorBundle(root);
  return `<!doctype html><html><head><meta charset="utf-8"><meta name="viewport" content="width=device-width"></head><body><script>${script.replace(/<\/script/gi, '<\\/script')}</script></body></html>`;
}

/** One size: every demo's lab drags and floor drags, throttled and not. */
async function measureSize(browser: Browser, serverUrl: string, html: string, size: Size, results: Map<string, Partial<DemoCpu>>): Promise<string[]> {
  const { viewport, touch } = SIZES[size];
  const options = touch ? { viewport, deviceScaleFactor: 1, hasTouch: true, isMobile: true } : { viewport, deviceScaleFactor: 1 };
  const floorUrl = new URL(FLOOR_PATH, serverUrl).href;
  const labContext = await browser.newContext(options);
  const floorContext = await browser.newContext(options);
  await floorContext.route(floorUrl, (route) => route.fulfill({ status: 200, contentType: 'text/html', headers: { ...ISOLATION_HEADERS }, body: html }));
  try {
    const page = await labContext.newPage();
    await page.goto(serverUrl);
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await page.evaluate(() => window.vectorLab.idle());
    const tab = await openTab(page);
    const floorTab = await openTab(await floorContext.newPage());
    const ids = selectedDemos(await page.evaluate(() => window.vectorLab.demos.map((d) => d.id)));
    for (const id of ids) {
      const r = results.get(id) ?? {};
      results.set(id, r);
      const lab = await measureLab(tab, id, touch, THROTTLE_RATE);
      const lab1 = await measureLab(tab, id, touch, 1);
      if (size === 'desktop') r.update = { cpuP95Ms: stats(lab1.d).inputP95Ms, labWallP95Ms: Number(q(lab1.updateWall, 0.95).toFixed(3)) };
      await showDemo(page, id);
      const setup: FloorSetup = await page.evaluate(([texts, fields]) => {
        const c = document.querySelector('.vgl-canvas')!.getBoundingClientRect();
        return {
          drawables: window.vectorLab.debug.drawables() as FloorSetup['drawables'], dim: window.vectorLab.demos.find((d) => d.id === window.vectorLab.demo)!.dim,
          camera: window.vectorLab.debug.camera()!, canvas: { x: c.x, y: c.y, width: c.width, height: c.height }, texts, fields,
        };
      }, [lab.writes.texts, lab.writes.fields] as const);
      const at = (await firstHandle(page)) ?? { x: setup.canvas.x + setup.canvas.width / 2, y: setup.canvas.y + setup.canvas.height / 2 };
      const floor = await measureFloor(floorTab, floorUrl, setup, at, touch, THROTTLE_RATE, id);
      const floor1 = await measureFloor(floorTab, floorUrl, setup, at, touch, 1, id);
      r[size] = { throttled: stats(lab.d), unthrottled: stats(lab1.d), floor: { throttled: stats(floor), unthrottled: stats(floor1) }, writes: lab.writes };
    }
    return ids;
  } finally {
    await labContext.close();
    await floorContext.close();
  }
}

/** Measures every selected demo at both sizes (see the module comment); prints the tables and returns `drag.cpu`. */
export async function measureCpu(browser: Browser, serverUrl: string, root: string): Promise<BenchFigures> {
  const html = await floorHtml(root);
  const load0 = loadavg();
  const results = new Map<string, Partial<DemoCpu>>();
  let ids: string[] = [];
  for (const size of Object.keys(SIZES) as Size[]) ids = await measureSize(browser, serverUrl, html, size, results);
  const load1 = loadavg();
  const all = ids.map((id) => [id, results.get(id) as DemoCpu] as const);
  const f = (x: number) => x.toFixed(1);
  const ratio = (a: CpuStats, b: CpuStats) => (a.p95Ms / b.p95Ms).toFixed(2);
  for (const size of Object.keys(SIZES) as Size[]) {
    const { viewport, touch } = SIZES[size];
    console.log(`\n${viewport.width} × ${viewport.height}, ${touch ? 'touch' : 'mouse'} (ms of main-thread CPU per drag frame):`);
    printTable(
      ['demo', `${THROTTLE_RATE}× p50`, 'p95', 'max', `> ${FRAME_BUDGET_MS} ms`, 'floor p95', 'ratio', 'wall p95', '1× p50', 'p95', 'floor p95', 'ratio', `4 × 1× p95`, 'texts+fields'],
      all.map(([id, { [size]: r }]) => [
        id, f(r.throttled.p50Ms), f(r.throttled.p95Ms), f(r.throttled.maxMs), `${r.throttled.overBudget}/${r.throttled.frames}`, f(r.floor.throttled.p95Ms), ratio(r.throttled, r.floor.throttled), f(r.throttled.wallP95Ms),
        f(r.unthrottled.p50Ms), f(r.unthrottled.p95Ms), f(r.floor.unthrottled.p95Ms), ratio(r.unthrottled, r.floor.unthrottled), f(4 * r.unthrottled.p95Ms), `${r.writes.texts}+${r.writes.fields}`,
      ]),
    );
    for (const [id, { [size]: r }] of all) {
      const s = r.throttled;
      console.log(`  ${id}: a ${THROTTLE_RATE}× frame's CPU by event (self ms per frame): ${Object.entries(s.top as Record<string, { selfMs: number }>).map(([n, v]) => `${n} ${(v.selfMs / s.frames).toFixed(1)}`).join(', ')}`);
    }
  }
  console.log('\nunthrottled, 1280 × 800: the update (the pointermove dispatch: compute + scene + panels), ms:');
  printTable(['demo', 'CPU p95 (trace)', 'lab wall p95 (performance.now)'], all.map(([id, r]) => [id, r.update.cpuP95Ms.toFixed(2), r.update.labWallP95Ms.toFixed(2)]));
  console.log(`CPU = Σ thread time of the renderer main thread's top-level tasks per animation frame (trace: ${CATEGORIES.join(', ')}); a frame without a move counts with the one before; wall = Σ wall time of the same tasks. `
    + `floor = a bare page with the same 3D view, drawables and camera that rewrites as many texts and fields per move as the lab did. `
    + `${THROTTLE_RATE}× = Emulation.setCPUThrottlingRate, which on Linux stops the thread by spinning it in a signal handler: that spin is thread time too, so the ${THROTTLE_RATE}× figures grow with the machine's load; `
    + `4 × 1× is the unthrottled CPU time scaled, which does not. Load average ${load0.map((x) => x.toFixed(1)).join(' / ')} before, ${load1.map((x) => x.toFixed(1)).join(' / ')} after.`);
  const worst = (size: Size, k: 'throttled' | 'unthrottled') => all.reduce((a, b) => (b[1][size][k].p95Ms > a[1][size][k].p95Ms ? b : a));
  const sizeFigures = (size: Size): BenchFigures => {
    const [w, w1] = [worst(size, 'throttled'), worst(size, 'unthrottled')];
    const { viewport, touch } = SIZES[size];
    return {
      frameP95Ms: w[1][size].throttled.p95Ms, demo: w[0], viewport: `${viewport.width}x${viewport.height}`, input: touch ? 'touch' : 'mouse',
      floorRatioP95: Number((w[1][size].throttled.p95Ms / w[1][size].floor.throttled.p95Ms).toFixed(3)),
      unthrottledFrameP95Ms: w1[1][size].unthrottled.p95Ms, unthrottledDemo: w1[0],
      unthrottledFloorRatioP95: Number((w1[1][size].unthrottled.p95Ms / w1[1][size].floor.unthrottled.p95Ms).toFixed(3)),
    };
  };
  const wu = all.reduce((a, b) => (b[1].update.cpuP95Ms > a[1].update.cpuP95Ms ? b : a));
  const desktop = sizeFigures('desktop');
  return {
    loadAverage: [...load0, ...load1].map((x) => Number(x.toFixed(2))),
    rate: THROTTLE_RATE,
    desktop,
    phone: sizeFigures('phone'),
    unthrottled: { updateP95Ms: wu[1].update.cpuP95Ms, demo: wu[0], labWallUpdateP95Ms: wu[1].update.labWallP95Ms },
    floorRatioP95: desktop.floorRatioP95 as number,
    perDemo: Object.fromEntries(all.map(([id, r]) => [id, { desktop: r.desktop, phone: r.phone, update: r.update }])),
  };
}

/** `npm run bench -- cpu`: this part alone. */
export const cpuSection: BenchSection = {
  name: 'cpu',
  title: `Browser CPU: one drag frame's main-thread CPU time per demo (Chrome trace), CPU throttled ${THROTTLE_RATE}× at 1280 × 800 (mouse) and 390 × 844 (touch), with its floor`,
  async run({ root }) {
    const executablePath = chromiumPath();
    if (!executablePath) {
      console.log('skipped: no Chromium at /usr/bin/chromium (set CHROMIUM_PATH)');
      return;
    }
    const server = await serve(await buildSite(root));
    const browser = await launchChromium(executablePath);
    try {
      return { drag: { cpu: await measureCpu(browser, server.url, root) } };
    } finally {
      await browser.close();
      await server.close();
    }
  },
};
