// Every demo of the registry, swept once in Chromium: its page opened at #demo=<id> on a 1280×800
// screen and on a 390×844 touch phone (one tab per viewport, each demo's URL opened once in it),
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
// warning, a failed request or a request to another origin during it.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition } from '../../src/demos/types';
import { loadDemoCodes } from '../../src/demos/load';
import { inspect } from 'node:util';
import { embedFrame, hostPage, html, startEmbedEnv, type EmbedEnv } from './embed-harness';
import { ConsoleCollector, showDemoState } from './harness';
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

/** A tab of the sweep, with what it logged and what it tried to load from elsewhere since the last check. */
interface Tab {
  readonly page: Page;
  readonly console: ConsoleCollector;
  readonly foreign: string[];
}

let env: EmbedEnv;
let desktop: Tab;
let phone: Tab;
let host: Tab;
let embed: Frame;
let baseline: Baseline = {};
let loads = 0;
/** The demo states each tab was checked in (`<id> (default)`, `<id> (preset)`). */
const checked = { desktop: new Set<string>(), phone: new Set<string>(), embed: new Set<string>() };

/** A tab at `url`, offline except for the test server; a phone has touch and a mobile viewport. */
async function openTab(url: string, viewport: { width: number; height: number }, touch = false): Promise<Tab> {
  const context = await env.browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: touch, isMobile: touch });
  const foreign: string[] = [];
  const origin = env.server.origin;
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith(origin + '/') || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    foreign.push(u);
    return route.abort();
  });
  const page = await context.newPage();
  // Generous: the machine may be shared, and WebGL runs on the CPU (SwiftShader).
  page.setDefaultTimeout(60_000);
  const collector = new ConsoleCollector(page);
  // Name the URL of a failed response (the console only says "Failed to load resource: 404").
  page.on('response', (r) => {
    if (r.status() >= 400) collector.entries.push({ type: 'http', text: `${r.status()} ${r.url()}` });
  });
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return { page, console: collector, foreign };
}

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

function errorText(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  const a = e as Error & { actual?: unknown; expected?: unknown };
  const values = 'actual' in a ? ` — actual ${inspect(a.actual, { depth: 4, breakLength: Infinity })}, expected ${inspect(a.expected, { depth: 4, breakLength: Infinity })}` : '';
  return `${e.message}${values}`.slice(0, 4000);
}

/**
 * Runs one check in `tab` and records what it found (a soft failure named `label`, so that the
 * demo's other checks still run): the problems it returned, or the assertion it failed, and the
 * console problems and foreign requests of the tab meanwhile. True when it found nothing.
 */
async function check(tab: Tab, label: string, run: () => Promise<string[] | void>): Promise<boolean> {
  let problems: string[];
  try {
    problems = (await run()) ?? [];
  } catch (e) {
    problems = [`failed: ${errorText(e)}`];
  }
  problems.push(...tab.console.problems().map((p) => `console: ${p}`), ...tab.foreign.splice(0).map((u) => `requested from elsewhere: ${u}`));
  tab.console.clear();
  expect.soft(problems, label).toEqual([]);
  return problems.length === 0;
}

/** The desktop pass: everything, default state then preset. */
async function desktopPass(demo: DemoDefinition<any>): Promise<void> {
  const { page } = desktop;
  const at = (what: string) => `${demo.id} · 1280×800 · ${what}`;
  const fresh = FRESH.has(demo.id);
  const opened = await check(desktop, at(`opens at #demo=<id> (${fresh ? 'a fresh page load' : 'the address bar of the open lab'}) in its default state, the readouts match the core, the canvas shows a picture`), async () => {
    await openDemo(page, demo.id, fresh);
    await checkOpened(page, demo, baseline);
  });
  if (opened) checked.desktop.add(`${demo.id} (default)`);
  await check(desktop, at('default · axe: WCAG 2 A/AA and best practices, zero violations'), () => auditDemoState(page, 'default'));
  await check(desktop, at('default · layout of the panel'), () => layoutProblems(page));
  await check(desktop, at('default · labels apart, off the handles and inside the canvas'), () => checkLabels(page, demo.id, 'default'));
  await check(desktop, at('a real pointer drag changes the state and the readouts, which match src/core for the new state'), () => checkDrag(page, demo));
  await check(desktop, at('a keyboard nudge moves the focused handle by one step, and the live region says so'), () => checkNudge(page, demo));
  await check(desktop, at('formula panel during a drag (from the default state): always KaTeX\'s typeset of the current numbers'), async () => {
    await page.evaluate((id) => {
      window.vectorLab.show(id);
      return window.vectorLab.idle();
    }, demo.id);
    const problems = await formulaDuringDrag(page);
    // Off the canvas: no handle hovered in the checks that follow.
    await page.mouse.move(0, 0);
    return problems;
  });
  if (await check(desktop, at('its preset button shows the notes\' numbers'), () => checkPreset(page, demo))) checked.desktop.add(`${demo.id} (preset)`);
  await check(desktop, at('preset · axe: WCAG 2 A/AA and best practices, zero violations'), () => auditDemoState(page, 'preset'));
  await check(desktop, at('preset · layout of the panel'), () => layoutProblems(page));
  await check(desktop, at('preset · labels apart, off the handles and inside the canvas'), () => checkLabels(page, demo.id, 'preset'));
}

