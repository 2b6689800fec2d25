// The lab without a mouse, in Chromium, with page.keyboard only: a demo picked from
// the home page, Tab to a handle, nudges to the notes' worked example (points-vectors: Q from
// (4, 3) to the preset's (3, 2), two Shift-nudges of 1), the result read from the live region and
// compared with the core, the scene's description equal to the demo's describe() computed here
// in Node, undo / redo, Preset / Reset and Share reached by Tab, the camera orbited, panned and
// zoomed by keys, a visible focus ring. Then a 390×844 touch phone: the camera buttons.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { length, sub } from '../../src/core/vectors';
import { loadDemoCodes } from '../../src/demos/load';
import { demos, findDemo } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { defaults, presetOf } from '../demos/arbitraries';
import { launch, openLab, reload, screenshot, type LabPage } from './harness';

let browser: Browser;
let lab: LabPage;
let page: Page;
// The full result in Node too (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));
// One browser for the file; closing it closes the lab's context and the phone's.
beforeAll(async () => void ({ page } = lab = await openLab(browser = await launch())));
afterAll(() => browser?.close());

/** The demo's own sentence for `state`, computed in Node. */
function sentence(id: string, state: DemoState): string {
  const demo = findDemo(id) as DemoDefinition<unknown>;
  return demo.describe(state, demo.compute(state));
}

/** What the focused element is: a short description for failure messages and checks. */
function focused(): Promise<string> {
  return page.evaluate(() => {
    const a = document.activeElement as HTMLElement | null;
    if (!a || a === document.body) return 'body';
    const data = a.dataset;
    return [a.tagName.toLowerCase(), data.demo && `demo=${data.demo}`, data.handle && `handle=${data.handle}`,
      data.action && `action=${data.action}`, data.mode && `mode=${data.mode}`, a.classList.contains('vgl-canvas') && 'canvas']
      .filter(Boolean).join(' ');
  });
}

/** Presses Tab (Shift+Tab with `back`) until the focused element matches `selector`; returns the stops on the way. */
async function tabTo(selector: string, max = 120, back = false): Promise<string[]> {
  const stops: string[] = [];
  for (let i = 0; i < max; i++) {
    await page.keyboard.press(back ? 'Shift+Tab' : 'Tab');
    stops.push(await focused());
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return stops;
  }
  throw new Error(`Tab never reached ${selector}; stops: ${stops.join(' | ')}`);
}

async function announcement(): Promise<string> {
  return page.evaluate(() => window.vectorLab.debug.announcement());
}

/** Waits until the live region says `text` (the description is read once the state settles, ~1 s). */
async function waitForAnnouncement(text: string): Promise<void> {
  await page.waitForFunction((t) => window.vectorLab.debug.announcement() === t, text, { timeout: 10_000 });
}

/** The focused element's outline (computed style). */
function outline(): Promise<{ style: string; width: number; color: string }> {
  return page.evaluate(() => {
    const s = getComputedStyle(document.activeElement!);
    return { style: s.outlineStyle, width: parseFloat(s.outlineWidth), color: s.outlineColor };
  });
}

function distance(c: { position: number[]; target: number[] }): number {
  return Math.hypot(...c.position.map((p, i) => p - c.target[i]));
}

