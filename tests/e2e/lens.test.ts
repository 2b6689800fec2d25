// The precision lens in the browser: loaded only when its toggle is first used; its
// numbers equal src/lens's for the same state (computed here in Node); the farther control, the
// ±1e15 limit, the ulp map and its clicks, the verdict drawn in the scene; phone and embed sizes.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, BrowserContext, Page, Response } from 'playwright-core';
import { ulpMapCell, type LensDemoId } from '../../src/lens';
import { fartherState, lensReport, pointInPolygonUlpMap } from '../../src/features/lens/lens-states';
import type { DemoState } from '../../src/demos/types';
import { cellAt } from '../../src/features/lens/ulp-map-view';
import { baseUrl, ConsoleCollector, launch, screenshot } from './harness';

/** A unit sphere `distance` away along d, the ray's line passing `q` from its centre (as tests/lens/ray-sphere.test.ts). */
function farSphere(dir: readonly number[], distance: number, q: number) {
  const unit = (v: readonly number[]) => {
    const l = Math.hypot(...v);
    return v.map((x) => x / l);
  };
  const d = unit(dir);
  const w = unit(Math.abs(d[0]) < 0.9 ? [0, -d[2], d[1]] : [-d[2], 0, d[0]]);
  return { P0: [0, 0, 0], v: d, C: d.map((x, i) => distance * x + q * w[i]), r: 1, method: 'algebraic' };
}

/** Strings only the lens's modules hold (src/lens, src/core/exact, src/features/lens/lens-panel.ts): a chunk with one of them is a lens chunk. */
const LENS_MARKERS = ['textbook formula, float64', 'vgl-lens-rows', 'exactRaySphere'];

let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

/** A page whose every JavaScript response is kept (url, body), opened at `hash`. */
async function openWatched(hash: string, viewport = { width: 1280, height: 800 }, mobile = false) {
  const context: BrowserContext = await browser.newContext({ viewport, deviceScaleFactor: mobile ? 2 : 1, hasTouch: mobile, isMobile: mobile });
  const page = await context.newPage();
  const problems = new ConsoleCollector(page);
  const scripts: { url: string; body: Promise<string> }[] = [];
  page.on('response', (r: Response) => {
    if (/\.js(\?|$)/.test(r.url())) scripts.push({ url: r.url(), body: r.text().catch(() => '') });
  });
  await page.goto(baseUrl() + hash);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await idle(page);
  return { context, page, problems, scripts };
}

async function idle(page: Page): Promise<void> {
  await page.evaluate(() => window.vectorLab.idle());
}

/** The scripts so far that hold a lens marker. */
/** The scripts of the lens itself (not lens-input: the toggle's declaration, part of the demos). */
async function lensScripts(scripts: { url: string; body: Promise<string> }[]): Promise<string[]> {
  const out: string[] = [];
  for (const s of scripts) {
    const body = await s.body;
    if (LENS_MARKERS.some((m) => body.includes(m)) || /lens(?!-input)|ulp-map|exact/i.test(s.url.split('/').pop() ?? '')) out.push(s.url);
  }
  return out;
}

/** Whether the lens's heading and the start of its content are inside the panel's visible part (and the window). */
function lensInView(page: Page): Promise<boolean> {
  return page.evaluate(() => {
    const lens = document.querySelector('.vgl-lens')!.getBoundingClientRect();
    const panel = document.querySelector('.vgl-panel')!.getBoundingClientRect();
    const top = Math.max(panel.top, 0);
    const bottom = Math.min(panel.bottom, innerHeight);
    return lens.top >= top - 1 && lens.top + 60 <= bottom;
  });
}

const lensReadouts = (r: Record<string, unknown> | null) => Object.fromEntries(Object.entries(r ?? {}).filter(([k]) => /^(ulps|bits lost) /.test(k)));