/** The phone pass: axe, layout and labels, default state then preset. */
async function phonePass(demo: DemoDefinition<any>): Promise<void> {
  const { page } = phone;
  const at = (what: string) => `${demo.id} · 390×844 touch · ${what}`;
  for (const which of ['default', 'preset'] as const) {
    let shown = false;
    await check(phone, at(which === 'default' ? 'opens at #demo=<id> (the address bar of the open lab)' : 'shows its preset'), async () => {
      if (which === 'default') await openDemo(page, demo.id, false);
      else if (!(await clickPreset(page))) return ['no preset button shown'];
      shown = true;
    });
    if (!shown) continue;
    checked.phone.add(`${demo.id} (${which})`);
    await check(phone, at(`${which} · axe: WCAG 2 A/AA and best practices, zero violations`), () => auditDemoState(page, which));
    await check(phone, at(`${which} · layout of the panel`), () => layoutProblems(page));
    await check(phone, at(`${which} · labels apart, off the handles and inside the canvas`), () => checkLabels(page, demo.id, which));
  }
}

/** The embed pass: the panel's layout in the default state (it is the lab page's layout, narrower). */
async function embedPass(demo: DemoDefinition<any>): Promise<void> {
  await check(host, `${demo.id} · embed 640×400 · default · layout of the panel`, async () => {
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
  [desktop, phone, host] = await Promise.all([
    openTab(`${env.base}index.html`, DESKTOP),
    openTab(`${env.base}index.html`, PHONE, true),
    openTab(hostUrl, { width: 800, height: 700 }),
  ]);
  await Promise.all([ready(desktop.page), ready(phone.page)]);
  embed = await embedFrame(host.page, '#f');
}, 180_000);

afterAll(async () => {
  for (const t of [desktop, phone, host]) await t?.page.context().close().catch(() => undefined);
  await env?.close();
});

it('the registry in Node and vectorLab.demos list the same 24 demos; an empty demo shows only grid and axes', async () => {
  const ids = await desktop.page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
  expect(ids).toEqual(demos.map((d) => d.id));
  expect(ids).toHaveLength(24);
  expect(Object.keys(independent).sort()).toEqual([...ids].sort());
  baseline = await measureBaseline(desktop.page);
  expect(desktop.console.problems()).toEqual([]);
  desktop.console.clear();
});

describe('every demo page: desktop, phone and embed checks in one visit', () => {
  for (const demo of demos) {
    it(demo.id, async () => {
      // The three tabs are independent: most of the time is spent waiting for frames.
      await Promise.all([desktopPass(demo), phonePass(demo), embedPass(demo)]);
    }, 300_000);
  }

  it('checked every demo in its default and preset state (desktop, phone) and in its default state (embed)', () => {
    const all = demos.map((d) => d.id);
    expect([...checked.desktop].sort()).toEqual(all.flatMap((id) => [`${id} (default)`, `${id} (preset)`]).sort());
    expect([...checked.phone].sort()).toEqual(all.flatMap((id) => [`${id} (default)`, `${id} (preset)`]).sort());
    expect([...checked.embed].sort()).toEqual(all.map((id) => `${id} (default)`).sort());
  });
});
