/**
 * Bench sections measured on the built app:
 *
 * - "bundle": the production build's gzipped sizes (gzip -9 of each file) — the first page
 *   (index.html's entry script, the chunks it imports statically and its stylesheets), then each
 *   lazy chunk (the lab, KaTeX) and, for both pages, what a deep link (#demo=…) loads before it
 *   draws its demo: the entry, the lab and the API, and that demo's own module with what it
 *   imports (the other demos, KaTeX and lil-gui wait for the first frame). Goals: the first page
 *   and every deep link's JavaScript before the first frame < 200 KB.
 * - "browser": in Chromium (Debian's, through playwright-core, the flags of tests/e2e/harness.ts),
 *   per demo, the main-thread time of one drag update (compute + draw + formula + readouts +
 *   scene sync, the lab's own performance.now() around Lab.update) over a real drag: page.mouse
 *   down on the demo's first handle, MOVES pointer moves along an arc, up. Demos without a handle
 *   get setState steps (one per animation frame). Also the whole pointermove handler (the update
 *   plus the panels' DOM: readouts, fields, keys) and the KaTeX typesetting the drag caused (once
 *   per animation frame, outside the update). Then the JS heap (after a forced GC, DevTools
 *   protocol) and renderer.info.memory before and after 100 demo switches, and frames drawn
 *   while idle (render on demand: 0).
 *
 * `BENCH_BASELINE_DIST=<a built dist/> npm run bench -- browser` also measures that build (say,
 * the previous commit's) in the same run, demo by demo, and prints both side by side.
 * `BENCH_VIEWPORT=390x844` measures at another viewport (a phone's: the panel is below the
 * picture), `BENCH_DEMOS=a,b` only those demos. After the throttled drags, the floor
 * (browser-floor.ts): a bare page that only writes numbers, measured the same way. Then the main
 * thread's CPU time per drag frame from Chrome traces, at 1280 × 800 and 390 × 844 with its
 * floor (browser-cpu.ts: `drag.cpu` in --json; `npm run bench -- cpu` runs it alone), and the
 * ray tracer's pictures after drags (browser-tracer.ts: `tracer.*`).
 *
 * The page is served cross-origin isolated (COOP / COEP), so performance.now() has 5 µs
 * resolution instead of 100 µs. Timings share 2 CPU cores with the software GPU (SwiftShader)
 * and whatever else runs: compare figures within one run.
 */
import { readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Page } from 'playwright-core';
import type { BenchFigures, BenchSection } from './harness';
import { mergeFigures, printTable } from './harness';
import { measureFloor } from './browser-floor';
import { measureTracer } from './browser-tracer';
import { measureCpu } from './browser-cpu';
import { buildSite, chromiumPath, launchChromium, ms, q, selectedDemos, serve, throttle, VIEWPORT } from './browser-env';

/** The update budget (ms, main thread, every demo). */
export const UPDATE_BUDGET_MS = 1;
/** One drag frame's main-thread work (handler + typesetting + URL writes) at p95, CPU throttled 4×. */
export const FRAME_BUDGET_MS = 8;
export const THROTTLE_RATE = 4;
export const FIRST_PAGE_GOAL_BYTES = 200 * 1024;
/** The JavaScript a deep link loads before it draws its demo (gzipped). */
export const DEEP_LINK_GOAL_BYTES = 200 * 1024;
const MOVES = 60;
const WARMUP_MOVES = 12;
const SWITCHES = 100;
interface ManifestChunk {
  file: string;
  src?: string;
  isEntry?: boolean;
  isDynamicEntry?: boolean;
  imports?: string[];
  dynamicImports?: string[];
  css?: string[];
}
type Manifest = Record<string, ManifestChunk>;

const kb = (n: number) => `${(n / 1024).toFixed(1)} KB`;

/** Files (relative to dist) of a chunk and everything it imports statically, CSS included. */
function closure(m: Manifest, keys: readonly string[], into = new Set<string>(), seen = new Set<string>()): Set<string> {
  for (const k of keys) {
    if (seen.has(k) || !m[k]) continue;
    seen.add(k);
    into.add(m[k].file);
    for (const c of m[k].css ?? []) into.add(c);
    closure(m, m[k].imports ?? [], into, seen);
  }
  return into;
}

function gz(dir: string, file: string): { raw: number; gzip: number } {
  const buf = readFileSync(join(dir, file));
  return { raw: buf.length, gzip: gzipSync(buf, { level: 9 }).length };
}

