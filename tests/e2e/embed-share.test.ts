// The lab's share & export section, in Chromium, with the built dist/ served from a sub-folder:
// a share link round-trips a dragged state (and the world and the camera) exactly; the embed
// code opens the same view in an iframe; the PNG export is a valid, non-blank PNG of the canvas
// size that matches what is on screen; the JSON export re-imports to the same state through
// the file picker and by drag-and-drop; bad files only show a notice.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { defaultState } from '../../src/shell/state/state';
import { demos } from '../../src/demos/registry';
import { crop, decodePng, pixelStats, type DecodedPng } from './png';
import { embedFrame, hostPage, html, openPage, startEmbedEnv, type EmbedEnv, type OpenPage } from './embed-harness';

const BACKGROUND = [0xf8, 0xfa, 0xfc] as const;

// WebGL runs on the CPU (SwiftShader) and the machine may be shared: these tests get more time.
vi.setConfig({ testTimeout: 300_000, hookTimeout: 300_000 });

let env: EmbedEnv;
let o: OpenPage;
let page: Page;

beforeAll(async () => {
  env = await startEmbedEnv();
  o = await openPage(env, `${env.base}#demo=ray-sphere`, { clipboard: true });
  page = o.page;
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
});

afterAll(async () => {
  await o?.context.close();
  await env?.close();
});

function expectClean(x: OpenPage = o): void {
  expect(x.console.problems()).toEqual([]);
  expect(x.foreign).toEqual([]);
}

type Camera = { position: number[]; target: number[] };

function expectCameraClose(a: Camera, b: Camera): void {
  for (const k of ['position', 'target'] as const) {
    a[k].forEach((x, i) => expect(Math.abs(x - b[k][i]), `${k}[${i}]`).toBeLessThan(1e-3));
  }
}

async function dragHandle(p: Page, name: string, dx: number, dy: number): Promise<void> {
  const h = (await p.evaluate(() => window.vectorLab.handles())).find((x) => x.name === name)!;
  expect(h.visible).toBe(true);
  await p.mouse.move(h.x, h.y);
  await p.mouse.down();
  for (let i = 1; i <= 6; i++) await p.mouse.move(h.x + (dx * i) / 6, h.y + (dy * i) / 6);
  await p.mouse.up();
}

/** Orbits the camera by dragging the background near the canvas's right edge. */
async function orbit(p: Page): Promise<void> {
  const box = (await p.locator('.vgl-canvas').boundingBox())!;
  const x = box.x + box.width - 60;
  const y = box.y + box.height / 2 + 120;
  await p.mouse.move(x, y);
  await p.mouse.down();
  await p.mouse.move(x - 70, y - 25, { steps: 6 });
  await p.mouse.up();
}

/** Clicks a copy button; returns the text copied (the clipboard, which the field must match). */
async function copied(action: 'copy-link' | 'copy-embed'): Promise<string> {
  await page.bringToFront(); // the clipboard wants a focused document
  await page.evaluate(() => (document.querySelector('.vgl-share-status')!.textContent = ''));
  await page.click(`[data-action="${action}"]`);
  await page.waitForFunction(() => /copied|did not allow/.test(document.querySelector('.vgl-share-status')?.textContent ?? ''));
  const field = await page.inputValue('.vgl-share-field');
  const status = await page.textContent('.vgl-share-status');
  if (/did not allow/.test(status ?? '')) {
    // Refused (it happens to headless Chromium under load): the text waits, selected, in the field.
    expect(await page.evaluate(() => document.activeElement?.className)).toBe('vgl-share-field');
    return field;
  }
  expect(status).toMatch(/copied to the clipboard/);
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(field);
  return field;
}

