// The ray-tracer demo in Chromium, one browser: the demo loads with no console problem;
// the traced image (rendered by the tracer pool's Web Workers) is not blank and is, byte for
// byte, what our core renders in Node for the same state; a real pointer drag of a sphere's
// centre changes it; a click on one of its pixels picks that pixel — its ray tree is drawn and
// its readouts equal what the core computes for that ray in Node (tracePixel), its colour the
// image's; the bounce buttons step through the tree; the acne toggle (more dark pixels) and the
// depth slider change the image; Share & export saves it as a PNG; pickPixel; a phone (tap to
// pick) and an embed. The 3D view frames the scene to fill it (at 1280 × 800 and on a phone, at
// first and after Fit view) and shows at most MAX_LABELS labels by default, an object's name on
// hovering its handle. Then three.js agreement: the default scene's object ids at 256 × 256,
// ours against three.js's WebGL render of the same objects and camera, on ≥ 99 % of pixels.
// Screenshots: tests/e2e/screenshots/tracer-*.png.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { build } from 'esbuild';
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { loadDemoCode } from '../../src/demos/load';
import demo from '../../src/demos/ray-tracer';
import { IMAGE_HEIGHT, IMAGE_WIDTH, optionsOf, sceneOf } from '../../src/demos/lib/tracer-scene';
import type { DemoState, Readout, StateValue } from '../../src/demos/types';
import { compileScene, DEFAULT_SCENE, renderRegion, tracePixel, type CompiledScene } from '../../src/trace';
import { Vector3 } from 'three';
import { baseUrl, ConsoleCollector, launch, openLab, screenshot, type LabPage } from './harness';
import { cameraOf, toScreen } from './label-segments';
import { decodePng } from './png';

type State = Record<string, StateValue>;
interface Image { width: number; height: number; data: Uint8Array }

let browser: Browser;
let lab: LabPage;
let page: Page;

beforeAll(async () => {
  await loadDemoCode(demo); // the full result in Node too (DemoDefinition.load: the ray tree)
  browser = await launch();
  lab = await openLab(browser, '#demo=ray-tracer');
  page = lab.page;
});

beforeEach(() => lab?.console.clear());

afterAll(async () => {
  await lab?.context.close();
  await browser?.close();
});

// ------------------------------------------------------------------ helpers

const getState = async (p: Page = page) => (await p.evaluate(() => window.vectorLab.getState()))! as State;
const getReadouts = async (p: Page = page) => (await p.evaluate(() => window.vectorLab.readouts()))! as Record<string, Readout>;

/** The traced image of the current scene, once complete (vectorLab.tracedImage(): base64 RGBA). */
async function traced(p: Page = page): Promise<Image> {
  const r = await p.evaluate(() => window.vectorLab.tracedImage());
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.data, 'base64')) };
}

function expectClean(l: { console: ConsoleCollector } = lab): void {
  expect(l.console.problems()).toEqual([]);
  l.console.clear();
}

function compiled(state: DemoState): CompiledScene {
  const c = compileScene(sceneOf(state));
  if (c.kind !== 'ok') throw new Error(c.message);
  return c.value;
}

/** Our renderer's image of the state, in Node (the same code the workers run). */
function nodeImage(state: DemoState): Uint8ClampedArray {
  const rgba = new Uint8ClampedArray(4 * IMAGE_WIDTH * IMAGE_HEIGHT);
  renderRegion(compiled(state), optionsOf(state), IMAGE_WIDTH, IMAGE_HEIGHT, 0, 0, IMAGE_WIDTH, IMAGE_HEIGHT, rgba);
  return rgba;
}

/** Pixels of `a` that differ from `b`. */
function differing(a: Uint8Array | Uint8ClampedArray, b: Uint8Array | Uint8ClampedArray): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n++;
  return n;
}

