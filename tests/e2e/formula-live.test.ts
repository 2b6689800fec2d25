// The formula panel during a real pointer drag, in every demo with a handle: after each move
// (and one frame), every row shows exactly KaTeX's typeset of the demo's current formula — the
// numbers shown are the current ones, though the panel only rewrote their digits
// (src/shell/panel/tex-patch.ts) — and after the drag (idle) too. KaTeX runs here in Node with the
// panel's options; the page serializes both sides, so escaping cannot differ.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import katex from 'katex';
import type { Browser, Page } from 'playwright-core';
import { demos } from '../../src/demos/registry';
import { formatReadout } from '../../src/shell/panel/format';
import { HEADROOM_PX } from '../../src/shell/panel/on-screen';
import { launch, openLab, type LabPage } from './harness';
import { breakableTex } from '../../src/shell/panel/formula-fit';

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
      // The panel typesets each row with its list commas breakable (formula-fit.ts).
      if (tex) expected.push({ tex, html: katex.renderToString(breakableTex(tex), KATEX_OPTIONS) });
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

/**
 * The panel's sections whose first number (a digit in the formula or the values, a field of the
 * inputs) starts less than {@link HEADROOM_PX} below the section's top: a section peeking in by
 * that much counts as out of sight during a drag (src/shell/panel/on-screen.ts), so none may show a number there.
 */
