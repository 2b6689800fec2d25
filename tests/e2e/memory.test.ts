// Resources over time, in Chromium: the scene renders on demand only (no frames while nothing
// changes), and the home page works before and after the lazy lab chunk arrives. Deterministic:
// counts, no timings. (The 40-cycle memory check is tests/e2e/memory.release.test.ts.)
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { baseUrl, launch, openLab, reload, type LabPage } from './harness';

let browser: Browser;
let lab: LabPage;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  lab = await openLab(browser, '', { width: 800, height: 600 });
  page = lab.page;
});

beforeEach(() => lab?.console.clear());

afterAll(async () => {
  await lab?.context.close();
  await browser?.close();
});

describe('render on demand', () => {
  it('draws no frame while nothing changes, one after a change', async () => {
    const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
    for (const id of [ids[0], ids[ids.length - 1]]) {
      await page.evaluate((i) => {
        window.vectorLab.show(i);
        return window.vectorLab.idle();
      }, id);
      // Let the formula typeset, fonts load and anything pending settle, then watch the counter.
      await page.evaluate(() => document.fonts.ready.then(() => undefined));
      await page.waitForTimeout(500);
      const before = await page.evaluate(() => window.vectorLab.debug.renderCount());
      await page.waitForTimeout(1000);
      const after = await page.evaluate(() => window.vectorLab.debug.renderCount());
      expect(after, `${id}: frames drawn while idle`).toBe(before);

      // One state change → exactly one frame (several changes in one task still one frame).
      const counted = await page.evaluate(async () => {
        const api = window.vectorLab;
        const s = api.getState()!;
        const key = Object.keys(s).find((k) => Array.isArray(s[k]) || typeof s[k] === 'number');
        if (!key) return null;
        const v = s[key];
        const r0 = api.debug.renderCount();
        for (let i = 1; i <= 3; i++) {
          api.setState({ [key]: Array.isArray(v) ? v.map((x, j) => (j === 0 ? x + 0.01 * i : x)) : (v as number) + 0.01 * i });
        }
        await api.idle();
        return api.debug.renderCount() - r0;
      });
      if (counted !== null) expect(counted, `${id}: frames after three changes in one task`).toBe(1);
      await page.waitForTimeout(500);
      const settled = await page.evaluate(() => window.vectorLab.debug.renderCount());
      await page.waitForTimeout(500);
      expect(await page.evaluate(() => window.vectorLab.debug.renderCount()), `${id}: frames after the change settled`).toBe(settled);
    }
    expect(lab.console.problems()).toEqual([]);
  });
});

describe('lazy lab chunk', () => {
  it('the home page shows the picker, then the lab takes over; a deep link opens its demo', async () => {
    await reload(page, '');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBeNull();
    expect(await page.locator('.vgl-card').count()).toBeGreaterThanOrEqual(23);
    // Exactly one header and one picker (the lab replaced the entry's, it did not add a second).
    expect(await page.locator('.vgl-header').count()).toBe(1);
    expect(await page.locator('.vgl-home').count()).toBe(1);

    await reload(page, '#demo=cross-product');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe('cross-product');
    expect(await page.evaluate(() => window.vectorLab.debug.objectCount())).toBeGreaterThan(0);
    expect(await page.evaluate(() => window.vectorLab.handles().length)).toBeGreaterThan(0);
    expect(lab.console.problems()).toEqual([]);
  });

  it('a card clicked before the lab chunk has arrived still opens its demo', async () => {
    // The picker needs the home page's entry and the demo list (lazy chunks of their own); the
    // lab chunk and the API are held back until the card has been clicked.
    const lazyLab = /\/assets\/(lab|api)-[^/]*\.js$/;
    const context = page.context();
    let release: () => void = () => undefined;
    const gate = new Promise<void>((r) => (release = r));
    let held = 0;
    const hold = async (route: import('playwright-core').Route) => {
      if (lazyLab.test(new URL(route.request().url()).pathname)) {
        held++;
        await gate;
      }
      await route.continue();
    };
    await context.route(/\.js$/, hold);
    try {
      await page.goto('about:blank');
      await page.goto(baseUrl());
      await page.locator('.vgl-card').first().waitFor();
      expect(await page.evaluate(() => typeof window.vectorLab)).toBe('undefined');
      expect(held).toBeGreaterThan(0);
      const card = page.locator('.vgl-card').nth(2);
      const id = await card.getAttribute('data-demo');
      await card.click();
      expect(page.url()).toContain(`#demo=${id}`);
      release();
      await page.waitForFunction(() => typeof window.vectorLab === 'object');
      await page.evaluate(() => window.vectorLab.idle());
      expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
    } finally {
      release();
      await context.unroute(/\.js$/, hold);
    }
    expect(lab.console.problems()).toEqual([]);
  });
});
