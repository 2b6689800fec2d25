// Pointer input beyond the mouse: touch and pen, with CDP touch events in `hasTouch` contexts.
// - An embed (a 640×400 iframe of embed.html, and a mount(), in a host page that scrolls): a
//   one-finger swipe over the inactive figure scrolls the page and leaves the camera alone;
//   one that starts on a handle drags the handle and not the page; a tap activates the figure,
//   after which a swipe orbits; a tap outside or the Done button releases it.
// - The lab page at 390×844: a touch drag, and (at 1280×800) a pen drag, move the handle under
//   the finger / pen.
// - 2D demos keep every drag in their plane: determinant's 2D mode (u, v planar), by a real
//   pointer drag from an oblique view, a nudge along z and a state from outside.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, CDPSession, Frame, Page } from 'playwright-core';
import { embedFrame, hostPage, html, startEmbedEnv, type EmbedEnv } from './embed-harness';
import { ConsoleCollector } from './harness';

interface Pt {
  x: number;
  y: number;
}

let env: EmbedEnv;
const contexts: BrowserContext[] = [];

/** A touch context (a phone-like page of `width` × `height`) with a CDP session for touch events. */
async function touchPage(url: string, width: number, height: number): Promise<{ page: Page; cdp: CDPSession; console: ConsoleCollector }> {
  const context = await env.browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
  contexts.push(context);
  const page = await context.newPage();
  page.setDefaultTimeout(60_000);
  const collector = new ConsoleCollector(page);
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return { page, cdp: await context.newCDPSession(page), console: collector };
}

/** A one-finger swipe from `a` to `b` (page CSS px), as a finger does it: down, moves, up. */
async function swipe(page: Page, cdp: CDPSession, a: Pt, b: Pt, steps = 10): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a.x, y: a.y, id: 1 }] });
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t, id: 1 }] });
    await page.waitForTimeout(16);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(150);
}