/** Distinct colours (6 bits a channel) and dark pixels (every channel below 40) of an image. */
function stats(img: Image): { colours: number; dark: number } {
  const seen = new Set<number>();
  let dark = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
    seen.add(((r >> 2) << 12) | ((g >> 2) << 6) | (b >> 2));
    if (r < 40 && g < 40 && b < 40) dark++;
  }
  return { colours: seen.size, dark };
}

function close(a: number, b: number): boolean {
  return a === b || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
}

function sameReadout(a: Readout | undefined, e: Readout | undefined): boolean {
  if (e === null || e === undefined) return a === null || a === undefined;
  if (a === null || a === undefined) return false;
  if (typeof e === 'number') return typeof a === 'number' && close(a, e);
  return Array.isArray(a) && a.length === e.length && e.every((x, i) => close(a[i], x));
}

/** Browser readouts equal the Node demo's for the browser's state, key by key. */
function expectNodeReadouts(actual: Record<string, Readout>, state: State): void {
  const expected = demo.readouts(state, demo.compute(state));
  expect(Object.keys(actual)).toEqual(Object.keys(expected));
  const wrong = Object.keys(expected).filter((k) => !sameReadout(actual[k], expected[k]));
  expect(wrong.map((k) => `${k}: browser ${JSON.stringify(actual[k])}, Node ${JSON.stringify(expected[k])}`)).toEqual([]);
}

/**
 * Where to click for pixel (x, y) of the traced image: the whole CSS pixel nearest its centre
 * (a mouse event's clientX / clientY are whole CSS pixels), and the image pixel that point is in
 * (the panel's mapping: the canvas box scaled to 640 × 480) — the target itself when the image
 * is shown at full size, a neighbour within the scale when it is shown smaller.
 */
async function pixelOnScreen(p: Page, x: number, y: number): Promise<{ sx: number; sy: number; px: number; py: number }> {
  const canvas = p.locator('.vgl-traced-canvas');
  await canvas.scrollIntoViewIfNeeded();
  await p.evaluate(() => window.vectorLab.idle());
  const b = (await canvas.boundingBox())!;
  const sx = Math.round(b.x + ((x + 0.5) / IMAGE_WIDTH) * b.width), sy = Math.round(b.y + ((y + 0.5) / IMAGE_HEIGHT) * b.height);
  const px = Math.floor(((sx - b.x) / b.width) * IMAGE_WIDTH), py = Math.floor(((sy - b.y) / b.height) * IMAGE_HEIGHT);
  const scale = IMAGE_WIDTH / b.width;
  expect(Math.abs(px - x), 'the click lands next to the pixel').toBeLessThanOrEqual(Math.ceil(scale));
  expect(Math.abs(py - y), 'the click lands next to the pixel').toBeLessThanOrEqual(Math.ceil(scale));
  return { sx, sy, px, py };
}

async function drawableKeys(p: Page = page): Promise<string[]> {
  return p.evaluate(() => window.vectorLab.debug.drawables().map((d) => d.key ?? ''));
}

// ------------------------------------------------------------------ the page

