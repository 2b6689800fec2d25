// The formula panel during a real pointer drag, in every demo with a handle: after each move
// (and one frame), every row shows exactly KaTeX's typeset of the demo's current formula — the
// numbers shown are the current ones, though the panel only rewrote their digits
// (src/ui/tex-patch.ts) — and after the drag (idle) too. KaTeX runs here in Node with the
// panel's options; the page serializes both sides, so escaping cannot differ.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import katex from 'katex';
import type { Browser, Page } from 'playwright-core';
import { demos } from '../../src/demos/registry';
import { launch, openLab, type LabPage } from './harness';

const MOVES = 4;
const KATEX_OPTIONS = { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' } as const;
const ROW_KEYS = ['symbolic', 'substituted', 'result'] as const;

let browser: Browser;
let lab: LabPage;

beforeAll(async () => {
  browser = await launch();
  lab = await openLab(browser, '#demo=dot-product');
});

afterAll(async () => {
  await lab?.context.close();
  await browser?.close();
});

/**
 * Rows that differ from KaTeX's typeset of the current formula view (empty when all agree):
 * the panel's visible rows, in order, against the view's non-empty rows.
 */
async function mismatches(page: Page): Promise<string[]> {
  const view = await page.evaluate(() => window.vectorLab.formula());
  const expected: { tex: string; html: string }[] = [];
  for (const line of view?.lines ?? []) {
    for (const key of ROW_KEYS) {
      const tex = line[key];
      if (tex) expected.push({ tex, html: katex.renderToString(tex, KATEX_OPTIONS) });
    }
  }
  return page.evaluate((want) => {
    const cells = [...document.querySelectorAll<HTMLElement>('.vgl-formula .vgl-formula-row:not([hidden]) .vgl-formula-tex')];
    const out: string[] = [];
    if (cells.length !== want.length) out.push(`${cells.length} rows shown, ${want.length} in the view`);
    want.forEach((w, i) => {
      // The panel's one change to KaTeX's output: \text's no-break spaces become spaces outside tables.
      const t = document.createElement('template');
      t.innerHTML = w.html;
      for (const span of t.content.querySelectorAll('.katex-html .mord.text')) {
        if (span.closest('.mtable')) continue;
        const walker = document.createTreeWalker(span, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) n.nodeValue = (n.nodeValue ?? '').replace(/\u00a0/g, ' ');
      }
      const shown = cells[i]?.innerHTML;
      if (shown !== t.innerHTML) out.push(`row ${i} (${w.tex}) shows ${cells[i]?.textContent?.slice(0, 120)}`);
    });
    return out;
  }, expected);
}

const nextFrames = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

describe('formula panel during a drag: always KaTeX\'s typeset of the current numbers', () => {
  for (const demo of demos) {
    it(demo.id, async () => {
      const { page } = lab;
      await page.evaluate((id) => {
        window.vectorLab.show(id);
        return window.vectorLab.idle();
      }, demo.id);
      const handle = (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.visible);
      if (!handle) return;
      expect(await mismatches(page), 'before the drag').toEqual([]);
      const before = JSON.stringify(await page.evaluate(() => window.vectorLab.getState()));
      await page.mouse.move(handle.x, handle.y);
      await page.mouse.down();
      const seen = new Set<string>();
      for (let i = 1; i <= MOVES; i++) {
        // A wide arc, so that signs and digit counts change on the way.
        const a = (i / MOVES) * Math.PI * 1.5;
        await page.mouse.move(handle.x + 70 * Math.sin(a), handle.y - 50 * (1 - Math.cos(a)));
        await nextFrames(page);
        seen.add(JSON.stringify(await page.evaluate(() => window.vectorLab.formula())));
        expect(await mismatches(page), `after move ${i}`).toEqual([]);
      }
      await page.mouse.up();
      await page.evaluate(() => window.vectorLab.idle());
      expect(await mismatches(page), 'after the drag').toEqual([]);
      expect(JSON.stringify(await page.evaluate(() => window.vectorLab.getState())), 'the drag moved the handle').not.toBe(before);
      expect(seen.size, 'the formula changed during the drag').toBeGreaterThan(1);
    });
  }
  it('no console errors', () => {
    expect(lab.console.problems()).toEqual([]);
  });
});
