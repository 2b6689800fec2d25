// The demo panel's details at every size — the lab page at 1280×800, on a 390×844 touch phone,
// and embed.html in a 640×400 iframe inside a page that scrolls, one page per size: a new demo's
// panel starts at the top, formula rows fit after a drag, matrices are shown as rows, readouts
// are cleaned; and the stage: what a deep link loads before and after its first frame. (Every
// demo's panel in its default and preset state is measured by demo-pages.test.ts, with
// checks/layout.ts.)
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Frame, Page } from 'playwright-core';
import { embedFrame, hostPage, html, startEmbedEnv, type EmbedEnv } from './embed-harness';
import { ConsoleCollector } from './harness';
import { probePanel } from './checks/layout';

type Size = 'desktop' | 'phone' | 'embed';

let env: EmbedEnv;
const contexts: BrowserContext[] = [];
const consoles: ConsoleCollector[] = [];

/** Records the time of the page's (and its frames') first WebGL draw call, and keeps every resource timing. */
function recordFirstDraw(): void {
  const w = window as unknown as { __firstDraw: number | null };
  w.__firstDraw = null;
  performance.setResourceTimingBufferSize(2000);
  for (const C of [WebGLRenderingContext, WebGL2RenderingContext]) {
    for (const fn of ['drawArrays', 'drawElements'] as const) {
      const proto = C.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
      const orig = proto[fn];
      proto[fn] = function (this: unknown, ...a: unknown[]) {
        w.__firstDraw ??= performance.now();
        return orig.apply(this, a);
      };
    }
  }
}

/** A new context (with the first-draw recorder) and page at `url`. */
async function open(url: string, viewport: { width: number; height: number }, touch = false): Promise<Page> {
  const context = await env.browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: touch, isMobile: touch });
  contexts.push(context);
  await context.addInitScript(recordFirstDraw);
  const page = await context.newPage();
  page.setDefaultTimeout(60_000);
  consoles.push(new ConsoleCollector(page));
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return page;
}
const targets = new Map<Size, Page | Frame>();
/** What the lab page and the embed loaded, and when, up to the end of their deep link's start. */
let deepLink: { firstDraw: number | null; resources: { name: string; start: number }[] }[] = [];
/** The same for a deep link to the ray tracer (its ray tree's code comes after the first frame), with its readouts once idle. */
let tracerLink: { firstDraw: number | null; resources: { name: string; start: number }[]; readouts: Record<string, unknown> | null } | null = null;

beforeAll(async () => {
  env = await startEmbedEnv();
  const host = hostPage(env, 'layout-host.html', html(`
    <p style="height: 300px">Course text above the figure.</p>
    <iframe id="f" src="./embed.html#demo=handedness" style="width: 640px; height: 400px; border: 0"></iframe>
    <p style="height: 2000px">More course text.</p>`));
  const [desktop, phone, embed, tracer] = await Promise.all([
    open(`${env.base}index.html#demo=handedness`, { width: 1280, height: 800 }),
    open(`${env.base}index.html#demo=handedness`, { width: 390, height: 844 }, true),
    open(host, { width: 800, height: 700 }),
    open(`${env.base}index.html#demo=ray-tracer`, { width: 1280, height: 800 }),
  ]);
  for (const p of [desktop, phone, tracer]) {
    await p.waitForFunction(() => typeof window.vectorLab === 'object');
    await p.evaluate(() => window.vectorLab.idle());
  }
  targets.set('desktop', desktop);
  targets.set('phone', phone);
  targets.set('embed', await embedFrame(embed, '#f'));
  deepLink = await Promise.all([desktop, targets.get('embed')!].map((t) => t.evaluate(() => ({
    firstDraw: (window as unknown as { __firstDraw: number | null }).__firstDraw,
    resources: performance.getEntriesByType('resource').map((e) => ({ name: e.name, start: e.startTime })),
  }))));
  tracerLink = await tracer.evaluate(() => ({
    firstDraw: (window as unknown as { __firstDraw: number | null }).__firstDraw,
    resources: performance.getEntriesByType('resource').map((e) => ({ name: e.name, start: e.startTime })),
    readouts: window.vectorLab.readouts(),
  }));
  await tracer.context().close();
}, 180_000);

afterAll(async () => {
  for (const c of contexts) await c.close();
  await env?.close();
});