/** Back to the top once any fling of an earlier swipe has stopped. */
async function toTop(page: Page): Promise<void> {
  for (let i = 0, last = -1; i < 40; i++) {
    const y = await page.evaluate(() => window.scrollY);
    if (y === last) break;
    last = y;
    await page.waitForTimeout(100);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForTimeout(50);
}

async function tap(page: Page, p: Pt): Promise<void> {
  await page.touchscreen.tap(p.x, p.y);
  await page.waitForTimeout(100);
}

/** A point of the figure's canvas (page px) at least 60 px from every handle and clear of the toolbar. */
async function emptySpot(target: Page | Frame, offset: Pt): Promise<Pt> {
  const spot = await target.evaluate(() => {
    const c = document.querySelector('.vgl-canvas')!.getBoundingClientRect();
    const hs = window.vectorLab.handles();
    for (const fy of [0.7, 0.55, 0.85, 0.4]) {
      for (const fx of [0.15, 0.3, 0.5, 0.7, 0.85]) {
        const p = { x: c.left + c.width * fx, y: c.top + c.height * fy };
        if (hs.every((h) => Math.hypot(h.x - p.x, h.y - p.y) > 60)) return p;
      }
    }
    return null;
  });
  expect(spot, 'a spot of the canvas away from the handles').not.toBeNull();
  return { x: spot!.x + offset.x, y: spot!.y + offset.y };
}

const cameraOf = (target: Page | Frame) => target.evaluate(() => window.vectorLab.debug.camera()!.position);

let desktopPage: Page | null = null;
let desktopConsole: ConsoleCollector | null = null;
/** The lab page at 1280×800 (mouse and pen), opened once. */
async function desktop(): Promise<Page> {
  if (desktopPage) return desktopPage;
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  contexts.push(context);
  const page = await context.newPage();
  page.setDefaultTimeout(60_000);
  desktopConsole = new ConsoleCollector(page);
  await page.goto(`${env.base}index.html#demo=dot-product`);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
  desktopPage = page;
  return page;
}

beforeAll(async () => {
  env = await startEmbedEnv();
});

afterAll(async () => {
  for (const c of contexts) await c.close();
  await env?.close();
});

describe('an embed on a touch screen, in a page that scrolls', () => {
  let page: Page;
  let cdp: CDPSession;
  let frame: Frame;
  let offset: Pt;
  let collector: ConsoleCollector;
  const scrollY = () => page.evaluate(() => window.scrollY);
  const active = () => frame.evaluate(() => document.querySelector('.vgl')!.classList.contains('vgl-active'));

  beforeAll(async () => {
    const url = hostPage(env, 'touch-host.html', html(`
      <p style="height: 120px; margin: 0">Course text above the figure.</p>
      <iframe id="f" src="./embed.html#demo=dot-product" style="width: 640px; height: 400px; border: 0; display: block"></iframe>
      <p style="height: 2400px">More course text.</p>`, '<meta name="viewport" content="width=device-width, initial-scale=1">'));
    ({ page, cdp, console: collector } = await touchPage(url, 700, 640));
    frame = await embedFrame(page, '#f');
    const box = (await page.locator('#f').boundingBox())!;
    offset = { x: box.x, y: box.y };
  });

  it('a one-finger swipe over the inactive figure scrolls the page, again and again, and never turns the scene', async () => {
    const cam = await cameraOf(frame);
    for (let i = 0; i < 2; i++) {
      await toTop(page);
      const p = await emptySpot(frame, offset);
      await swipe(page, cdp, p, { x: p.x + 10, y: p.y - 160 });
      expect(await scrollY(), `swipe ${i + 1} scrolled the page`).toBeGreaterThan(40);
      expect(await cameraOf(frame)).toEqual(cam);
      expect(await active()).toBe(false);
    }
  });

  it('a swipe that starts on a handle drags the handle (under the finger) and not the page', async () => {
    await toTop(page);
    const before = await frame.evaluate(() => window.vectorLab.getState());
    const [h] = await frame.evaluate(() => window.vectorLab.handles().filter((x) => x.visible));
    const a = { x: h.x + offset.x, y: h.y + offset.y };
    const b = { x: a.x + 40, y: a.y + 30 };
    await swipe(page, cdp, a, b);
    expect(await scrollY()).toBe(0);
    const after = await frame.evaluate((name) => window.vectorLab.handles().find((x) => x.name === name)!, h.name);
    expect(Math.hypot(after.x + offset.x - b.x, after.y + offset.y - b.y), 'the handle ended under the finger').toBeLessThan(4);
    expect(await frame.evaluate(() => window.vectorLab.getState())).not.toEqual(before);
    expect(await active()).toBe(false);
    await frame.evaluate(() => window.vectorLab.undo());
  });

  it('a tap activates the figure (Done shows); then a swipe orbits and the page stays', async () => {
    await toTop(page);
    const p = await emptySpot(frame, offset);
    await tap(page, p);
    expect(await active()).toBe(true);
    expect(await frame.locator('[data-action="done"]').isVisible()).toBe(true);
    const cam = await cameraOf(frame);
    await swipe(page, cdp, p, { x: p.x + 80, y: p.y - 60 });
    expect(await scrollY()).toBe(0);
    expect(await cameraOf(frame)).not.toEqual(cam);
  });

  it('a tap outside releases it, and so does Done: swipes scroll the page again', async () => {
    await tap(page, { x: 300, y: 40 }); // the course text
    expect(await active()).toBe(false);
    const p = await emptySpot(frame, offset);
    await swipe(page, cdp, p, { x: p.x, y: p.y - 160 });
    expect(await scrollY()).toBeGreaterThan(40);

    await toTop(page);
    await tap(page, p);
    expect(await active()).toBe(true);
    const done = (await frame.locator('[data-action="done"]').boundingBox())!;
    await tap(page, { x: done.x + offset.x + done.width / 2, y: done.y + offset.y + done.height / 2 });
    expect(await active()).toBe(false);
    expect(await frame.locator('[data-action="done"]').isVisible()).toBe(false);
    await swipe(page, cdp, p, { x: p.x, y: p.y - 160 });
    expect(await scrollY()).toBeGreaterThan(40);
    expect(collector.problems()).toEqual([]);
  });

  it('mount() in the page follows the same rules', async () => {
    await page.addScriptTag({
      type: 'module',
      content: `import { mount } from './lib/index.js';
        const div = document.createElement('div');
        div.id = 'm';
        div.style.cssText = 'width: 640px; height: 400px';
        document.body.insertBefore(div, document.body.children[1]);
        window.labM = mount(div, { demo: 'dot-product', panel: 'none' });
        window.labM.idle().then(() => (window.labReady = true));`,
    });
    await page.waitForFunction(() => (window as any).labReady === true);
    await toTop(page);
    const box = (await page.locator('#m .vgl-canvas').boundingBox())!;
    const p = { x: box.x + box.width * 0.15, y: box.y + box.height * 0.8 };
    const cam = await page.evaluate(() => (window as any).labM.getCamera());
    await swipe(page, cdp, p, { x: p.x, y: p.y - 160 });
    expect(await scrollY()).toBeGreaterThan(40);
    expect(await page.evaluate(() => (window as any).labM.getCamera())).toEqual(cam);
    await toTop(page);
    await tap(page, p);
    expect(await page.evaluate(() => document.querySelector('#m .vgl')!.classList.contains('vgl-active'))).toBe(true);
    await swipe(page, cdp, p, { x: p.x + 80, y: p.y - 40 });
    expect(await scrollY()).toBe(0);
    expect(await page.evaluate(() => (window as any).labM.getCamera())).not.toEqual(cam);
    expect(collector.problems()).toEqual([]);
  });
});

describe('the lab page: touch and pen drags', () => {
  it('a touch drag on a 390×844 phone moves the handle under the finger, and the page does not scroll', async () => {
    const { page, cdp, console: collector } = await touchPage(`${env.base}index.html#demo=dot-product`, 390, 844);
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await page.evaluate(() => window.vectorLab.idle());
    const [h] = await page.evaluate(() => window.vectorLab.handles().filter((x) => x.visible));
    const before = await page.evaluate(() => window.vectorLab.getState());
    const b = { x: h.x - 40, y: h.y + 30 };
    await swipe(page, cdp, h, b);
    const after = await page.evaluate((name) => window.vectorLab.handles().find((x) => x.name === name)!, h.name);
    expect(Math.hypot(after.x - b.x, after.y - b.y)).toBeLessThan(4);
    expect(await page.evaluate(() => window.vectorLab.getState())).not.toEqual(before);
    expect(await page.evaluate(() => document.querySelector('.vgl-main')!.scrollTop)).toBe(0);
    // The toolbar keeps to one row on the phone.
    const rows = await page.evaluate(() => {
      const tops = [...document.querySelectorAll<HTMLElement>('.vgl-toolbar > .vgl-toolgroup')]
        .filter((g) => g.offsetParent !== null).map((g) => Math.round(g.getBoundingClientRect().top));
      return new Set(tops).size;
    });
    expect(rows).toBe(1);
    expect(collector.problems()).toEqual([]);
  });

  it('a pen drag (pointerType pen) moves the handle under the pen', async () => {
    const page = await desktop();
    await page.evaluate(() => {
      window.vectorLab.show('dot-product');
      return window.vectorLab.idle();
    });
    const context = page.context();
    await page.evaluate(() => {
      (window as any).penEvents = [];
      window.addEventListener('pointerdown', (e) => (window as any).penEvents.push(e.pointerType), true);
    });
    const cdp = await context.newCDPSession(page);
    const [h] = await page.evaluate(() => window.vectorLab.handles().filter((x) => x.visible));
    const b = { x: h.x + 50, y: h.y - 30 };
    await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: h.x, y: h.y, pointerType: 'pen' });
    await cdp.send('Input.dispatchMouseEvent', { type: 'mousePressed', x: h.x, y: h.y, button: 'left', buttons: 1, clickCount: 1, pointerType: 'pen' });
    for (let i = 1; i <= 8; i++) {
      await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: h.x + (b.x - h.x) * (i / 8), y: h.y + (b.y - h.y) * (i / 8), button: 'left', buttons: 1, pointerType: 'pen' });
    }
    await cdp.send('Input.dispatchMouseEvent', { type: 'mouseReleased', x: b.x, y: b.y, button: 'left', buttons: 0, clickCount: 1, pointerType: 'pen' });
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(() => (window as any).penEvents)).toContain('pen');
    const after = await page.evaluate((name) => window.vectorLab.handles().find((x) => x.name === name)!, h.name);
    expect(Math.hypot(after.x - b.x, after.y - b.y)).toBeLessThan(4);
  });
});

