// The panel's sections out of sight during a real pointer drag: left as they were, and current the
// moment they may come into view, and once the drag ends (a phone, whose panel is below the picture,
// and the desktop, whose panel scrolls). (Every demo's formula rows during a drag — always KaTeX's
// typeset of the current numbers — are checked by demo-pages.test.ts, with checks/formula.ts.)
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { formatReadout } from '../../src/shell/panel/format';
import { launch, openLab, type LabPage } from './harness';
import { nextFrames } from './checks/formula';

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

// During a drag, the panel's sections out of sight are not rewritten on every move;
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
