// Demos in Chromium beyond the sweep (every demo page's own checks are in demo-pages.test.ts):
// the degenerate cases, a refused field, undo of a drag and a state from the URL.
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { loadDemoCodes } from '../../src/demos/load';
import { demos } from '../../src/demos/registry';
import { baseUrl, launch, openLab, type LabPage } from './harness';
import { expectIndependent } from './checks/core-independent';
import { drag as dragOn } from './checks/interaction';
import { changedKeys, defaults, expectReadouts, getReadouts as readoutsOf, getState as stateOf, nodeReadouts, type State } from './checks/readouts';
import { formulaMessage as messageOf, formulaRows as rowsOf } from './checks/worked-examples';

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
const getState = () => stateOf(page);
const getReadouts = () => readoutsOf(page);
const formulaRows = () => rowsOf(page);
const formulaMessage = () => messageOf(page);
const drag = (x: number, y: number, dx: number, dy: number) => dragOn(page, x, y, dx, dy);

function expectClean(): void {
  expect(lab.console.problems()).toEqual([]);
  lab.console.clear();
}

let loads = 0;
/** Opens `hash` with a fresh page load (a different query string makes it a real navigation). */
async function open(id: string, hash: string): Promise<void> {
  await page.goto(`${baseUrl()}?load=${++loads}${hash}`);
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await idle();
  expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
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
    await open('ray-sphere', `#demo=ray-sphere&state=${encodeURIComponent(JSON.stringify(state))}`);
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
