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
 *
 * The page is served cross-origin isolated (COOP / COEP), so performance.now() has 5 µs
 * resolution instead of 100 µs. Timings share 2 CPU cores with the software GPU (SwiftShader)
 * and whatever else runs: compare figures within one run.
 */
import { existsSync, readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, type Page } from 'playwright-core';
import type { BenchSection } from './harness';
import { printTable } from './harness';
import { measureTracer } from './browser-tracer';

/** The update budget of issue 3 (ms, main thread, every demo). */
export const UPDATE_BUDGET_MS = 1;
export const FIRST_PAGE_GOAL_BYTES = 200 * 1024;
/** Issue 7: the JavaScript a deep link loads before it draws its demo (gzipped). */
export const DEEP_LINK_GOAL_BYTES = 200 * 1024;
const MOVES = 60;
const WARMUP_MOVES = 12;
const SWITCHES = 100;
/** Same as tests/e2e/harness.ts (that module needs vitest's inject, so it is not imported here). */
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
];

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

function outDir(root: string): string {
  return join(root, 'node_modules', '.cache', 'vector-geometry-lab-bench', 'dist');
}

/** Builds the site (as `npm run build` does for the pages) into the bench's cache, once per run. */
let built: Promise<string> | null = null;
function buildSite(root: string): Promise<string> {
  built ??= (async () => {
    const { build } = await import('vite');
    const dir = outDir(root);
    const nodeEnv = process.env.NODE_ENV;
    process.env.NODE_ENV = 'production';
    try {
      await build({
        root, configFile: join(root, 'vite.config.ts'), mode: 'production', logLevel: 'warn',
        build: { outDir: dir, emptyOutDir: true, manifest: 'manifest.json' },
      });
    } finally {
      process.env.NODE_ENV = nodeEnv;
    }
    return dir;
  })();
  return built;
}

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

/** Manifest keys of what a deep link loads only after its first frame (see main.ts, embed.ts). */
function deferredKey(k: string): boolean {
  return /^src\/demos\/[a-z0-9-]+\.ts$/.test(k) || /^node_modules\/katex\/dist\/katex\.(mjs|min\.css)$/.test(k) || k === 'src/ui/gui-panel.ts';
}

/** A demo module's manifest key (src/demos/<id>.ts, dynamically imported one by one by catalogue.ts). */
function demoKey(m: Manifest, k: string): boolean {
  return /^src\/demos\/[a-z0-9-]+\.ts$/.test(k) && k !== 'src/demos/registry.ts' && !!m[k].isDynamicEntry;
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
    const demos = Object.keys(m).filter((k) => demoKey(m, k));
    const pages = Object.keys(m).filter((k) => m[k].isEntry && k.endsWith('.html'));
    for (const page of pages) {
      const first = closure(m, [page]);
      const s = sum(dir, first);
      const html = gz(dir, page);
      rows.push([`${page}: first page (JS + CSS)`, kb(s.raw), kb(s.gzip), `JS ${kb(s.js)} + CSS ${kb(s.css)}; HTML ${kb(html.gzip)}`]);
      // A deep link awaits the entry's own lazy chunks (the lab, the API) and the demo's module.
      const awaited = (m[page].dynamicImports ?? []).filter((k) => !deferredKey(k));
      for (const k of awaited) {
        const files = closure(m, [k]);
        for (const f of first) files.delete(f);
        const ls = sum(dir, files);
        rows.push([`  lazy, awaited by a deep link: ${k}`, kb(ls.raw), kb(ls.gzip), short(files)]);
      }
      const base = closure(m, [page, ...awaited]);
      const deep = demos.map((k) => {
        const files = closure(m, [page, ...awaited, k]);
        return { demo: k.replace(/^src\/demos\/|\.ts$/g, ''), files, size: sum(dir, files) };
      }).sort((a, b) => b.size.js - a.size.js);
      if (deep.length) {
        const own = deep.map((d) => sum(dir, [...d.files].filter((f) => !base.has(f))).gzip);
        rows.push([`  lazy: one demo's module (${deep.length} demos)`, '', `${kb(Math.min(...own))}–${kb(Math.max(...own))}`, 'with the core modules it imports']);
        const worst = deep[0];
        const later = new Set<string>();
        for (const k of Object.keys(m)) {
          if (!deferredKey(k)) continue;
          for (const f of closure(m, [k])) if (!worst.files.has(f)) later.add(f);
        }
        const after = sum(dir, later);
        rows.push([`  ${page}#demo=…: before the first frame (largest: ${worst.demo})`, kb(worst.size.raw), kb(worst.size.gzip), `JS ${kb(worst.size.js)} + CSS ${kb(worst.size.css)}; smallest (${deep[deep.length - 1].demo}): JS ${kb(deep[deep.length - 1].size.js)}`]);
        rows.push([`  ${page}#demo=…: after the first frame (KaTeX, lil-gui, the other demos)`, kb(after.raw), kb(after.gzip), `JS ${kb(after.js)} + CSS ${kb(after.css)}`]);
        const verdict = worst.size.js <= DEEP_LINK_GOAL_BYTES ? 'met' : 'NOT MET';
        console.log(`${page}: a deep link loads at most ${kb(worst.size.js)} of JavaScript (gzipped; ${worst.demo}) before it draws its demo — goal ≤ ${kb(DEEP_LINK_GOAL_BYTES)}: ${verdict}`);
      }
      if (page === 'index.html') {
        console.log(`first page (the picker, ${page}): ${kb(s.gzip)} gzipped (+ the demo list, ${kb(sum(dir, [...closure(m, ['src/demos/registry.ts'])].filter((f) => !first.has(f))).gzip)}) — goal < ${kb(FIRST_PAGE_GOAL_BYTES)}: ${s.gzip < FIRST_PAGE_GOAL_BYTES ? 'met' : 'NOT MET'}`);
      }
    }
    for (const k of ['src/demos/registry.ts', 'src/ui/gui-panel.ts', 'node_modules/katex/dist/katex.mjs', 'node_modules/katex/dist/katex.min.css']) {
      if (!m[k]) continue;
      const files = closure(m, [k]);
      for (const f of closure(m, ['src/app/lab.ts', ...Object.keys(m).filter((x) => m[x].file.includes('/lab-'))])) files.delete(f);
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
  renders: number;
}

function q(xs: readonly number[], p: number): number {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(p * s.length) - 1))];
}
const ms = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '—');