function sum(dir: string, files: Iterable<string>): { raw: number; gzip: number; js: number; css: number } {
  let raw = 0, gzip = 0, js = 0, css = 0;
  for (const f of files) {
    const s = gz(dir, f);
    raw += s.raw;
    gzip += s.gzip;
    if (f.endsWith('.css')) css += s.gzip;
    else js += s.gzip;
  }
  return { raw, gzip, js, css };
}

/**
 * Manifest keys of what a deep link loads only after its first frame (see main.ts, embed.ts): the
 * other demos, KaTeX, lil-gui, the automation API (`window.vectorLab`), the xAPI statement of
 * a task message (built with the first task result: messages.ts) and the embed instance's
 * state-file and PNG code (lab-files.ts, loaded just after the first frame: embed.ts). tests/e2e/layout.test.ts
 * checks in Chromium that these (and the lab's own lazy chunks: the task machinery, OrbitControls,
 * Share & export) are requested only after the first draw call.
 */
function deferredKey(k: string, demos: ReadonlySet<string>): boolean {
  return demos.has(k) || /^src\/demos\/[a-z0-9-]+\.ts$/.test(k) || /^node_modules\/katex\/dist\/katex\.(mjs|min\.css)$/.test(k)
    || k === 'src/shell/panel/gui-panel.ts' || k === 'src/surfaces/page/api.ts' || k === 'src/tasks/xapi.ts' || k === 'src/shell/links/lab-files.ts' || k === 'src/surfaces/embed/messages.ts';
}

/** Every demo's id, in the registry's order (src/demos/registry.ts: one `import x from './<id>'` per demo). */
function registryIds(root: string): string[] {
  const text = readFileSync(join(root, 'src', 'demos', 'registry.ts'), 'utf8');
  return [...text.matchAll(/^import\s+\w+\s+from\s+'\.\/([a-z0-9-]+)';/gm)].map((x) => x[1]);
}

/**
 * The manifest key of each demo's module (catalogue.ts imports them one by one): src/demos/<id>.ts,
 * or — for a demo module other lazy modules import too (the precision lens imports five) — the
 * shared chunk named after it that a chunk imports dynamically.
 */
function demoKeys(m: Manifest, ids: readonly string[]): Map<string, string> {
  const dynamic = new Set(Object.values(m).flatMap((c) => c.dynamicImports ?? []));
  const out = new Map<string, string>();
  for (const id of ids) {
    const own = `src/demos/${id}.ts`;
    const key = m[own] ? own : [...dynamic].find((k) => (m[k] as ManifestChunk & { name?: string } | undefined)?.name === id && !m[k].src);
    if (!key) throw new Error(`bench: the build has no chunk for the demo "${id}"`);
    out.set(id, key);
  }
  return out;
}

