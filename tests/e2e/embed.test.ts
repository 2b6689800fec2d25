// Embedding, in Chromium, with the built dist/ served from a sub-folder (/courses/geometry/) and
// every other origin refused: the sample course page's three demos (iframe, <vector-lab>,
// mount + slider) render and stay independent; a host page's setState moves the scene and the
// readouts; destroy() leaves no canvas, WebGL context or listener behind (20 mounts); several
// mounts on one page; the custom element follows its attributes; postMessage get / set / change
// across the iframe with malformed messages ignored, and those sent before its code is in answered
// in order after ready; the embed options; and an embed does not
// take the page's wheel until clicked.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { outDir } from './global-setup';
import { serveStatic } from './static-server';
import { defaultState } from '../../src/shell/state/state';
import { loadDemoCodes } from '../../src/demos/load';
import { demos } from '../../src/demos/registry';
import type { DemoState } from '../../src/demos/types';
import { formatReadout } from '../../src/shell/panel/format';
import { decodePng, pixelStats } from './png';
import { embedFrame, embedSuite, hostPage, html, idleAll, openPage, PREFIX, type EmbedEnv, type OpenPage } from './embed-harness';

const BACKGROUND = [0xf8, 0xfa, 0xfc] as const;

/** What the demo module computes in Node for `changes` over its defaults (the browser must agree). */
function expected(id: string, changes: Record<string, unknown>): Record<string, unknown> {
  const demo = demos.find((d) => d.id === id)!;
  const state = { ...defaultState(demo), ...changes } as DemoState;
  return JSON.parse(JSON.stringify(demo.readouts(state, demo.compute(state))));
}

// WebGL runs on the CPU (SwiftShader) and the machine may be shared: these tests get more time.
vi.setConfig({ testTimeout: 300_000, hookTimeout: 300_000 });

const suite = embedSuite();
let env: EmbedEnv;
// The full result in Node too (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

beforeAll(() => {
  env = suite.env();
});

async function open(url: string, opts?: Parameters<typeof openPage>[2]): Promise<OpenPage> {
  return suite.track(await openPage(env, url, opts));
}

function expectClean(o: OpenPage): void {
  expect(o.console.problems()).toEqual([]);
  expect(o.foreign).toEqual([]);
}

/** Pixel statistics of a PNG data URL. */
function statsOf(dataUrl: string) {
  expect(dataUrl).toMatch(/^data:image\/png;base64,/);
  return pixelStats(decodePng(Buffer.from(dataUrl.split(',')[1], 'base64')), BACKGROUND);
}

/**
 * The canvas (of a mount / element inside `selector`) as the page shows it, a PNG data URL: a
 * screenshot of it, since the lab's canvas keeps no drawing buffer to read back (a page that
 * reads it asks for `preserveDrawingBuffer`).
 */
async function canvasPng(target: Page | Frame, selector: string): Promise<string> {
  const png = await target.locator(`${selector} canvas.vgl-canvas`).screenshot();
  return `data:image/png;base64,${png.toString('base64')}`;
}

/** An element's picture from its own toPNG() (the same state gives the same bytes), base64. */
async function pngOfLab(element: Element): Promise<string> {
  const blob = await (element as unknown as { toPNG(): Promise<Blob | null> }).toPNG();
  const bytes = new Uint8Array(await blob!.arrayBuffer());
  let text = '';
  for (const b of bytes) text += String.fromCharCode(b);
  return btoa(text);
}

function readout(target: Page | Frame, selector: string, name: string): Promise<string> {
  return target.$eval(`${selector} .vgl-readouts tr[data-name="${name}"] td`, (td) => td.textContent ?? '');
}

const LIB = `<script type="module">import * as lib from './lib/index.js'; window.lib = lib; window.libReady = true;</script>`;

declare global {
  interface Window {
    lib: typeof import('../../src/lib/index');
    libReady: boolean;
    msgs: { data: any; fromFrame: boolean }[];
    __pwned?: number;
  }
}