describe('share links', () => {
  it('a link to a dragged state (with the world and the camera) restores exactly that', async () => {
    await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'left', up: 'z' }));
    await page.evaluate(() => window.vectorLab.idle());
    await dragHandle(page, 'C', 37, -23);
    await dragHandle(page, 'P0', -19, 31);
    await orbit(page);
    await page.evaluate(() => window.vectorLab.idle());
    const state = (await page.evaluate(() => window.vectorLab.getState()))!;
    const camera = (await page.evaluate(() => window.vectorLab.debug.camera()))!;
    expect(state.C).not.toEqual([1, 0, 0]);
    // A real drag gives unround numbers: they must survive the link bit for bit.
    expect((state.C as number[]).some((x) => !Number.isInteger(x * 4))).toBe(true);

    const link = await copied('copy-link');
    expect(link.startsWith(`${env.base}#demo=ray-sphere&state=`)).toBe(true);
    expect(link).toContain('&world=left&up=z&camera=');

    const other = await openPage(env, link);
    await other.page.waitForFunction(() => typeof window.vectorLab === 'object');
    await other.page.evaluate(() => window.vectorLab.idle());
    expect(await other.page.evaluate(() => window.vectorLab.getState())).toEqual(state);
    expect(await other.page.evaluate(() => window.vectorLab.getWorld())).toEqual({ handedness: 'left', up: 'z' });
    expectCameraClose((await other.page.evaluate(() => window.vectorLab.debug.camera()))!, camera);
    expect(await other.page.evaluate(() => window.vectorLab.notice())).toBeNull();
    expectClean(other);
    await other.context.close();
    expectClean();
  });

  it('the embed code is an iframe of embed.html with the same state and view', async () => {
    const state = await page.evaluate(() => window.vectorLab.getState());
    const camera = (await page.evaluate(() => window.vectorLab.debug.camera()))!;
    const code = await copied('copy-embed');
    expect(code).toMatch(/^<iframe src="[^"<>]+" title="Ray–sphere intersection — Vector Geometry Lab" width="100%" height="480" [^<>]*><\/iframe>$/);
    const src = code.match(/src="([^"]+)"/)![1].replace(/&amp;/g, '&');
    expect(src.startsWith(`${env.base}embed.html#demo=ray-sphere&state=`)).toBe(true);

    // Pasted into a course page: the iframe shows the same state and camera.
    const url = hostPage(env, 'host-snippet.html', html(`<h1>My course</h1>${code}`));
    const host = await openPage(env, url);
    const frame = await embedFrame(host.page, 'iframe');
    expect(await frame.evaluate(() => window.vectorLab.getState())).toEqual(state);
    expect(await frame.evaluate(() => window.vectorLab.getWorld())).toEqual({ handedness: 'left', up: 'z' });
    expectCameraClose((await frame.evaluate(() => window.vectorLab.debug.camera()))!, camera);
    expect(await frame.evaluate(() => window.vectorLab.notice())).toBeNull();
    expectClean(host);
    await host.context.close();
    expectClean();
  });
});

