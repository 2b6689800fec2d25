// Every demo of the registry, in Chromium: it loads from its URL without a console problem, draws
// a picture, a real pointer drag of a handle and a keyboard nudge change the state and the
// readouts — which equal what the demo module and src/core compute in Node for the browser's
// state — and its preset shows the notes' numbers in the values and the formula panel.
// Screenshots of each demo (default and preset) go to tests/e2e/screenshots/<id>(-preset).png.
// Then the degenerate cases, a refused field, undo of a drag and a state from the URL.
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import {
  add, applyTransform, cross, det, det3, dot, faceOutwardNormal, intersectRayEllipsoid, intersectRayPlane,
  intersectRayPolygon, intersectRaySphere, length, matMul, pointInConvexPolygon, projectOnto, reflect, scale, sub,
  type Matrix, type Vec, type Vec3,
} from '../../src/core';
import { loadDemoCodes } from '../../src/demos/load';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition, DemoState, Readout, StateValue } from '../../src/demos/types';
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { baseUrl, launch, openLab, screenshotDir, type LabPage } from './harness';
import { crop, decodePng, pixelStats } from './png';
import { formatTuple } from '../../src/shell/panel/format';

type State = Record<string, StateValue>;
type Readouts = Record<string, Readout>;
interface ScreenHandle { name: string; x: number; y: number; visible: boolean }

/** The scene's clear colour (src/scene/view.ts BACKGROUND = 0xf8fafc). */
const BACKGROUND = [0xf8, 0xfa, 0xfc] as const;

let browser: Browser;
let lab: LabPage;
let page: Page;

// The full result in Node too (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

beforeAll(async () => {
  browser = await launch();
  lab = await openLab(browser);
  page = lab.page;
  // Name the URL of a failed response (the console only says "Failed to load resource: 404").
  page.on('response', (r) => {
    if (r.status() >= 400) lab.console.entries.push({ type: 'http', text: `${r.status()} ${r.url()}` });
  });
});

beforeEach(() => lab?.console.clear());

afterAll(async () => {
  await lab?.context.close();
  await browser?.close();
});

// ------------------------------------------------------------------ helpers

const idle = () => page.evaluate(() => window.vectorLab.idle());
const getState = async () => (await page.evaluate(() => window.vectorLab.getState()))! as State;
const getReadouts = async () => (await page.evaluate(() => window.vectorLab.readouts()))! as Readouts;

function expectClean(): void {
  expect(lab.console.problems()).toEqual([]);
  lab.console.clear();
}

/**
 * Demos opened with a fresh page load (the app boots at `#demo=<id>`): one of each kind — no
 * handles, 2D, the inset view, a ray demo. Booting the lab takes seconds on loaded cores, so the
 * others are opened by entering `#demo=<id>` in the address bar of the open lab (a same-document
 * navigation: the lab follows the hash, as it does for a link).
 */
const FRESH = new Set(['handedness', 'points-vectors', 'viewer-axes', 'ray-polyhedron']);
let loads = 0;
async function open(id: string, hash = `#demo=${id}`, fresh = FRESH.has(id)): Promise<void> {
  const current = page.url();
  if (fresh || !current.startsWith(baseUrl())) {
    // A different query string makes it a real navigation, without a detour through about:blank.
    await page.goto(`${baseUrl()}?load=${++loads}${hash}`);
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
  } else {
    await page.goto(current.split('#')[0] + hash);
    await page.waitForFunction((i) => window.vectorLab?.demo === i, id);
  }
  await idle();
  expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
}

/** Opens the demo if another one is shown (tests of one demo share the page). */
async function ensure(id: string): Promise<void> {
  if ((await page.evaluate(() => window.vectorLab.demo)) !== id) await open(id);
}

function defaults(demo: DemoDefinition<any>): State {
  return Object.fromEntries(demo.inputs.map((i) => [i.name, i.default as StateValue]));
}