describe('the sample course page (examples/course-page.html)', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;

  beforeAll(async () => {
    o = await open(`${env.base}examples/course-page.html`);
    page = o.page;
    frame = await embedFrame(page, '#dot-frame');
    await page.waitForFunction(() => document.querySelectorAll('.vgl-canvas').length === 2);
    await idleAll(page, '#sphere-demo');
    await page.waitForFunction(() => document.querySelector('#line-demo .katex') !== null);
  });

  it('renders its three demos (iframe, custom element, mount), fonts and all, from the sub-folder', async () => {
    for (const [target, sel] of [[frame, 'body'], [page, '#sphere-demo'], [page, '#line-demo']] as const) {
      const s = statsOf(await canvasPng(target, sel));
      expect(s.coloured, sel).toBeGreaterThan(800);
      expect(s.colours, sel).toBeGreaterThan(20);
    }
    expect(await frame.evaluate(() => window.vectorLab.demo)).toBe('dot-product');
    expect(await page.$eval('#sphere-demo', (e) => (e as any).getState().r)).toBe(2);
    expect(await readout(page, '#line-demo', 't')).toBe('1.5');
    // The iframe has no panel (panel=none); the other two show formula and values.
    expect(await frame.isVisible('.vgl-panel')).toBe(false);
    expect(await page.isVisible('#line-demo .vgl-panel')).toBe(true);
    // KaTeX typeset with its own fonts, loaded from the library next to index.js.
    expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
    const fonts = env.server.requests.filter((r) => r.includes('/KaTeX_'));
    expect(fonts.some((r) => r.startsWith(`${PREFIX}lib/katex/fonts/`))).toBe(true);
    expect(env.server.requests.every((r) => r.startsWith(PREFIX))).toBe(true);
    // The iframe's change messages reach the page.
    await page.waitForFunction(() => document.getElementById('dot-live')!.textContent!.includes('u · v = 5'));
    expectClean(o);
  });

  it('the slider drives the mounted demo through setState; the other two do not move', async () => {
    const before = {
      frame: await frame.evaluate(() => window.vectorLab.getState()),
      element: await page.$eval('#sphere-demo', (e) => (e as any).getState()),
      elementPng: await page.$eval('#sphere-demo', pngOfLab),
      linePng: await canvasPng(page, '#line-demo'),
      p: await readout(page, '#line-demo', 'p'),
    };
    await page.focus('#t-slider');
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight'); // 1.5 + 10 × 0.05
    await page.waitForFunction(() => document.querySelector('#line-demo tr[data-name="t"] td')?.textContent === '2');
    await page.evaluate(() => new Promise(requestAnimationFrame));
    expect(await page.textContent('#t-value')).toBe('2');
    // p = P + t v, as the demo module computes it in Node
    const p = formatReadout(expected('line-ray', { t: 2 }).p as number[]);
    expect(await readout(page, '#line-demo', 'p')).toBe(p);
    expect(before.p).not.toBe(p);
    expect(await canvasPng(page, '#line-demo')).not.toBe(before.linePng);
    expect(await frame.evaluate(() => window.vectorLab.getState())).toEqual(before.frame);
    expect(await page.$eval('#sphere-demo', (e) => (e as any).getState())).toEqual(before.element);
    expect(await page.$eval('#sphere-demo', pngOfLab)).toBe(before.elementPng);
    expectClean(o);
  });

  it('a drag in the iframe changes only the iframe, and the page hears of it', async () => {
    const line = await page.$eval('#line-demo .vgl-readouts', (t) => t.textContent);
    const element = await page.$eval('#sphere-demo', (e) => (e as any).getState());
    await page.locator('#dot-frame').scrollIntoViewIfNeeded(); // the screenshots above may have scrolled it away
    const box = (await page.locator('#dot-frame').boundingBox())!;
    const [u] = await frame.evaluate(() => window.vectorLab.handles());
    expect(u.visible).toBe(true);
    const x = box.x + u.x;
    const y = box.y + u.y;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + i * 6, y - i * 5);
    await page.mouse.up();
    const after = await frame.evaluate(() => window.vectorLab.getState()!);
    expect(after.u).not.toEqual([3, 1, 0]);
    await page.waitForFunction((uu) => document.getElementById('dot-live')!.textContent!.includes(`u = (${(uu as number[]).join(', ')})`), after.u);
    expect(await page.$eval('#line-demo .vgl-readouts', (t) => t.textContent)).toBe(line);
    expect(await page.$eval('#sphere-demo', (e) => (e as any).getState())).toEqual(element);
    expectClean(o);
  });
});