function headroomProblems(page: Page): Promise<string[]> {
  return page.evaluate((headroom) => {
    const out: string[] = [];
    for (const s of document.querySelectorAll<HTMLElement>('.vgl-panel > .vgl-section')) {
      if (s.hidden) continue;
      const top = s.getBoundingClientRect().top;
      let first = Infinity;
      const walker = document.createTreeWalker(s, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const box = n.parentElement?.closest('button') ? null : n.parentElement?.getBoundingClientRect();
        if (box && box.height > 0 && /\d/.test((n as Text).data)) first = Math.min(first, box.top);
      }
      for (const f of s.querySelectorAll('input, select, textarea')) {
        const box = f.getBoundingClientRect();
        if (box.height > 0) first = Math.min(first, box.top);
      }
      if (first - top < headroom) out.push(`${s.getAttribute('aria-label')}: a number ${Math.round(first - top)} px below its top`);
    }
    return out;
  }, HEADROOM_PX);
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
      expect(await headroomProblems(page), 'no number in the top of a section').toEqual([]);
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

/** Gives `page` a `shownValues()`: the values table as shown (name → text), read in the page at the moment a check needs. */
async function installValuesReader(page: Page): Promise<void> {
  await page.evaluate(() => {
    (window as unknown as { shownValues(): Record<string, string> }).shownValues = () => Object.fromEntries(
      [...document.querySelectorAll<HTMLElement>('.vgl-readouts tr[data-name]')].map((tr) => [tr.dataset.name!, tr.querySelector('td')?.textContent ?? '']),
    );
  });
}
declare function shownValues(): Record<string, string>;

/** The values table as shown (name → text), and as the core's current readouts would show it. */
async function valuesTable(page: Page): Promise<{ shown: Record<string, string>; current: Record<string, string> }> {
  const r = await page.evaluate(() => ({
    shown: shownValues(),
    readouts: window.vectorLab.readouts(),
  }));
  const current = Object.fromEntries(Object.keys(r.shown).map((k) => [k, formatReadout(r.readouts?.[k] as never)]));
  return { shown: r.shown, current };
}

// Issue 12: during a drag, the panel's sections out of sight are not rewritten on every move;
// they show the current numbers the moment they may come into view, and once the drag ends.
describe('panel sections out of sight during a drag (a phone: the panel is below the picture)', () => {
  let phone: LabPage;
  beforeAll(async () => {
    phone = await openLab(browser, '#demo=dot-product', { width: 390, height: 844 });
    await installValuesReader(phone.page);
    await installValuesReader(lab.page);
  });
  afterAll(() => phone?.context.close());

  it('are left as they were while out of sight, and current as soon as they are scrolled to, and after the drag', async () => {
    const { page } = phone;
    const handle = (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.visible)!;
    expect(handle, 'a handle in the picture').toBeTruthy();
    const before = await valuesTable(page);
    expect(before.shown, 'the values before the drag').toEqual(before.current);
    expect(await page.$eval('.vgl-readouts', (t) => t.getBoundingClientRect().top > innerHeight), 'the values table is below the screen').toBe(true);

    await page.mouse.move(handle.x, handle.y);
    await page.mouse.down();
    await page.mouse.move(handle.x + 40, handle.y - 30);
    await nextFrames(page);
    const during = await valuesTable(page);
    expect(during.current, 'the drag changed the values').not.toEqual(before.current);
    expect(during.shown, 'out of sight: not rewritten').toEqual(before.shown);

    // Scrolled into view mid-drag: the scroll event runs before the frame's animation callbacks and paint.
    const inFrame = await page.evaluate(() => new Promise<Record<string, string>>((resolve) => {
      document.querySelector('.vgl-readouts')!.scrollIntoView({ block: 'center' });
      requestAnimationFrame(() => resolve(shownValues()));
    }));
    expect(inFrame, 'in the first frame it is in view').toEqual(during.current);

    // In view now: rewritten on every move, like the formula.
    await page.mouse.move(handle.x + 10, handle.y - 50);
    await nextFrames(page);
    const moved = await valuesTable(page);
    expect(moved.current).not.toEqual(during.current);
    expect(moved.shown, 'in view: current after each move').toEqual(moved.current);

    // Back out of sight; the drag ends there: everything shows the final state.
    await page.evaluate(() => window.scrollTo(0, 0));
    await nextFrames(page);
    await page.mouse.move(handle.x - 20, handle.y - 10);
    await nextFrames(page);
    await page.mouse.up();
    await nextFrames(page);
    const after = await valuesTable(page);
    expect(after.current).not.toEqual(moved.current);
    expect(after.shown, 'after the drag').toEqual(after.current);
    expect(phone.console.problems()).toEqual([]);
  });

  it('are current in the very frame a change of layout above them brings them into view (desktop, the panel scrolls)', async () => {
    const { page } = lab;
    await page.evaluate(() => {
      window.vectorLab.show('cross-product');
      return window.vectorLab.idle();
    });
    const handle = (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.visible)!;
    const geometry = await page.evaluate(() => ({
      values: document.querySelector('.vgl-readouts')!.getBoundingClientRect().top,
      intro: document.querySelector('.vgl-intro')!.getBoundingClientRect().height,
      bottom: document.querySelector('.vgl-panel')!.getBoundingClientRect().bottom,
    }));
    expect(geometry.values, 'the values are below the fold of the panel').toBeGreaterThan(geometry.bottom);
    expect(geometry.values - geometry.intro, 'and come into view without the intro').toBeLessThan(geometry.bottom - 20);
    const before = await valuesTable(page);
    await page.mouse.move(handle.x, handle.y);
    await page.mouse.down();
    await page.mouse.move(handle.x + 40, handle.y - 30);
    await nextFrames(page);
    const during = await valuesTable(page);
    expect(during.current).not.toEqual(before.current);
    expect(during.shown, 'out of sight: not rewritten').toEqual(before.shown);
    // The intro goes: the values move up into view. A ResizeObserver made after the lab's runs
    // after it, before the frame is painted: what it reads is what that frame shows.
    const painted = await page.evaluate(() => new Promise<Record<string, string>>((resolve) => {
      const intro = document.querySelector<HTMLElement>('.vgl-intro')!;
      const ro = new ResizeObserver(([entry]) => {
        // The first call reports the intro's size as it is; hide it in the next frame.
        if (entry.contentRect.height > 0) return void requestAnimationFrame(() => { intro.style.display = 'none'; });
        ro.disconnect();
        resolve(shownValues());
      });
      ro.observe(intro);
    }));
    expect(painted, 'in the frame that shows them').toEqual(during.current);
    await page.mouse.up();
    await page.evaluate(() => document.querySelector<HTMLElement>('.vgl-intro')!.style.removeProperty('display'));
    expect(lab.console.problems()).toEqual([]);
  });
});