describe('export and import', () => {
  it('the PNG export is a valid, non-blank PNG of the canvas size: the picture on screen, labels included', async () => {
    await page.mouse.move(1, 1); // no hover tip
    await page.evaluate(() => window.vectorLab.idle());
    const size = await page.$eval('.vgl-canvas', (c) => ({ w: (c as HTMLCanvasElement).width, h: (c as HTMLCanvasElement).height }));
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="export-png"]')]);
    expect(download.suggestedFilename()).toBe('ray-sphere.png');
    const buf = readFileSync((await download.path())!);
    expect([...buf.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect(buf.toString('latin1', 12, 16)).toBe('IHDR');
    expect({ w: buf.readUInt32BE(16), h: buf.readUInt32BE(20) }).toEqual(size);
    const png = decodePng(buf);
    const s = pixelStats(png, BACKGROUND);
    expect(s.coloured).toBeGreaterThan(2000);
    expect(s.colours).toBeGreaterThan(40);

    // It is what the reader sees: compare with a screenshot of the canvas, away from the DOM
    // overlays (toolbar on top, help at the bottom left) — labels are drawn into the canvas.
    const box = (await page.locator('.vgl-canvas').boundingBox())!;
    const shot = decodePng(await page.screenshot({ clip: box }));
    const region = (img: DecodedPng) => crop(img, img.width * 0.55, 70, img.width * 0.45 - 4, img.height - 80);
    const a = region(png);
    const b = region(shot);
    expect([a.width, a.height]).toEqual([b.width, b.height]);
    let diff = 0;
    for (let i = 0; i < a.width * a.height; i++) {
      const d = Math.abs(a.data[i * a.channels] - b.data[i * b.channels]) + Math.abs(a.data[i * a.channels + 1] - b.data[i * b.channels + 1])
        + Math.abs(a.data[i * a.channels + 2] - b.data[i * b.channels + 2]);
      if (d > 30) diff++;
    }
    expect(diff / (a.width * a.height)).toBeLessThan(0.01);
    expect(await page.textContent('.vgl-share-status')).toContain('Saved ray-sphere.png');
    expectClean();
  });

  it('the JSON export re-imports to the same state, by the file picker and by drag-and-drop', async () => {
    const state = (await page.evaluate(() => window.vectorLab.getState()))!;
    const camera = (await page.evaluate(() => window.vectorLab.debug.camera()))!;
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="export-json"]')]);
    expect(download.suggestedFilename()).toBe('ray-sphere-state.json');
    const path = (await download.path())!;
    const text = readFileSync(path, 'utf8');
    const file = JSON.parse(text);
    expect(file).toMatchObject({ format: 'vector-geometry-lab-state', version: 1, demo: 'ray-sphere', state, world: { handedness: 'left', up: 'z' } });
    expectCameraClose(file.camera, camera);

    const defaults = async () => {
      await page.click('[data-action="reset"]');
      await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'right', up: 'y' }));
      expect(await page.evaluate(() => window.vectorLab.getState())).not.toEqual(state);
    };

    await defaults();
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('[data-action="import-json"]')]);
    await chooser.setFiles(path);
    await page.waitForFunction((s) => JSON.stringify(window.vectorLab.getState()) === s, JSON.stringify(state));
    expect(await page.evaluate(() => window.vectorLab.getWorld())).toEqual({ handedness: 'left', up: 'z' });
    expectCameraClose((await page.evaluate(() => window.vectorLab.debug.camera()))!, camera);
    expect(await page.evaluate(() => window.vectorLab.notice())).toBeNull();
    expect(await page.evaluate(() => document.querySelectorAll('input[type=file]').length)).toBe(0);

    await defaults();
    await drop(text, 'saved.json');
    await page.waitForFunction((s) => JSON.stringify(window.vectorLab.getState()) === s, JSON.stringify(state));
    expect(await page.evaluate(() => window.vectorLab.getWorld())).toEqual({ handedness: 'left', up: 'z' });
    expect(await page.$eval('#app', (e) => e.classList.contains('vgl-drop-target'))).toBe(false);
    // Undo goes back to the state before the import.
    expect(await page.evaluate(() => window.vectorLab.undo())).toBe(true);
    expect(await page.evaluate(() => window.vectorLab.getState())).not.toEqual(state);
    expectClean();
  });

  it('a file of another demo opens that demo; bad files only show a notice', async () => {
    const other = JSON.stringify({ format: 'vector-geometry-lab-state', version: 1, demo: 'dot-product', state: { u: [1, 2, 3], v: [4, 5, 6] } });
    await drop(other, 'dot.json');
    await page.waitForFunction(() => window.vectorLab.demo === 'dot-product');
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual({ u: [1, 2, 3], v: [4, 5, 6] });

    const state = await page.evaluate(() => window.vectorLab.getState());
    const evil = '<img src=x onerror="window.__pwned=1">';
    const bad: [string, RegExp][] = [
      [evil, /not valid JSON/],
      [JSON.stringify({ hello: 1 }), /not a Vector Geometry Lab state file/],
      [JSON.stringify({ format: 'vector-geometry-lab-state', version: 2, demo: 'dot-product', state: {} }), /newer version/],
      [JSON.stringify({ format: 'vector-geometry-lab-state', version: 1, demo: evil, state: {} }), /which does not exist/],
    ];
    for (const [content, pattern] of bad) {
      await drop(content, `${evil}.json`);
      await page.waitForFunction(() => window.vectorLab.notice() !== null);
      const notice = (await page.evaluate(() => window.vectorLab.notice()))!;
      expect(notice).toMatch(pattern);
      expect(notice).toContain(`${evil}.json`.slice(0, 40));
      expect(await page.isVisible('.vgl-notice')).toBe(true);
      expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(state);
      await page.click('.vgl-notice-close');
    }
    // Values that do not fit are ignored, like a link's: the file's good values over the defaults.
    await drop(JSON.stringify({ format: 'vector-geometry-lab-state', version: 1, demo: 'dot-product', state: { u: [1, 'x', 3], v: [0, 0, 7], [evil]: 1 } }), 'partly.json');
    await page.waitForFunction(() => window.vectorLab.notice() !== null);
    expect(await page.evaluate(() => window.vectorLab.notice())).toMatch(/Ignored 2 invalid values: u \(expected finite numbers\), <img/);
    const defaults = defaultState(demos.find((d) => d.id === 'dot-product')!);
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual({ ...defaults, v: [0, 0, 7] });
    expect(await page.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expectClean();
  });
});

/** Drops a file with `text` on the lab, as a real drag-and-drop from the desktop would. */
async function drop(text: string, name: string): Promise<void> {
  const dt = await page.evaluateHandle(([t, n]) => {
    const d = new DataTransfer();
    d.items.add(new File([t], n, { type: 'application/json' }));
    return d;
  }, [text, name] as const);
  for (const type of ['dragenter', 'dragover', 'drop']) await page.dispatchEvent('.vgl-stage', type, { dataTransfer: dt });
  await dt.dispose();
}