describe('the lab by keyboard alone', () => {
  const id = 'points-vectors';
  const demo = findDemo(id) as DemoDefinition<unknown>;
  const preset = presetOf(demo);

  it('opens a demo from the home page, nudges a handle to the worked example, and hears the result', async () => {
    expect(await page.evaluate(() => window.vectorLab.demo)).toBeNull();
    await tabTo(`a.vgl-card[data-demo="${id}"]`);
    await page.keyboard.press('Enter');
    await page.waitForFunction((d) => window.vectorLab.demo === d, id);
    await page.evaluate(() => window.vectorLab.idle());
    // The keyboard goes on from the scene: the view has the focus, named after the demo.
    expect(await focused()).toContain('canvas');
    const canvas = await page.evaluate(() => {
      const c = document.querySelector('.vgl-canvas')!;
      return { label: c.getAttribute('aria-label'), describedBy: c.getAttribute('aria-describedby') };
    });
    expect(canvas.label).toContain(demo.title);
    const descText = () => page.evaluate((i) => document.getElementById(i!)?.textContent, canvas.describedBy);
    const start = sentence(id, defaults(demo));
    expect(await descText()).toBe(start);
    expect(await page.evaluate(() => window.vectorLab.sceneDescription())).toBe(start);

    // The focus ring of the view and of the first tool are clearly visible.
    expect(await outline()).toMatchObject({ style: 'solid' });
    expect((await outline()).width).toBeGreaterThanOrEqual(2);
    const stops = await tabTo('.vgl-handle-key[data-handle="Q"]');
    // A sensible order: the tools, then the handles in the demo's order.
    expect(stops.indexOf('button action=fit')).toBeGreaterThanOrEqual(0);
    expect(stops.indexOf('button action=fit')).toBeLessThan(stops.indexOf('button handle=v'));
    expect(stops.slice(-3)).toEqual(['button handle=v', 'button handle=P', 'button handle=Q']);
    const ring = await outline();
    expect(ring.style).toBe('solid');
    expect(ring.width).toBeGreaterThanOrEqual(2);

    // The worked example: Q from (4, 3) to (3, 2) — two nudges of 10 steps of 0.1.
    expect(preset.Q).toEqual([3, 2]);
    await page.keyboard.press('Shift+ArrowLeft');
    await page.keyboard.press('Shift+ArrowDown');
    expect(await page.evaluate(() => window.vectorLab.getState()!.Q)).toEqual(preset.Q);
    expect(await announcement()).toBe('Q (end point) = (3, 2)');
    // Once the nudges settle, the live region reads the scene's sentence: the demo's describe()
    // for the preset state, with the core's Q − P.
    const expected = sentence(id, preset);
    await waitForAnnouncement(expected);
    const d = sub(preset.Q as number[], preset.P as number[]);
    expect(d).toEqual([2, 3]);
    expect(await announcement()).toContain(`Q − P = ⟨${d.join(', ')}⟩, the same vector as v`);
    expect(await page.evaluate(() => window.vectorLab.readouts())).toMatchObject({ 'Q − P': d, '|Q − P|': length(d) });
    expect(await page.evaluate(() => window.vectorLab.sceneDescription())).toBe(expected);
    expect(await descText()).toBe(expected);
    expect(expected).not.toBe(start);
    await screenshot(page, 'keyboard-worked-example');
  });

  it('undoes and redoes by keys, and reads the description again', async () => {
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.Q)).toEqual([3, 3]);
    expect(await announcement()).toBe('Undone');
    await waitForAnnouncement(sentence(id, { ...preset, Q: [3, 3] }));
    await page.keyboard.press('Control+Shift+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.Q)).toEqual([3, 2]);
    await waitForAnnouncement(sentence(id, preset));
  });

  it('reaches Reset, the preset and Share & export by Tab', async () => {
    await tabTo('button[data-action="reset"]');
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(defaults(demo));
    await tabTo('button[data-action="preset"]', 5, true);
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(preset);
    await waitForAnnouncement(sentence(id, preset));
    await tabTo('button[data-action="copy-link"]');
    expect((await outline()).style).toBe('solid');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.querySelector('.vgl-share-status')?.textContent !== '');
    expect(await page.evaluate(() => document.querySelector('.vgl-share-status')!.textContent)).toMatch(/link/i);
  });

  it('pans and zooms a 2D view by keys on the focused scene', async () => {
    await tabTo('.vgl-canvas', 200, true);
    const c0 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    await page.keyboard.press('ArrowRight');
    const c1 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    expect(c1.target[0]).toBeGreaterThan(c0.target[0]); // the camera went right
    expect(distance(c1)).toBeCloseTo(distance(c0), 6);
    expect(await announcement()).toBe('Panned right');
    await page.keyboard.press('+');
    expect(distance((await page.evaluate(() => window.vectorLab.getCamera()))!)).toBeLessThan(distance(c1) * 0.9);
    // The handles' keys are untouched by the camera: the state did not change.
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(preset);
  });

  it("solves the demo's task by keys: nudges, then the task bar's Check", async () => {
    await reload(page, `#demo=${id}&task=same-vector`);
    await tabTo('.vgl-handle-key[data-handle="Q"]'); // v and P are locked: Q is the only handle
    await page.keyboard.press('Shift+ArrowLeft');
    await page.keyboard.press('Shift+ArrowDown');
    await tabTo('[data-task="check"]', 60, true);
    expect((await outline()).style).toBe('solid');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => (document.querySelector('.vgl-task-feedback')?.textContent ?? '') !== '');
    expect(await page.evaluate(() => [window.vectorLab.getScore(), window.vectorLab.getMaxScore()])).toEqual([1, 1]);
  });

  it('orbits, pans, zooms and fits a 3D view by keys', async () => {
    await reload(page, '#demo=dot-product');
    await tabTo('.vgl-canvas');
    const c0 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    await page.keyboard.press('ArrowLeft');
    const c1 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    expect(c1.position).not.toEqual(c0.position);
    c1.target.forEach((t, i) => expect(t).toBeCloseTo(c0.target[i], 9)); // an orbit turns around the target
    expect(distance(c1)).toBeCloseTo(distance(c0), 6);
    expect(await announcement()).toBe('Orbited left');
    await page.keyboard.press('ArrowUp');
    const c2 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    expect(c2.position[1] - c2.target[1]).toBeGreaterThan(c1.position[1] - c1.target[1]); // higher up
    await page.keyboard.press('Shift+ArrowDown');
    const c3 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    expect(c3.target).not.toEqual(c2.target);
    await page.keyboard.press('-');
    const c4 = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    expect(distance(c4)).toBeGreaterThan(distance(c3) * 1.1);
    await page.keyboard.press('0');
    expect(await page.evaluate(() => window.vectorLab.debug.contentInView())).toBe(true);
    expect(await announcement()).toBe('View framed to fit everything');
    // Undo / redo keys still belong to the history with the view focused.
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(defaults(findDemo('dot-product') as DemoDefinition<unknown>));
    expect(lab.console.problems()).toEqual([]);
  });
});

