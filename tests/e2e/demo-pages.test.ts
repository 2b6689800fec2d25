// Every demo of the registry, swept once in Chromium: its page opened at #demo=<id> once on a
// 1280×800 screen and once on a 390×844 touch phone (in open tabs of the lab, see LANES),
// and shown in the embed (embed.html in a 640×400 iframe of a page that scrolls); there every
// check of tests/e2e/checks/ runs, in the default state and then in the preset:
// - desktop: the demo opens from its URL with its default state, readouts that match the demo
//   module and src/core, and a picture (screenshot <id>.png); axe, the panel's layout and the
//   labels; a real pointer drag and a keyboard nudge (readouts against the core again); the
//   formula rows live and current during a drag; the preset's worked example (<id>-preset.png);
//   axe, layout and labels in the preset;
// - phone: axe, layout and labels, default and preset;
// - embed: the panel's layout, default state.
// Each demo is one test; a failure names the demo, the viewport, the state and the check, and
// every check of the demo runs even when one fails. Each check also fails on a console error or
// warning, a failed request or a request to another origin during it. Two demos are swept at a
// time, each in tabs of its own (most of the time is spent waiting for frames): the test of a
// demo starts the next demo's sweep, then reports its own.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition } from '../../src/demos/types';
import { loadDemoCodes } from '../../src/demos/load';
import { embedFrame, hostPage, html, startEmbedEnv, type EmbedEnv } from './embed-harness';
import { showDemoState } from './harness';
import { check, Lane, openTab, report, type Finding, type Tab } from './sweep-harness';
import { auditDemoState } from './checks/axe';
import { independent } from './checks/core-independent';
import { formulaDuringDrag } from './checks/formula';
import { checkDrag, checkNudge } from './checks/interaction';
import { checkLabels } from './checks/labels';
import { layoutProblems } from './checks/layout';
import { checkOpened, measureBaseline, type Baseline } from './checks/picture';
import { idle } from './checks/readouts';
import { checkPreset } from './checks/worked-examples';

const DESKTOP = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };
/**
 * Demos opened on the desktop with a fresh page load (the app boots at `#demo=<id>`): one of each
 * kind — no handles, 2D, the inset view, a ray demo. Booting the lab takes seconds on loaded
 * cores, so the others are opened by entering `#demo=<id>` in the address bar of the open lab (a
 * same-document navigation: the lab follows the hash, as it does for a link).
 */
const FRESH = new Set(['handedness', 'points-vectors', 'viewer-axes', 'ray-polyhedron']);

/** Demos swept at the same time, each in a desktop and a phone tab of its own (the embed is quick: one for all). */
const LANES = 2;

let env: EmbedEnv;
let desktops: Lane[] = [];
let phones: Lane[] = [];
let host: Lane;
let embed: Frame;
let baseline: Baseline = {};
let loads = 0;
/** The demo states each tab was checked in (`<id> (default)`, `<id> (preset)`). */
const checked = { desktop: new Set<string>(), phone: new Set<string>(), embed: new Set<string>() };

async function ready(page: Page): Promise<void> {
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await idle(page);
}

/** Opens demo `id` from its URL: a fresh page load, or the hash entered in the address bar of the open lab. */
async function openDemo(page: Page, id: string, fresh: boolean): Promise<void> {
  if (fresh) {
    // A different query string makes it a real navigation, without a detour through about:blank.
    await page.goto(`${env.base}index.html?load=${++loads}#demo=${id}`, { waitUntil: 'domcontentloaded' });
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
  } else {
    await page.goto(`${page.url().split('#')[0]}#demo=${id}`);
    await page.waitForFunction((i) => window.vectorLab?.demo === i, id);
  }
  await idle(page);
  expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
}

/** Clicks the panel's preset button (the demo is shown, in any state) and waits until it is drawn; false when it has none. */
async function clickPreset(page: Page): Promise<boolean> {
  const has = await page.evaluate(() => {
    const b = document.querySelector<HTMLButtonElement>('[data-action="preset"]');
    if (!b || b.hidden) return false;
    b.click();
    return true;
  });
  if (has) await idle(page);
  return has;
}

/** The desktop pass: everything, default state then preset. */
async function desktopPass(desktop: Tab, demo: DemoDefinition<any>, out: Finding[]): Promise<void> {
  const { page } = desktop;
  const at = (what: string) => `${demo.id} · 1280×800 · ${what}`;
  const fresh = FRESH.has(demo.id);
  const opened = await check(out, desktop, at(`opens at #demo=<id> (${fresh ? 'a fresh page load' : 'the address bar of the open lab'}) in its default state, the readouts match the core, the canvas shows a picture`), async () => {
    await openDemo(page, demo.id, fresh);
    await checkOpened(page, demo, baseline);
  });
  if (opened) checked.desktop.add(`${demo.id} (default)`);
  await check(out, desktop, at('default · axe: WCAG 2 A/AA and best practices, zero violations'), () => auditDemoState(page, 'default'));
  await check(out, desktop, at('default · layout of the panel'), () => layoutProblems(page));
  await check(out, desktop, at('default · labels apart, off the handles and inside the canvas'), () => checkLabels(page, demo.id, 'default'));
  await check(out, desktop, at('a real pointer drag changes the state and the readouts, which match src/core for the new state'), () => checkDrag(page, demo));
  await check(out, desktop, at('a keyboard nudge moves the focused handle by one step, and the live region says so'), () => checkNudge(page, demo));
  await check(out, desktop, at('formula panel during a drag (from the default state): always KaTeX\'s typeset of the current numbers'), async () => {
    await page.evaluate((id) => {
      window.vectorLab.show(id);
      return window.vectorLab.idle();
    }, demo.id);
    const problems = await formulaDuringDrag(page);
    // Off the canvas: no handle hovered in the checks that follow.
    await page.mouse.move(0, 0);
    return problems;
  });
  if (await check(out, desktop, at('its preset button shows the notes\' numbers'), () => checkPreset(page, demo))) checked.desktop.add(`${demo.id} (preset)`);
  await check(out, desktop, at('preset · axe: WCAG 2 A/AA and best practices, zero violations'), () => auditDemoState(page, 'preset'));
  await check(out, desktop, at('preset · layout of the panel'), () => layoutProblems(page));
  await check(out, desktop, at('preset · labels apart, off the handles and inside the canvas'), () => checkLabels(page, demo.id, 'preset'));
}