/** What the demo module computes in Node for a state. */
function nodeReadouts(demo: DemoDefinition<any>, state: State): Readouts {
  return { ...demo.readouts(state as DemoState, demo.compute(state as DemoState)) };
}

function close(a: number, b: number): boolean {
  return Object.is(a, b) || a === b || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
}

function readoutClose(a: Readout | undefined, e: Readout | undefined): boolean {
  if (e === null || e === undefined) return a === null || a === undefined;
  if (a === null || a === undefined) return false;
  if (typeof e === 'number') return typeof a === 'number' && close(a, e);
  return Array.isArray(a) && a.length === e.length && e.every((x, i) => close(a[i], x));
}

/** Browser readouts equal the expected ones: same keys, numbers within 1e-9 relative, null equal. */
function expectReadouts(actual: Readouts, expected: Readouts, what: string): void {
  expect(Object.keys(actual), what).toEqual(Object.keys(expected));
  const wrong = Object.keys(expected).filter((k) => !readoutClose(actual[k], expected[k]));
  expect(wrong.map((k) => `${k}: browser ${JSON.stringify(actual[k])}, expected ${JSON.stringify(expected[k])}`), what).toEqual([]);
}

// ---- independent core calls: for each demo, a few readouts recomputed here from the state.

const v = (s: State, k: string) => s[k] as unknown as Vec3;
const n = (s: State, k: string) => s[k] as number;
const okOr = <T>(b: { kind: string; value?: T }): T | null => (b.kind === 'ok' ? b.value! : null);
const hitT = (h: { kind: string; t?: number }): number | null => (h.kind === 'hit' ? h.t! : null);
const unflat4 = (m: Readout): Matrix => [0, 1, 2, 3].map((i) => (m as number[]).slice(4 * i, 4 * i + 4));
/** A ray against the axis-aligned cube |x − C| ≤ h (slabs; not the demo's face-plane method). */
function slabCube(P0: Vec3, d: Vec3, C: Vec3, h: number): number | null {
  let t0 = -Infinity, t1 = Infinity;
  for (let i = 0; i < 3; i++) {
    const a = (C[i] - h - P0[i]) / d[i], b = (C[i] + h - P0[i]) / d[i];
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  if (!(t1 >= Math.max(t0, 0))) return null;
  return t0 >= 0 ? t0 : t1;
}

const independent: Record<string, (s: State, r: Readouts) => [string, Readout][]> = {
  handedness: (s, r) => [["det[x';y';z']", det3(r["x'"] as Vec3, r["y'"] as Vec3, r["z'"] as Vec3)], ["det[x';y';z']", s.mirror ? -1 : 1]],
  'points-vectors': (s) => [['|Q − P|', length(sub(v(s, 'Q'), v(s, 'P')))], ['|v|', length(v(s, 'v'))]],
  determinant: (s) => (s.mode === '3D'
    ? [['det[u;v;w]', det([v(s, 'u'), v(s, 'v'), v(s, 'w')])]]
    : [['det[u;v]', det([v(s, 'u').slice(0, 2), v(s, 'v').slice(0, 2)])]]),
  'add-scale': (s) => [['A + kB', add(v(s, 'A'), scale(v(s, 'B'), n(s, 'k')))]],
  'dot-product': (s) => [['u•v', dot(v(s, 'u'), v(s, 'v'))]],
  projection: (s) => (s.onto === 'N' ? [['r', okOr(projectOnto(v(s, 'B'), v(s, 'N')))]] : [['p', okOr(projectOnto(v(s, 'B'), v(s, 'A')))]]),
  'cross-product': (s) => [['a × b', cross(v(s, 'a'), v(s, 'b'))]],
  'matrix-transform': (s, r) => {
    const T = matMul(unflat4(r.T1), unflat4(r.T2));
    return [['T1T2', T.flat()], ['x T1 T2', applyTransform(v(s, 'x'), T)]];
  },
  'line-ray': (s) => [['p', add(v(s, 'P'), scale(sub(v(s, 'Q'), v(s, 'P')), n(s, 't')))]],
  plane: (s) => [['N', cross(sub(v(s, 'P2'), v(s, 'P1')), sub(v(s, 'P3'), v(s, 'P1')))]],
  'outward-normals': (s) => [
    ['N0', okOr(faceOutwardNormal([v(s, 'V0'), v(s, 'V2'), v(s, 'V1')]))],
    ['det', det3(sub(v(s, 'V1'), v(s, 'V0')), sub(v(s, 'V2'), v(s, 'V0')), sub(v(s, 'V3'), v(s, 'V0')))],
  ],
  'viewer-axes': (s) => {
    const z = sub(v(s, 'lookat'), v(s, 'eye'));
    const x = cross(z, v(s, 'up'));
    return [['Vz', z], ['Vx', x], ['Vy', cross(x, z)]];
  },
  'distance-point-line': (s) => [['dist', length(cross(v(s, 'v'), sub(v(s, 'p'), v(s, 'P1')))) / length(v(s, 'v'))]],
  'distance-point-plane': (s) => [['signed dist', (dot(v(s, 'N'), v(s, 'p')) - dot(v(s, 'N'), v(s, 'a'))) / length(v(s, 'N'))]],
  'point-in-polygon': (s) => {
    const c = pointInConvexPolygon(s.p as Vec, ['P0', 'P1', 'P2', 'P3', 'P4'].map((k) => s[k] as Vec));
    return [['failing', c.kind === 'degenerate' ? null : c.tests.filter((t) => !t.passes).length]];
  },
  'point-in-polyhedron': (s) => (s.solid !== 'cube' ? [] : [[
    'failing', [0, 1, 2].reduce((k, i) => k + Number(Math.abs(v(s, 'p')[i] - v(s, 'C')[i]) > n(s, 's')), 0),
  ]]),
  reflection: (s) => [['R', okOr(reflect(v(s, 'L'), v(s, 'N')))], ['|L|', length(v(s, 'L'))]],
  'ray-sphere': (s) => [
    ['t', hitT(intersectRaySphere({ origin: v(s, 'P0'), direction: v(s, 'v') }, { center: v(s, 'C'), radius: n(s, 'r') }))],
    ['A•v', dot(sub(v(s, 'C'), v(s, 'P0')), v(s, 'v'))],
  ],
  'ray-ellipsoid': (s) => [['t', hitT(intersectRayEllipsoid(
    { origin: v(s, 'P0'), direction: v(s, 'v') }, { center: v(s, 'C'), radii: [n(s, 'a'), n(s, 'b'), n(s, 'c')] },
  ))]],
  'ray-plane': (s) => {
    const h = intersectRayPlane({ origin: v(s, 'P0'), direction: v(s, 'v') }, { normal: v(s, 'N'), d: dot(v(s, 'N'), v(s, 'Q')) });
    return [['t', h.kind === 'hit' ? h.t : h.reason === 'behind-origin' ? h.t : null], ['N•v', dot(v(s, 'N'), v(s, 'v'))]];
  },
  'ray-polygon': (s) => {
    const [p0, p1, p3] = [v(s, 'p0'), v(s, 'p1'), v(s, 'p3')];
    const p2 = add(p0, add(scale(sub(p1, p0), n(s, 'α')), scale(sub(p3, p0), n(s, 'β'))));
    const h = intersectRayPolygon({ origin: v(s, 'P0'), direction: v(s, 'v') }, [p0, p1, p2, p3], { reportInPlane: s.reportInPlane === true });
    return [['p2', p2], ['t', hitT(h)]];
  },
  'line-line': (s) => (s.space === 'z0' ? [] : [['N', cross(v(s, 'v0'), v(s, 'v1'))]]),
  'ray-polyhedron': (s) => (s.shape !== 'cube' ? [] : [['t', slabCube(v(s, 'P0'), v(s, 'v'), v(s, 'C'), n(s, 'size'))]]),
  'ray-tracer': (s) => {
    // The picked pixel's primary ray from the viewer axes (topic 12), v = Vz + sx Vx + sy Vy (unit axes, fov 45°, 640 × 480).
    const unit = (a: Vec3) => scale(a, 1 / length(a));
    const z = sub(v(s, 'lookat'), v(s, 'eye')), x = cross(z, v(s, 'up')), y = cross(x, z);
    const th = Math.tan(Math.PI / 8), sx = ((2 * (n(s, 'px') + 0.5)) / 640 - 1) * th * (640 / 480), sy = (1 - (2 * (n(s, 'py') + 0.5)) / 480) * th;
    return [['v', add(unit(z), add(scale(unit(x), sx), scale(unit(y), sy)))]];
  },
};

/** The independent checks of a demo hold for the browser's state and readouts; returns how many had a value. */
function expectIndependent(id: string, state: State, r: Readouts): number {
  const pairs = independent[id](state, r);
  const wrong = pairs.filter(([k, e]) => !readoutClose(r[k], e)).map(([k, e]) => `${k}: browser ${JSON.stringify(r[k])}, core ${JSON.stringify(e)}`);
  expect(wrong, `${id}: independent core check`).toEqual([]);
  return pairs.filter(([, e]) => e !== null).length;
}

/** The formula panel's visible rows as plain text (KaTeX's HTML rendering, whitespace dropped, − as -). */
async function formulaRows(): Promise<string[]> {
  const rows = await page.$$eval('.vgl-formula .vgl-formula-row:not([hidden]) .vgl-formula-tex', (els) =>
    els.map((e) => ((e.querySelector('.katex-html') as HTMLElement | null)?.innerText ?? '')));
  return rows.map((t) => t.replace(/[\s\u200b]+/g, '').replace(/\u2212/g, '-'));
}

async function formulaMessage(): Promise<string | null> {
  const m = page.locator('.vgl-formula-message');
  return (await m.isVisible()) ? (await m.textContent()) ?? '' : null;
}

/** A visible handle away from the canvas edges and from the other handles, in input order. */
async function pickHandle(): Promise<ScreenHandle | null> {
  const hs = (await page.evaluate(() => window.vectorLab.handles())) as ScreenHandle[];
  const box = (await page.locator('.vgl-canvas').boundingBox())!;
  return hs.find((h) => h.visible
    && h.x > box.x + 60 && h.x < box.x + box.width - 100 && h.y > box.y + 60 && h.y < box.y + box.height - 60
    && !hs.some((o) => o !== h && o.visible && Math.hypot(o.x - h.x, o.y - h.y) < 30)) ?? null;
}

/** A real drag: press at (x, y), move by (dx, dy) in steps, release. */
async function drag(x: number, y: number, dx: number, dy: number, steps = 4): Promise<void> {
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(x + (dx * i) / steps, y + (dy * i) / steps);
  await page.mouse.up();
  await idle();
}

/** Tab from the toolbar's last control (just before the handle buttons) until the button of `name` has the focus. */
async function tabToHandle(name: string): Promise<void> {
  await page.evaluate(() => {
    // The toolbar's last control that is shown (the camera buttons are hidden on a desktop stage).
    const controls = [...document.querySelectorAll<HTMLElement>('.vgl-toolbar button:not([disabled]), .vgl-toolbar select')]
      .filter((c) => c.getClientRects().length > 0);
    controls[controls.length - 1].focus();
  });
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press('Tab');
    if ((await page.evaluate(() => document.activeElement?.getAttribute('data-handle'))) === name) return;
  }
  throw new Error(`Tab never reached the handle button of ${name}`);
}