describe("the ray tracer's pixel pick by keys", () => {
  it('Tab reaches the traced image; arrow keys move the picked pixel; the description follows', async () => {
    await reload(page, '#demo=ray-tracer');
    await tabTo('.vgl-traced-canvas', 200);
    expect((await outline()).style).toBe('solid');
    const before = (await page.evaluate(() => window.vectorLab.getState()))!;
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowDown');
    const after = (await page.evaluate(() => window.vectorLab.getState()))!;
    expect([after.px, after.py]).toEqual([(before.px as number) + 1, (before.py as number) + 10]);
    expect(await announcement()).toBe(`Picked pixel (${after.px}, ${after.py})`);
    const expected = sentence('ray-tracer', after);
    expect(expected).toContain(`the picked pixel (${after.px}, ${after.py})`);
    await waitForAnnouncement(expected);
    expect(await page.evaluate(() => window.vectorLab.sceneDescription())).toBe(expected);
  });
});

describe('the camera as buttons on a touch phone', () => {
  it('at 390×844 the camera buttons are in the "⋯" menu, named, and orbit and zoom', async () => {
    const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
    try {
      const phone = await context.newPage();
      await phone.goto(`${page.url().split('#')[0]}#demo=dot-product`);
      await phone.waitForFunction(() => typeof window.vectorLab === 'object');
      await phone.evaluate(() => window.vectorLab.idle());
      const labels = await phone.$$eval('.vgl-camera-button', (bs) => bs.map((b) => b.getAttribute('aria-label')));
      expect(labels).toEqual(['Orbit left', 'Orbit right', 'Orbit up', 'Orbit down', 'Zoom in', 'Zoom out']);
      await phone.tap('.vgl-more-button');
      const left = phone.locator('.vgl-camera-button[data-camera="left"]');
      expect(await left.isVisible()).toBe(true);
      const c0 = (await phone.evaluate(() => window.vectorLab.getCamera()))!;
      await left.tap();
      const c1 = (await phone.evaluate(() => window.vectorLab.getCamera()))!;
      expect(c1.position).not.toEqual(c0.position);
      expect(distance(c1)).toBeCloseTo(distance(c0), 6);
      await phone.locator('.vgl-camera-button[data-camera="in"]').tap();
      const c2 = (await phone.evaluate(() => window.vectorLab.getCamera()))!;
      expect(distance(c2)).toBeLessThan(distance(c1) * 0.9);
      expect(await phone.evaluate(() => window.vectorLab.debug.announcement())).toBe('Zoomed in');
      // The toolbar still keeps to one row.
      const rows = await phone.evaluate(() => new Set([...document.querySelectorAll<HTMLElement>('.vgl-toolbar > .vgl-toolgroup')]
        .filter((g) => g.offsetParent !== null).map((g) => Math.round(g.getBoundingClientRect().top))).size);
      expect(rows).toBe(1);
      await screenshot(phone, 'keyboard-phone-camera');
    } finally {
      await context.close();
    }
  });
});