describe('mount() in a host page', () => {
  let o: OpenPage;
  let page: Page;

  beforeAll(async () => {
    const url = hostPage(env, 'host-mount.html', html(`
      <p id="intro">A host page.</p>
      <div id="a" style="width: 720px; height: 420px">fallback A</div>
      <div id="b" style="width: 720px; height: 420px"></div>
      <div id="c" style="width: 720px; height: 420px"></div>
      ${LIB}`));
    o = await open(url);
    page = o.page;
    await page.waitForFunction(() => window.libReady === true);
  });

  it('importing lib/index.js has no global effect: no element defined, no stylesheet until a mount; defineVectorLab() defines it', async () => {
    const r = await page.evaluate(() => ({
      element: customElements.get('vector-lab') ?? null,
      links: document.querySelectorAll('link[data-vector-lab-style]').length,
      exports: Object.keys(window.lib).sort(),
    }));
    expect(r).toEqual({ element: null, links: 0, exports: ['defineVectorLab', 'demos', 'mount'] });
    const defined = await page.evaluate(() => {
      const cls = window.lib.defineVectorLab('host-lab');
      return { same: cls === customElements.get('host-lab'), again: window.lib.defineVectorLab('host-lab') === cls, plain: customElements.get('vector-lab') ?? null };
    });
    expect(defined).toEqual({ same: true, again: true, plain: null });
  });

  it('a host-page setState moves the scene and the readouts; on("change") reports it', async () => {
    const r = await page.evaluate(async () => {
      const lab = window.lib.mount(document.getElementById('a')!, { demo: 'line-ray' });
      (window as any).labA = lab;
      await lab.idle();
      const events: unknown[] = [];
      lab.on('change', (e) => events.push(e.state?.t));
      const png0 = URL.createObjectURL((await lab.toPNG())!);
      const before = lab.readouts();
      const res = lab.setState({ t: -2, bogus: 1, P: [1, 'x', 2] });
      await lab.idle();
      const png1 = URL.createObjectURL((await lab.toPNG())!);
      const text = document.querySelector('#a tr[data-name="p"] td')!.textContent;
      return { before, after: lab.readouts(), res, events, text, state: lab.getState(), png0, png1, notice: lab.notice() };
    });
    expect(r.before!.t).toBe(1.5);
    expect(r.after!.t).toBe(-2);
    const p = expected('line-ray', { t: -2 }).p as number[];
    expect(r.after!.p).toEqual(p); // P − 2 v
    expect(r.after!.p).not.toEqual(r.before!.p);
    expect(r.text).toBe(formatReadout(p));
    expect(r.res.applied).toEqual(['t']);
    expect(r.res.rejected.map((x) => x.name).sort()).toEqual(['P', 'bogus']);
    expect(r.events).toEqual([-2]);
    expect(r.notice).toBeNull(); // setState reports refusals to its caller, not to the reader
    const pngs = await page.evaluate(async ([a, b]) => Promise.all([a, b].map(async (u) => {
      const buf = await (await fetch(u as string)).arrayBuffer();
      return btoa(String.fromCharCode(...new Uint8Array(buf)));
    })), [r.png0, r.png1]);
    const s0 = pixelStats(decodePng(Buffer.from(pngs[0], 'base64')), BACKGROUND);
    const s1 = pixelStats(decodePng(Buffer.from(pngs[1], 'base64')), BACKGROUND);
    expect(s0.coloured).toBeGreaterThan(500);
    expect(pngs[0]).not.toBe(pngs[1]); // the scene moved
    expect(s1.coloured).toBeGreaterThan(500);
    expectClean(o);
  });

  it('several instances on one page are independent; each keeps its drawing buffer only if asked', async () => {
    const r = await page.evaluate(async () => {
      const b = window.lib.mount(document.getElementById('b')!, { demo: 'line-ray', state: { t: 0.5 }, preserveDrawingBuffer: true });
      const c = window.lib.mount(document.getElementById('c')!, { demo: 'ray-sphere', readonly: true, panel: 'none' });
      const a = (window as any).labA as ReturnType<typeof window.lib.mount>;
      await Promise.all([a.idle(), b.idle(), c.idle()]);
      b.setState({ t: 3 });
      c.setState({ r: 1 });
      const out = {
        a: a.getState()!.t, b: b.getState()!.t, c: c.getState()!.r,
        canvases: document.querySelectorAll('canvas.vgl-canvas').length,
        panels: [...document.querySelectorAll('.vgl-panel')].map((p) => (p as HTMLElement).offsetParent !== null),
        kept: ['a', 'b', 'c'].map((id) => (document.querySelector(`#${id} canvas.vgl-canvas`) as HTMLCanvasElement).getContext('webgl2')?.getContextAttributes()?.preserveDrawingBuffer),
      };
      b.destroy();
      c.destroy();
      return out;
    });
    expect(r).toEqual({ a: -2, b: 3, c: 1, canvases: 3, panels: [true, true, false], kept: [false, true, false] });
    expectClean(o);
  });

  it('destroy() leaves no canvas, WebGL context or listener behind (mount and destroy 20 times)', async () => {
    const cdp = await o.context.newCDPSession(page);
    const listeners = async () => {
      const counts: Record<string, number> = {};
      for (const expr of ['window', 'document']) {
        const { result } = await cdp.send('Runtime.evaluate', { expression: expr });
        const { listeners: l } = await cdp.send('DOMDebugger.getEventListeners', { objectId: result.objectId! });
        counts[expr] = l.length;
      }
      return counts;
    };
    await page.evaluate(() => (window as any).labA.destroy());
    expect(await page.evaluate(() => document.getElementById('a')!.textContent)).toBe('fallback A');
    const baseline = await listeners();
    const r = await page.evaluate(async () => {
      const host = document.getElementById('a')!;
      const lost: boolean[] = [];
      const left: number[] = [];
      for (let i = 0; i < 20; i++) {
        const lab = window.lib.mount(host, { demo: i % 2 ? 'ray-sphere' : 'dot-product', state: { r: 2 } });
        await lab.idle();
        const canvas = host.querySelector('canvas') as HTMLCanvasElement;
        const gl = (canvas.getContext('webgl2') ?? canvas.getContext('webgl')) as WebGLRenderingContext;
        lab.destroy();
        lab.destroy(); // twice is harmless
        lost.push(gl.isContextLost());
        left.push(document.querySelectorAll('canvas').length);
        if (lab.getState() !== null || lab.readouts() !== null) throw new Error('a destroyed instance answered');
      }
      return { lost, left, content: host.innerHTML };
    });
    expect(r.lost).toEqual(new Array(20).fill(true));
    expect(r.left).toEqual(new Array(20).fill(0));
    expect(r.content).toBe('fallback A');
    expect(await listeners()).toEqual(baseline);
    // No "Too many active WebGL contexts" warning: every context was released.
    expectClean(o);
    await cdp.detach();
  });

  it('bad options never throw: a notice says what was ignored, the default state is shown', async () => {
    const r = await page.evaluate(async () => {
      const host = document.getElementById('b')!;
      const out: { notice: string | null; state: unknown; view: string | undefined }[] = [];
      const cases: unknown[] = [
        { demo: 'ray-sphere', state: { r: NaN, C: [1e308, 0, 0], zzz: 1 } },
        { demo: 'ray-sphere', state: '{"r": NaN}' },
        { demo: 'ray-sphere', stat: { r: 1 }, panel: 'sometimes', readonly: 'yes', camera: [1, 2] },
        { demo: '<img src=x onerror="window.__pwned=1">' },
        { demo: 42 },
        null,
      ];
      for (const c of cases) {
        const lab = window.lib.mount(host, c as any);
        await lab.idle();
        out.push({ notice: lab.notice(), state: lab.getState(), view: host.querySelector<HTMLElement>('.vgl')?.dataset.view });
        lab.destroy();
      }
      const ref = window.lib.mount(host, { demo: 'ray-sphere' });
      const defaults = ref.getState();
      ref.destroy();
      return { out, defaults, imgs: document.querySelectorAll('img').length, pwned: window.__pwned };
    });
    const [nan, json, keys, html1, num, none] = r.out;
    expect(nan.state).toEqual(r.defaults);
    expect(nan.notice).toMatch(/r \(expected a finite number\)/);
    expect(nan.notice).toMatch(/C \(too large/);
    expect(nan.notice).toMatch(/zzz \(no such input\)/);
    expect(json.state).toEqual(r.defaults);
    expect(json.notice).toMatch(/not valid JSON/);
    expect(keys.state).toEqual(r.defaults);
    expect(keys.notice).toMatch(/stat/);
    expect(keys.notice).toMatch(/panel/);
    expect(keys.notice).toMatch(/readonly/);
    expect(keys.notice).toMatch(/camera/);
    expect(html1.view).toBe('home');
    expect(html1.notice).toContain('<img src=x onerror="window.__pwned=1">');
    expect(num.view).toBe('home');
    expect(num.notice).toMatch(/demo=42/);
    expect(none.view).toBe('home');
    expect(none.notice).toMatch(/No demo/);
    expect(r.imgs).toBe(0);
    expect(r.pwned).toBeUndefined();
    expect(await page.evaluate(() => { try { window.lib.mount(null as any, { demo: 'x' }); return 'no'; } catch (e) { return (e as Error).name; } })).toBe('TypeError');
    expectClean(o);
  });
});

describe('<vector-lab>', () => {
  let o: OpenPage;
  let page: Page;
  const el = (id: string) => `#${id}`;

  beforeAll(async () => {
    const url = hostPage(env, 'host-element.html', html(`
      <vector-lab id="one" demo="ray-sphere" state='{"r": 2}' style="width: 700px; height: 400px"></vector-lab>
      <vector-lab id="bad1" demo="ray-sphere" state='{"r": 2' style="width: 400px; height: 300px"></vector-lab>
      <vector-lab id="bad2" demo="ray-sphere" state='{"r": 1e308, "C": [1, "x", 3], "<script>window.__pwned=1</script>": 1}' panel="<img src=x onerror=window.__pwned=1>" style="width: 400px; height: 300px"></vector-lab>
      <vector-lab id="bad3" demo="<img src=x onerror=window.__pwned=1>" style="width: 400px; height: 300px"></vector-lab>
      <vector-lab id="bad4" demo="ray-sphere" camera="1,2,NaN,0,0,0" world="upside-down" style="width: 400px; height: 300px"></vector-lab>
      <script type="module" src="./lib/element.js"></script>`));
    o = await open(url);
    page = o.page;
    await page.waitForFunction(() => document.querySelectorAll('vector-lab canvas').length === 4);
    await idleAll(page);
  });

  it('mounts from its attributes and follows their changes', async () => {
    expect(await page.$eval(el('one'), (e: any) => e.getState().r)).toBe(2);
    const r = await page.$eval(el('one'), async (e: any) => {
      const events: unknown[] = [];
      e.addEventListener('change', (ev: CustomEvent) => events.push(ev.detail.state?.r ?? ev.detail.demo));
      e.setAttribute('state', '{"r": 3.5}');
      await new Promise((ok) => setTimeout(ok, 0));
      const afterState = e.getState().r;
      e.setAttribute('readonly', '');
      e.setAttribute('panel', 'none');
      await new Promise((ok) => setTimeout(ok, 0));
      await e.idle();
      const ro = { r: e.getState().r, panel: e.querySelector('.vgl-panel').hidden, readonly: e.querySelector('.vgl').classList.contains('vgl-readonly'), canvases: e.querySelectorAll('canvas').length };
      e.setAttribute('demo', 'dot-product');
      e.removeAttribute('state'); // the same task: both changes are applied together
      await new Promise((ok) => setTimeout(ok, 0));
      const demo = e.instance.demo;
      return { afterState, ro, demo, events, state: e.getState() };
    });
    expect(r.afterState).toBe(3.5);
    expect(r.ro).toEqual({ r: 3.5, panel: true, readonly: true, canvases: 1 });
    expect(r.demo).toBe('dot-product');
    expect(r.state).toEqual({ u: [3, 1, 0], v: [1, 2, 2] });
    expect(r.events).toContain(3.5);
    expect(await page.$eval(el('one'), (e: any) => e.notice())).toBeNull();
    // Removed from the page: the demo is destroyed with it.
    const left = await page.evaluate(async () => {
      const e = document.getElementById('one')!;
      e.remove();
      await new Promise((ok) => setTimeout(ok, 0));
      return { inside: e.querySelectorAll('canvas').length, all: document.querySelectorAll('vector-lab canvas').length };
    });
    expect(left).toEqual({ inside: 0, all: 3 });
    expectClean(o);
  });

  it('bad attributes: the default state (or the demo list) with a notice, no error, nothing injected', async () => {
    const defaults = await page.evaluate(async () => {
      const e = document.createElement('vector-lab') as any;
      e.setAttribute('demo', 'ray-sphere');
      document.body.append(e);
      await new Promise((ok) => setTimeout(ok, 0));
      const s = e.getState();
      e.remove();
      return s;
    });
    const info = (id: string) => page.$eval(el(id), (e: any) => ({ notice: e.notice(), state: e.getState(), visible: !!e.querySelector('.vgl-notice:not([hidden])') }));
    const b1 = await info('bad1');
    expect(b1.state).toEqual(defaults);
    expect(b1.notice).toMatch(/not valid JSON/);
    const b2 = await info('bad2');
    expect(b2.state).toEqual(defaults);
    expect(b2.notice).toMatch(/r \(too large/);
    expect(b2.notice).toMatch(/C \(expected finite numbers\)/);
    expect(b2.notice).toContain('<script>window.__pwned=1</script>');
    expect(b2.notice).toContain('panel=<img src=x onerror=window.__pwned=1>');
    const b3 = await info('bad3');
    expect(b3.state).toBeNull();
    expect(b3.notice).toContain('<img src=x onerror=window.__pwned=1>');
    expect(await page.$eval(el('bad3'), (e) => e.querySelectorAll('.vgl-card').length)).toBe(24);
    const b4 = await info('bad4');
    expect(b4.state).toEqual(defaults);
    expect(b4.notice).toMatch(/camera/);
    expect(b4.notice).toMatch(/world/);
    for (const b of [b1, b2, b3, b4]) expect(b.visible).toBe(true);
    // A bad attribute set later: same treatment.
    const later = await page.$eval(el('bad1'), async (e: any) => {
      e.setAttribute('state', '{"r": "<img src=x onerror=window.__pwned=1>"}');
      await new Promise((ok) => setTimeout(ok, 0));
      return { notice: e.notice(), r: e.getState().r };
    });
    expect(later.r).toBe(defaults!.r);
    expect(later.notice).toMatch(/r \(expected a finite number\)/);
    expect(await page.evaluate(() => ({ imgs: document.querySelectorAll('img').length, scripts: document.querySelectorAll('script').length, pwned: window.__pwned })))
      .toEqual({ imgs: 0, scripts: 1, pwned: undefined });
    expectClean(o);
  });
});

describe('embed.html and postMessage', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;

  const post = (msg: unknown) => page.evaluate((m) => {
    (document.getElementById('f') as HTMLIFrameElement).contentWindow!.postMessage(m, '*');
  }, msg);
  const settle = () => page.evaluate(() => new Promise((ok) => setTimeout(ok, 150)));
  const messages = () => page.evaluate(() => window.msgs.filter((m) => m.fromFrame).map((m) => m.data));

  beforeAll(async () => {
    const url = hostPage(env, 'host-frame.html', html(`
      <iframe id="f" src="./embed.html#demo=ray-sphere" style="width: 800px; height: 450px; border: 0"></iframe>
      <iframe id="g" srcdoc="<p>a sibling frame</p>" style="width: 10px; height: 10px"></iframe>
      <script>
        window.msgs = [];
        window.addEventListener('message', (e) => window.msgs.push({ data: e.data, fromFrame: e.source === document.getElementById('f').contentWindow }));
      </script>`));
    o = await open(url);
    page = o.page;
    frame = await embedFrame(page, '#f');
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.type === 'vector-lab:ready'));
  });

  it('says it is ready, answers get-state, applies set-state and reports changes', async () => {
    const ready = (await messages()).find((m) => m.type === 'vector-lab:ready');
    expect(ready.demo).toBe('ray-sphere');
    expect(ready.state.r).toBe(5);
    await page.evaluate(() => (window.msgs.length = 0));
    await post({ type: 'vector-lab:get-state', requestId: 'q1' });
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.requestId === 'q1'));
    const got = (await messages()).find((m) => m.requestId === 'q1');
    expect(got).toMatchObject({ type: 'vector-lab:state', reason: 'get', demo: 'ray-sphere', state: await frame.evaluate(() => window.vectorLab.getState()) });
    expect(got.camera.position).toHaveLength(3);

    const before = await frame.evaluate(() => window.vectorLab.readouts());
    await post({ type: 'vector-lab:set-state', state: { r: 3, nope: 1 }, requestId: 7 });
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.requestId === 7));
    const all = await messages();
    const change = all.find((m) => m.reason === 'change');
    const set = all.find((m) => m.requestId === 7);
    expect(change).toMatchObject({ type: 'vector-lab:state', demo: 'ray-sphere' });
    expect(change.state.r).toBe(3);
    expect(set).toMatchObject({ type: 'vector-lab:state', reason: 'set', applied: ['r'], rejected: [{ name: 'nope', reason: 'no such input' }] });
    expect(await frame.evaluate(() => window.vectorLab.getState()!.r)).toBe(3);
    expect(await frame.evaluate(() => window.vectorLab.readouts())).not.toEqual(before);

    // A drag inside the frame is reported too.
    await page.evaluate(() => (window.msgs.length = 0));
    await frame.evaluate(() => window.vectorLab.idle());
    const box = (await page.locator('#f').boundingBox())!;
    const h = (await frame.evaluate(() => window.vectorLab.handles())).find((x) => x.name === 'C')!;
    await page.mouse.move(box.x + h.x, box.y + h.y);
    await page.mouse.down();
    for (let i = 1; i <= 4; i++) await page.mouse.move(box.x + h.x + i * 8, box.y + h.y + i * 4);
    await page.mouse.up();
    const dragged = await frame.evaluate(() => window.vectorLab.getState()!.C);
    await page.waitForFunction((c) => window.msgs.some((m) => m.fromFrame && m.data?.reason === 'change' && JSON.stringify(m.data.state.C) === JSON.stringify(c)), dragged);
    expectClean(o);
  });

  it('ignores malformed, unknown and foreign messages, and never evaluates them', async () => {
    const state = await frame.evaluate(() => window.vectorLab.getState());
    await page.evaluate(() => (window.msgs.length = 0));
    const bad: unknown[] = [
      'vector-lab:get-state', null, 42, [], ['vector-lab:set-state', { r: 1 }],
      { type: 'vector-lab:eval', code: 'window.__pwned = 1' },
      { type: 'vector-lab:set-state', state: 'window.__pwned = 1' },
      { type: 'vector-lab:set-state', state: [1, 2] },
      { type: 'vector-lab:set-state', state: null },
      { type: 'vector-lab:set-state', state: { r: 1 }, requestId: { toString: 'x' } },
      { type: 'vector-lab:set-state', state: { r: 1 }, extra: '<img src=x onerror="window.__pwned=1">' },
      { type: 'vector-lab:set-state', state: new Date(0) },
      { type: 'vector-lab:get-state', state: {} },
      { type: 'VECTOR-LAB:GET-STATE' },
      { type: '<script>window.__pwned = 1</script>' },
    ];
    for (const m of bad) await post(m);
    // From a window that is not the parent: ignored as well.
    await page.evaluate(() => {
      const g = (document.getElementById('g') as HTMLIFrameElement);
      const script = g.contentDocument!.createElement('script');
      script.textContent = "parent.frames[0].postMessage({ type: 'vector-lab:set-state', state: { r: 1 } }, '*')";
      g.contentDocument!.body.append(script);
    });
    // A valid message with values that do not fit: validated, refused, reported, nothing applied.
    await post({ type: 'vector-lab:set-state', state: { r: '<img src=x onerror="window.__pwned=1">', C: [NaN, 0, 0] }, requestId: 'last' });
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.requestId === 'last'));
    await settle();
    const got = await messages();
    expect(got).toHaveLength(1);
    expect(got[0].rejected.map((x: { name: string }) => x.name)).toEqual(['r', 'C']);
    expect(await frame.evaluate(() => window.vectorLab.getState())).toEqual(state);
    expect(await frame.evaluate(() => (window as any).__pwned)).toBeUndefined();
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await frame.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    expectClean(o);
  });

  it('with origin= in the link, it talks to that origin only', async () => {
    await page.evaluate(() => (window.msgs.length = 0));
    await frame.evaluate(() => (location.hash = '#demo=dot-product&origin=https://course.example.org'));
    await frame.waitForFunction(() => window.vectorLab.demo === 'dot-product');
    await post({ type: 'vector-lab:get-state', requestId: 'x' });
    await settle();
    expect(await messages()).toEqual([]); // the ready message went to course.example.org: not delivered here
    await frame.evaluate(() => (location.hash = `#demo=dot-product&origin=${encodeURIComponent(parent.location.origin)}`));
    await frame.waitForFunction(() => window.vectorLab.notice() === null && window.vectorLab.demo === 'dot-product');
    await post({ type: 'vector-lab:get-state', requestId: 'y' });
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.requestId === 'y'));
    // Chromium warns about the messages addressed to course.example.org, which were not delivered here.
    expect(o.console.problems().filter((p) => !p.includes("target origin provided ('https://course.example.org')"))).toEqual([]);
    expect(o.foreign).toEqual([]);
  });
});

