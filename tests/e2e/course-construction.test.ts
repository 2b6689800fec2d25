// A course's construction steps in the player (course.html, standalone): the author's own
// construction opens in Construct mode, the student drags a free vector with the mouse and the
// derived cross product follows; leaving the step and coming back, and reloading the page, give
// back what the student built (kept with the progress). A construction task as a step's task: a
// wrong construction scores less than the built solution, whose check solves the step, and the
// summary counts it.
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { baseUrl, ConsoleCollector, launch } from './harness';

const CROSS = {
  version: 1, dimension: 3,
  objects: [{ id: 'u', type: 'vector', value: [3, 1, 0] }, { id: 'v', type: 'vector', value: [1, 2, 2] }, { id: 'n', op: 'cross', args: ['u', 'v'], label: 'u × v' }],
};
const COURSE = {
  format: 'vector-geometry-lab-course', version: 1, id: 'construction-steps', title: 'Constructions',
  steps: [
    { id: 'explore', title: 'Explore', text: 'Drag $u$: the normal $u \\times v$ follows.', construction: CROSS },
    { id: 'project', title: 'Build the projection', text: 'Dot products, a ratio and scaling only.', task: 'projection-dot-scale' },
    { id: 'dot', text: 'A demo after them.', demo: 'dot-product' },
  ],
};
const PATH = `course.html#course=${encodeURIComponent(JSON.stringify(COURSE))}`;

let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

async function open(): Promise<{ context: BrowserContext; page: Page; console: ConsoleCollector }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const collector = new ConsoleCollector(page);
  await page.goto(baseUrl() + PATH);
  await ready(page);
  return { context, page, console: collector };
}

/** The course's one demo step; the others show constructions. */
const DEMO_STEP = COURSE.steps.findIndex((s) => 'demo' in s);

/** The player is ready and the step's lab idle; on a construction step, Construct mode is open. */
async function ready(page: Page): Promise<void> {
  await page.waitForFunction(() => document.getElementById('course')?.dataset.state === 'ready', null, { timeout: 60_000 });
  await page.waitForFunction((demoStep) => {
    const c = window.vectorCourse!;
    return c.progress().current === demoStep ? !!c.lab() : c.lab()?.getConstruction() != null;
  }, DEMO_STEP, { timeout: 60_000 });
  await page.evaluate(() => window.vectorCourse!.lab()?.idle());
}

type Obj = { id: string; value?: number[]; op?: string };
const objects = (page: Page) => page.evaluate(() => (window.vectorCourse!.lab()!.getConstruction()!.objects as unknown as Obj[]));
const valueOf = async (page: Page, id: string) => (await objects(page)).find((o) => o.id === id)?.value;
const goTo = async (page: Page, step: number) => {
  await page.click(`.vgc-step-dot[data-step="${step}"]`);
  await page.waitForFunction((i) => window.vectorCourse!.progress().current === i, step);
  await ready(page);
};

describe('construction steps in the course player', () => {
  it('shows the author\'s construction in Construct mode, follows a mouse drag, and keeps what the student built across steps and a reload', async () => {
    const { context, page, console } = await open();
    expect(await page.textContent('.vgc-step-title')).toBe('Explore');
    expect((await objects(page)).map((o) => o.id)).toEqual(['u', 'v', 'n']);
    const handles = await page.evaluate(() => window.vectorCourse!.lab()!.handles());
    const u = handles.find((h) => h.name === 'u' && h.visible)!;
    expect(u, 'u has a handle on screen').toBeTruthy();
    await page.mouse.move(u.x, u.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(u.x + 6 * i, u.y - 4 * i);
    await page.mouse.up();
    await page.evaluate(() => window.vectorCourse!.lab()!.idle());
    const dragged = (await valueOf(page, 'u'))!;
    expect(dragged).not.toEqual([3, 1, 0]);
    const r = await page.evaluate(() => window.vectorCourse!.lab()!.readouts()!);
    const [a, b] = [r.u as number[], r.v as number[]];
    const want = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    (r.n as number[]).forEach((x, i) => expect(x).toBeCloseTo(want[i], 9));

    await goTo(page, DEMO_STEP);
    await goTo(page, 0);
    expect(await valueOf(page, 'u')).toEqual(dragged);
    await page.reload();
    await ready(page);
    expect(await page.evaluate(() => window.vectorCourse!.progress().current)).toBe(0);
    expect(await valueOf(page, 'u')).toEqual(dragged);
    expect(console.problems()).toEqual([]);
    await context.close();
  });

  it('poses a construction task as a step\'s task: a check without an answer scores 0, the built solution solves the step, and the summary counts it', async () => {
    const { context, page, console } = await open();
    await goTo(page, 1);
    await page.waitForFunction(() => window.vectorCourse!.lab()!.getTask()?.id === 'projection-dot-scale');
    expect(await page.textContent('.vgc-step-title')).toBe('Build the projection');
    expect((await objects(page)).map((o) => o.id)).toEqual(['u', 'v']);
    const first = await page.evaluate(() => window.vectorCourse!.lab()!.check());
    expect(first).toMatchObject({ passed: false, score: 0 });
    expect(await page.textContent('.vgc-result')).toMatch(/^Not solved yet: best score 0 % after 1 check/);
    // Built as a student does, with the tool bar, the scene and the object list.
    const click = async (name: string) => {
      const h = (await page.evaluate(() => window.vectorCourse!.lab()!.handles())).find((x) => x.name === name && x.visible)!;
      await page.mouse.click(h.x, h.y);
    };
    const pick = (id: string) => page.click(`[data-construct="pick"][aria-label="Pick ${id}"]`);
    await page.click('[data-tool="op:dot"]');
    await click('u');
    await click('v');
    // The tool stays in use for the next dot product.
    await click('u');
    await click('u');
    await page.click('[data-tool="op:ratio"]');
    await pick('k');
    await pick('k1');
    await page.click('[data-tool="op:scale"]');
    await click('u');
    await pick('k2');
    await page.keyboard.press('Escape');
    await page.selectOption('[data-task="answer"]', 'v1');
    await page.click('[data-task="check"]');
    expect(await page.evaluate(() => window.vectorCourse!.lab()!.getTask())).toMatchObject({ status: 'solved' });
    expect(await page.textContent('.vgc-result')).toMatch(/^Solved ✓ \(2 checks\)/);
    const p = await page.evaluate(() => window.vectorCourse!.progress());
    expect(p.steps[1]).toMatchObject({ passed: true, checks: 2, score: 1 });
    expect((p.steps[1].construction as { answer?: string }).answer).toBe('v1');
    await page.click(`.vgc-step-dot[data-step="${COURSE.steps.length}"]`); // the summary
    expect(await page.textContent('.vgc-summary tbody tr:nth-child(2)')).toContain('solved');
    expect(await page.textContent('.vgc-summary tfoot')).toContain('1 of 1 solved');
    expect(console.problems()).toEqual([]);
    await context.close();
  });
});