describe('the ray-tracer demo in the lab page', () => {
  it('loads with no console problem; the traced image is not blank and is what the core renders in Node', async () => {
    expect(await page.textContent('.vgl-title')).toBe(demo.title);
    expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
    const img = await traced();
    expect([img.width, img.height]).toEqual([IMAGE_WIDTH, IMAGE_HEIGHT]);
    const s = stats(img);
    expect(s.colours, 'distinct colours').toBeGreaterThan(200);
    // The workers run the same renderer as Node: the same bytes.
    const state = await getState();
    expect(differing(img.data, nodeImage(state)), 'pixels unlike Node’s render').toBe(0);
    const timing = await page.evaluate(() => window.vectorLab.debug.tracer());
    expect(timing!.workers).toBeGreaterThanOrEqual(1);
    const last = timing!.renders[timing!.renders.length - 1];
    expect(last.firstMs, 'a first pass came before the full image').toBeLessThanOrEqual(last.fullMs!);
    // The meter is painted on the frame after the image completes.
    await page.waitForFunction(() => /rays\/s/.test(document.querySelector('.vgl-traced-meter')?.textContent ?? ''), undefined, { timeout: 10_000 });
    await screenshot(page, 'tracer-desktop');
    expectClean();
  });

  it('a real pointer drag of the red sphere’s centre changes the state and the image', async () => {
    const before = await traced();
    const stateBefore = await getState();
    const h = (await page.evaluate(() => window.vectorLab.handles())).find((x) => x.name === 'C1')!;
    expect(h.visible).toBe(true);
    await page.mouse.move(h.x, h.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(h.x + 8 * i, h.y - 5 * i);
    await page.mouse.up();
    const state = await getState();
    expect(state.C1).not.toEqual(stateBefore.C1);
    const after = await traced();
    expect(differing(after.data, before.data), 'pixels changed by the drag').toBeGreaterThan(0.01 * IMAGE_WIDTH * IMAGE_HEIGHT);
    expectNodeReadouts(await getReadouts(), state);
    await page.evaluate(() => window.vectorLab.undo());
    expect((await getState()).C1).toEqual(stateBefore.C1);
    expectClean();
  });

  it('during a continuous drag the picture follows the hand: no stale pass replaces a newer one; the final image is Node’s', async () => {
    await page.evaluate(() => window.vectorLab.show('ray-tracer'));
    await traced();
    const t0 = await page.evaluate(() => performance.now());
    const h = (await page.evaluate(() => window.vectorLab.handles())).find((x) => x.name === 'C1')!;
    await page.mouse.move(h.x, h.y);
    await page.mouse.down();
    for (let i = 1; i <= 24; i++) {
      await page.mouse.move(h.x + 40 * Math.sin((i / 24) * Math.PI), h.y - 3 * i);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
    }
    await page.mouse.up();
    const after = await traced();
    const state = await getState();
    expect(differing(after.data, nodeImage(state)), 'the final image, whatever the drag before it').toBe(0);
    const t = (await page.evaluate(() => window.vectorLab.debug.tracer()))!;
    const shown = t.shown.filter((s) => s.at >= t0);
    const renders = t.renders.filter((r) => r.startedAt >= t0);
    expect(renders.length, 'a render per state of the drag').toBeGreaterThan(10);
    // What was drawn, in order: never an older scene after a newer one, never an earlier pass of the same scene.
    for (let i = 1; i < shown.length; i++) {
      const [a, b] = [shown[i - 1], shown[i]];
      expect(b.generation, `picture ${i}: scene ${b.generation} after ${a.generation}`).toBeGreaterThanOrEqual(a.generation);
      if (b.generation === a.generation) expect(b.pass, `picture ${i}: pass ${b.pass} after ${a.pass}`).toBeGreaterThanOrEqual(a.pass);
      // A newer scene goes on screen only with a complete pass.
      if (b.generation > a.generation) expect(b.complete).toBe(true);
    }
    const generations = new Set(shown.map((s) => s.generation));
    expect(generations.size, 'pictures of several states of the drag were drawn').toBeGreaterThan(1);
    const last = shown.at(-1)!;
    expect(last).toMatchObject({ generation: renders.at(-1)!.generation, final: true, complete: true, width: IMAGE_WIDTH, height: IMAGE_HEIGHT });
    // Each render's first pass traces direct light only, smaller than the full image (the budget).
    const first = renders.at(-1)!.passes[0];
    expect(first.shadows || first.depth > 0 || first.width === IMAGE_WIDTH).toBe(false);
    await page.evaluate(() => window.vectorLab.show('ray-tracer'));
    expectClean();
  });

  it('a click on a pixel of the traced image shows its ray tree; its readouts are tracePixel’s, its colour the image’s', async () => {
    // A ground pixel whose reflection shows the red sphere.
    const img = await traced();
    const { sx, sy, px, py } = await pixelOnScreen(page, 250, 330);
    const target = [px, py];
    await page.mouse.click(sx, sy);
    const state = await getState();
    expect([state.px, state.py]).toEqual(target);
    const r = await getReadouts();
    expectNodeReadouts(r, state);
    // The core itself, for that ray: the pixel function's tree.
    const t = tracePixel(compiled(state), target[0], target[1], IMAGE_WIDTH, IMAGE_HEIGHT, optionsOf(state));
    expect(r.object).toBe(t.ray.hit!.index);
    expect(r.t).toBe(t.ray.hit!.t);
    expect(r.P).toEqual(t.ray.hit!.point);
    expect(r.N).toEqual(t.ray.hit!.normal);
    expect(r.R).toEqual(t.ray.reflection!.direction);
    expect(r['bounce object']).toBe(t.ray.reflection!.hit!.index);
    expect(r.rgba).toEqual(t.rgba);
    // The pixel function's colour is the rendered image's.
    const i = 4 * (target[1] * IMAGE_WIDTH + target[0]);
    expect([...img.data.subarray(i, i + 4)]).toEqual(t.rgba);
    const keys = await drawableKeys();
    for (const k of ['tree-0-ray', 'tree-0-hit', 'tree-0-N', 'tree-0-R', 'pixel']) expect(keys, k).toContain(k);
    expect(keys.filter((k) => k.startsWith('tree-0-shadow-')).length).toBeGreaterThan(0);
    expect(keys.some((k) => k.startsWith('tree-1-'))).toBe(false);
    // The next-bounce button: the reflection's hit joins the picture, its step the formula.
    await page.click('[data-action="bounce-next"]');
    expect((await getState()).step).toBe(1);
    expect(await drawableKeys()).toContain('tree-1-hit');
    const formula = await page.evaluate(() => window.vectorLab.formula());
    expect(formula!.lines.some((l) => l.symbolic.includes('R_{0}'))).toBe(true);
    expect(await page.evaluate(() => window.vectorLab.message())).toMatch(/bounce 1 of/);
    await screenshot(page, 'tracer-picked');
    expectClean();
  });

  it('the acne toggle (no origin offset) darkens the image with acne; the depth slider changes it', async () => {
    await page.evaluate(() => window.vectorLab.show('ray-tracer'));
    const clean = await traced();
    const toggle = page.locator('.lil-gui [data-input="acne"] input[type="checkbox"]');
    await toggle.scrollIntoViewIfNeeded();
    await toggle.click();
    expect((await getState()).acne).toBe(true);
    const acne = await traced();
    const [a, b] = [stats(clean), stats(acne)];
    expect(b.dark, `dark pixels: ${a.dark} with the offset, ${b.dark} without`).toBeGreaterThan(a.dark + 0.05 * IMAGE_WIDTH * IMAGE_HEIGHT);
    expect(differing(acne.data, nodeImage(await getState()))).toBe(0);
    await toggle.click();
    // The depth slider, dragged to its left end: 0 bounces, so the mirror sphere reflects nothing.
    const slider = page.locator('.lil-gui [data-input="depth"] .lil-slider');
    await slider.scrollIntoViewIfNeeded();
    const box = (await slider.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 4, box.y + box.height / 2);
    await page.mouse.move(box.x - 40, box.y + box.height / 2);
    await page.mouse.up();
    expect((await getState()).depth).toBe(0);
    const flat = await traced();
    expect(differing(flat.data, clean.data), 'pixels changed by depth 2 → 0').toBeGreaterThan(0.01 * IMAGE_WIDTH * IMAGE_HEIGHT);
    expect((await getReadouts()).R).toBeNull();
    expectClean();
  });

  it('Share & export saves the traced image as a PNG; pickPixel picks like a click', async () => {
    await page.evaluate(() => window.vectorLab.show('ray-tracer'));
    const img = await traced();
    const button = page.locator('[data-action="export-traced-png"]');
    await button.scrollIntoViewIfNeeded();
    const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
    expect(download.suggestedFilename()).toBe('ray-tracer-traced.png');
    const png = decodePng(readFileSync((await download.path())!));
    expect([png.width, png.height, png.channels]).toEqual([IMAGE_WIDTH, IMAGE_HEIGHT, 4]);
    expect(differing(png.data, img.data)).toBe(0);
    expect(await page.textContent('.vgl-share-status')).toContain('ray-tracer-traced.png');

    expect(await page.evaluate(() => window.vectorLab.pickPixel(100, 400))).toBe(true);
    const s = await getState();
    expect([s.px, s.py]).toEqual([100, 400]);
    expectNodeReadouts(await getReadouts(), s);
    expect(await page.evaluate(() => window.vectorLab.pickPixel(640, 0))).toBe(false);
    expect(await page.evaluate(() => window.vectorLab.pickPixel(1.5, 0))).toBe(false);
    // No traced image elsewhere: no button, pickPixel false, tracedImage rejects.
    await page.evaluate(() => window.vectorLab.show('ray-sphere'));
    expect(await page.locator('[data-action="export-traced-png"]').isVisible()).toBe(false);
    expect(await page.evaluate(() => window.vectorLab.pickPixel(1, 1))).toBe(false);
    expect(await page.evaluate(() => window.vectorLab.tracedImage().then(() => 'resolved', (e: Error) => e.message))).toMatch(/no traced image/);
    await page.evaluate(() => window.vectorLab.show('ray-tracer'));
    expectClean();
  });

  it('a camera without a frame (lookat = eye) says so instead of an image', async () => {
    await page.evaluate(() => window.vectorLab.setState({ lookat: [0, 2.2, 7.5] }));
    expect(await page.locator('.vgl-traced-message').isVisible()).toBe(true);
    expect(await page.textContent('.vgl-traced-message')).toMatch(/camera has no frame/);
    expect(await page.evaluate(() => window.vectorLab.tracedImage().then(() => 'resolved', (e: Error) => e.message))).toMatch(/camera/);
    expect(await page.evaluate(() => window.vectorLab.readouts()!.t)).toBeNull();
    await page.evaluate(() => window.vectorLab.undo());
    expect(await page.locator('.vgl-traced-message').isVisible()).toBe(false);
    expect((await traced()).width).toBe(IMAGE_WIDTH);
    expectClean();
  });
});

describe('phone and embed', () => {
  it('on a 390 × 844 phone the image fits the width and a tap picks a pixel', async () => {
    const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
    const p = await context.newPage();
    const phone = { console: new ConsoleCollector(p) };
    try {
      await p.goto(`${baseUrl()}#demo=ray-tracer`);
      await p.waitForFunction(() => typeof window.vectorLab === 'object');
      await traced(p);
      const b = (await p.locator('.vgl-traced-canvas').boundingBox())!;
      expect(b.width).toBeLessThanOrEqual(390);
      expect(b.width).toBeGreaterThan(300);
      await screenshot(p, 'tracer-phone');
      const { sx, sy, px, py } = await pixelOnScreen(p, 320, 200);
      await p.touchscreen.tap(sx, sy);
      const s = await getState(p);
      expect([s.px, s.py]).toEqual([px, py]);
      expectNodeReadouts(await getReadouts(p), s);
      await p.screenshot({ path: resolve(import.meta.dirname, 'screenshots/tracer-phone-image.png') });
      expectClean(phone);
    } finally {
      await context.close();
    }
  });

  it('in an embed the image scales down and a click picks', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
    const p = await context.newPage();
    const embed = { console: new ConsoleCollector(p) };
    try {
      await p.goto(`${baseUrl()}embed.html#demo=ray-tracer`);
      await p.waitForFunction(() => typeof window.vectorLab === 'object');
      await traced(p);
      const b = (await p.locator('.vgl-traced-canvas').boundingBox())!;
      expect(b.width).toBeLessThan(640);
      const { sx, sy, px, py } = await pixelOnScreen(p, 500, 300);
      await p.mouse.click(sx, sy);
      const s = await getState(p);
      expect([s.px, s.py]).toEqual([px, py]);
      await screenshot(p, 'tracer-embed');
      expectClean(embed);
    } finally {
      await context.close();
    }
  });
});