describe('the precision lens on the lab page (1280×800)', () => {
  let page: Page;
  let context: BrowserContext;
  let problems: ConsoleCollector;
  let scripts: { url: string; body: Promise<string> }[];
  const state = () => page.evaluate(() => window.vectorLab.getState()) as Promise<DemoState>;

  beforeAll(async () => {
    ({ page, context, problems, scripts } = await openWatched('#demo=ray-sphere'));
  });
  afterAll(async () => {
    await context?.close();
  });

  it('loads nothing of the lens until its toggle is used, then loads it', async () => {
    // Use the demo first: a field, a setState, another demo and back.
    await page.evaluate(() => window.vectorLab.setState({ r: 4 }));
    await page.evaluate(() => window.vectorLab.show('point-in-polygon'));
    await page.evaluate(() => window.vectorLab.show('ray-sphere'));
    await idle(page);
    expect(scripts.length).toBeGreaterThan(1);
    expect(await lensScripts(scripts)).toEqual([]);
    expect(await page.locator('.vgl-lens').count()).toBe(0);
    const before = await page.evaluate(() => window.vectorLab.readouts());
    expect(Object.keys(lensReadouts(before))).toEqual([]);

    // A real click on the declared toggle (an ordinary input: a checkbox in the inputs panel).
    await page.locator('.lil-gui [data-input="lens"] input[type="checkbox"]').click();
    await page.waitForSelector('.vgl-lens');
    await idle(page);
    expect((await state()).lens).toBe(true);
    // The lens is far above the toggle in the panel: it is brought into view, where the reader looks.
    expect(await lensInView(page)).toBe(true);
    expect((await lensScripts(scripts)).length).toBeGreaterThan(0);
    // Its readouts are there, as src/lens computes them for the same state.
    const s = await state();
    expect(lensReadouts(await page.evaluate(() => window.vectorLab.readouts()))).toEqual(lensReport('ray-sphere', s).readouts);
    // The toggle undoes like any input: the lens goes, and comes back on redo.
    expect(await page.evaluate(() => window.vectorLab.undo())).toBe(true);
    await idle(page);
    expect(await page.locator('.vgl-lens').isHidden()).toBe(true);
    expect(Object.keys(lensReadouts(await page.evaluate(() => window.vectorLab.readouts())))).toEqual([]);
    expect(await page.evaluate(() => window.vectorLab.redo())).toBe(true);
    await idle(page);
    expect(await page.locator('.vgl-lens').isVisible()).toBe(true);
    // Loaded already, ticked again from the bottom of the panel: in view again.
    await page.locator('.lil-gui [data-input="lens"] input[type="checkbox"]').click();
    await idle(page);
    expect((await state()).lens).toBe(false);
    await page.locator('.lil-gui [data-input="lens"] input[type="checkbox"]').click();
    await idle(page);
    expect((await state()).lens).toBe(true);
    expect(await lensInView(page)).toBe(true);
  });

  it('a unit sphere 1e7 away: stable ≤ 4 ulps, textbook ≥ 10^4 ulps, in words and in readouts, equal to lensReport', async () => {
    const far = farSphere([1, 2, 3], 1e7, 0.4);
    const res = await page.evaluate((f) => window.vectorLab.setState(f), far);
    expect(res.rejected).toEqual([]);
    await idle(page);
    const s = await state();
    const expected = lensReport('ray-sphere', s);
    const readouts = await page.evaluate(() => window.vectorLab.readouts());
    expect(lensReadouts(readouts)).toEqual(expected.readouts);
    expect(readouts!['ulps stable']).toBeLessThanOrEqual(4);
    expect(readouts!['ulps textbook']).toBeGreaterThanOrEqual(1e4);
    // In words, in the panel's rows (and in its values table).
    const row = (m: string) => page.locator(`.vgl-lens-row[data-method="${m}"]`);
    const tb = expected.methods[0], st = expected.methods[2];
    expect(await row('textbook').getAttribute('data-ulps')).toBe(String(tb.ulps));
    expect(await row('textbook').locator('.vgl-lens-error').textContent()).toMatch(new RegExp(`^${tb.ulps} ulps · \\d+(\\.\\d)? of 53 bits lost$`));
    expect(await row('stable').locator('.vgl-lens-error').textContent()).toMatch(st.ulps === 0 ? /^0 ulps: correctly rounded$/ : new RegExp(`^${st.ulps} ulps? · `));
    expect(await row('textbook').locator('.vgl-lens-value').textContent()).toBe(String(tb.value));
    expect(await row('exact').locator('.vgl-lens-value').textContent()).toBe(expected.exact.decimal);
    expect(await page.locator('.vgl-readouts tr[data-name="ulps textbook"] td').textContent()).not.toBe('— (not defined)');
  });

  it('the farther control moves the object as fartherState says, the plot redraws, undo steps back', async () => {
    const base = { P0: [-4.3, 3.1, 0.7], v: [2.2, -0.3, 0.1], C: [1.1, 0.2, -0.3], r: 5.2 };
    await page.evaluate((b) => window.vectorLab.setState(b), base);
    await idle(page);
    const s0 = await state();
    const plot = page.locator('.vgl-lens-plot-canvas');
    await plot.scrollIntoViewIfNeeded();
    const picture0 = await plot.evaluate((c: HTMLCanvasElement) => c.toDataURL());
    const range = page.locator('.vgl-lens-range');
    await range.focus();
    await page.keyboard.press('ArrowRight');
    await idle(page);
    expect(await state()).toEqual(fartherState('ray-sphere', s0, 1));
    await page.keyboard.press('End');
    await idle(page);
    const s9 = await state();
    expect(s9).toEqual(fartherState('ray-sphere', s0, 9));
    expect(await plot.getAttribute('data-k')).toBe('9');
    expect(await plot.evaluate((c: HTMLCanvasElement) => c.toDataURL())).not.toBe(picture0);
    expect(await page.locator('.vgl-lens-range-out').textContent()).toBe('k = 9: ×10⁹');
    // The readouts follow the moved state (the textbook formula falls apart, the stable one holds).
    expect(lensReadouts(await page.evaluate(() => window.vectorLab.readouts()))).toEqual(lensReport('ray-sphere', s9).readouts);
    // k is about the base: from k = 9 to k = 3 is fartherState(base, 3), not a move of the moved state.
    await range.fill('3');
    await idle(page);
    expect(await state()).toEqual(fartherState('ray-sphere', s0, 3));
    // Undo goes back to k = 9, with the control showing it; the address bar holds the moved centre.
    await page.evaluate(() => window.vectorLab.undo());
    await idle(page);
    expect(await state()).toEqual(s9);
    expect(await range.inputValue()).toBe('9');
    await page.waitForFunction((x) => decodeURIComponent(location.hash).includes(String(x)), (s9.C as number[])[0]);
    await screenshot(page, 'lens-farther-1280');
  });

  it('values up to ±1e15 are accepted with the lens on, refused with it off; the lens stays on while the scene is far', async () => {
    const on = await page.evaluate(() => window.vectorLab.setState({ C: [1e15, -1e15, 3], P0: [0, 0, 1e12] }));
    expect(on.rejected).toEqual([]);
    expect((await state()).C).toEqual([1e15, -1e15, 3]);
    const beyond = await page.evaluate(() => window.vectorLab.setState({ C: [2e15, 0, 0] }));
    expect(beyond.rejected).toEqual([{ name: 'C', reason: 'too large (beyond ±1000000000000000)' }]);
    // Typed into a field with the lens on: accepted.
    const cx = page.locator('.vgl-gui-tuple[data-input="C"] input').first();
    await cx.fill('123456789012');
    await cx.press('Enter');
    await idle(page);
    expect(((await state()).C as number[])[0]).toBe(123456789012);
    // Turning the lens off while a value is beyond ±1e6 is refused (its link would not open again).
    const off = await page.evaluate(() => window.vectorLab.setState({ lens: false }));
    expect(off.rejected[0]).toMatchObject({ name: 'lens' });
    expect(off.rejected[0].reason).toMatch(/^stays on while P0, C are beyond ±1000000/);
    expect((await state()).lens).toBe(true);
    // Back near, the lens goes off; then the old limit holds for setState, links and typing.
    await page.evaluate(() => window.vectorLab.setState({ C: [1, 0, 0], P0: [-4, 3, 0], lens: false }));
    await idle(page);
    expect((await state()).lens).toBe(false);
    const refused = await page.evaluate(() => window.vectorLab.setState({ C: [1e7, 0, 0] }));
    expect(refused.rejected).toEqual([{ name: 'C', reason: 'too large (beyond ±1000000)' }]);
    await cx.fill('12345678');
    await cx.press('Enter');
    await idle(page);
    expect(((await state()).C as number[])[0]).toBe(1);
    expect(await page.evaluate(() => window.vectorLab.notice())).toMatch(/Refused .*C \(too large \(beyond ±1000000\)\)/);
    // A link with lens: true may carry far values.
    const ok = await page.evaluate(() => window.vectorLab.show('ray-sphere', { lens: true, C: [1e9, 0, 0] }));
    expect(ok).toBe(true);
    await idle(page);
    expect((await state()).C).toEqual([1e9, 0, 0]);
  });

  it('a wrong verdict is said in words and drawn in the scene (a grazing ray 1e7 away: false misses)', async () => {
    const graze = farSphere([1, 2, 3], 1e7, 0.9999);
    await page.evaluate((g) => window.vectorLab.setState({ ...g, lens: true }), graze);
    await idle(page);
    const expected = lensReport('ray-sphere', await state());
    expect(expected.methods[0].verdict?.kind).toBe('false-miss');
    expect(await page.locator('.vgl-lens-row[data-method="textbook"]').getAttribute('data-verdict')).toBe('false-miss');
    expect(await page.locator('.vgl-lens-row[data-method="textbook"] .vgl-lens-verdict').textContent()).toMatch(/^✗ false miss: The textbook formula \(float64\) reports no hit/);
    const marks = (await page.evaluate(() => window.vectorLab.debug.drawables())).filter((d) => String(d.key).startsWith('lens:'));
    expect(marks).toHaveLength(1);
    expect(marks[0]).toMatchObject({ kind: 'point', color: 'bad', label: 'textbook, float32: false miss ✗', at: expected.exact.point });
    await page.evaluate(() => window.vectorLab.fitView());
    await idle(page);
    const label = (await page.evaluate(() => window.vectorLab.debug.labelRects())).find((l) => l.text.includes('false miss'));
    expect(label).toBeDefined();
    expect(label!.hidden).toBe(false);
    expect(label!.missingGlyphs).toBe(0);
    await page.locator('.vgl-lens-row[data-method="textbook"]').scrollIntoViewIfNeeded();
    await screenshot(page, 'lens-false-miss-1280');
    expect(problems.problems()).toEqual([]);
  });
});