describe('embed.html and postMessage before its code is in', () => {
  it('messages sent as soon as the frame has loaded (before its demo, and its postMessage code, are in) are all answered, in order, after ready', async () => {
    // The iframe's load event comes before its demo's module (and, after the first frame, messages.ts) is in.
    const url = hostPage(env, 'host-early.html', html(`
      <iframe id="f" src="./embed.html#demo=ray-sphere" style="width: 640px; height: 400px; border: 0"></iframe>
      <script>
        window.msgs = [];
        const f = document.getElementById('f');
        window.addEventListener('message', (e) => window.msgs.push({ data: e.data, fromFrame: e.source === f.contentWindow }));
        f.addEventListener('load', () => {
          window.readyBeforeLoad = window.msgs.some((m) => m.data?.type === 'vector-lab:ready');
          const w = f.contentWindow;
          w.postMessage({ type: 'vector-lab:get-state', requestId: 'early-get' }, '*');
          w.postMessage({ type: 'vector-lab:set-state', state: { r: 3 }, requestId: 'early-set' }, '*');
          w.postMessage({ type: 'vector-lab:bogus' }, '*');
          w.postMessage({ type: 'vector-lab:get-state', requestId: 'early-get-2' }, '*');
          w.postMessage({ type: 'vector-lab:check', requestId: 'early-check' }, '*');
        }, { once: true });
      </script>`));
    const o = await open(url);
    const { page } = o;
    const frame = await embedFrame(page, '#f');
    await page.waitForFunction(() => window.msgs.some((m) => m.data?.requestId === 'early-check'));
    expect(await page.evaluate(() => (window as unknown as { readyBeforeLoad: boolean }).readyBeforeLoad)).toBe(false);
    const got = await page.evaluate(() => window.msgs.filter((m) => m.fromFrame && m.data?.type !== 'vector-lab:resize').map((m) => m.data));
    expect(got.map((m) => [m.type, m.reason ?? null, m.requestId ?? null])).toEqual([
      ['vector-lab:ready', null, null],
      ['vector-lab:state', 'get', 'early-get'],
      ['vector-lab:state', 'change', null],
      ['vector-lab:state', 'set', 'early-set'],
      ['vector-lab:state', 'get', 'early-get-2'],
      ['vector-lab:error', 'task', 'early-check'],
    ]);
    expect(got[0]).toMatchObject({ demo: 'ray-sphere', task: null });
    expect(got[0].state.r).toBe(5); // the demo as it was first shown
    expect(got[1].state.r).toBe(5);
    expect(got[1].camera.position).toHaveLength(3);
    expect(got[2].state.r).toBe(3);
    expect(got[3]).toMatchObject({ applied: ['r'], rejected: [] });
    expect(got[4].state).toEqual(await frame.evaluate(() => window.vectorLab.getState()));
    expect(got[4].state.r).toBe(3);
    // The content height came too (once, the frame's own height), after ready.
    const all = await page.evaluate(() => window.msgs.filter((m) => m.fromFrame).map((m) => m.data.type));
    expect(all.indexOf('vector-lab:resize')).toBeGreaterThan(all.indexOf('vector-lab:ready'));
    expect(await page.evaluate(() => window.msgs.filter((m) => m.fromFrame && m.data.type === 'vector-lab:resize').map((m) => m.data.height))).toEqual([400]);
    expectClean(o);
  });
});