export const bundleSection: BenchSection = {
  name: 'bundle',
  title: 'Bundle: the production build, gzip -9 per file (first page = the page\'s entry + its static imports + CSS)',
  async run({ root }) {
    const dir = await buildSite(root);
    const m = JSON.parse(readFileSync(join(dir, 'manifest.json'), 'utf8')) as Manifest;
    const rows: string[][] = [];
    const short = (files: Iterable<string>) => {
      const list = [...files].map((f) => f.replace(/^assets\//, ''));
      return list.length > 4 ? `${list.slice(0, 4).join(', ')} + ${list.length - 4} more` : list.join(', ');
    };
    const ids = registryIds(root);
    const keys = demoKeys(m, ids);
    const demoSet = new Set(keys.values());
    const deferred = (k: string) => deferredKey(k, demoSet);
    const pages = Object.keys(m).filter((k) => m[k].isEntry && k.endsWith('.html'));
    for (const page of pages) {
      const first = closure(m, [page]);
      const s = sum(dir, first);
      const html = gz(dir, page);
      rows.push([`${page}: first page (JS + CSS)`, kb(s.raw), kb(s.gzip), `JS ${kb(s.js)} + CSS ${kb(s.css)}; HTML ${kb(html.gzip)}`]);
      // A deep link awaits the entry's own lazy chunks (the lab, the API) and the demo's module.
      const awaited = (m[page].dynamicImports ?? []).filter((k) => !deferred(k));
      for (const k of awaited) {
        const files = closure(m, [k]);
        for (const f of first) files.delete(f);
        const ls = sum(dir, files);
        rows.push([`  lazy, awaited by a deep link: ${k}`, kb(ls.raw), kb(ls.gzip), short(files)]);
      }
      const base = closure(m, [page, ...awaited]);
      const deep = ids.map((id) => {
        const files = closure(m, [page, ...awaited, keys.get(id)!]);
        return { demo: id, files, size: sum(dir, files) };
      }).sort((a, b) => b.size.js - a.size.js);
      if (deep.length) {
        const own = deep.map((d) => sum(dir, [...d.files].filter((f) => !base.has(f))).gzip);
        rows.push([`  lazy: one demo's module (${deep.length} demos)`, '', `${kb(Math.min(...own))}–${kb(Math.max(...own))}`, 'with the core modules it imports']);
        const worst = deep[0];
        const later = new Set<string>();
        for (const k of Object.keys(m)) {
          if (!deferred(k)) continue;
          for (const f of closure(m, [k])) if (!worst.files.has(f)) later.add(f);
        }
        const after = sum(dir, later);
        const best = deep[deep.length - 1];
        rows.push([`  ${page}#demo=…: before the first frame (largest: ${worst.demo})`, kb(worst.size.raw), kb(worst.size.gzip), `JS ${kb(worst.size.js)} + CSS ${kb(worst.size.css)}; smallest (${best.demo}): JS ${kb(best.size.js)}`]);
        rows.push([`  ${page}#demo=…: after the first frame (KaTeX, lil-gui, the other demos, the API)`, kb(after.raw), kb(after.gzip), `JS ${kb(after.js)} + CSS ${kb(after.css)}`]);
        const verdict = worst.size.js <= DEEP_LINK_GOAL_BYTES ? 'met' : 'NOT MET';
        const over = deep.filter((d) => d.size.js > DEEP_LINK_GOAL_BYTES).length;
        console.log(`${page}: a deep link loads ${kb(best.size.js)} (${best.demo}) to ${kb(worst.size.js)} (${worst.demo}) of JavaScript (gzipped) before it draws its demo, ${deep.length} demos (${over} over) — goal ≤ ${kb(DEEP_LINK_GOAL_BYTES)} each: ${verdict}`);
      }
      if (page === 'index.html') {
        console.log(`first page (the picker, ${page}): ${kb(s.gzip)} gzipped (+ the demo list, ${kb(sum(dir, [...closure(m, ['src/demos/registry.ts'])].filter((f) => !first.has(f))).gzip)}) — goal < ${kb(FIRST_PAGE_GOAL_BYTES)}: ${s.gzip < FIRST_PAGE_GOAL_BYTES ? 'met' : 'NOT MET'}`);
      }
    }
    for (const k of ['src/demos/registry.ts', 'src/shell/panel/gui-panel.ts', 'node_modules/katex/dist/katex.mjs', 'node_modules/katex/dist/katex.min.css']) {
      if (!m[k]) continue;
      const files = closure(m, [k]);
      for (const f of closure(m, ['src/shell/lab/lab.ts', ...Object.keys(m).filter((x) => m[x].file.includes('/lab-'))])) files.delete(f);
      const ls = sum(dir, files);
      rows.push([`after the first frame: ${k}`, kb(ls.raw), kb(ls.gzip), short(files)]);
    }
    printTable(['what', 'raw', 'gzip', 'files / split'], rows);
    console.log('The lab page draws the picker, then loads its lab chunk in the background; a deep link loads the lab and that demo\'s module at once, draws, and then loads KaTeX, lil-gui and the other demos.');
  },
};

// ------------------------------------------------------------------ browser

interface DemoTiming {
  id: string;
  how: string;
  n: number;
  update: number[];
  demo: number[];
  sync: number[];
  handler: number[];
  typeset: number[];
  /** Per drag frame (from one pointer move to the next): handler + typesetting + URL writes. */
  frame: number[];
  /** Per drag frame: the other animation-frame callbacks (the scene's render), not in `frame`. */
  render: number[];
  /** Every URL write (history.replaceState / pushState) during the drag. */
  url: number[];
  renders: number;
}

/** Installs the per-update recorders (once per page). */
async function instrument(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as Record<string, any>;
    if (w.__bench) return;
    const b = {
      on: false, update: [] as number[], demo: [] as number[], sync: [] as number[], handler: [] as number[], t: 0,
      /** [start, duration] of each pointermove dispatch, animation-frame callback and URL write. */
      moves: [] as [number, number][], rafs: [] as [number, number][], urls: [] as [number, number][],
    };
    w.__bench = b;
    window.vectorLab.on('change', () => {
      if (!b.on) return;
      const u = window.vectorLab.debug.lastUpdate();
      b.update.push(u.demo + u.sync);
      b.demo.push(u.demo);
      b.sync.push(u.sync);
    });
    // The whole pointermove dispatch: window capture (first) to window bubble (last).
    window.addEventListener('pointermove', () => { b.t = performance.now(); }, { capture: true });
    window.addEventListener('pointermove', () => {
      if (b.on && b.t) {
        const d = performance.now() - b.t;
        b.handler.push(d);
        b.moves.push([b.t, d]);
      }
      b.t = 0;
    });
    // Every animation-frame callback (the formula panel's pass, the scene's render) and URL write, timed.
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) => raf((time) => {
      const t0 = performance.now();
      try {
        cb(time);
      } finally {
        if (b.on) b.rafs.push([t0, performance.now() - t0]);
      }
    });
    for (const name of ['replaceState', 'pushState'] as const) {
      const f = history[name].bind(history);
      history[name] = (...args: Parameters<History['replaceState']>) => {
        const t0 = performance.now();
        try {
          f(...args);
        } finally {
          if (b.on) b.urls.push([t0, performance.now() - t0]);
        }
      };
    }
  });
}