/** The phone pass: axe, layout and labels, default state then preset. */
async function phonePass(phone: Tab, demo: DemoDefinition<any>, out: Finding[]): Promise<void> {
  const { page } = phone;
  const at = (what: string) => `${demo.id} · 390×844 touch · ${what}`;
  for (const which of ['default', 'preset'] as const) {
    let shown = false;
    await check(out, phone, at(which === 'default' ? 'opens at #demo=<id> (the address bar of the open lab)' : 'shows its preset'), async () => {
      if (which === 'default') await openDemo(page, demo.id, false);
      else if (!(await clickPreset(page))) return ['no preset button shown'];
      shown = true;
    });
    if (!shown) continue;
    checked.phone.add(`${demo.id} (${which})`);
    await check(out, phone, at(`${which} · axe: WCAG 2 A/AA and best practices, zero violations`), () => auditDemoState(page, which));
    await check(out, phone, at(`${which} · layout of the panel`), () => layoutProblems(page));
    await check(out, phone, at(`${which} · labels apart, off the handles and inside the canvas`), () => checkLabels(page, demo.id, which));
  }
}

/** The embed pass: the panel's layout in the default state (it is the lab page's layout, narrower). */
async function embedPass(host: Tab, demo: DemoDefinition<any>, out: Finding[]): Promise<void> {
  await check(out, host, `${demo.id} · embed 640×400 · default · layout of the panel`, async () => {
    expect(await showDemoState(embed, demo.id, 'default'), 'shown').toBe(true);
    checked.embed.add(`${demo.id} (default)`);
    return layoutProblems(embed, true);
  });
}

// The full result in Node too (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

beforeAll(async () => {
  env = await startEmbedEnv();
  const hostUrl = hostPage(env, 'sweep-host.html', html(`
    <p style="height: 300px">Course text above the figure.</p>
    <iframe id="f" src="./embed.html#demo=handedness" style="width: 640px; height: 400px; border: 0"></iframe>
    <p style="height: 2000px">More course text.</p>`));
  const tabs = await Promise.all([
    ...Array.from({ length: LANES }, () => openTab(env, `${env.base}index.html`, DESKTOP)),
    ...Array.from({ length: LANES }, () => openTab(env, `${env.base}index.html`, PHONE, true)),
    openTab(env, hostUrl, { width: 800, height: 700 }),
  ]);
  desktops = tabs.slice(0, LANES).map((t) => new Lane(t));
  phones = tabs.slice(LANES, 2 * LANES).map((t) => new Lane(t));
  host = new Lane(tabs[2 * LANES]);
  await Promise.all(tabs.slice(0, 2 * LANES).map((t) => ready(t.page)));
  embed = await embedFrame(host.tab.page, '#f');
}, 180_000);

afterAll(async () => {
  // A sweep started ahead of a test that was filtered out ends before its tabs close.
  await Promise.allSettled(sweeps.values());
  for (const l of [...desktops, ...phones, host]) await l?.tab.page.context().close().catch(() => undefined);
  await env?.close();
});

const sweeps = new Map<number, Promise<Finding[]>>();

/** Sweeps demo `i` (once): its desktop and phone passes in the tabs of its lane, its embed pass in the embed, all at the same time. */
function sweep(i: number): Promise<Finding[]> {
  let s = sweeps.get(i);
  if (!s) {
    const demo = demos[i];
    const found: [Finding[], Finding[], Finding[]] = [[], [], []];
    s = Promise.all([
      desktops[i % LANES].run((t) => desktopPass(t, demo, found[0])),
      phones[i % LANES].run((t) => phonePass(t, demo, found[1])),
      host.run((t) => embedPass(t, demo, found[2])),
    ]).then(() => found.flat());
    sweeps.set(i, s);
  }
  return s;
}

it('the registry in Node and vectorLab.demos list the same 24 demos; an empty demo shows only grid and axes', async () => {
  const { page, console } = desktops[0].tab;
  const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
  expect(ids).toEqual(demos.map((d) => d.id));
  expect(ids).toHaveLength(24);
  expect(Object.keys(independent).sort()).toEqual([...ids].sort());
  // Every desktop tab has the same canvas: one baseline for all.
  baseline = await measureBaseline(page);
  expect(console.problems()).toEqual([]);
  console.clear();
});

describe('every demo page: desktop, phone and embed checks in one visit', () => {
  for (const [i, demo] of demos.entries()) {
    it(demo.id, async () => {
      const mine = sweep(i);
      if (i + 1 < demos.length) void sweep(i + 1);
      report(await mine);
    }, 300_000);
  }

  it('checked every demo in its default and preset state (desktop, phone) and in its default state (embed)', () => {
    const all = demos.map((d) => d.id);
    expect([...checked.desktop].sort()).toEqual(all.flatMap((id) => [`${id} (default)`, `${id} (preset)`]).sort());
    expect([...checked.phone].sort()).toEqual(all.flatMap((id) => [`${id} (default)`, `${id} (preset)`]).sort());
    expect([...checked.embed].sort()).toEqual(all.map((id) => `${id} (default)`).sort());
  });
});
