/**
 * Helpers of the embed tests: the built dist/ (global-setup builds the site and the library into
 * tests/e2e/.artifacts/dist) served from a sub-folder, /courses/geometry/, by a tiny node:http
 * server; browser contexts that refuse every request to another origin (offline: nothing may
 * be loaded from elsewhere); host pages served from memory on the same server.
 */
import type { Browser, BrowserContext, Frame, Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { ConsoleCollector, launch } from './harness';
import { outDir } from './global-setup';
import { serveStatic, type StaticServer } from './static-server';

export const PREFIX = '/courses/geometry/';

export interface EmbedEnv {
  readonly browser: Browser;
  readonly server: StaticServer;
  /** e.g. http://127.0.0.1:PORT/courses/geometry/ */
  readonly base: string;
  close(): Promise<void>;
}

export async function startEmbedEnv(): Promise<EmbedEnv> {
  const server = await serveStatic(outDir, PREFIX);
  const browser = await launch();
  return {
    browser,
    server,
    base: `${server.origin}${PREFIX}`,
    close: async () => {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * One environment for a whole test file: started before its tests, closed after them with every
 * page opened through `track`. `env()` is the environment (inside tests and hooks).
 */
export function embedSuite(): { env(): EmbedEnv; track(o: OpenPage): OpenPage } {
  let env: EmbedEnv | undefined;
  const opened: OpenPage[] = [];
  beforeAll(async () => {
    env = await startEmbedEnv();
  });
  afterAll(async () => {
    for (const o of opened) await o.context.close().catch(() => undefined);
    await env?.close();
  });
  return {
    env: () => env!,
    track: (o) => {
      opened.push(o);
      return o;
    },
  };
}

export interface OpenPage {
  readonly context: BrowserContext;
  readonly page: Page;
  readonly console: ConsoleCollector;
  /** URLs of other origins the page tried to load (each was refused). */
  readonly foreign: string[];
}

/** A new context + page, offline except for the test server (or `origin`), with console collection. */
export async function openPage(env: EmbedEnv, url: string, opts: { viewport?: { width: number; height: number }; clipboard?: boolean; origin?: string } = {}): Promise<OpenPage> {
  const origin = opts.origin ?? env.server.origin;
  const context = await env.browser.newContext({ viewport: opts.viewport ?? { width: 1280, height: 900 }, deviceScaleFactor: 1, acceptDownloads: true });
  if (opts.clipboard) await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin });
  const foreign: string[] = [];
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith(origin + '/') || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    foreign.push(u);
    return route.abort();
  });
  const page = await context.newPage();
  // Generous: the machine may be shared, and WebGL runs on the CPU (SwiftShader).
  page.setDefaultTimeout(60_000);
  const collector = new ConsoleCollector(page);
  // Not 'load': that waits for every iframe of the page; callers wait for what they need.
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return { context, page, console: collector, foreign };
}

/** Registers an in-memory page at `PREFIX + name` and returns its URL. */
export function hostPage(env: EmbedEnv, name: string, html: string): string {
  env.server.pages.set(PREFIX + name, html);
  return env.base + name;
}

/** The frame of the iframe matching `selector`, once its embed page's API is ready and drawn. */
export async function embedFrame(page: Page, selector: string): Promise<Frame> {
  const handle = await page.waitForSelector(selector);
  const frame = (await handle.contentFrame())!;
  await frame.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.demo !== undefined);
  await frame.evaluate(() => window.vectorLab.idle());
  return frame;
}

/** A minimal HTML page around `body` (a favicon so that Chromium asks for nothing at the root). */
export function html(body: string, head = ''): string {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>host</title>`
    + `<link rel="icon" href="data:,">${head}</head><body>${body}</body></html>`;
}

/** Waits for a mounted instance / element: the scene drawn and the formula typeset. */
export async function idleAll(page: Page, selector = 'vector-lab'): Promise<void> {
  await page.evaluate(async (sel) => {
    for (const el of document.querySelectorAll(sel)) await (el as unknown as { idle(): Promise<void> }).idle();
  }, selector);
}
