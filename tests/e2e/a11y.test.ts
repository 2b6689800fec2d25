// The accessibility audit: axe-core, WCAG 2 A and AA plus best practices (checks/axe.ts), on the
// pages a student meets beyond the demos themselves (every demo, default and preset, on a 1280×800
// screen and a 390×844 touch phone, is audited by demo-pages.test.ts): the home page, a task bar
// and the precision lens open, the embed page with and without its panel, and the sample course
// pages with their figures. Zero violations; a failure lists each rule with its impact, the
// elements' selectors and their HTML. Then the preferences: forced colours keep focus rings and
// buttons visible in system colours, reduced motion stops every transition.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { embedFrame, openPage, startEmbedEnv, type EmbedEnv, type OpenPage } from './embed-harness';
import { ConsoleCollector } from './harness';
import { at, audit, type Finding } from './checks/axe';

const DESKTOP = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };

let env: EmbedEnv;
const opened: OpenPage[] = [];

async function open(url: string, viewport = DESKTOP, touch = false): Promise<Page> {
  if (!touch) {
    const o = await openPage(env, url, { viewport });
    opened.push(o);
    return ready(o.page);
  }
  const context = await env.browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  page.setDefaultTimeout(60_000);
  opened.push({ context, page, console: new ConsoleCollector(page), foreign: [] });
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return ready(page);
}

async function ready(page: Page): Promise<Page> {
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
  return page;
}

beforeAll(async () => {
  env = await startEmbedEnv();
}, 120_000);

afterAll(async () => {
  for (const o of opened) await o.context.close().catch(() => undefined);
  await env?.close();
});

describe('axe-core: WCAG 2 A/AA and best practices, zero violations', () => {
  let desktop: Page;
  let phone: Page;

  beforeAll(async () => {
    [desktop, phone] = await Promise.all([open(`${env.base}index.html`), open(`${env.base}index.html`, PHONE, true)]);
  }, 120_000);

  it('the home page (desktop and phone)', async () => {
    expect([...at('desktop home', await audit(desktop)), ...at('phone home', await audit(phone))]).toEqual([]);
  });

  it('a demo with the precision lens open, and with a task posed (desktop and phone)', async () => {
    const findings: Finding[] = [];
    for (const [where, page] of [['desktop', desktop], ['phone', phone]] as const) {
      await page.evaluate(() => window.vectorLab.show('ray-sphere', { lens: true }));
      await page.evaluate(() => window.vectorLab.idle());
      expect(await page.locator('.vgl-lens').count(), `${where}: the lens panel is shown`).toBeGreaterThan(0);
      findings.push(...at(`${where} lens`, await audit(page)));
      expect(await page.evaluate(() => window.vectorLab.startTask('graze', { demo: 'ray-sphere' }))).toBe(true);
      await page.evaluate(() => window.vectorLab.idle());
      await page.evaluate(() => {
        window.vectorLab.check();
        window.vectorLab.hint();
      });
      await page.evaluate(() => window.vectorLab.idle());
      expect(await page.locator('.vgl-task').count(), `${where}: the task bar is shown`).toBeGreaterThan(0);
      findings.push(...at(`${where} task`, await audit(page)));
      await page.evaluate(() => window.vectorLab.stopTask());
    }
    expect(findings).toEqual([]);
  }, 120_000);

  it('the embed page, with and without its panel, with the lens open and with a task link', async () => {
    const findings: Finding[] = [];
    // One page: a new hash rebuilds the embed (embed.ts), as when a course page changes the iframe's src.
    const page = await open(`${env.base}embed.html#demo=ray-sphere`, { width: 800, height: 600 });
    for (const hash of ['demo=ray-sphere', 'demo=ray-sphere&panel=none', 'demo=dot-product&task=perpendicular', 'demo=ray-sphere&state=%7B%22lens%22%3Atrue%7D']) {
      if (!page.url().endsWith(`#${hash}`)) {
        await page.evaluate((h) => {
          (window as unknown as { vectorLab?: unknown }).vectorLab = undefined;
          location.hash = h;
        }, hash);
        await ready(page);
      }
      const shown = await page.evaluate(() => ({
        demo: window.vectorLab.demo,
        heading: document.querySelector('h1')?.textContent ?? null,
        panel: !document.querySelector<HTMLElement>('.vgl-panel')?.hidden,
      }));
      expect(shown.heading, hash).toMatch(/ — Vector Geometry Lab$/);
      expect(shown.panel, hash).toBe(!hash.includes('panel=none'));
      findings.push(...at(`embed ${hash} (${shown.demo})`, await audit(page)));
    }
    expect(findings).toEqual([]);
  }, 180_000);

  it.each(['course-page.html', 'course-tasks.html'])('the sample course page %s, and every figure in it', async (name) => {
    const o = await openPage(env, `${env.base}examples/${name}`, { viewport: DESKTOP });
    opened.push(o);
    const page = o.page;
    await page.waitForLoadState('load');
    const findings: Finding[] = [];
    // The iframes load lazily: scroll each into view, then audit its own document.
    const frames = page.locator('iframe');
    for (let i = 0; i < (await frames.count()); i++) {
      await frames.nth(i).scrollIntoViewIfNeeded();
      const frame = await embedFrame(page, `iframe >> nth=${i}`);
      findings.push(...at(`${name} iframe ${i}`, await audit(frame)));
    }
    await page.evaluate(async () => {
      for (const e of document.querySelectorAll('vector-lab')) await (e as unknown as { idle(): Promise<void> }).idle();
    });
    findings.push(...at(name, await audit(page)));
    expect(findings).toEqual([]);
  }, 120_000);
});