describe('2D demos keep every drag in their plane', () => {
  it("determinant's 2D mode: a drag from an oblique view, a z nudge and a state from outside all keep u in z = 0", async () => {
    const page = await desktop();
    await page.evaluate(() => {
      window.vectorLab.show('determinant');
      return window.vectorLab.idle();
    });
    expect(await page.evaluate(() => window.vectorLab.getState()!.mode)).toBe('2D');
    // Orbit to an oblique view, so the plane facing the camera is not z = 0.
    const canvas = (await page.locator('.vgl-canvas').boundingBox())!;
    await page.mouse.move(canvas.x + 120, canvas.y + canvas.height - 120);
    await page.mouse.down();
    await page.mouse.move(canvas.x + 260, canvas.y + canvas.height - 60, { steps: 8 });
    await page.mouse.up();
    await page.evaluate(() => window.vectorLab.idle());
    for (const [dx, dy] of [[60, -40], [-30, 70]]) {
      const u = (await page.evaluate(() => window.vectorLab.handles().find((x) => x.name === 'u')!))!;
      const to = { x: u.x + dx, y: u.y + dy };
      await page.mouse.move(u.x, u.y);
      await page.mouse.down();
      await page.mouse.move(to.x, to.y, { steps: 8 });
      await page.mouse.up();
      await page.evaluate(() => window.vectorLab.idle());
      const s = await page.evaluate(() => window.vectorLab.getState()!);
      expect((s.u as number[])[2]).toBe(0);
      expect((s.u as number[]).slice(0, 2)).not.toEqual([3, 1]);
      const after = (await page.evaluate(() => window.vectorLab.handles().find((x) => x.name === 'u')!))!;
      expect(Math.hypot(after.x - to.x, after.y - to.y), 'u ended under the pointer, in z = 0').toBeLessThan(4);
    }
    // Keyboard: Page Up (z) does nothing to a planar input.
    await page.focus('.vgl-handle-key[data-handle="u"]');
    await page.keyboard.press('PageUp');
    expect((await page.evaluate(() => window.vectorLab.getState()!.u as number[]))[2]).toBe(0);
    // The z field is disabled; a state from outside gets z = 0.
    expect(await page.locator('.vgl-gui-tuple[data-input="u"] .lil-controller').nth(2).evaluate((c) => c.classList.contains('lil-disabled'))).toBe(true);
    await page.evaluate(() => window.vectorLab.setState({ u: [1, 2, 3] }));
    expect(await page.evaluate(() => window.vectorLab.getState()!.u)).toEqual([1, 2, 0]);
    // In 3D mode u may leave the plane again.
    await page.evaluate(() => window.vectorLab.setState({ mode: '3D', u: [1, 2, 3] }));
    expect(await page.evaluate(() => window.vectorLab.getState()!.u)).toEqual([1, 2, 3]);
    expect(desktopConsole!.problems()).toEqual([]);
  });
});