/** Saves a PNG of the page to tests/e2e/screenshots/<name>.png (git-ignored) and returns it. */
async function shot(name: string): Promise<Buffer> {
  mkdirSync(screenshotDir, { recursive: true });
  await page.evaluate(() => {
    window.scrollTo(0, 0);
    for (const e of document.querySelectorAll('.vgl-panel, .vgl-main')) e.scrollTop = 0;
  });
  await idle();
  return page.screenshot({ path: resolve(screenshotDir, `${name}.png`) });
}

function changedKeys(a: State, b: State): string[] {
  return Object.keys(b).filter((k) => JSON.stringify(a[k]) !== JSON.stringify(b[k]));
}

/** The notes' worked examples: what the preset must show (readouts, and text of formula rows). */
const worked: Record<string, { readouts: Readouts; rows: string[]; message?: RegExp }> = {
  'points-vectors': { readouts: { '|v|': Math.sqrt(13), '|Q − P|': Math.sqrt(13), 'Q − P': [2, 3] }, rows: ['13≈3.606', '⟨2,3⟩'] },
  determinant: { readouts: { 'det[u;v]': 2, area: 2 }, rows: ['4⋅3-2⋅5', '2'] },
  'add-scale': { readouts: { 'A + kB': [7, 5, 5] }, rows: ['⟨7,5,5⟩'] },
  'dot-product': { readouts: { 'u•v': 32 }, rows: ['1⋅4+2⋅5+3⋅6', '32'] },
  'line-ray': { readouts: { p: [6, -1, 7], v: [2, -1, 2], tv: [4, -2, 4] }, rows: ['⟨6,-1,7⟩'], message: /misprint/ },
  plane: { readouts: { 'A, B, C, D': [1, 0, -1, 0], 'P2 − P1': [0, -1, 0], 'P3 − P1': [1, 0, 1] }, rows: ['x-z=0'] },
  'viewer-axes': {
    readouts: { 'unit Vx': [1, 0, 0], 'unit Vy': [0, 1, 0], 'unit Vz': [0, 0, -1], Vx: [1, 0, 0], Vy: [0, 1, 0], Vz: [0, 0, -1] },
    rows: ['⟨1,0,0⟩', '⟨0,1,0⟩', '⟨0,0,-1⟩'],
  },
};