describe('preferences', () => {
  it('forced colours: focus outlines, buttons and the focused handle use system colours', async () => {
    const page = await open(`${env.base}index.html#demo=dot-product`);
    await page.emulateMedia({ forcedColors: 'active' });
    await page.keyboard.press('Shift'); // focus by keyboard from now on: programmatic focus is :focus-visible
    const s = await page.evaluate(() => {
      const probe = document.body.appendChild(document.createElement('span'));
      probe.style.color = 'Highlight';
      const highlight = getComputedStyle(probe).color;
      probe.remove();
      const ring = (e: HTMLElement | null) => {
        if (!e) return 'missing';
        e.focus();
        const c = getComputedStyle(e);
        return `${c.outlineStyle} ${c.outlineWidth} ${c.outlineColor === highlight ? 'Highlight' : c.outlineColor}`;
      };
      const button = document.querySelector<HTMLElement>('.vgl-panel [data-action="reset"]')!;
      return {
        forced: matchMedia('(forced-colors: active)').matches,
        buttonBorder: getComputedStyle(button).borderTopStyle,
        buttonRing: ring(button),
        handleRing: ring(document.querySelector<HTMLElement>('.vgl-handle-key')),
      };
    });
    expect(s).toEqual({ forced: true, buttonBorder: 'solid', buttonRing: 'solid 3px Highlight', handleRing: 'solid 3px Highlight' });
    await page.context().close();
  });

  it('reduced motion: no CSS transition or animation anywhere', async () => {
    const page = await open(`${env.base}index.html`);
    const moving = () => [...document.querySelectorAll('*')].filter((e) => {
      const c = getComputedStyle(e);
      const dur = (v: string) => v.split(',').some((d) => parseFloat(d) > 0);
      return dur(c.transitionDuration) || (c.animationName !== 'none' && dur(c.animationDuration));
    }).map((e) => e.className || e.tagName);
    // The check can fail: without the preference the home page's cards do move.
    expect((await page.evaluate(moving)).length).toBeGreaterThan(0);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    expect(await page.evaluate(moving)).toEqual([]);
    await page.evaluate(() => window.vectorLab.show('ray-sphere', { lens: true }));
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(moving)).toEqual([]);
    await page.context().close();
  });
});

describe('the pages audited', () => {
  it('logged no console error or warning, and loaded nothing from elsewhere', () => {
    expect(opened.flatMap((o) => o.console.problems())).toEqual([]);
    expect(opened.flatMap((o) => o.foreign)).toEqual([]);
  });
});