describe('embed.html options', () => {
  it('panel=none, controls=none, readonly (no drags, camera only) and camera=', async () => {
    const camera = '6,4,9,0.5,0,0';
    const o = await open(`${env.base}embed.html#demo=ray-sphere&controls=none&readonly&camera=${camera}`, { viewport: { width: 900, height: 500 } });
    const page = o.page;
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.isVisible('.vgl-panel')).toBe(true);
    expect(await page.isVisible('.vgl-formula')).toBe(true);
    expect(await page.locator('.lil-gui').count()).toBe(0);
    expect(await page.isVisible('section[aria-label="Inputs"]')).toBe(false);
    expect(await page.isVisible('.vgl-header')).toBe(false);
    expect(await page.evaluate(() => window.vectorLab.handles())).toEqual([]);
    const cam = (await page.evaluate(() => window.vectorLab.debug.camera()))!;
    expect(cam.position.map((x) => Math.round(x * 1e4) / 1e4)).toEqual([6, 4, 9]);
    expect(cam.target.map((x) => Math.round(x * 1e4) / 1e4)).toEqual([0.5, 0, 0]);
    // Where the P0 handle would be, a drag orbits the camera and changes no value.
    const state = await page.evaluate(() => window.vectorLab.getState());
    const box = (await page.locator('.vgl-canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 10, { steps: 5 });
    await page.mouse.up();
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(state);
    expect((await page.evaluate(() => window.vectorLab.debug.camera()))!.position).not.toEqual(cam.position);
    expect(await page.locator('.vgl-handle-key').count()).toBe(0);

    await page.goto(`${env.base}embed.html#demo=ray-sphere&panel=none`);
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.isVisible('.vgl-panel')).toBe(false);
    const canvas = (await page.locator('.vgl-canvas').boundingBox())!;
    expect(canvas.width).toBeGreaterThan(880); // the scene fills the frame
    expect(canvas.height).toBeGreaterThan(480);
    expect((await page.evaluate(() => window.vectorLab.handles())).length).toBeGreaterThan(0);
    expectClean(o);
    await o.context.close();
  });
});