// ------------------------------------------------------------------ every demo

/** What the canvas shows with no drawables at all (grid and world axes), per dimension. */
const baseline: Partial<Record<2 | 3, ReturnType<typeof pixelStats>>> = {};

async function canvasStats(name?: string): Promise<ReturnType<typeof pixelStats>> {
  const box = (await page.locator('.vgl-canvas').boundingBox())!;
  const png = decodePng(name ? await shot(name) : await page.screenshot());
  return pixelStats(crop(png, box.x, box.y, box.width, box.height), BACKGROUND);
}

it('the registry in Node and vectorLab.demos list the same 24 demos; an empty demo shows only grid and axes', async () => {
  const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
  expect(ids).toEqual(demos.map((d) => d.id));
  expect(ids).toHaveLength(24);
  expect(Object.keys(independent).sort()).toEqual([...ids].sort());
  for (const dim of [2, 3] as const) {
    await page.evaluate((d) => {
      window.vectorLab.debug.registerDemo({
        id: `empty-${d}d`, title: 'Nothing drawn (test demo)', part: 1, topics: [0], explanation: 'No drawables.', dim: d, inputs: [],
        compute: () => null, draw: () => [], formula: () => ({ lines: [] }), readouts: () => ({}), describe: () => 'Nothing is drawn.',
      });
      window.vectorLab.show(`empty-${d}d`);
    }, dim);
    await idle();
    baseline[dim] = await canvasStats();
  }
  expectClean();
});

