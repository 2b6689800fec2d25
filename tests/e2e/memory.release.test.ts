// A release check (npm run test:release: slow, run before a release and in CI, not in npm test):
// switching through every demo 40 times leaves the GPU objects (renderer.info.memory) at their
// first-cycle counts and the JS heap (after a forced GC, through the DevTools protocol) within
// 20 % of it. Deterministic: counts and bounds, no timings.
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { launch, openLab, type LabPage } from './harness';

/**
 * 40 cycles of 24 demos: a leak of about 2.5 KB per switch grows the ~11 MB heap past the bound
 * below (the bench, `npm run bench -- browser`, reports 100 switches). 100 cycles here took a
 * minute more of `npm test` for a bound twice as fine.
 */
const CYCLES = 40;
/** Bound on the JS heap growth from the first cycle to the last, after a forced GC. */
const HEAP_GROWTH = 0.2;

let browser: Browser;
let lab: LabPage;
let page: Page;
let cdp: CDPSession;

beforeAll(async () => {
  browser = await launch();
  lab = await openLab(browser, '', { width: 800, height: 600 });
  page = lab.page;
  cdp = await page.context().newCDPSession(page);
});

beforeEach(() => lab?.console.clear());

afterAll(async () => {
  await cdp?.detach().catch(() => undefined);
  await lab?.context.close();
  await browser?.close();
});

/** JS heap in use after a full garbage collection (bytes). */
async function heapAfterGc(): Promise<number> {
  for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  return usedSize;
}

/**
 * Shows every demo once, in order, and then the first demo again; returns its GPU memory.
 * `rendered`: a frame (and the formula) is drawn for each demo, so every geometry and texture
 * reaches the GPU and renderer.info counts it. Otherwise the switches run back to back (the
 * scene objects are still built, synced and disposed; no frame in between).
 */
async function cycle(ids: readonly string[], rendered: boolean, times = 1): Promise<{ geometries: number; textures: number }> {
  return page.evaluate(async ([list, draw, n]) => {
    const api = window.vectorLab;
    for (let c = 0; c < (n as number); c++) {
      for (const id of list as string[]) {
        if (!api.show(id)) throw new Error(`show(${id}) failed`);
        if (draw) await api.idle();
      }
      if (!draw) await new Promise((r) => setTimeout(r, 0));
    }
    api.show((list as string[])[0]);
    await api.idle();
    return api.debug.memory()!;
  }, [ids, rendered, times] as const);
}

describe('memory across demo switches', () => {
  it(`switching through every demo ${CYCLES} times leaves GPU objects flat and the JS heap bounded`, async () => {
    const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
    expect(ids.length).toBeGreaterThanOrEqual(23);
    // Cycle 1, every demo drawn: the reference.
    const first = await cycle(ids, true);
    const heapFirst = await heapAfterGc();
    expect(first.geometries).toBeGreaterThan(0);
    expect(first.textures).toBeGreaterThan(0);

    // Cycles 2 … CYCLES − 1 back to back (drawing thousands of frames in software GL takes
    // minutes), then the last cycle drawn again: whatever a drawn switch leaks shows up twice
    // as often as in the reference, whatever any switch leaks shows up ~CYCLES times.
    await cycle(ids, false, CYCLES - 2);
    const later = await cycle(ids, true);
    let heapLast = await heapAfterGc();
    // Work still in flight when the cycle ends (an idle-time typeset check, a deferred save) holds
    // memory for a moment: one run of seven here measured twice the usual growth. A leak stays, so
    // a second measure a second later decides.
    if ((heapLast - heapFirst) / heapFirst >= HEAP_GROWTH) {
      await page.evaluate(() => window.vectorLab.idle());
      await page.waitForTimeout(1000);
      heapLast = Math.min(heapLast, await heapAfterGc());
    }
    expect(later).toEqual(first);
    const growth = (heapLast - heapFirst) / heapFirst;
    console.log(`memory: ${CYCLES} cycles × ${ids.length} demos; GPU ${JSON.stringify(first)} → ${JSON.stringify(later)}; `
      + `JS heap after GC ${(heapFirst / 1048576).toFixed(2)} MB → ${(heapLast / 1048576).toFixed(2)} MB (${(growth * 100).toFixed(1)} %)`);
    expect(growth).toBeLessThan(HEAP_GROWTH);

    // The home page frees the demo's objects too.
    const shown = await page.evaluate(async () => {
      window.vectorLab.home();
      await window.vectorLab.idle();
      return window.vectorLab.debug.objectCount();
    });
    expect(shown).toBe(0);
    expect(lab.console.problems()).toEqual([]);
  }, 600_000);
});