describe('the ulp map on a phone (390×844, touch), opened by a link with lens: true', () => {
  let page: Page;
  let context: BrowserContext;
  let problems: ConsoleCollector;
  const state = () => page.evaluate(() => window.vectorLab.getState()) as Promise<DemoState>;

  beforeAll(async () => {
    ({ page, context, problems } = await openWatched(`#demo=point-in-polygon&state=${encodeURIComponent(JSON.stringify({ lens: true }))}`, { width: 390, height: 844 }, true));
    await page.waitForSelector('.vgl-lens-map-canvas:not([hidden])');
    await idle(page);
  });
  afterAll(async () => {
    await context?.close();
  });

  it('shows the map of the demo\'s state with its wrong cells marked and counted', async () => {
    const s = await state();
    const map = pointInPolygonUlpMap(s)!;
    expect(map.wrong).toBeGreaterThan(0);
    const out = page.locator('.vgl-lens-map-wrong');
    expect(await out.getAttribute('data-wrong')).toBe(String(map.wrong));
    expect(await out.textContent()).toMatch(new RegExp(`^Wrong sign in ${map.wrong} of 65,536 cells \\(0\\.\\d+ %\\), marked ×\\.$`));
    // A wrong cell has its white × (the canvas pixel at the cell's corner), a right one its light colour.
    const wrongCell = map.differs.indexOf(1), rightCell = map.differs.indexOf(0);
    const [crossPx, rightPx] = await page.locator('.vgl-lens-map-canvas').evaluate((cv: HTMLCanvasElement, cells) => {
      const all = cv.getContext('2d')!.getImageData(0, 0, cv.width, cv.height).data; // one read-back
      return cells.map((c) => {
        const o = (((255 - Math.floor(c / 256)) * 4) * cv.width + (c % 256) * 4) * 4;
        return [all[o], all[o + 1], all[o + 2]];
      });
    }, [wrongCell, rightCell]);
    expect(crossPx).toEqual([255, 255, 255]);
    expect(rightPx.every((v) => v > 150)).toBe(true);
  });

  it('a tap on a cell moves p to that cell\'s coordinates exactly', async () => {
    const map = pointInPolygonUlpMap(await state())!;
    const canvas = page.locator('.vgl-lens-map-canvas');
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    const x = box.x + box.width * 0.3, y = box.y + box.height * 0.6;
    await page.touchscreen.tap(x, y);
    await idle(page);
    const cell = cellAt(x - box.x, y - box.y, box.width, box.height, 256)!;
    expect((await state()).p).toEqual(ulpMapCell(map, cell.i, cell.j));
    // The same map stays (p is one of its cells), and the lens reports the new p.
    expect(await page.locator('.vgl-lens-map-wrong').getAttribute('data-wrong')).toBe(String(map.wrong));
    expect(lensReadouts(await page.evaluate(() => window.vectorLab.readouts()))).toEqual(lensReport('point-in-polygon', await state()).readouts);
    await screenshot(page, 'lens-map-390');
  });

  it('the orientation test has its own map', async () => {
    await page.locator('.vgl-lens-map-tests input[value="orientation"]').check();
    await idle(page);
    const map = pointInPolygonUlpMap(await state(), { test: 'orientation' })!;
    expect(await page.locator('.vgl-lens-map-wrong').getAttribute('data-wrong')).toBe(String(map.wrong));
  });

  it('stays inside the panel at phone width: nothing wider than the panel', async () => {
    const widths = await page.evaluate(() => {
      const panel = document.querySelector('.vgl-panel')!.getBoundingClientRect();
      const parts = ['.vgl-lens', '.vgl-lens-plot-canvas', '.vgl-lens-map-canvas', '.vgl-lens-rows'].map((s) => document.querySelector(s)!.getBoundingClientRect());
      const lens = document.querySelector<HTMLElement>('.vgl-lens')!;
      return { panel: [panel.left, panel.right], parts: parts.map((r) => [r.left, r.right]), overflow: lens.scrollWidth - lens.clientWidth };
    });
    for (const [l, r] of widths.parts) {
      expect(l).toBeGreaterThanOrEqual(widths.panel[0]);
      expect(r).toBeLessThanOrEqual(widths.panel[1]);
    }
    expect(widths.overflow).toBeLessThanOrEqual(0);
    await page.evaluate(() => document.querySelector('.vgl-lens')!.scrollIntoView());
    await screenshot(page, 'lens-rows-390');
    await page.locator('.vgl-lens-plot').scrollIntoViewIfNeeded();
    await screenshot(page, 'lens-plot-390');
    expect(problems.problems()).toEqual([]);
  });
});

describe('the lens in a 640×400 embed', () => {
  it('fits its panel; its readouts are there', async () => {
    const { context, page, problems } = await openWatched(`embed.html#demo=line-line&state=${encodeURIComponent(JSON.stringify({ lens: true }))}`, { width: 640, height: 400 });
    await page.waitForSelector('.vgl-lens');
    await idle(page);
    const s = await page.evaluate(() => window.vectorLab.getState()) as DemoState;
    expect(lensReadouts(await page.evaluate(() => window.vectorLab.readouts()))).toEqual(lensReport('line-line' as LensDemoId, s).readouts);
    const fit = await page.evaluate(() => {
      const panel = document.querySelector('.vgl-panel')!.getBoundingClientRect();
      return [...document.querySelectorAll('.vgl-lens, .vgl-lens-plot-canvas, .vgl-lens-rows')].every((e) => {
        const r = e.getBoundingClientRect();
        return r.left >= panel.left - 0.5 && r.right <= panel.right + 0.5;
      });
    });
    expect(fit).toBe(true);
    await page.locator('.vgl-lens').scrollIntoViewIfNeeded();
    await screenshot(page, 'lens-embed-640');
    expect(problems.problems()).toEqual([]);
    await context.close();
  });
});