for (const demo of demos) {
  describe(`demo ${demo.id}`, () => {
    const hasHandles = demo.inputs.some((i) => i.kind === 'point' || i.kind === 'vector');

    it(`loads at #demo=<id> (${FRESH.has(demo.id) ? 'a fresh page load' : 'the address bar of the open lab'}) with no console problem, and the canvas shows a picture`, async () => {
      await open(demo.id);
      expect(await page.textContent('.vgl-title')).toBe(demo.title);
      expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
      expect(await getState()).toEqual(defaults(demo));
      expectReadouts(await getReadouts(), nodeReadouts(demo, defaults(demo)), `${demo.id} defaults`);
      // More than the background: against a demo that draws nothing (grid and world axes only,
      // ~0.5 % coloured pixels, ~120 colours), thousands more coloured pixels and many more colours.
      const stats = await canvasStats(demo.id);
      // (Measured by the first test; when it was filtered out, its typical values.)
      const base = baseline[demo.dim] ?? { total: stats.total, inked: 0.04 * stats.total, coloured: 0.006 * stats.total, colours: 130 };
      const what = `${JSON.stringify(stats)} vs nothing drawn ${JSON.stringify(base)}`;
      expect(stats.coloured - base.coloured, what).toBeGreaterThan(0.003 * stats.total);
      expect(stats.inked, what).toBeGreaterThan(base.inked);
      expect(stats.colours - base.colours, what).toBeGreaterThan(60);
      expect(await page.locator('.vgl-formula .katex').count()).toBeGreaterThan(0);
      expectClean();
    });

    it('a real pointer drag changes the state and the readouts, which match src/core for the new state', async () => {
      await ensure(demo.id);
      const before = await getState();
      const readoutsBefore = await getReadouts();
      const tableBefore = await page.textContent('.vgl-readouts');
      let dragged: string;
      if (hasHandles) {
        const h = await pickHandle();
        expect(h, 'a visible handle to drag').not.toBeNull();
        dragged = h!.name;
        await drag(h!.x, h!.y, 40, -30);
      } else {
        // No point or vector inputs (handedness): drag the first slider of the panel instead.
        const scalar = demo.inputs.find((i) => i.kind === 'scalar')!;
        dragged = scalar.name;
        const slider = page.locator(`.lil-gui [data-input="${scalar.name}"] .lil-slider`);
        await slider.scrollIntoViewIfNeeded();
        const box = (await slider.boundingBox())!;
        await drag(box.x + box.width / 2, box.y + box.height / 2, box.width / 5, 0);
      }
      const after = await getState();
      expect(changedKeys(before, after), `dragging ${dragged}`).toEqual([dragged]);
      const readouts = await getReadouts();
      expect(readouts, 'the readouts changed').not.toEqual(readoutsBefore);
      expect(await page.textContent('.vgl-readouts'), 'the values table changed').not.toBe(tableBefore);
      expectReadouts(readouts, nodeReadouts(demo, after), `${demo.id} after dragging ${dragged}`);
      expectIndependent(demo.id, after, readouts);
      expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
      expectClean();
    });

    it('a keyboard nudge moves the focused handle by one step, and the live region says so', async () => {
      await ensure(demo.id);
      const before = await getState();
      if (!hasHandles) {
        // Its sliders' number fields take the arrow keys instead (lil-gui: ↑ = one step).
        const scalar = demo.inputs.find((i) => i.kind === 'scalar')!;
        if (scalar.kind !== 'scalar') throw new Error('no scalar');
        const field = page.locator(`.lil-gui [data-input="${scalar.name}"] input`);
        await field.focus();
        await page.keyboard.press('ArrowUp');
        await field.blur();
        const after = await getState();
        expect(after[scalar.name]).toBeCloseTo(Math.min(scalar.max, (before[scalar.name] as number) + scalar.step), 9);
        expect(changedKeys(before, after)).toEqual([scalar.name]);
        expectReadouts(await getReadouts(), nodeReadouts(demo, after), `${demo.id} after the arrow key`);
        expectClean();
        return;
      }
      const h = (await pickHandle()) ?? ((await page.evaluate(() => window.vectorLab.handles())) as ScreenHandle[])[0];
      await tabToHandle(h.name);
      await page.keyboard.press('ArrowRight');
      const after = await getState();
      expect(changedKeys(before, after)).toEqual([h.name]);
      const b = before[h.name] as number[], a = after[h.name] as number[];
      expect(a[0]).toBeCloseTo(b[0] + 0.1, 9);
      expect(a.slice(1)).toEqual(b.slice(1));
      const said = await page.evaluate(() => window.vectorLab.debug.announcement());
      expect(said).toContain(`${h.name} (`);
      expect(said).toContain(formatTuple(a)); // by the lab's one display rule
      expect(await page.textContent('.vgl-handle-key[data-handle="' + h.name + '"]')).toContain(h.name);
      await idle();
      const readouts = await getReadouts();
      expectReadouts(readouts, nodeReadouts(demo, after), `${demo.id} after nudging ${h.name}`);
      expectIndependent(demo.id, after, readouts);
      expectClean();
    });

    it(`its preset button shows the notes' numbers${worked[demo.id] ? ' (worked example)' : ''}`, async () => {
      await ensure(demo.id);
      expect(demo.preset, 'every demo has a preset').toBeDefined();
      const button = page.locator('[data-action="preset"]');
      expect(await button.textContent()).toBe(demo.preset!.label);
      await button.click();
      await idle();
      const expectedState = { ...defaults(demo), ...demo.preset!.state } as State;
      const state = await getState();
      expect(state).toEqual(expectedState);
      const readouts = await getReadouts();
      expectReadouts(readouts, nodeReadouts(demo, state), `${demo.id} preset`);
      expect(expectIndependent(demo.id, state, readouts), 'an independent check with a value').toBeGreaterThan(0);
      const w = worked[demo.id];
      if (w) {
        for (const [k, e] of Object.entries(w.readouts)) expect(readoutClose(readouts[k], e), `${k} = ${JSON.stringify(readouts[k])}, notes ${JSON.stringify(e)}`).toBe(true);
        const rows = await formulaRows();
        for (const text of w.rows) expect(rows.some((r) => r.includes(text)), `formula panel shows ${text}: ${JSON.stringify(rows)}`).toBe(true);
        if (w.message) expect(await formulaMessage()).toMatch(w.message);
      }
      expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
      await shot(`${demo.id}-preset`);
      expectClean();
    });
  });
}