async function record(page: Page, on: boolean): Promise<void> {
  await page.evaluate((v) => {
    const b = (window as unknown as Record<string, any>).__bench;
    b.on = v;
    if (v) b.update = [], b.demo = [], b.sync = [], b.handler = [], b.moves = [], b.rafs = [], b.urls = [];
  }, on);
}

/**
 * The drag frames: from the start of one pointermove dispatch to the start of the next (the last
 * one to `end`), each with the main-thread work it caused — the handler (the update and the
 * panels), the typesetting pass and the URL writes that began in it — and, apart, the other
 * animation-frame callbacks (the render). `typeset` pairs each pass's start with its duration;
 * without starts (an older build) passes are taken in order, one per frame.
 */
export function dragFrames(
  moves: readonly (readonly [number, number])[],
  typeset: readonly (readonly [number, number])[] | readonly number[],
  rafs: readonly (readonly [number, number])[],
  urls: readonly (readonly [number, number])[],
  end: number,
): { frame: number[]; render: number[] } {
  const frame: number[] = [];
  const render: number[] = [];
  const timed = typeset.length > 0 && Array.isArray(typeset[0]);
  moves.forEach(([t0, d], k) => {
    const t1 = k + 1 < moves.length ? moves[k + 1][0] : end;
    const inside = (xs: readonly (readonly [number, number])[]) => xs.filter(([t]) => t >= t0 && t < t1);
    const passes = timed
      ? inside(typeset as readonly (readonly [number, number])[]).map(([, x]) => x)
      : [(typeset as readonly number[])[k] ?? 0];
    const tex = passes.reduce((a, x) => a + x, 0);
    const raf = inside(rafs).reduce((a, [, x]) => a + x, 0);
    frame.push(d + tex + inside(urls).reduce((a, [, x]) => a + x, 0));
    render.push(Math.max(0, raf - tex));
  });
  return { frame, render };
}

async function drag(page: Page, x: number, y: number, moves: number, radius = 36): Promise<void> {
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= moves; i++) {
    const a = (i / moves) * Math.PI * 2;
    await page.mouse.move(x + radius * Math.sin(a), y - radius * (1 - Math.cos(a)) * 0.6);
  }
  await page.mouse.up();
}

/** setState steps on the demo's first numeric input, one per animation frame. */
async function steps(page: Page, n: number): Promise<string> {
  return page.evaluate(async (count) => {
    const api = window.vectorLab;
    const s = api.getState()!;
    const key = Object.keys(s).find((k) => typeof s[k] === 'number' || Array.isArray(s[k]));
    if (!key) return 'no numeric input';
    const v0 = s[key] as number | number[];
    for (let i = 1; i <= count; i++) {
      const d = Math.sin((i / count) * Math.PI * 2) * 15;
      const b = (window as unknown as Record<string, any>).__bench;
      const t0 = performance.now();
      api.setState({ [key]: Array.isArray(v0) ? v0.map((x, j) => (j === 0 ? x + d / 10 : x)) : v0 + d });
      // The step stands for a pointer move: its time is the frame's handler.
      if (b?.on) {
        b.handler.push(performance.now() - t0);
        b.moves.push([t0, performance.now() - t0]);
      }
      await new Promise((r) => requestAnimationFrame(r));
    }
    return `setState ${key}`;
  }, n);
}