// ------------------------------------------------------------------ the 3D view

/**
 * The labels the 3D view shows by default, by the demo's rule: the picked pixel's ray tree (its
 * hit, N, R and the two shadow rays: 5), the camera (eye, lookat, the pixel: 3), the two lights
 * (2), and the world's x, y, z (3). The objects' names are not among them (17 labels crowded the
 * scene before): each shows on hovering its handle.
 */
const MAX_LABELS = 13;
/** The framed scene's projected bounds span at least this share of the canvas' shorter side (a third before). */
const MIN_FILL = 0.6;

/**
 * How much of the canvas the scene fills: the larger side of the screen box around what the
 * scene shows (every object's outline, the lights, the camera and its image plane, the ray tree;
 * not the ground plane's patch, a backdrop), over the canvas' shorter side.
 */
async function sceneFill(p: Page): Promise<number> {
  const s = await p.evaluate(() => {
    const c = document.querySelector('canvas.vgl-canvas')!.getBoundingClientRect();
    return { drawables: window.vectorLab.debug.drawables(), camera: window.vectorLab.debug.camera()!, canvas: { x: c.left, y: c.top, width: c.width, height: c.height } };
  });
  const cam = cameraOf(s.camera, s.canvas);
  const right = new Vector3().setFromMatrixColumn(cam.matrixWorld, 0);
  const up = new Vector3().setFromMatrixColumn(cam.matrixWorld, 1);
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  const add = (t: readonly number[], r = 0) => {
    const c = new Vector3(t[0], t[1], t[2]);
    // A sphere's outline reaches about r to each side and up and down.
    for (const [a, b] of r > 0 ? [[1, 0], [-1, 0], [0, 1], [0, -1]] : [[0, 0]]) {
      const q = toScreen(c.clone().addScaledVector(right, a * r).addScaledVector(up, b * r), cam, s.canvas);
      x0 = Math.min(x0, q.x); x1 = Math.max(x1, q.x); y0 = Math.min(y0, q.y); y1 = Math.max(y1, q.y);
    }
  };
  for (const d of s.drawables as unknown as Record<string, any>[]) {
    if (d.kind === 'arrow' || d.kind === 'segment') { add(d.from); add(d.to); }
    if (d.kind === 'point') add(d.at);
    if (d.kind === 'polygon' || d.kind === 'polyhedron') for (const v of d.vertices) add(v);
    if (d.kind === 'sphere') add(d.center, d.radius);
    if (d.kind === 'ellipsoid') add(d.center, Math.max(...d.radii));
  }
  expect(x1).toBeGreaterThan(x0);
  return Math.max(x1 - x0, y1 - y0) / Math.min(s.canvas.width, s.canvas.height);
}

