/**
 * A demo as it opens: its title, its default state and readouts (against the demo module in
 * Node), a picture on the canvas — measured against what the same canvas shows with nothing
 * drawn — and a typeset formula. Screenshots go to tests/e2e/screenshots/<name>.png.
 */
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { DemoDefinition } from '../../../src/demos/types';
import { screenshotDir } from '../harness';
import { crop, decodePng, pixelStats, type PixelStats } from '../png';
import { defaults, expectReadouts, getReadouts, getState, idle, nodeReadouts } from './readouts';

/** The scene's clear colour (src/scene/view.ts BACKGROUND = 0xf8fafc). */
const BACKGROUND = [0xf8, 0xfa, 0xfc] as const;

/** What the canvas shows with no drawables at all (grid and world axes), per dimension. */
export type Baseline = Partial<Record<2 | 3, PixelStats>>;

/** Saves a PNG of the page, scrolled to the top, to tests/e2e/screenshots/<name>.png (git-ignored) and returns it. */
export async function shot(page: Page, name: string): Promise<Buffer> {
  mkdirSync(screenshotDir, { recursive: true });
  await page.evaluate(() => {
    window.scrollTo(0, 0);
    for (const e of document.querySelectorAll('.vgl-panel, .vgl-main')) e.scrollTop = 0;
  });
  await idle(page);
  return page.screenshot({ path: resolve(screenshotDir, `${name}.png`) });
}

/** The canvas's pixels against the background (saved as screenshot `name` when given). */
export async function canvasStats(page: Page, name?: string): Promise<PixelStats> {
  const box = (await page.locator('.vgl-canvas').boundingBox())!;
  const png = decodePng(name ? await shot(page, name) : await page.screenshot());
  return pixelStats(crop(png, box.x, box.y, box.width, box.height), BACKGROUND);
}

/** Registers a demo that draws nothing, in 2D and in 3D, and measures what its canvas shows (grid and axes). */
export async function measureBaseline(page: Page): Promise<Baseline> {
  const baseline: Baseline = {};
  for (const dim of [2, 3] as const) {
    await page.evaluate((d) => {
      window.vectorLab.debug.registerDemo({
        id: `empty-${d}d`, title: 'Nothing drawn (test demo)', part: 1, topics: [0], explanation: 'No drawables.', dim: d, inputs: [],
        compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}), describe: () => 'Nothing is drawn.',
      });
      window.vectorLab.show(`empty-${d}d`);
    }, dim);
    await idle(page);
    baseline[dim] = await canvasStats(page);
  }
  return baseline;
}

/**
 * The demo just opened (at its default state): its title, no error, the default state, the
 * readouts the demo module computes, a picture on the canvas (screenshot `<id>`), a typeset formula.
 */
export async function checkOpened(page: Page, demo: DemoDefinition<any>, baseline: Baseline): Promise<void> {
  expect(await page.textContent('.vgl-title')).toBe(demo.title);
  expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
  expect(await getState(page)).toEqual(defaults(demo));
  expectReadouts(await getReadouts(page), nodeReadouts(demo, defaults(demo)), `${demo.id} defaults`);
  // More than the background: against a demo that draws nothing (grid and world axes only,
  // ~0.5 % coloured pixels, ~120 colours), thousands more coloured pixels and many more colours.
  const stats = await canvasStats(page, demo.id);
  // (When the baseline was not measured — its test filtered out —, its typical values.)
  const base = baseline[demo.dim] ?? { total: stats.total, inked: 0.04 * stats.total, coloured: 0.006 * stats.total, colours: 130 };
  const what = `${JSON.stringify(stats)} vs nothing drawn ${JSON.stringify(base)}`;
  expect(stats.coloured - base.coloured, what).toBeGreaterThan(0.003 * stats.total);
  expect(stats.inked, what).toBeGreaterThan(base.inked);
  expect(stats.colours - base.colours, what).toBeGreaterThan(60);
  expect(await page.locator('.vgl-formula .katex').count()).toBeGreaterThan(0);
}