describe('scrolling a page over an embed', () => {
  it('the wheel scrolls the page until the demo is clicked; then it zooms; clicking outside gives it back', async () => {
    const url = hostPage(env, 'host-scroll.html', html(`
      <div style="height: 40px">top</div>
      <iframe id="f" src="./embed.html#demo=dot-product" style="width: 700px; height: 340px; border: 0"></iframe>
      <div id="m" style="width: 700px; height: 340px"></div>
      <div style="height: 3000px">bottom</div>
      ${LIB}`));
    const o = await open(url, { viewport: { width: 1000, height: 800 } });
    const page = o.page;
    const frame = await embedFrame(page, '#f');
    await page.waitForFunction(() => window.libReady === true);
    await page.evaluate(async () => {
      const lab = window.lib.mount(document.getElementById('m')!, { demo: 'dot-product' });
      (window as any).labM = lab;
      await lab.idle();
    });
    const distance = async (target: 'frame' | 'mount') => {
      const c = target === 'frame'
        ? (await frame.evaluate(() => window.vectorLab.debug.camera()))!
        : (await page.evaluate(() => (window as any).labM.getCamera()));
      return Math.hypot(...c.position.map((x: number, i: number) => x - c.target[i]));
    };
    const scrollY = () => page.evaluate(() => window.scrollY);
    const wheelOver = async (selector: string) => {
      const b = (await page.locator(selector).boundingBox())!;
      await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
      await page.mouse.wheel(0, 120);
    };
    // The wheel is handled asynchronously (the frame's main thread may be drawing): wait for its effect.
    const pageScrolled = () => page.waitForFunction(() => window.scrollY > 50, null, { timeout: 10_000 });

    for (const [target, sel] of [['frame', '#f'], ['mount', '#m .vgl-canvas']] as const) {
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.mouse.click(5, 5); // focus back on the host page
      const d0 = await distance(target);
      await wheelOver(sel);
      await pageScrolled();
      expect(await distance(target), `${target}: not zoomed before a click`).toBeCloseTo(d0, 6);

      await page.evaluate(() => window.scrollTo(0, 0));
      const b = (await page.locator(sel).boundingBox())!;
      await page.mouse.click(b.x + b.width - 30, b.y + b.height - 30); // activate (a click, not a drag)
      await wheelOver(sel);
      await expect.poll(async () => Math.abs((await distance(target)) - d0), { timeout: 10_000 }).toBeGreaterThan(0.01);
      await page.waitForTimeout(200);
      expect(await scrollY(), `${target}: the page did not scroll`).toBe(0);

      await page.mouse.click(900, 20); // outside: the page gets its wheel back
      const d1 = await distance(target);
      await wheelOver(sel);
      await pageScrolled();
      expect(await distance(target)).toBeCloseTo(d1, 6);
    }
    expectClean(o);
    await o.context.close();
  });
});