// ------------------------------------------------------------------ edge cases on real demos

describe('degenerate states, refused text, undo, URL state', () => {
  async function showDemo(id: string): Promise<void> {
    expect(await page.evaluate((i) => window.vectorLab.show(i), id)).toBe(true);
    await idle();
  }

  async function setState(partial: Record<string, unknown>): Promise<void> {
    const res = await page.evaluate((p) => window.vectorLab.setState(p), partial);
    expect(res.rejected).toEqual([]);
    await idle();
  }

  /** The message is in the API and visible in the panel, styled as a warning; no exception. */
  async function expectWarning(pattern: RegExp): Promise<void> {
    const message = await page.evaluate(() => window.vectorLab.message());
    expect(message).toMatch(pattern);
    expect(await formulaMessage()).toBe(message);
    expect(await page.getAttribute('.vgl-formula-message', 'class')).toContain('vgl-warn');
    expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
    expect(await page.isVisible('.vgl-error')).toBe(false);
    const id = (await page.evaluate(() => window.vectorLab.demo))!;
    expectReadouts(await getReadouts(), nodeReadouts(demos.find((d) => d.id === id)!, await getState()), `${id} degenerate`);
  }

  it('ray-plane: a ray parallel to the plane says "parallel"', async () => {
    await showDemo('ray-plane');
    await setState({ P0: [-2, -1, 4], v: [2, 0, -1], Q: [0, 0, 1], N: [1, 0, 2] }); // N • v = 0, N • P0 ≠ D
    await expectWarning(/parallel/);
    expect((await getReadouts()).t).toBeNull();
    expect(await page.evaluate(() => window.vectorLab.readouts()!['N•v'])).toBe(0);
    expect((await formulaRows()).some((r) => r.includes('parallel'))).toBe(true);
    expectClean();
  });

  it('plane: three collinear points define no plane', async () => {
    await showDemo('plane');
    await setState({ P1: [0, 0, 0], P2: [1, 1, 1], P3: [2, 2, 2] });
    await expectWarning(/one line|collinear/);
    expect((await getReadouts()).N).toBeNull();
    await setState({ P3: [0, 0, 0] }); // and coincident points
    await expectWarning(/coincide/);
    expectClean();
  });

  it('cross-product and dot-product: a zero vector', async () => {
    await showDemo('cross-product');
    await setState({ a: [0, 0, 0] });
    await expectWarning(/zero vector/);
    expect((await getReadouts())['a × b']).toEqual([0, 0, 0]);
    await showDemo('dot-product');
    await setState({ v: [0, 0, 0] });
    await expectWarning(/zero vector/);
    expect((await getReadouts())['θ°']).toBeNull();
    expectClean();
  });

  it('a point field of a real demo refuses "abc" with a visible message and keeps the state', async () => {
    await showDemo('ray-sphere');
    const before = await getState();
    const field = page.locator('.vgl-gui-tuple[data-input="P0"] input').first();
    await field.click();
    await page.keyboard.press('Control+a');
    await page.keyboard.type('abc');
    await page.keyboard.press('Enter');
    const msg = page.locator('.vgl-field-error:not([hidden])');
    expect(await msg.count()).toBe(1);
    expect(await msg.isVisible()).toBe(true);
    expect(await msg.textContent()).toMatch(/^P0\.x: .*kept −?4$/);
    expect(await field.inputValue()).toBe('-4');
    expect(await getState()).toEqual(before);
    // Good text is taken (and clears the message).
    await field.click();
    await page.keyboard.press('Control+a');
    await page.keyboard.type('-3.5');
    await page.keyboard.press('Enter');
    expect((await getState()).P0).toEqual([-3.5, 3, 0]);
    expect(await page.locator('.vgl-field-error:not([hidden])').count()).toBe(0);
    expectClean();
  });

  it('Ctrl+Z after a real drag restores the previous state and readouts', async () => {
    await showDemo('ray-sphere');
    const before = await getState();
    const readoutsBefore = await getReadouts();
    const h = (await page.evaluate(() => window.vectorLab.handles())).find((x) => x.name === 'C')!;
    expect(h.visible).toBe(true);
    await drag(h.x, h.y, -50, 35);
    const moved = await getState();
    expect(changedKeys(before, moved)).toEqual(['C']);
    await page.click('.vgl-panel .vgl-title');
    await page.keyboard.press('Control+z');
    await idle();
    expect(await getState()).toEqual(before);
    expectReadouts(await getReadouts(), readoutsBefore, 'after undo');
    expect(await page.evaluate(() => window.vectorLab.debug.announcement())).toBe('Undone');
    await page.keyboard.press('Control+Shift+z');
    expect(await getState()).toEqual(moved);
    expectClean();
  });

  it('#demo=ray-sphere&state=… loads that state', async () => {
    const demo = demos.find((d) => d.id === 'ray-sphere')!;
    const state = { ...defaults(demo), P0: [-4, 1, 0.5], v: [1.5, 0, 0], C: [1, 0, 0], r: 2, method: 'geometric' } as State;
    await open('ray-sphere', `#demo=ray-sphere&state=${encodeURIComponent(JSON.stringify(state))}`, true);
    expect(await getState()).toEqual(state);
    expect(await page.evaluate(() => window.vectorLab.notice())).toBeNull();
    const readouts = await getReadouts();
    expectReadouts(readouts, nodeReadouts(demo, state), 'state from the URL');
    expectIndependent('ray-sphere', state, readouts);
    expect(readouts.t).not.toBeNull();
    expect(await page.inputValue('.vgl-gui-tuple[data-input="P0"] input >> nth=2')).toBe('0.5');
    expect((await formulaRows()).some((r) => /^h=\d/.test(r)), 'the geometric method\'s h row').toBe(true);
    expectClean();
  });
});