describe('panel details', () => {
  it('opening a demo starts its panel at the top (desktop and phone)', async () => {
    for (const size of ['desktop', 'phone'] as const) {
      const page = targets.get(size)!;
      const top = await page.evaluate(() => {
        window.vectorLab.show('ray-sphere');
        for (const s of document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')) s.scrollTop = s.scrollHeight;
        const scrolled = Math.max(...[...document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')].map((s) => s.scrollTop));
        window.vectorLab.show('line-line');
        const after = [...document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')].map((s) => s.scrollTop);
        return { scrolled, after };
      });
      expect(top.scrolled, size).toBeGreaterThan(100);
      expect(top.after, size).toEqual([0, 0]);
    }
  });

  it('after a real drag, every formula row still fits its panel (desktop and phone)', async () => {
    for (const size of ['desktop', 'phone'] as const) {
      const page = targets.get(size) as Page;
      await page.evaluate(() => {
        window.vectorLab.show('projection');
        return window.vectorLab.idle();
      });
      for (const name of ['B', 'A']) {
        const h = await page.evaluate((n) => window.vectorLab.handles().find((x) => x.name === n)!, name);
        expect(h.visible, `${size}: ${name} on screen`).toBe(true);
        await page.mouse.move(h.x, h.y);
        await page.mouse.down();
        for (let i = 1; i <= 8; i++) await page.mouse.move(h.x - 9 * i, h.y + 4 * i);
        await page.mouse.up();
      }
      await page.evaluate(() => window.vectorLab.idle());
      const p = await page.evaluate(probePanel);
      expect(p.wide, size).toEqual([]);
      expect(p.broken, size).toEqual([]);
    }
  });

  it('wheeling the panel past its end, or Space with nothing focused, never scrolls the page (the header stays)', async () => {
    const page = targets.get('desktop') as Page;
    await page.evaluate(() => {
      window.vectorLab.show('ray-tracer');
      return window.vectorLab.idle();
    });
    const panel = (await page.locator('.vgl-panel').boundingBox())!;
    await page.mouse.move(panel.x + panel.width / 2, panel.y + panel.height / 2);
    for (let i = 0; i < 12; i++) await page.mouse.wheel(0, 900);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Space');
    await page.waitForTimeout(200);
    const r = await page.evaluate(() => ({
      y: scrollY,
      header: Math.round(document.querySelector('.vgl-header')!.getBoundingClientRect().top),
      panel: (() => { const p = document.querySelector('.vgl-panel')!; return p.scrollTop + p.clientHeight >= p.scrollHeight - 1; })(),
    }));
    expect(r).toEqual({ y: 0, header: 0, panel: true });
  });

  it('two rotations by 0.5 rad: no matrix entry breaks across lines (desktop and phone)', async () => {
    for (const size of ['desktop', 'phone'] as const) {
      const page = targets.get(size) as Page;
      await page.evaluate(() => {
        window.vectorLab.show('matrix-transform', { T1: 'rotateX', a1: 0.5, T2: 'rotateZ', a2: 0.5 });
        return window.vectorLab.idle();
      });
      const p = await page.evaluate(probePanel);
      expect(p.broken, size).toEqual([]);
      expect(p.page, size).toEqual([]);
    }
  });

  it('matrices are shown as rows; the readouts API keeps the flat numbers', async () => {
    const page = targets.get('desktop')!;
    const r = await page.evaluate(() => {
      window.vectorLab.show('matrix-transform');
      const cell = document.querySelector('.vgl-readouts tr[data-name="T1"] .vgl-readout-value');
      const rows = [...(cell?.querySelectorAll('.vgl-matrix tr') ?? [])].map((tr) => [...tr.children].map((td) => td.textContent));
      return { rows, api: window.vectorLab.readouts()?.T1 };
    });
    expect(r.rows).toHaveLength(4);
    expect(r.rows.every((row) => row.length === 4)).toBe(true);
    expect(r.rows[3]).toEqual(['0', '0', '0', '1']);
    expect(r.api).toHaveLength(16);
  });

  it('readouts are cleaned relative to the state’s magnitude, tuples to their own; the API keeps the raw numbers', async () => {
    const page = targets.get('desktop')!;
    const r = await page.evaluate(() => {
      // A state of magnitude 180 (degrees): 1e−9 is noise at that scale (not at 1), and so is cos 90° in a unit tuple.
      const text = { describe: () => 'Noisy readouts.' };
      window.vectorLab.debug.registerDemo({
        ...text,
        id: 'noisy-readouts', title: 'Noisy readouts', part: 1, topics: [1], explanation: 'Rounding noise.', dim: 3,
        inputs: [{ name: 'angle', description: 'degrees', kind: 'scalar', default: 180, min: 0, max: 360, step: 1 }],
        compute: () => null, draw: () => [], formula: () => ({ lines: [] }),
        readouts: () => ({ 'θ°': 1e-9, 'x′': [6.123233995736766e-17, 0, -1], small: 0.0003 }),
      });
      window.vectorLab.show('noisy-readouts');
      const shown = Object.fromEntries([...document.querySelectorAll('.vgl-readouts tr')].map((tr) => [tr.getAttribute('data-name'), tr.querySelector('td')?.textContent]));
      return { raw: window.vectorLab.readouts()!, shown };
    });
    expect(r.shown).toEqual({ 'θ°': '0', 'x′': '(0, 0, −1)', small: '3e−4' });
    expect(r.raw['θ°']).toBe(1e-9);
    expect((r.raw['x′'] as number[])[0]).toBe(6.123233995736766e-17);
  });
});

describe('the stage', () => {
  it('a deep link (lab page and embed) draws its demo before it requests KaTeX, lil-gui or the other demos', () => {
    for (const [i, where] of ['lab page', 'embed'].entries()) {
      const { firstDraw, resources } = deepLink[i];
      expect(firstDraw, `${where}: drew a frame`).not.toBeNull();
      const later = resources.filter((r) => /\/(katex|gui-panel|registry)[^/]*\.(js|css)$/.test(r.name));
      expect(later.map((r) => r.name.split('/').pop()!.split('-')[0]).sort(), where).toEqual(expect.arrayContaining(['gui', 'katex', 'registry']));
      for (const r of later) expect(r.start, `${where}: ${r.name} requested after the first frame`).toBeGreaterThan(firstDraw!);
    }
  });

  it('a deep link without task= requests the task machinery, the orbit controls, the toolbar, the formula panel, Share & export, the state-file and PNG code, the embed’s postMessage code and the API only after its first frame (the embed: no task chunk at all)', () => {
    const file = (r: { name: string }) => r.name.split('/').pop()!;
    for (const [i, where] of ['lab page', 'embed'].entries()) {
      const { firstDraw, resources } = deepLink[i];
      const chunk = /^(task-control|xapi|OrbitControls|toolbar|formula-panel|share-actions|lab-files|files|messages|traced-image-api|api)-[\w-]+\.js$/;
      const deferred = resources.filter((r) => chunk.test(file(r)));
      for (const r of deferred) expect(r.start, `${where}: ${file(r)} requested after the first frame`).toBeGreaterThan(firstDraw!);
      const kinds = deferred.map((r) => file(r).match(chunk)![1]);
      // window.vectorLab (the API) was there, and its idle() waited for the orbit controls (and the lab page's Share & export): they came, after the frame.
      // The state-file and PNG code (state-io, export) comes with Share & export on the lab page, and just after the first frame in the embed (its instance's toPNG / exportState / importState),
      // as does the embed's postMessage code (its parent's messages wait until then).
      expect(kinds, where).toEqual(expect.arrayContaining(where === 'lab page' ? ['api', 'OrbitControls', 'toolbar', 'formula-panel', 'share-actions', 'lab-files', 'files'] : ['api', 'OrbitControls', 'toolbar', 'formula-panel', 'lab-files', 'files', 'messages']));
      if (where === 'lab page') expect(kinds, `${where}: no postMessage code`).not.toContain('messages');
      if (where === 'embed') expect(kinds.filter((k) => k === 'task-control' || k === 'xapi' || k === 'share-actions'), `${where}: no task, no Share & export`).toEqual([]);
      expect(kinds, `${where}: not the ray tracer's helpers`).not.toContain('traced-image-api');
    }
  });

  it('a deep link to the ray tracer requests its ray tree’s code (tracer-trace) only after its first frame; once idle, the readouts have the tree', () => {
    const { firstDraw, resources, readouts } = tracerLink!;
    expect(firstDraw, 'drew a frame').not.toBeNull();
    const trace = resources.filter((r) => /\/tracer-trace-[\w-]+\.js$/.test(r.name));
    expect(trace, 'the tracer-trace chunk was requested').toHaveLength(1);
    expect(trace[0].start, 'tracer-trace requested after the first frame').toBeGreaterThan(firstDraw!);
    expect(readouts?.object, 'the picked pixel’s hit (the mirror sphere)').toBe(2);
    expect(readouts?.bounces).toBe(2);
  });

  it('the help can be folded away, and stays folded after a reload', async () => {
    const page = targets.get('desktop') as Page;
    await page.evaluate(() => window.vectorLab.show('dot-product'));
    const body = page.locator('.vgl-help-body');
    expect(await body.isVisible()).toBe(true);
    await page.click('[data-action="help"]');
    expect(await body.isVisible()).toBe(false);
    await page.reload();
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.locator('.vgl-help').isVisible()).toBe(true);
    expect(await body.isVisible()).toBe(false);
    await page.click('[data-action="help"]');
    expect(await body.isVisible()).toBe(true);
  });

  it('the drag tools and the help show only while the demo has a handle', async () => {
    const page = targets.get('desktop') as Page;
    const shown = () => page.evaluate(() => ({
      drag: (document.querySelector('[data-group="drag"]') as HTMLElement).offsetParent !== null,
      help: (document.querySelector('.vgl-help') as HTMLElement).offsetParent !== null,
    }));
    await page.evaluate(() => {
      const text = { describe: () => 'A slider and nothing to drag.' };
      window.vectorLab.debug.registerDemo({
        ...text,
        id: 'no-handles', title: 'No handles', part: 1, topics: [1], explanation: 'Only a slider.', dim: 3,
        inputs: [{ name: 'k', description: 'a number', kind: 'scalar', default: 1, min: 0, max: 2, step: 0.1 }],
        compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}),
      });
      window.vectorLab.show('no-handles');
    });
    expect(await shown()).toEqual({ drag: false, help: false });
    await page.evaluate(() => window.vectorLab.show('dot-product'));
    expect(await shown()).toEqual({ drag: true, help: true });
    // determinant: w's handle comes and goes with the mode, the tools stay (u and v remain).
    await page.evaluate(() => window.vectorLab.show('determinant', { mode: '2D' }));
    expect(await shown()).toEqual({ drag: true, help: true });
  });

  it('a state set from outside that leaves the view is framed again; one inside it keeps the camera', async () => {
    for (const size of ['desktop', 'phone', 'embed'] as const) {
      const t = targets.get(size)!;
      await t.evaluate(() => {
        window.vectorLab.show('dot-product');
        return window.vectorLab.idle();
      });
      const cam0 = await t.evaluate(() => window.vectorLab.debug.camera()!.position);
      await t.evaluate(() => window.vectorLab.setState({ u: [3.2, 1, 0] }));
      expect(await t.evaluate(() => window.vectorLab.debug.camera()!.position), `${size}: a small change keeps the camera`).toEqual(cam0);
      await t.evaluate(() => window.vectorLab.setState({ u: [40, -25, 10] }));
      await t.evaluate(() => window.vectorLab.idle());
      const u = await t.evaluate(() => window.vectorLab.handles().find((h) => h.name === 'u')!);
      expect(u.visible, `${size}: u is back in view`).toBe(true);
    }
  });

  it('labels keep clear of the toolbar and the help (where the scene reports its labels)', async () => {
    for (const size of ['desktop', 'phone'] as const) {
      const page = targets.get(size) as Page;
      const r = await page.evaluate(async () => {
        const debug = window.vectorLab.debug;
        const covered = [...document.querySelectorAll<HTMLElement>('.vgl-toolbar > .vgl-toolgroup, .vgl-toolbar-more > .vgl-toolgroup, .vgl-help')]
          .filter((e) => e.offsetParent !== null).map((e) => e.getBoundingClientRect());
        const bad: string[] = [];
        for (const id of ['dot-product', 'ray-sphere', 'handedness']) {
          window.vectorLab.show(id);
          await window.vectorLab.idle();
          for (const l of debug.labelRects()) {
            if (l.hidden) continue;
            for (const c of covered) {
              if (l.x < c.right && l.x + l.width > c.left && l.y < c.bottom && l.y + l.height > c.top) bad.push(`${id}: “${l.text}” under ${Math.round(c.left)},${Math.round(c.top)}`);
            }
          }
        }
        return bad;
      });
      expect(r, size).toEqual([]);
    }
  });

  it('no console errors', () => {
    expect(consoles.flatMap((c) => c.problems())).toEqual([]);
  });
});