describe("the README's snippets", () => {
  it('pasted as they are into a page next to a copy of dist/ named vector-lab/, all three work', async () => {
    const readme = readFileSync(resolve(import.meta.dirname, '../../README.md'), 'utf8');
    const start = readme.indexOf('## Embed a demo in your course page');
    const end = readme.indexOf('\n## ', start + 1); // the section ends where the next one begins
    const section = readme.slice(start, end < 0 ? undefined : end);
    const blocks = [...section.matchAll(/```html\n([\s\S]*?)```/g)].map((m) => m[1]);
    expect(blocks).toHaveLength(3);
    const server = await serveStatic(outDir, '/site/vector-lab/');
    server.pages.set('/site/course.html', html(`<h1>My course</h1>${blocks.join('\n<p>Some text.</p>\n')}`));
    const o = await open(`${server.origin}/site/course.html`, { origin: server.origin });
    const page = o.page;
    try {
      const frame = await embedFrame(page, 'iframe');
      expect(await frame.evaluate(() => window.vectorLab.getState()!.r)).toBe(2);
      await page.waitForFunction(() => document.querySelectorAll('canvas.vgl-canvas').length === 3);
      await idleAll(page);
      expect(await page.$$eval('vector-lab', (els) => els.map((e) => (e as any).instance.demo))).toEqual(['ray-sphere', 'dot-product']);
      expect(await page.$eval('vector-lab', (e) => (e as any).getState().r)).toBe(2);
      expect(await page.$eval('vector-lab', (e) => (e as HTMLElement).offsetHeight)).toBe(480);
      const before = await page.$eval('#figure .vgl-readouts', (t) => t.textContent);
      await page.$eval('#radius', (el) => {
        (el as HTMLInputElement).value = '4.5';
        el.dispatchEvent(new Event('input', { bubbles: true }));
      });
      expect(await page.$eval('#figure .vgl-readouts', (t) => t.textContent)).not.toBe(before);
      expect(server.requests.every((r) => r.startsWith('/site/'))).toBe(true);
      expect(server.requests.some((r) => r.startsWith('/site/vector-lab/lib/katex/'))).toBe(true);
      expectClean(o);
      await o.context.close();
    } finally {
      await server.close();
    }
  });
});

