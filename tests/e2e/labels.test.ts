// Scene labels in Chromium beyond the sweep (every demo's labels, default and preset, desktop and
// phone, are checked by demo-pages.test.ts with checks/labels.ts): no label lies across the
// arrows and lines of dot-product at rest (1280×800 and a 390×844 touch phone), nor across those
// of ray-sphere and projection during a real pointer drag (the segments projected by the test
// itself, label-segments.ts). Then: a real pointer drag of a vector drawn from a point shows the
// vector's value (v = ⟨…⟩) in its drag label, gone once the drag ends; switching cross-product to
// left-handed keeps the plane of a and b facing the viewer; a long label wraps on a phone; content
// out of view is said; the 2D demos keep every drag in their plane.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { cross, dot, length } from '../../src/core';
import { demos } from '../../src/demos/registry';
import { baseUrl, ConsoleCollector, launch, screenshot, showDemoState, type LabPage } from './harness';
import { circle, crossingsDuringDrag, labelCrossings, labelProblems, projectionChecked, straight } from './checks/labels';

const SIZES = [
  { name: 'desktop', viewport: { width: 1280, height: 800 }, touch: false },
  { name: 'phone', viewport: { width: 390, height: 844 }, touch: true },
] as const;

let browser: Browser;
const labs: LabPage[] = [];

beforeAll(async () => {
  browser = await launch();
});

afterAll(async () => {
  for (const l of labs) await l.context.close();
  await browser?.close();
});

/** A page of the lab at `size` (a phone: touch, mobile viewport). */
async function openAt(size: (typeof SIZES)[number]): Promise<LabPage> {
  const context = await browser.newContext({ viewport: size.viewport, deviceScaleFactor: 1, hasTouch: size.touch, isMobile: size.touch });
  const page = await context.newPage();
  const lab = { context, page, console: new ConsoleCollector(page) };
  labs.push(lab);
  await page.goto(`${baseUrl()}#demo=dot-product`);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
  return lab;
}

function showDemo(page: Page, id: string, preset: boolean): Promise<boolean> {
  return showDemoState(page, id, preset ? 'preset' : 'default');
}

for (const size of SIZES) {
  describe(`labels at ${size.viewport.width}×${size.viewport.height} (${size.name})`, () => {
    let lab: LabPage;
    beforeAll(async () => {
      lab = await openAt(size);
    });

    it('dot-product: no label lies across an arrow or a line (θ in the angle\'s opening)', async () => {
      const page = lab.page;
      await showDemo(page, 'dot-product', false);
      await projectionChecked(page, ['u', 'v']);
      expect(await labelCrossings(page)).toEqual([]);
      await screenshot(page, `labels-dot-product-${size.viewport.width}`);
      expect(lab.console.problems()).toEqual([]);
    });
  });
}