async function measureDemo(page: Page, id: string): Promise<DemoTiming> {
  await page.evaluate((i) => {
    window.vectorLab.show(i);
    return window.vectorLab.idle();
  }, id);
  const handles = await page.evaluate(() => window.vectorLab.handles());
  const h = handles.find((x) => x.visible);
  // Warm-up (JIT, label glyphs, shader programs), unrecorded, then back to the defaults.
  if (h) await drag(page, h.x, h.y, WARMUP_MOVES, 20);
  else await steps(page, WARMUP_MOVES);
  await page.evaluate((i) => {
    window.vectorLab.show(i);
    return window.vectorLab.idle();
  }, id);
  const t0 = await page.evaluate(() => ({
    typeset: window.vectorLab.debug.typesetTimes(), starts: window.vectorLab.debug.typesetStarts?.() ?? [],
    renders: window.vectorLab.debug.renderCount(),
  }));
  await record(page, true);
  let how: string;
  if (h) {
    await drag(page, h.x, h.y, MOVES);
    how = `drag ${h.name}`;
  } else how = await steps(page, MOVES);
  const end = await page.evaluate(() => performance.now());
  await page.evaluate(() => window.vectorLab.idle());
  await record(page, false);
  const r = await page.evaluate((start) => {
    const b = (window as unknown as Record<string, any>).__bench;
    return {
      update: b.update as number[], demo: b.demo as number[], sync: b.sync as number[], handler: b.handler as number[],
      moves: b.moves as [number, number][], rafs: b.rafs as [number, number][], urls: b.urls as [number, number][],
      typeset: window.vectorLab.debug.typesetTimes(), starts: window.vectorLab.debug.typesetStarts?.() ?? [],
      renders: window.vectorLab.debug.renderCount() - start.renders,
    };
  }, t0);
  const typeset = appended(t0.typeset, r.typeset);
  const starts = r.starts.length === r.typeset.length ? r.starts.slice(r.starts.length - typeset.length) : [];
  const passes = starts.length ? starts.map((t, i) => [t, typeset[i]] as [number, number]) : typeset;
  const { frame, render } = dragFrames(r.moves, passes, r.rafs, r.urls.filter(([t]) => t < end), end);
  return {
    id, how, n: r.update.length, update: r.update, demo: r.demo, sync: r.sync, handler: r.handler,
    typeset, frame, render, url: r.urls.map(([, d]) => d), renders: r.renders,
  };
}

/**
 * What `after` has that `before` had not, for a list that keeps only its last entries (the
 * lab's typesetTimes keeps 200): the shortest shift that lines the two up.
 */
export function appended(before: readonly number[], after: readonly number[]): number[] {
  for (let shift = 0; shift <= before.length; shift++) {
    const overlap = before.length - shift;
    if (overlap > after.length) continue;
    let same = true;
    for (let i = 0; i < overlap && same; i++) same = before[shift + i] === after[i];
    if (same) return after.slice(overlap);
  }
  return [...after];
}

async function heapAfterGc(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  try {
    for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage');
    return (await cdp.send('Runtime.getHeapUsage')).usedSize;
  } finally {
    await cdp.detach();
  }
}

