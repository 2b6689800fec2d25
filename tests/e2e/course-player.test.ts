// The course player standalone (course.html on the built site, no LMS): the example course's
// steps one at a time with their typeset text and live demo, a check kept and resumed from
// localStorage after a reload, the layout at 1280×800 and at 390×844 with touch, the summary's
// "Download for your LMS" zip, and course input that is malformed or hostile: it gets a clear
// error, and nothing of it runs.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { unzipSync, strFromU8 } from 'fflate';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { outDir } from './global-setup';
import { baseUrl, ConsoleCollector, launch } from './harness';

const EXAMPLE = 'course.html?src=courses/vector-geometry-basics.json';
const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** axe-core's WCAG 2 A / AA and best-practice violations of the page, one line per node. */
async function audit(page: Page): Promise<string[]> {
  await page.addScriptTag({ content: AXE });
  return page.evaluate(async () => {
    const axe = (window as unknown as { axe: typeof import('axe-core') }).axe;
    const r = await axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'] }, resultTypes: ['violations'] });
    return r.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${n.target.join(' ')} — ${n.html.slice(0, 120)}`));
  });
}

let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

async function open(path: string, viewport = { width: 1280, height: 800 }, touch = false): Promise<{ context: BrowserContext; page: Page; console: ConsoleCollector }> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: touch, isMobile: touch, acceptDownloads: true });
  const page = await context.newPage();
  const collector = new ConsoleCollector(page);
  await page.goto(baseUrl() + path);
  await page.waitForFunction(() => document.getElementById('course')?.dataset.state !== 'loading', null, { timeout: 60_000 });
  return { context, page, console: collector };
}

const state = (page: Page) => page.evaluate(() => document.getElementById('course')!.dataset.state);

/** Layout facts: horizontal overflow, the figure's and the buttons' boxes. */
function layout(page: Page) {
  return page.evaluate(() => {
    const box = (sel: string) => document.querySelector(sel)!.getBoundingClientRect().toJSON() as DOMRect;
    return { overflow: document.documentElement.scrollWidth - innerWidth, figure: box('.vgc-figure'), next: box('.vgc-next'), prev: box('.vgc-prev'), title: box('.vgc-step-title') };
  });
}

describe('the course player, standalone', () => {
  it('shows a step with its formula typeset and its demo, keeps a check and resumes after a reload (1280×800)', async () => {
    const { context, page, console } = await open(EXAMPLE);
    expect(await state(page)).toBe('ready');
    expect(await page.evaluate(() => document.getElementById('course')!.dataset.lms)).toBe('standalone');
    expect(await page.textContent('.vgc-step-title')).toBe('The vector between two points');
    expect(await page.locator('.vgc-text .katex').count()).toBeGreaterThan(2);
    await page.evaluate(() => window.vectorCourse!.lab()!.idle());
    expect(await page.locator('.vgc-figure canvas').count()).toBeGreaterThan(0);
    const l = await layout(page);
    expect(l.overflow).toBeLessThanOrEqual(0);
    expect(l.figure.height).toBeGreaterThanOrEqual(400);
    expect(l.figure.width).toBeGreaterThan(1000);

    await page.evaluate(async () => {
      const lab = window.vectorCourse!.lab()!;
      lab.setState({ Q: [3, 2] });
      lab.check();
    });
    expect(await page.textContent('.vgc-result')).toMatch(/^Solved ✓/);
    expect(await page.getAttribute('.vgc-step-dot[data-step="0"]', 'class')).toContain('is-passed');
    await page.click('.vgc-next');
    await page.waitForFunction(() => window.vectorCourse!.progress().current === 1);
    await page.reload();
    await page.waitForFunction(() => document.getElementById('course')?.dataset.state === 'ready');
    const p = await page.evaluate(() => window.vectorCourse!.progress());
    expect(p.current).toBe(1);
    expect(p.steps[0]).toMatchObject({ visited: true, passed: true, checks: 1 });
    expect(p.steps[0].state).toMatchObject({ Q: [3, 2] });
    expect(await page.textContent('.vgc-count')).toBe('Step 2 of 10 · 1 of 9 tasks solved');
    expect(console.problems()).toEqual([]);
    await context.close();
  });

  it('reads well on a phone (390×844, touch): no sideways scrolling, a tall figure, thumb-sized buttons', async () => {
    const { context, page, console } = await open(EXAMPLE, { width: 390, height: 844 }, true);
    await page.evaluate(() => window.vectorCourse!.lab()!.idle());
    const l = await layout(page);
    expect(l.overflow).toBeLessThanOrEqual(0);
    expect(l.figure.height).toBeGreaterThanOrEqual(420);
    expect(l.next.height).toBeGreaterThanOrEqual(44);
    expect(l.next.right).toBeLessThanOrEqual(390);
    await page.tap('.vgc-next');
    await page.waitForFunction(() => window.vectorCourse!.progress().current === 1);
    expect(await page.textContent('.vgc-step-title')).toBe('The dot product and right angles');
    expect(console.problems()).toEqual([]);
    await context.close();
  });

  it('shows the score per step and the total in the summary, and downloads the course for an LMS', async () => {
    const { context, page, console } = await open(EXAMPLE);
    await page.evaluate(() => localStorage.clear());
    await page.reload();
    await page.waitForFunction(() => document.getElementById('course')?.dataset.state === 'ready');
    await page.evaluate(() => { const lab = window.vectorCourse!.lab()!; lab.setState({ Q: [3, 2] }); lab.check(); });
    await page.click('.vgc-step-sum');
    await page.waitForSelector('.vgc-summary');
    expect(await page.locator('.vgc-summary tbody tr').count()).toBe(10);
    expect(await page.textContent('.vgc-summary tbody tr:first-child td:last-child')).toBe('100 %');
    expect(await page.getAttribute('.vgc-summary tfoot [data-total]', 'data-total')).toBe('11');
    expect(await page.textContent('.vgc-status')).toMatch(/^Not completed yet: 8 tasks to check, 9 steps to see\./);
    await page.selectOption('#vgc-format', 'scorm2004');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('.vgc-download')]);
    expect(download.suggestedFilename()).toBe('vector-geometry-basics-scorm2004.zip');
    const files = unzipSync(new Uint8Array(readFileSync(await download.path())));
    const list = JSON.parse(readFileSync(resolve(outDir, 'course-files.json'), 'utf8')).files as string[];
    expect(Object.keys(files).sort()).toEqual(['imsmanifest.xml', 'course.json', ...list].sort());
    expect(strFromU8(files['imsmanifest.xml'])).toContain('<schemaversion>2004 4th Edition</schemaversion>');
    expect(JSON.parse(strFromU8(files['course.json'])).id).toBe('vector-geometry-basics');
    expect(console.problems()).toEqual([]);
    await context.close();
  });
});

describe('the course player\'s accessibility (axe-core)', () => {
  for (const [name, viewport, touch] of [['desktop', { width: 1280, height: 800 }, false], ['phone', { width: 390, height: 844 }, true]] as const) {
    it(`has no violations on a step and on the summary (${name})`, async () => {
      const { context, page } = await open(EXAMPLE, viewport, touch);
      await page.evaluate(() => window.vectorCourse!.lab()!.idle());
      expect(await audit(page)).toEqual([]);
      await page.click('.vgc-step-sum');
      await page.waitForSelector('.vgc-summary');
      expect(await audit(page)).toEqual([]);
      await context.close();
    });
  }
});

describe('bad course input', () => {
  const hostile = {
    format: 'vector-geometry-lab-course', version: 1, id: 'hostile', title: '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>',
    steps: [{ title: '</h1><script>window.__pwned=3</script>', text: 'Text <b onmouseover="window.__pwned=4">bold</b> and $\\href{javascript:window.__pwned=5}{x}$.', demo: 'dot-product' }],
  };

  it('shows hostile text as text: nothing of it runs, no element is made from it', async () => {
    const { context, page, console } = await open(`course.html#course=${encodeURIComponent(JSON.stringify(hostile))}`);
    expect(await state(page)).toBe('ready');
    expect(await page.textContent('.vgc-course')).toBe(hostile.title);
    expect(await page.textContent('.vgc-step-title')).toBe(hostile.steps[0].title);
    expect(await page.evaluate(() => ({
      pwned: (window as { __pwned?: number }).__pwned ?? null,
      injected: document.querySelectorAll('.vgc-head :is(script, img), .vgc-step-title *, .vgc-text :is(script, img, b, a, [href], [onmouseover])').length,
      title: document.title,
    }))).toEqual({ pwned: null, injected: 0, title: `${hostile.title} — Vector Geometry Lab` });
    expect(console.problems()).toEqual([]);
    await context.close();
  });

  for (const [what, path, message] of [
    ['a malformed course', `course.html#course=${encodeURIComponent('{"format":"vector-geometry-lab-course","version":1,"title":"T","steps":[{"text":"x","demo":"nope"}]}')}`, 'step 1: demo: “nope” is not a demo of the lab'],
    ['broken JSON', `course.html#course=${encodeURIComponent('{"format":')}`, 'the course file is not JSON'],
    ['a course file on another site', 'course.html?src=https://evil.example/course.json', 'the course file (src=) must be on the same site as this page'],
    ['a course link that is too large', `course.html#course=${'x'.repeat(300_000)}`, 'the course in the link is too large'],
    ['a missing course file (the server answers with its home page)', 'course.html?src=courses/none.json', 'the course address gives a web page, not a course file'],
  ] as const) {
    it(`${what}: a clear error, no demo mounted`, async () => {
      const { context, page } = await open(path);
      expect(await state(page)).toBe('error');
      expect(await page.textContent('[role="alert"]')).toContain(message);
      expect(await page.locator('canvas').count()).toBe(0);
      await context.close();
    });
  }
});
