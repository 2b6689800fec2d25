/**
 * What every browser bench section shares: the production build of the site (once per run, into
 * the bench's cache), a static server for it, Debian's Chromium launched with the e2e harness's
 * flags, CPU throttling of a page, quantiles and the viewport / demo selection from the
 * environment (BENCH_VIEWPORT, BENCH_DEMOS).
 */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser, type CDPSession, type Page } from 'playwright-core';

/** Same as tests/e2e/harness.ts (that module needs vitest's inject, so it is not imported here). */
export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
];

/** The page's viewport: 1280 × 800 unless BENCH_VIEWPORT says (e.g. 390x844). */
export const VIEWPORT = (() => {
  const m = /^(\d+)x(\d+)$/.exec(process.env.BENCH_VIEWPORT ?? '');
  return m ? { width: Number(m[1]), height: Number(m[2]) } : { width: 1280, height: 800 };
})();

/** The demos BENCH_DEMOS names (comma-separated), in `all`'s order; every demo when it is unset. */
export function selectedDemos(all: readonly string[]): string[] {
  const only = process.env.BENCH_DEMOS?.split(',').map((s) => s.trim()).filter(Boolean);
  if (!only?.length) return [...all];
  const unknown = only.filter((id) => !all.includes(id));
  if (unknown.length) throw new Error(`BENCH_DEMOS: no demo ${unknown.join(', ')}; known: ${all.join(', ')}`);
  return all.filter((id) => only.includes(id));
}

function outDir(root: string): string {
  return join(root, 'node_modules', '.cache', 'vector-geometry-lab-bench', 'dist');
}

/** Builds the site (as `npm run build` does for the pages) into the bench's cache, once per run. */
let built: Promise<string> | null = null;
export function buildSite(root: string): Promise<string> {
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

/** The headers that make a page cross-origin isolated (performance.now() at 5 µs instead of 100 µs). */
export const ISOLATION_HEADERS = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' } as const;

/** Serves a built dist/ (vite preview), cross-origin isolated. */
export async function serve(dir: string): Promise<{ url: string; close(): Promise<void> }> {
  const { preview } = await import('vite');
  const server = await preview({
    root: join(dir, '..'),
    configFile: false,
    logLevel: 'warn',
    build: { outDir: dir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false, headers: { ...ISOLATION_HEADERS } },
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('bench: vite preview did not report a URL');
  return { url, close: () => server.close() };
}

/** Chromium's path (CHROMIUM_PATH or Debian's), or null when there is none. */
export function chromiumPath(): string | null {
  const p = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
  return existsSync(p) ? p : null;
}

/** Launches Chromium with the e2e harness's flags. */
export function launchChromium(executablePath: string): Promise<Browser> {
  return chromium.launch({ executablePath, args: CHROMIUM_ARGS });
}

const throttlers = new WeakMap<Page, CDPSession>();
/** CPU throttling of one page (DevTools protocol; the session stays open, its overrides end with it): 1 is none, 4 a mid-range phone. */
export async function throttle(page: Page, rate: number): Promise<void> {
  let cdp = throttlers.get(page);
  if (!cdp) throttlers.set(page, cdp = await page.context().newCDPSession(page));
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
}

/** The p-quantile of xs (nearest rank); NaN for none. */
export function q(xs: readonly number[], p: number): number {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(p * s.length) - 1))];
}

/** ms with three decimals, or a dash for none. */
export const ms = (x: number): string => (Number.isFinite(x) ? x.toFixed(3) : '—');