export const browserSection: BenchSection = {
  name: 'browser',
  title: `Browser: one drag update and one drag frame per demo (ms of main thread; ${MOVES} pointer moves), unthrottled and CPU throttled ${THROTTLE_RATE}×; heap over ${SWITCHES} demo switches`,
  async run(ctx) {
    const { root } = ctx;
    const executablePath = chromiumPath();
    if (!executablePath) {
      console.log('skipped: no Chromium at /usr/bin/chromium (set CHROMIUM_PATH)');
      return;
    }
    const dir = await buildSite(root);
    const server = await serve(dir);
    // Optional: a baseline build (a dist/ of another version) measured in the same run,
    // demo by demo, alternating which goes first: BENCH_BASELINE_DIST=/path/to/dist.
    const baseDir = process.env.BENCH_BASELINE_DIST;
    const baseServer = baseDir ? await serve(baseDir) : null;
    const browser = await launchChromium(executablePath);
    try {
      const problems: string[] = [];
      const open = async (url: string, tag: string): Promise<Page> => {
        const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
        const p = await context.newPage();
        p.on('console', (m) => {
          if (m.type() === 'error' || m.type() === 'warning') problems.push(`${tag} ${m.type()}: ${m.text()}`);
        });
        p.on('pageerror', (e) => problems.push(`${tag} pageerror: ${e.message}`));
        await p.goto(url);
        await p.waitForFunction(() => typeof window.vectorLab === 'object');
        await p.evaluate(() => window.vectorLab.idle());
        await instrument(p);
        return p;
      };
      const page = await open(server.url, '');
      const basePage = baseServer ? await open(baseServer.url, '[baseline]') : null;
      const isolated = await page.evaluate(() => window.crossOriginIsolated);
      const allIds = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
      // A demo the baseline does not have is measured on this build only.
      const baseIds = basePage ? await basePage.evaluate(() => window.vectorLab.demos.map((d) => d.id)) : [];

      const fmtLoad = () => loadavg().map((x) => x.toFixed(1)).join(' / ');
      const ids = selectedDemos(allIds);
      /** Every demo under one CPU throttling rate, on this build and the baseline (alternating which goes first). */
      const pass = async (rate: number): Promise<{ results: DemoTiming[]; baseline: Map<string, DemoTiming> }> => {
        for (const p of [page, basePage]) if (p) await throttle(p, rate);
        // Warm-up: the first demos measured on a fresh page (or rate) would pay for the JIT's first tiers.
        for (const p of [page, basePage]) if (p) for (const id of (p === page ? ids : ids.filter((x) => baseIds.includes(x))).slice(0, rate > 1 ? 1 : 3)) await measureDemo(p, id);
        const results: DemoTiming[] = [];
        const baseline = new Map<string, DemoTiming>();
        for (const [i, id] of ids.entries()) {
          const base = basePage && baseIds.includes(id) ? basePage : null;
          if (base && i % 2 === 1) baseline.set(id, await measureDemo(base, id));
          results.push(await measureDemo(page, id));
          if (base && i % 2 === 0) baseline.set(id, await measureDemo(base, id));
        }
        for (const p of [page, basePage]) if (p) await throttle(p, 1);
        return { results, baseline };
      };

      const load0 = fmtLoad();
      const { results, baseline } = await pass(1);
      const rows = results.map((r) => [
        r.id, r.how, String(r.n),
        ms(q(r.update, 0.5)), ms(q(r.update, 0.95)), ms(Math.max(...r.update)),
        ms(q(r.demo, 0.5)), ms(q(r.sync, 0.5)), ms(q(r.sync, 0.95)),
        ms(q(r.handler, 0.5)), ms(q(r.handler, 0.95)),
        ms(q(r.typeset, 0.5)), ms(q(r.frame, 0.95)), String(r.renders),
        q(r.update, 0.95) <= UPDATE_BUDGET_MS ? 'ok' : 'OVER',
      ]);
      console.log(`machine: ${cpus().length} CPUs; load average ${load0} before the drags, ${fmtLoad()} after (1 / 5 / 15 min)`);
      console.log(`timer: performance.now() ${isolated ? 'cross-origin isolated (5 µs)' : 'NOT isolated (100 µs steps)'}`);
      console.log('\nNo throttling:');
      printTable(
        ['demo', 'how', 'n', 'update p50', 'p95', 'max', 'demo p50', 'sync p50', 'sync p95', 'handler p50', 'p95', 'typeset p50', 'frame p95', 'frames', `p95 ≤ ${UPDATE_BUDGET_MS} ms`],
        rows,
      );
      const all = results.flatMap((r) => r.update);
      const worst = results.reduce((a, b) => (q(b.update, 0.95) > q(a.update, 0.95) ? b : a));
      console.log(`all demos: update p50 ${ms(q(all, 0.5))} ms, p95 ${ms(q(all, 0.95))} ms, p99 ${ms(q(all, 0.99))} ms; worst p95 ${worst.id} ${ms(q(worst.update, 0.95))} ms; `
        + `${results.filter((r) => q(r.update, 0.95) <= UPDATE_BUDGET_MS).length}/${results.length} demos within ${UPDATE_BUDGET_MS} ms at p95`);
      console.log('update = compute + draw + formula + readouts (demo) + scene sync (reconcile, labels, handles); handler = the whole pointermove dispatch; typeset = KaTeX, once per frame, outside the update.');
      if (basePage) {
        console.log(`\nbaseline ${baseDir} vs this build, same run, demo by demo:`);
        printTable(
          ['demo', 'baseline p50', 'p95', 'sync p50', 'this p50', 'p95', 'sync p50'],
          results.filter((r) => baseline.has(r.id)).map((r) => {
            const b = baseline.get(r.id)!;
            return [r.id, ms(q(b.update, 0.5)), ms(q(b.update, 0.95)), ms(q(b.sync, 0.5)), ms(q(r.update, 0.5)), ms(q(r.update, 0.95)), ms(q(r.sync, 0.5))];
          }),
        );
        const ball = [...baseline.values()].flatMap((r) => r.update);
        console.log(`all demos: baseline p50 ${ms(q(ball, 0.5))} / p95 ${ms(q(ball, 0.95))} ms; this build p50 ${ms(q(all, 0.5))} / p95 ${ms(q(all, 0.95))} ms`);
      }

      // The same drags with the CPU throttled 4× (a mid-range phone).
      const loadT = fmtLoad();
      const throttled = await pass(THROTTLE_RATE);
      console.log(`\nCPU throttled ${THROTTLE_RATE}× (CDP Emulation.setCPUThrottlingRate), viewport ${VIEWPORT.width} × ${VIEWPORT.height}; load average ${loadT} before, ${fmtLoad()} after:`);
      const stat = (xs: readonly number[]) => [ms(q(xs, 0.5)), ms(q(xs, 0.95)), ms(xs.length ? Math.max(...xs) : NaN)];
      printTable(
        ['demo', 'frames', 'frame p50', 'p95', 'max', 'handler p50', 'p95', 'max', 'typeset p50', 'p95', 'max', 'url writes', 'render p50', `frame p95 ≤ ${FRAME_BUDGET_MS} ms`],
        throttled.results.map((r) => [
          r.id, String(r.frame.length), ...stat(r.frame), ...stat(r.handler), ...stat(r.typeset),
          r.url.length ? `${r.url.length} × ≤ ${ms(Math.max(...r.url))}` : '0', ms(q(r.render, 0.5)),
          q(r.frame, 0.95) <= FRAME_BUDGET_MS ? 'ok' : 'OVER',
        ]),
      );
      const tall = (f: (r: DemoTiming) => number[]) => throttled.results.flatMap(f);
      const tworst = throttled.results.reduce((a, b) => (q(b.frame, 0.95) > q(a.frame, 0.95) ? b : a));
      console.log(`all demos, throttled: frame ${stat(tall((r) => r.frame)).join(' / ')} ms (p50 / p95 / max), handler ${stat(tall((r) => r.handler)).join(' / ')}, typeset ${stat(tall((r) => r.typeset)).join(' / ')}; `
        + `worst frame p95 ${tworst.id} ${ms(q(tworst.frame, 0.95))} ms; ${throttled.results.filter((r) => q(r.frame, 0.95) <= FRAME_BUDGET_MS).length}/${throttled.results.length} demos within ${FRAME_BUDGET_MS} ms at p95`);
      console.log('frame = one drag frame\'s main-thread work, from one pointer move to the next: the pointermove handler (update + panels) + the typesetting pass + URL writes; render = the other animation-frame callbacks (three.js), apart.');
      if (basePage) {
        console.log(`\nthrottled, baseline ${baseDir} vs this build, same run:`);
        printTable(
          ['demo', 'baseline frame p50', 'p95', 'typeset p95', 'this frame p50', 'p95', 'typeset p95', 'p95 ratio'],
          throttled.results.filter((r) => throttled.baseline.has(r.id)).map((r) => {
            const b = throttled.baseline.get(r.id)!;
            return [r.id, ms(q(b.frame, 0.5)), ms(q(b.frame, 0.95)), ms(q(b.typeset, 0.95)), ms(q(r.frame, 0.5)), ms(q(r.frame, 0.95)), ms(q(r.typeset, 0.95)),
              (q(r.frame, 0.95) / q(b.frame, 0.95)).toFixed(2)];
          }),
        );
        const bt = [...throttled.baseline.values()].flatMap((r) => r.frame);
        console.log(`all demos, throttled: baseline frame p95 ${ms(q(bt, 0.95))} ms; this build ${ms(q(tall((r) => r.frame), 0.95))} ms`);
      }
      // The floor: a bare page that only writes numbers, timed the same way (browser-floor.ts).
      console.log('\nthe floor: a bare page whose pointermove handler only writes numbers (no scene, no math), same drag, same timing:');
      const floorContext = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
      const floor = await measureFloor(await floorContext.newPage(), server.url, [1, THROTTLE_RATE], throttle, drag, MOVES, WARMUP_MOVES, q);
      await floorContext.close();
      const perDemo = (f: (id: string) => Record<string, number>) => Object.fromEntries(ids.map((id) => [id, f(id)]));
      const figures: BenchFigures = { drag: {
        loadAverage: loadavg(),
        unthrottled: {
          updateP95Ms: q(worst.update, 0.95), updateP95Demo: worst.id, updateP95AllMs: q(all, 0.95),
          perDemo: perDemo((id) => {
            const r = results.find((x) => x.id === id)!;
            return { updateP50Ms: q(r.update, 0.5), updateP95Ms: q(r.update, 0.95), frameP95Ms: q(r.frame, 0.95) };
          }),
        },
        throttled4x: {
          rate: THROTTLE_RATE, frameP95Ms: q(tworst.frame, 0.95), frameP95Demo: tworst.id, frameP95AllMs: q(tall((r) => r.frame), 0.95),
          viewport: `${VIEWPORT.width}x${VIEWPORT.height}`,
          floor: Object.fromEntries(floor.map((f) => [`${f.texts}texts+${f.fields}fields@${f.rate}x`, { p50Ms: f.p50Ms, p95Ms: f.p95Ms, maxMs: f.maxMs }])),
          perDemo: perDemo((id) => {
            const r = throttled.results.find((x) => x.id === id)!;
            return {
              frameP50Ms: q(r.frame, 0.5), frameP95Ms: q(r.frame, 0.95), frameMaxMs: Math.max(...r.frame),
              handlerP95Ms: q(r.handler, 0.95), typesetP95Ms: q(r.typeset, 0.95), renderP50Ms: q(r.render, 0.5),
            };
          }),
        },
      } };
      await basePage?.context().close();

      // The main thread's own work per drag frame, from Chrome traces, with its floor (browser-cpu.ts).
      console.log('\nmain-thread CPU time per drag frame (Chrome trace), both sizes, with the floor:');
      const cpu = await measureCpu(browser, server.url, root);

      // The ray tracer's image: drag → first picture, → full image (browser-tracer.ts).
      console.log('\nray tracer:');
      const tracer = await measureTracer(page);

      // Render on demand: no frame while nothing changes.
      await page.waitForTimeout(300);
      const f0 = await page.evaluate(() => window.vectorLab.debug.renderCount());
      await page.waitForTimeout(1000);
      const f1 = await page.evaluate(() => window.vectorLab.debug.renderCount());
      console.log(`render on demand: ${f1 - f0} frames drawn in 1 s of idle (expect 0)`);

      // Heap and GPU objects over demo switches.
      await page.evaluate(async (list) => {
        for (const id of list) {
          window.vectorLab.show(id);
          await window.vectorLab.idle();
        }
        window.vectorLab.show(list[0]);
        await window.vectorLab.idle();
      }, ids);
      const heap0 = await heapAfterGc(page);
      const gpu0 = await page.evaluate(() => window.vectorLab.debug.memory());
      const t = Date.now();
      await page.evaluate(async ([list, n]) => {
        for (let i = 1; i <= (n as number); i++) {
          window.vectorLab.show((list as string[])[i % (list as string[]).length]);
          await window.vectorLab.idle();
        }
        window.vectorLab.show((list as string[])[0]);
        await window.vectorLab.idle();
      }, [ids, SWITCHES] as const);
      const switchMs = (Date.now() - t) / SWITCHES;
      const heap1 = await heapAfterGc(page);
      const gpu1 = await page.evaluate(() => window.vectorLab.debug.memory());
      const mb = (n: number) => `${(n / 1048576).toFixed(2)} MB`;
      printTable(['', 'JS heap after GC', 'GPU geometries', 'GPU textures'], [
        ['after one pass over every demo', mb(heap0), String(gpu0?.geometries), String(gpu0?.textures)],
        [`after ${SWITCHES} more switches`, mb(heap1), String(gpu1?.geometries), String(gpu1?.textures)],
        ['change', `${(((heap1 - heap0) / heap0) * 100).toFixed(1)} %`, String((gpu1?.geometries ?? 0) - (gpu0?.geometries ?? 0)), String((gpu1?.textures ?? 0) - (gpu0?.textures ?? 0))],
      ]);
      console.log(`(${switchMs.toFixed(0)} ms per switch including its first frame)`);
      if (problems.length) console.log(`console problems:\n  ${problems.join('\n  ')}`);
      return mergeFigures(figures, { drag: { cpu }, tracer });
    } finally {
      await browser.close();
      await server.close();
      await baseServer?.close();
    }
  },
};