describe('the 3D view', () => {
  for (const size of [
    { name: '1280 × 800', viewport: { width: 1280, height: 800 }, touch: false },
    { name: '390 × 844 (phone)', viewport: { width: 390, height: 844 }, touch: true },
  ]) {
    it(`${size.name}: the scene fills the view, at first and after Fit view, under at most ${MAX_LABELS} labels; an object's name shows on its handle`, async () => {
      const context = await browser.newContext({ viewport: size.viewport, deviceScaleFactor: 1, hasTouch: size.touch, isMobile: size.touch });
      const p = await context.newPage();
      const view = { console: new ConsoleCollector(p) };
      try {
        await p.goto(`${baseUrl()}#demo=ray-tracer`);
        await p.waitForFunction(() => typeof window.vectorLab === 'object');
        await traced(p);
        await p.evaluate(() => window.vectorLab.idle());
        const first = await sceneFill(p);
        await p.evaluate(() => window.vectorLab.fitView());
        await p.evaluate(() => window.vectorLab.idle());
        const fitted = await sceneFill(p);
        console.log(`ray-tracer at ${size.name}: the scene spans ${(100 * first).toFixed(0)} % of the canvas' shorter side (${(100 * fitted).toFixed(0)} % after Fit view)`);
        expect(first).toBeGreaterThanOrEqual(MIN_FILL);
        expect(fitted).toBeGreaterThanOrEqual(MIN_FILL);
        const labels = (await p.evaluate(() => window.vectorLab.debug.labelRects())).filter((r) => !r.hidden).map((r) => r.text);
        expect(labels.length, JSON.stringify(labels)).toBeLessThanOrEqual(MAX_LABELS);
        expect(labels).toEqual(expect.arrayContaining(['eye', 'lookat', 'L1', 'L2', 'hit 0: mirror sphere']));
        expect(labels.filter((t) => /sphere|cube|pentagon|ellipsoid|plane/.test(t) && !t.startsWith('hit'))).toEqual([]);
        await screenshot(p, `tracer-view-${size.viewport.width}`);
        if (!size.touch) {
          // Hovering the mirror sphere's centre names it.
          const c2 = (await p.evaluate(() => window.vectorLab.handles())).find((h) => h.name === 'C2')!;
          expect(c2.visible).toBe(true);
          await p.mouse.move(c2.x, c2.y);
          await p.evaluate(() => window.vectorLab.idle());
          const hovered = (await p.evaluate(() => window.vectorLab.debug.labelRects())).map((r) => r.text);
          expect(hovered.some((t) => t.startsWith('C2') && t.includes('mirror sphere')), JSON.stringify(hovered)).toBe(true);
        }
        expectClean(view);
      } finally {
        await context.close();
      }
    });
  }
});

