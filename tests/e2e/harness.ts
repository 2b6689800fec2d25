/**
 * Shared helpers of the browser tests: launch Debian's Chromium through playwright-core (no
 * browser download), open the built lab, collect console problems, take screenshots.
 */
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { chromium, type Browser, type BrowserContext, type ConsoleMessage, type Frame, type Page } from 'playwright-core';
import { inject } from 'vitest';

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
];

export const screenshotDir = resolve(import.meta.dirname, 'screenshots');

/** The URL the built app is served at (from global-setup.ts). */
export function baseUrl(): string {
  return inject('baseUrl');
}

export function launch(): Promise<Browser> {
  return chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
}

/** Console errors / warnings and uncaught page errors of one page. */
export class ConsoleCollector {
  readonly entries: { type: string; text: string }[] = [];

  constructor(page: Page) {
    page.on('console', (m: ConsoleMessage) => {
      const type = m.type();
      if (type === 'error' || type === 'warning') this.entries.push({ type, text: m.text() });
    });
    page.on('pageerror', (e) => this.entries.push({ type: 'pageerror', text: `${e.name}: ${e.message}` }));
    page.on('requestfailed', (r) => {
      const why = r.failure()?.errorText ?? '';
      // A request cut short by the test navigating away is not a problem of the app.
      if (why !== 'net::ERR_ABORTED') this.entries.push({ type: 'requestfailed', text: `${r.url()} ${why}` });
    });
  }

  /** Everything reported so far, as text lines (empty when clean). */
  problems(): string[] {
    return this.entries.map((e) => `${e.type}: ${e.text}`);
  }

  clear(): void {
    this.entries.length = 0;
  }
}

export interface LabPage {
  readonly context: BrowserContext;
  readonly page: Page;
  readonly console: ConsoleCollector;
}

/** Opens the lab at `hash` (e.g. '#demo=dot-product') and waits until it is drawn. */
export async function openLab(browser: Browser, hash = '', viewport = { width: 1280, height: 800 }): Promise<LabPage> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const collector = new ConsoleCollector(page);
  await page.goto(baseUrl() + hash);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
  return { context, page, console: collector };
}

/** Navigates an open page to another hash (a real navigation: the app starts afresh). */
export async function reload(page: Page, hash: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(baseUrl() + hash);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
}

/** Saves a PNG of the page to tests/e2e/screenshots/<name>.png (git-ignored). */
export async function screenshot(page: Page, name: string): Promise<string> {
  mkdirSync(screenshotDir, { recursive: true });
  const path = resolve(screenshotDir, `${name}.png`);
  await page.evaluate(() => window.vectorLab.idle());
  await page.screenshot({ path });
  return path;
}

/**
 * Shows demo `id` in its default state, or in its preset by a click on the panel's preset button,
 * and waits until it is drawn and typeset. False (nothing shown) for a preset the demo lacks.
 */
export async function showDemoState(target: Page | Frame, id: string, which: 'default' | 'preset'): Promise<boolean> {
  const has = await target.evaluate(([i, w]) => {
    window.vectorLab.show(i);
    if (w === 'default') return true;
    const b = document.querySelector<HTMLButtonElement>('[data-action="preset"]');
    if (!b || b.hidden) return false;
    b.click();
    return true;
  }, [id, which] as const);
  if (has) await target.evaluate(() => window.vectorLab.idle());
  return has;
}