async function serve(dir: string): Promise<{ url: string; close(): Promise<void> }> {
  const { preview } = await import('vite');
  const server = await preview({
    root: join(dir, '..'),
    configFile: false,
    logLevel: 'warn',
    build: { outDir: dir },
    preview: {
      host: '127.0.0.1', port: 0, strictPort: false, open: false,
      // Cross-origin isolation: performance.now() at 5 µs instead of 100 µs.
      headers: { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' },
    },
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('bench: vite preview did not report a URL');
  return { url, close: () => server.close() };
}

/** Installs the per-update recorders (once per page). */
async function instrument(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as Record<string, any>;
    if (w.__bench) return;
    const b = { on: false, update: [] as number[], demo: [] as number[], sync: [] as number[], handler: [] as number[], t: 0 };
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
      if (b.on && b.t) b.handler.push(performance.now() - b.t);
      b.t = 0;
    });
  });
}

async function record(page: Page, on: boolean): Promise<void> {
  await page.evaluate((v) => {
    const b = (window as unknown as Record<string, any>).__bench;
    b.on = v;
    if (v) b.update = [], b.demo = [], b.sync = [], b.handler = [];
  }, on);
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
      api.setState({ [key]: Array.isArray(v0) ? v0.map((x, j) => (j === 0 ? x + d / 10 : x)) : v0 + d });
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
  const t0 = await page.evaluate(() => ({ typeset: window.vectorLab.debug.typesetTimes(), renders: window.vectorLab.debug.renderCount() }));
  await record(page, true);
  let how: string;
  if (h) {
    await drag(page, h.x, h.y, MOVES);
    how = `drag ${h.name}`;
  } else how = await steps(page, MOVES);
  await page.evaluate(() => window.vectorLab.idle());
  await record(page, false);
  const r = await page.evaluate((start) => {
    const b = (window as unknown as Record<string, any>).__bench;
    return {
      update: b.update as number[], demo: b.demo as number[], sync: b.sync as number[], handler: b.handler as number[],
      typeset: window.vectorLab.debug.typesetTimes(), renders: window.vectorLab.debug.renderCount() - start.renders,
    };
  }, t0);
  return { id, how, n: r.update.length, ...r, typeset: appended(t0.typeset, r.typeset) };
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
  title: `Browser: one drag update per demo (ms of main thread; ${MOVES} pointer moves), heap over ${SWITCHES} demo switches`,
  async run({ root }) {
    const executablePath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
    if (!existsSync(executablePath)) {
      console.log(`skipped: no Chromium at ${executablePath} (set CHROMIUM_PATH)`);
      return;
    }
    const dir = await buildSite(root);
    const server = await serve(dir);
    // Optional: a baseline build (a dist/ of another version) measured in the same run,
    // demo by demo, alternating which goes first: BENCH_BASELINE_DIST=/path/to/dist.
    const baseDir = process.env.BENCH_BASELINE_DIST;
    const baseServer = baseDir ? await serve(baseDir) : null;
    const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
    try {
      const problems: string[] = [];
      const open = async (url: string, tag: string): Promise<Page> => {
        const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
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
      const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));

      const fmtLoad = () => loadavg().map((x) => x.toFixed(1)).join(' / ');
      const load0 = fmtLoad();
      // Warm-up: the first demos measured on a fresh page would pay for the JIT's first tiers.
      for (const p of [page, basePage]) if (p) for (const id of ids.slice(0, 3)) await measureDemo(p, id);
      const results: DemoTiming[] = [];
      const baseline = new Map<string, DemoTiming>();
      for (const [i, id] of ids.entries()) {
        if (basePage && i % 2 === 1) baseline.set(id, await measureDemo(basePage, id));
        results.push(await measureDemo(page, id));
        if (basePage && i % 2 === 0) baseline.set(id, await measureDemo(basePage, id));
      }
      const rows = results.map((r) => [
        r.id, r.how, String(r.n),
        ms(q(r.update, 0.5)), ms(q(r.update, 0.95)), ms(Math.max(...r.update)),
        ms(q(r.demo, 0.5)), ms(q(r.sync, 0.5)), ms(q(r.sync, 0.95)),
        ms(q(r.handler, 0.5)), ms(q(r.handler, 0.95)),
        ms(q(r.typeset, 0.5)), String(r.renders),
        q(r.update, 0.5) <= UPDATE_BUDGET_MS ? 'ok' : 'OVER',
      ]);
      console.log(`machine: ${cpus().length} CPUs; load average ${load0} before the drags, ${fmtLoad()} after (1 / 5 / 15 min)`);
      console.log(`timer: performance.now() ${isolated ? 'cross-origin isolated (5 µs)' : 'NOT isolated (100 µs steps)'}`);
      printTable(
        ['demo', 'how', 'n', 'update p50', 'p95', 'max', 'demo p50', 'sync p50', 'sync p95', 'handler p50', 'p95', 'typeset p50', 'frames', `p50 ≤ ${UPDATE_BUDGET_MS} ms`],
        rows,
      );
      const all = results.flatMap((r) => r.update);
      const worst = results.reduce((a, b) => (q(b.update, 0.5) > q(a.update, 0.5) ? b : a));
      console.log(`all demos: update p50 ${ms(q(all, 0.5))} ms, p95 ${ms(q(all, 0.95))} ms, p99 ${ms(q(all, 0.99))} ms; worst p50 ${worst.id} ${ms(q(worst.update, 0.5))} ms; `
        + `${results.filter((r) => q(r.update, 0.5) <= UPDATE_BUDGET_MS).length}/${results.length} demos within ${UPDATE_BUDGET_MS} ms at p50`);
      console.log('update = compute + draw + formula + readouts (demo) + scene sync (reconcile, labels, handles); handler = the whole pointermove dispatch; typeset = KaTeX, once per frame, outside the update.');
      if (basePage) {
        console.log(`\nbaseline ${baseDir} vs this build, same run, demo by demo:`);
        printTable(
          ['demo', 'baseline p50', 'p95', 'sync p50', 'this p50', 'p95', 'sync p50'],
          results.map((r) => {
            const b = baseline.get(r.id)!;
            return [r.id, ms(q(b.update, 0.5)), ms(q(b.update, 0.95)), ms(q(b.sync, 0.5)), ms(q(r.update, 0.5)), ms(q(r.update, 0.95)), ms(q(r.sync, 0.5))];
          }),
        );
        const ball = [...baseline.values()].flatMap((r) => r.update);
        console.log(`all demos: baseline p50 ${ms(q(ball, 0.5))} / p95 ${ms(q(ball, 0.95))} ms; this build p50 ${ms(q(all, 0.5))} / p95 ${ms(q(all, 0.95))} ms`);
        await basePage.context().close();
      }

      // The ray tracer's image: drag → coarse frame, → full image (browser-tracer.ts).
      console.log('\nray tracer (issue 8):');
      await measureTracer(page);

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
    } finally {
      await browser.close();
      await server.close();
      await baseServer?.close();
    }
  },
};