describe('in a sandboxed frame (sandbox="allow-scripts", no allow-same-origin): an opaque origin', () => {
  /** A host page with the embed in a sandboxed iframe; it records the frame's messages. */
  function sandboxHost(name: string, hash: string): string {
    return hostPage(env, name, html(
      `<iframe id="box" sandbox="allow-scripts" src="embed.html${hash}" width="640" height="400"></iframe>`,
      '<script>window.msgs = []; addEventListener("message", (e) => window.msgs.push(e.data));</script>',
    ));
  }

  it('without Access-Control-Allow-Origin the scripts cannot load, and the frame says so, and why, a few seconds on', async () => {
    const o = await open(sandboxHost('sandbox-blank.html', '#demo=dot-product'));
    const frame = (await (await o.page.waitForSelector('#box')).contentFrame())!;
    const note = frame.locator('.vgl-boot-failed');
    await note.waitFor({ state: 'attached' });
    // Not at once (a page that loads never shows it): hidden until a CSS delay of seconds — read
    // from the style, not timed, so that a slow machine cannot make this fail.
    expect(await note.evaluate((e) => [getComputedStyle(e).animationName, parseFloat(getComputedStyle(e).animationDelay)])).toEqual(['vgl-boot-failed', 4]);
    await frame.waitForFunction(() => getComputedStyle(document.querySelector('.vgl-boot-failed')!).visibility === 'visible', null, { timeout: 15_000 });
    expect(await note.textContent()).toMatch(/scripts did not load.*sandbox.*allow-same-origin.*Access-Control-Allow-Origin/s);
    expect(await frame.evaluate(() => typeof (window as { vectorLab?: unknown }).vectorLab)).toBe('undefined');
    await o.context.close();
  });

  it('with it, the demo and its task work, though the frame has no storage', async () => {
    env.server.headers.set('access-control-allow-origin', '*');
    try {
      const o = await open(sandboxHost('sandbox-cors.html', '#demo=ray-sphere&task=graze&persist=sandboxed'));
      const frame = (await (await o.page.waitForSelector('#box')).contentFrame())!;
      await frame.waitForSelector('canvas.vgl-canvas');
      await frame.waitForSelector('[data-task="check"]');
      expect(await frame.evaluate(() => { try { return typeof localStorage.length; } catch (e) { return (e as Error).name; } })).toBe('SecurityError');
      await frame.click('[data-task="check"]');
      await o.page.waitForFunction(() => (window as unknown as { msgs: { type?: string }[] }).msgs.some((m) => m?.type === 'vector-lab:task'));
      const m = await o.page.evaluate(() => (window as unknown as { msgs: { type?: string }[] }).msgs.find((x) => x?.type === 'vector-lab:task'));
      expect(m).toMatchObject({ demo: 'ray-sphere', taskId: 'graze', passed: false, attempts: 1 });
      expect(await frame.isVisible('.vgl-boot-failed')).toBe(false);
      expect(o.console.problems()).toEqual([]);
      await o.context.close();
    } finally {
      env.server.headers.clear();
    }
  });
});