describe('labels while dragging and in other worlds', () => {
  let lab: LabPage;
  beforeAll(async () => {
    lab = labs[0] ?? (await openAt(SIZES[0]));
  });

  it('ray-sphere: while P0 is dragged, no label lies across the ray, the radius or an arrow', async () => {
    const page = lab.page;
    await showDemo(page, 'ray-sphere', false);
    await projectionChecked(page, ['P0', 'C']);
    expect(await labelCrossings(page)).toEqual([]);
    const along = await crossingsDuringDrag(page, 'P0', straight(120, 40));
    const around = await crossingsDuringDrag(page, 'P0', circle(50));
    expect([...along.texts, ...around.texts].some((t) => t.startsWith('far root'))).toBe(true);
    expect([...along.problems, ...around.problems]).toEqual([]);
    expect(await labelProblems(page)).toEqual([]);
  });

  it('projection: while B and A are dragged, p = proj_A B and the other labels lie off the arrows and the line of A', async () => {
    const page = lab.page;
    await showDemo(page, 'projection', false);
    await projectionChecked(page, ['A', 'B']);
    expect(await labelCrossings(page)).toEqual([]);
    const b = await crossingsDuringDrag(page, 'B', straight(120, 60));
    const a = await crossingsDuringDrag(page, 'A', circle(60));
    expect([...a.texts, ...b.texts]).toContain('p = proj_A B');
    expect([...b.problems, ...a.problems]).toEqual([]);
    expect(await labelProblems(page)).toEqual([]);
  });

  it('the drag label of a vector drawn from a point shows the vector, and goes away after the drag', async () => {
    const page = lab.page;
    await showDemo(page, 'distance-point-line', false);
    const v = (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.name === 'v')!;
    expect(v.visible).toBe(true);
    await page.mouse.move(v.x, v.y);
    await page.mouse.down();
    const seen: string[] = [];
    for (let i = 1; i <= 4; i++) {
      await page.mouse.move(v.x + 12 * i, v.y - 6 * i, { steps: 2 });
      await page.evaluate(() => window.vectorLab.idle());
      const state = (await page.evaluate(() => window.vectorLab.getState()))!;
      const texts = (await page.evaluate(() => window.vectorLab.debug.labelRects())).map((r) => r.text);
      const drag = texts.find((t) => t.startsWith('v = ⟨'));
      expect(drag, `a label "v = ⟨…⟩" among ${JSON.stringify(texts)}`).toBeDefined();
      const shown = drag!.slice(5, -1).split(', ').map((s) => Number(s.replace('−', '-')));
      const value = state.v as number[];
      expect(shown).toHaveLength(3);
      shown.forEach((x, k) => expect(x).toBeCloseTo(value[k], 1));
      expect(drag).not.toContain('-'); // a real minus sign
      seen.push(drag!);
    }
    expect(new Set(seen).size).toBeGreaterThan(1); // it follows the drag
    await page.mouse.up();
    await page.mouse.move(5, 400);
    await page.evaluate(() => window.vectorLab.idle());
    const after = (await page.evaluate(() => window.vectorLab.debug.labelRects())).map((r) => r.text);
    expect(after.filter((t) => t.startsWith('v = ') || t.startsWith('v — '))).toEqual([]);
    expect(lab.console.problems()).toEqual([]);
  });

  it('left-handed cross-product: the plane of a and b still faces the viewer, from the same side', async () => {
    const page = lab.page;
    await showDemo(page, 'cross-product', false);
    const view = async () => {
      const { camera, world } = await page.evaluate(() => ({ camera: window.vectorLab.debug.camera()!, world: window.vectorLab.getWorld() }));
      const d = camera.position.map((x, i) => x - camera.target[i]);
      // three.js → math coordinates (y up): left-handed mirrors z.
      return world.handedness === 'left' ? [d[0], d[1], -d[2]] : d;
    };
    const state = (await page.evaluate(() => window.vectorLab.getState()))!;
    const n = cross(state.a as [number, number, number], state.b as [number, number, number]);
    const facing = (d: number[]) => dot(d as [number, number, number], n) / (length(d as [number, number, number]) * length(n));
    const right = facing(await view());
    await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'left' }));
    await page.evaluate(() => window.vectorLab.idle());
    const left = facing(await view());
    await screenshot(page, 'labels-cross-product-left-1280');
    // The view direction is at more than 20° from the plane of a and b, on the same side as right-handed.
    expect(Math.abs(left)).toBeGreaterThan(Math.sin((20 * Math.PI) / 180));
    expect(Math.sign(left)).toBe(Math.sign(right));
    expect(await labelProblems(page)).toEqual([]);
    await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'right' }));
  });

  it('a label wider than the phone canvas wraps inside it', async () => {
    const phone = labs[1] ?? (await openAt(SIZES[1]));
    const page = phone.page;
    await page.evaluate(() => window.vectorLab.debug.registerDemo({
      id: 'long-label', title: 'A long label (test demo)', part: 1, topics: [0], explanation: 'One label longer than a phone is wide.', dim: 3, inputs: [],
      compute: () => null,
      draw: () => [
        { kind: 'point' as const, at: [1, 1, 0], label: 'a point whose label goes on and on, longer than any phone is wide, so it must wrap' },
        { kind: 'label' as const, at: [-1, 0, 0], text: 'short' },
      ],
      formula: () => ({ lines: [] }),
      describe: () => 'A point with a long label, and a short label.',
      readouts: () => ({}),
    }));
    await showDemo(page, 'long-label', false);
    const one = (await page.evaluate(() => window.vectorLab.debug.labelRects())).find((r) => r.text === 'short')!;
    const long = (await page.evaluate(() => window.vectorLab.debug.labelRects())).find((r) => r.text.startsWith('a point'))!;
    expect(long.height).toBeGreaterThan(1.8 * one.height); // two lines or more
    expect(await labelProblems(page)).toEqual([]);
    await screenshot(page, 'labels-long-label-390');
  });

  it('says when content left the view: a state set from outside is framed again, a zoom can leave it, a fit brings it back', async () => {
    const page = lab.page;
    await showDemo(page, 'dot-product', false);
    expect(await page.evaluate(() => window.vectorLab.debug.contentInView())).toBe(true);
    // The shell frames a state set from outside again when its content left the view.
    await page.evaluate(() => window.vectorLab.setState({ u: [60, 0, 0] }));
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(() => window.vectorLab.debug.contentInView())).toBe(true);
    // Zooming far in with the wheel (a user's own camera move) leaves content out of view.
    const c = await page.evaluate(() => {
      const r = document.querySelector('canvas.vgl-canvas')!.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    });
    await page.mouse.move(c.x, c.y);
    for (let i = 0; i < 25; i++) await page.mouse.wheel(0, -600);
    await page.waitForTimeout(300);
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(() => window.vectorLab.debug.contentInView())).toBe(false);
    await page.evaluate(() => window.vectorLab.fitView());
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(() => window.vectorLab.debug.contentInView())).toBe(true);
    expect(await labelProblems(page)).toEqual([]);
  });

  it('2D demos keep every drag in their plane', async () => {
    const page = lab.page;
    for (const demo of demos.filter((d) => d.dim === 2)) {
      await showDemo(page, demo.id, false);
      // Two handles per demo: one dragged freely, one with Shift (a 3D world's horizontal plane; still z = 0 in 2D).
      const handles = (await page.evaluate(() => window.vectorLab.handles())).filter((x) => x.visible).slice(0, 2);
      for (const [k, h] of handles.entries()) {
        await page.mouse.move(h.x, h.y);
        await page.mouse.down();
        if (k === 1) await page.keyboard.down('Shift');
        await page.mouse.move(h.x + 25, h.y - 20, { steps: 2 });
        if (k === 1) await page.keyboard.up('Shift');
        await page.mouse.up();
        const value = (await page.evaluate(() => window.vectorLab.getState()))![h.name] as number[];
        expect(value, `${demo.id} ${h.name}`).toHaveLength(2);
        expect(value.every(Number.isFinite)).toBe(true);
      }
      const drawn = await page.evaluate(() => window.vectorLab.debug.drawables());
      const zs = JSON.stringify(drawn).match(/\[-?[\d.e]+,-?[\d.e]+,(-?[\d.e]+)\]/g) ?? [];
      expect(zs.filter((t) => !/,0\]$/.test(t)), `${demo.id}: 3D points off z = 0`).toEqual([]);
    }
    expect(lab.console.problems()).toEqual([]);
  });
});