// ------------------------------------------------------------------ three.js agreement

describe('agreement with three.js', () => {
  it('the default scene’s object ids at 256 × 256: ours and three.js’s WebGL render agree on ≥ 99 % of pixels', async () => {
    const SIZE = 256;
    const ours = new Int32Array(SIZE * SIZE);
    const c = compileScene(DEFAULT_SCENE);
    if (c.kind !== 'ok') throw new Error(c.message);
    renderRegion(c.value, { depth: 0, shadows: false, offsetOrigins: true }, SIZE, SIZE, 0, 0, SIZE, SIZE, new Uint8ClampedArray(4 * SIZE * SIZE), ours);
    const bundle = await build({
      entryPoints: [resolve(import.meta.dirname, 'fixtures/three-object-ids.ts')],
      bundle: true, format: 'iife', write: false, platform: 'browser', logLevel: 'silent',
    });
    await page.addScriptTag({ content: bundle.outputFiles[0].text });
    const theirs = await page.evaluate(([scene, size]) => (window as unknown as { threeObjectIds(s: unknown, n: number): number[] }).threeObjectIds(scene, size), [DEFAULT_SCENE, SIZE] as const);
    let same = 0;
    const seen = new Set<number>();
    for (let i = 0; i < SIZE * SIZE; i++) {
      if (ours[i] === theirs[i]) same++;
      seen.add(ours[i]);
    }
    // Every object and the sky are in the picture (else agreeing would be too easy).
    expect([...seen].sort()).toEqual([-1, 0, 1, 2, 3, 4, 5]);
    const share = same / (SIZE * SIZE);
    console.log(`three.js agreement: ${(100 * share).toFixed(2)} % of ${SIZE * SIZE} pixels (${SIZE * SIZE - same} differ)`);
    expect(share).toBeGreaterThanOrEqual(0.99);
    // (The test's own copy of three.js next to the lab's is expected to be noted.)
    lab.console.entries.splice(0, lab.console.entries.length, ...lab.console.entries.filter((e) => !/Multiple instances of Three\.js/.test(e.text)));
    expectClean();
  });
});
