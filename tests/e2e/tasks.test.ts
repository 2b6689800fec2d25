// Tasks in Chromium, with the built dist/ served from a sub-folder and every other
// origin refused. The sample course page (examples/course-tasks.html) poses a task in an iframe,
// in a <vector-lab> element and through mount(): a wrong answer gets feedback in words and score
// 0 (the message equals checkTask in Node); hints come one at a time and the frame's height
// follows them; locked inputs do not move (no handle to drag, disabled fields, refused by
// set-state); solving by a real pointer drag passes (vector-lab:task, the element's task event,
// score 1); the checks run out; Show solution reaches the solution (animated, or at once under
// reduced motion); persist= keeps the attempt across a reload. Then lti=1, bad specs / demos /
// no WebGL (vector-lab:error and a clear message), every built-in task of every demo solved by
// its solution state set through the page, the lab page's Tasks section and task= links, and the
// README's "Ask your students" snippets (the page ones pasted as they are, the Node one run).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { demos } from '../../src/demos/registry';
import { builtInTasks, checkTask, taskSolutionState } from '../../src/tasks/index';
import type { TaskResultJSON } from '../../src/surfaces/types';
import { embedFrame, embedSuite, hostPage, html, openPage, type EmbedEnv, type OpenPage } from './embed-harness';
import { outDir } from './global-setup';
import { screenshotDir } from './harness';
import { serveStatic } from './static-server';

// WebGL runs on the CPU (SwiftShader) and the machine may be shared: these tests get more time.
vi.setConfig({ testTimeout: 300_000, hookTimeout: 300_000 });

/** Records every message the page receives, and which iframe sent it (runs before the page's scripts). */
const RECORD = `window.taskMsgs = [];
window.addEventListener('message', (e) => {
  const f = [...document.querySelectorAll('iframe')].find((x) => x.contentWindow === e.source);
  window.taskMsgs.push({ from: f ? f.id : null, data: e.data });
});`;

interface Msg {
  readonly from: string | null;
  readonly data: any;
}

declare global {
  interface Window {
    taskMsgs: Msg[];
    taskEvents: TaskResultJSON[];
  }
}

const suite = embedSuite();
let env: EmbedEnv;
beforeAll(() => {
  env = suite.env();
});

async function open(url: string, opts: Parameters<typeof openPage>[2] & { init?: string } = {}): Promise<OpenPage> {
  // openPage navigates at once: record the messages from the first one on, in a context of our own.
  const o = suite.track(await openPage(env, 'about:blank', opts));
  await o.context.addInitScript(RECORD + (opts.init ?? ''));
  await o.page.goto(url, { waitUntil: 'domcontentloaded' });
  return o;
}

function expectClean(o: OpenPage): void {
  expect(o.console.problems()).toEqual([]);
  expect(o.foreign).toEqual([]);
}

/** The messages of `type` (or `subject`) the page got from iframe `from`. */
function messages(page: Page, from: string, type: string): Promise<any[]> {
  return page.evaluate(([f, t]) => window.taskMsgs.filter((m) => m.from === f && (m.data?.type === t || m.data?.subject === t)).map((m) => m.data), [from, type]);
}

/** Waits until the page has more than `count` messages of `type` from `from`; returns the last. */
async function nextMessage(page: Page, from: string, type: string, count: number): Promise<any> {
  await page.waitForFunction(([f, t, n]) => window.taskMsgs.filter((m) => m.from === f && (m.data?.type === t || m.data?.subject === t)).length > (n as number), [from, type, count]);
  const all = await messages(page, from, type);
  return all[all.length - 1];
}

/** The text of an element of a frame or page. */
function text(target: Page | Frame, selector: string): Promise<string> {
  return target.$eval(selector, (e) => (e.textContent ?? '').replace(/\s+/g, ' ').trim());
}

interface Point {
  readonly x: number;
  readonly y: number;
}

/**
 * Drags with a real pointer from `from` in `dir` (pixels per step) until `read()` changes sign,
 * then bisects (the button held, sub-pixel moves) until `read()` is within `eps` of zero on the
 * side it started, and releases — as a student would, watching the number while dragging.
 * Returns the last value read.
 */
async function dragUntilZero(page: Page, from: Point, dir: Point, read: () => Promise<number>, eps: number): Promise<number> {
  const start = await read();
  const side = (x: number) => Math.sign(x) === Math.sign(start);
  const at = (k: number) => page.mouse.move(from.x + dir.x * k, from.y + dir.y * k);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  try {
    let lo = 0;
    let hi = 0;
    let value = start;
    for (let k = 1; k <= 60 && side(value); k++) {
      await at(k);
      value = await read();
      [lo, hi] = [k - 1, k];
    }
    expect(side(value), 'the drag crosses zero').toBe(false);
    for (let i = 0; i < 50 && !(side(value) && Math.abs(value) < eps); i++) {
      const mid = (lo + hi) / 2;
      await at(mid);
      value = await read();
      if (side(value)) lo = mid;
      else hi = mid;
    }
    return value;
  } finally {
    await page.mouse.up();
  }
}

/** What Node's checkTask says for the same state (the page must agree). */
function nodeCheck(task: string, demo: string, state: unknown, attempt = 1) {
  return JSON.parse(JSON.stringify(checkTask(task, demo, state, { attempt })));
}

/** The verdict fields a page result shares with Node's. */
function verdict(r: Pick<TaskResultJSON, 'passed' | 'score' | 'maxScore' | 'goals' | 'message' | 'state' | 'problems'>) {
  return { passed: r.passed, score: r.score, maxScore: r.maxScore, goals: r.goals, message: r.message, state: r.state, problems: r.problems };
}

describe('a course page with tasks (examples/course-tasks.html)', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;
  const FRAME = 'graze-frame';

  beforeAll(async () => {
    o = await open(`${env.base}examples/course-tasks.html`, { viewport: { width: 1280, height: 900 } });
    page = o.page;
    frame = await embedFrame(page, `#${FRAME}`);
    await page.waitForFunction(() => document.querySelectorAll('.vgl-task:not([hidden])').length === 2);
  });

  /** Clicks a task button in the frame (a real click, through the page). */
  const press = (action: string) => frame.click(`.vgl-task [data-task="${action}"]`);

  it('shows the prompt above the figure, with Check, the hints, Show solution and the checks left', async () => {
    const ready = (await messages(page, FRAME, 'vector-lab:ready'))[0];
    expect(ready).toMatchObject({ demo: 'ray-sphere', task: { id: 'graze' } });
    expect(await text(frame, '.vgl-task-prompt')).toBe(builtInTasks('ray-sphere').find((t) => t.id === 'graze')!.prompt);
    const bar = (await frame.locator('.vgl-task').boundingBox())!;
    const stage = (await frame.locator('.vgl-stage').boundingBox())!;
    expect(bar.y + bar.height).toBeLessThanOrEqual(stage.y + 1); // above the figure
    expect(await text(frame, '.vgl-task-meta')).toBe('3 of 3 checks left · P0, C and r are fixed');
    for (const [action, label] of [['check', 'Check'], ['hint', 'Hint 1 of 2'], ['solution', 'Show solution']]) {
      expect(await frame.$eval(`[data-task="${action}"]`, (b) => [b.tagName, (b as HTMLButtonElement).disabled, b.textContent])).toEqual(['BUTTON', false, label]);
    }
    expect(await frame.isVisible('[data-task="tryAgain"]')).toBe(false);
    expect(await frame.$eval('.vgl-task-feedback', (e) => [e.getAttribute('aria-live'), e.getAttribute('role')])).toEqual(['polite', 'status']);
    // The element and the mounted demo show theirs.
    expect(await text(page, '#perp-task .vgl-task-prompt')).toBe('Drag v until u and v are perpendicular.');
    expect(await text(page, '#line-task .vgl-task-prompt')).toBe('Set t so that P(t) lies halfway between P and Q.');
    expectClean(o);
  });

  it('a wrong answer gets feedback in words and score 0, the same result as checkTask in Node', async () => {
    const before = (await messages(page, FRAME, 'vector-lab:task')).length;
    await frame.focus('[data-task="check"]');
    await frame.press('[data-task="check"]', 'Enter');
    const m = await nextMessage(page, FRAME, 'vector-lab:task', before);
    expect(m).toMatchObject({ reason: 'check', demo: 'ray-sphere', taskId: 'graze', passed: false, score: 0, maxScore: 1, attempts: 1, attemptsLeft: 2 });
    expect(m.goals[0]).toMatchObject({ readout: 'Δ', passed: false, value: 64, message: 'Δ = 64: the ray still cuts the sphere twice' });
    expect(verdict(m)).toEqual(verdict(nodeCheck('graze', 'ray-sphere', m.state)));
    expect(m.xapi.verb.id).toBe('http://adlnet.gov/expapi/verbs/answered');
    expect(m.xapi.result).toMatchObject({ success: false, score: { scaled: 0 } });
    expect(await text(frame, '.vgl-task-verdict')).toBe('Not yet: 1 of 2 goals holds.');
    expect(await frame.$$eval('.vgl-task-goals li', (l) => l.map((e) => e.textContent))).toEqual(['Δ = 64: the ray still cuts the sphere twice']);
    expect(await frame.getAttribute('.vgl-task-feedback', 'data-tone')).toBe('bad');
    // Check stays available, and keeps the focus (the live region reads the verdict).
    expect(await frame.evaluate(() => (document.activeElement as HTMLElement).dataset.task)).toBe('check');
    expect(await text(frame, '.vgl-task-meta')).toMatch(/^2 of 3 checks left/);
    // The page shows the score it heard.
    expect(await text(page, '#graze-result')).toContain('Score 0 / 1 after 1 check');
    expectClean(o);
  });

  it('hints come one at a time, and the frame grows with them (vector-lab:resize, followed by the page)', async () => {
    const hints = builtInTasks('ray-sphere').find((t) => t.id === 'graze')!.hints!;
    const resizes = await messages(page, FRAME, 'vector-lab:resize');
    expect(resizes.length).toBeGreaterThan(0);
    const h0 = resizes[resizes.length - 1].height;
    expect(await page.$eval(`#${FRAME}`, (f) => (f as HTMLElement).style.height)).toBe(`${h0}px`);
    await frame.waitForFunction((h) => window.innerHeight === h, h0);
    const stage0 = await frame.$eval('.vgl-demo', (e) => e.getBoundingClientRect().height);
    await press('hint');
    expect(await frame.$$eval('.vgl-task-hint', (l) => l.map((e) => e.textContent))).toEqual([hints[0]]);
    const r1 = await nextMessage(page, FRAME, 'vector-lab:resize', resizes.length);
    expect(r1.height).toBeGreaterThan(h0);
    await page.waitForFunction(([id, h]) => (document.getElementById(id as string) as HTMLElement).style.height === `${h}px`, [FRAME, r1.height]);
    expect(await frame.textContent('[data-task="hint"]')).toBe('Hint 2 of 2');
    await press('hint');
    expect(await frame.$$eval('.vgl-task-hint', (l) => l.map((e) => e.textContent))).toEqual(hints);
    // No more hints: the button is disabled and the focus went to the new hint.
    expect(await frame.$eval('[data-task="hint"]', (b) => [(b as HTMLButtonElement).disabled, b.textContent])).toEqual([true, 'All hints shown']);
    expect(await frame.evaluate(() => document.activeElement?.textContent)).toBe(hints[1]);
    const r2 = await nextMessage(page, FRAME, 'vector-lab:resize', resizes.length + 1);
    expect(r2.height).toBeGreaterThan(r1.height);
    // The page followed, and the figure kept its size: the frame grew by what the bar grew.
    await page.waitForFunction(([id, h]) => (document.getElementById(id as string) as HTMLElement).style.height === `${h}px`, [FRAME, r2.height]);
    await frame.waitForFunction((h) => window.innerHeight === h, r2.height);
    const stage1 = await frame.$eval('.vgl-demo', (e) => e.getBoundingClientRect().height);
    expect(Math.abs(stage1 - stage0)).toBeLessThanOrEqual(1);
    await page.screenshot({ path: `${screenshotDir}/tasks-course-hints.png` });
    expectClean(o);
  });

  it('locked inputs do not move: no handle to drag, disabled fields, refused by set-state', async () => {
    const before = await frame.evaluate(() => window.vectorLab.getState()!);
    const handles = await frame.evaluate(() => window.vectorLab.handles());
    expect(handles.filter((h) => !h.locked).map((h) => h.name)).toEqual(['v']);
    const p0 = handles.find((h) => h.name === 'P0')!;
    expect(p0).toMatchObject({ locked: true, visible: true });
    const box = (await page.locator(`#${FRAME}`).boundingBox())!;
    await page.mouse.move(box.x + p0.x, box.y + p0.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(box.x + p0.x + i * 8, box.y + p0.y + i * 6);
    await page.mouse.up();
    const after = await frame.evaluate(() => window.vectorLab.getState()!);
    expect(after).toEqual(before); // the drag orbited the camera instead
    // The fields of P0, C and r are disabled; v's are not.
    const disabled = await frame.$$eval('.vgl-gui-host input', (ins) => ins.map((i) => [(i.closest('[data-input]') as HTMLElement | null)?.dataset.input, (i as HTMLInputElement).disabled]));
    const byInput = new Map<string, boolean[]>();
    for (const [name, d] of disabled) if (name) byInput.set(name as string, [...(byInput.get(name as string) ?? []), d as boolean]);
    for (const name of ['P0', 'C', 'r']) expect(byInput.get(name)!.every(Boolean), name).toBe(true);
    expect(byInput.get('v')!.some(Boolean)).toBe(false);
    // Typing cannot reach a disabled field; the page cannot set a locked value either.
    await frame.locator('[data-input="r"] input').first().fill('2', { force: true, timeout: 2000 }).catch(() => undefined);
    expect(await frame.evaluate(() => window.vectorLab.getState()!.r)).toBe(5);
    const n = (await messages(page, FRAME, 'vector-lab:state')).length;
    await page.evaluate((id) => (document.getElementById(id) as HTMLIFrameElement).contentWindow!.postMessage({ type: 'vector-lab:set-state', state: { r: 2, P0: [0, 0, 0], method: 'geometric' }, requestId: 7 }, '*'), FRAME);
    const set = await nextMessage(page, FRAME, 'vector-lab:state', n);
    expect(set).toMatchObject({ reason: 'set', requestId: 7, applied: ['method'] });
    expect(set.rejected).toEqual([{ name: 'r', reason: 'locked by the task' }, { name: 'P0', reason: 'locked by the task' }]);
    expect(set.state).toMatchObject({ r: 5, P0: [-4, 3, 0], method: 'geometric' });
    await frame.evaluate(() => window.vectorLab.setState({ method: 'algebraic' }));
    expectClean(o);
  });

  it('solving by a real pointer drag passes: vector-lab:task with score 1, and xAPI "completed"', async () => {
    const box = (await page.locator(`#${FRAME}`).boundingBox())!;
    const v = (await frame.evaluate(() => window.vectorLab.handles())).find((h) => h.name === 'v')!;
    const delta = () => frame.evaluate(() => window.vectorLab.readouts()!['Δ'] as number);
    expect(await delta()).toBe(64);
    // Up from the tip: the ray turns from cutting the sphere to missing it; in between it grazes.
    const last = await dragUntilZero(page, { x: box.x + v.x, y: box.y + v.y }, { x: 0, y: -6 }, delta, 0.2);
    expect(Math.abs(last)).toBeLessThan(0.2);
    const state = await frame.evaluate(() => window.vectorLab.getState()!);
    expect(state.v).not.toEqual([2, 0, 0]);
    expect(state.P0).toEqual([-4, 3, 0]);
    const before = (await messages(page, FRAME, 'vector-lab:task')).length;
    await press('check');
    const m = await nextMessage(page, FRAME, 'vector-lab:task', before);
    expect(m, JSON.stringify(m.goals)).toMatchObject({ passed: true, score: 1, attempts: 2, attemptsLeft: 1, hintsShown: 2, solutionShown: false });
    expect(verdict(m)).toEqual(verdict(nodeCheck('graze', 'ray-sphere', state)));
    expect(m.xapi.verb.id).toBe('http://adlnet.gov/expapi/verbs/completed');
    expect(m.xapi.result).toMatchObject({ success: true, completion: true, score: { scaled: 1, raw: 1, max: 1 } });
    expect(JSON.parse(m.xapi.result.response)).toEqual(m.state);
    expect(await text(frame, '.vgl-task-verdict')).toBe('Solved: every goal holds.');
    expect(await frame.getAttribute('.vgl-task-feedback', 'data-tone')).toBe('ok');
    // Check is done: disabled, and the focus moved to the feedback; Try again appears.
    expect(await frame.$eval('[data-task="check"]', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
    expect(await frame.evaluate(() => document.activeElement?.classList.contains('vgl-task-feedback'))).toBe(true);
    expect(await frame.isVisible('[data-task="tryAgain"]')).toBe(true);
    expect(await page.evaluate(() => (window as any).lastStatement.verb.display.en)).toBe('completed');
    // The host's Submit after solving: nothing counted, the standing is reported.
    await page.click('#graze-submit');
    const submit = await nextMessage(page, FRAME, 'vector-lab:task', before + 1);
    expect(submit).toMatchObject({ reason: 'request', requestId: 'submit', refused: 'solved', passed: true, score: 1, attempts: 2 });
    expectClean(o);
  });

  it('Try again, then the checks run out: Check disabled and a message; Submit gets the refusal', async () => {
    await press('tryAgain');
    expect(await frame.evaluate(() => window.vectorLab.getState()!.v)).toEqual([2, 0, 0]); // the task's start
    expect(await frame.evaluate(() => (document.activeElement as HTMLElement).dataset.task)).toBe('check');
    const before = (await messages(page, FRAME, 'vector-lab:task')).length;
    await press('check');
    const m = await nextMessage(page, FRAME, 'vector-lab:task', before);
    expect(m).toMatchObject({ passed: false, score: 0, attempts: 3, attemptsLeft: 0 });
    expect(m.xapi.verb.display.en).toBe('completed'); // no checks left: the attempt is over
    expect(await frame.$eval('[data-task="check"]', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
    expect(await text(frame, '.vgl-task-feedback')).toContain('No checks left: Show solution to see an answer.');
    expect(await text(frame, '.vgl-task-meta')).toMatch(/^0 of 3 checks left/);
    expect(await frame.evaluate(() => window.vectorLab.getTask()!.status)).toBe('out-of-attempts');
    await page.click('#graze-submit');
    const submit = await nextMessage(page, FRAME, 'vector-lab:task', before + 1);
    expect(submit).toMatchObject({ reason: 'request', refused: 'no-attempts-left', passed: false, score: 0, attempts: 3, attemptsLeft: 0, message: 'No checks left (all 3 used).' });
    expectClean(o);
  });

  it('Show solution moves the figure to the solution state (animated)', async () => {
    const solution = taskSolutionState(builtInTasks('ray-sphere').find((t) => t.id === 'graze')!, demos.find((d) => d.id === 'ray-sphere')!);
    await press('solution');
    // Animated: right after the click the figure is on its way, not there yet.
    const early = await frame.evaluate(() => window.vectorLab.getState()!.v);
    expect(early).not.toEqual(solution!.v);
    await frame.evaluate(() => window.vectorLab.idle());
    expect(await frame.evaluate(() => window.vectorLab.getState())).toEqual(solution);
    expect(await text(frame, '.vgl-task-verdict')).toBe('The solution is shown.');
    expect(await frame.$eval('[data-task="solution"]', (b) => (b as HTMLButtonElement).disabled)).toBe(false);
    // The move is one undo entry.
    expect(await frame.evaluate(() => window.vectorLab.undo())).toBe(true);
    expect(await frame.evaluate(() => window.vectorLab.getState()!.v)).toEqual([2, 0, 0]);
    expect(await frame.evaluate(() => window.vectorLab.redo())).toBe(true);
    expectClean(o);
  });

  /** Reloads the exercise's frame (what a reload of the page does to it, without reloading the other figures). */
  const reloadFrame = async () => {
    await frame.evaluate(() => {
      (window as Window & { beforeReload?: boolean }).beforeReload = true;
      setTimeout(() => location.reload(), 0);
    });
    await page.waitForFunction((id) => {
      const w = (document.getElementById(id as string) as HTMLIFrameElement).contentWindow as (Window & { vectorLab?: unknown; beforeReload?: boolean }) | null;
      return !!w && !w.beforeReload && typeof w.vectorLab === 'object';
    }, FRAME);
    frame = await embedFrame(page, `#${FRAME}`);
  };

  it('persist= keeps the attempt across a reload (checks used, hints, status and the state)', async () => {
    const state = await frame.evaluate(() => window.vectorLab.getState());
    await reloadFrame();
    expect(await frame.evaluate(() => window.vectorLab.getTask())).toMatchObject({ id: 'graze', status: 'out-of-attempts', attempts: 3, attemptsLeft: 0, hintsShown: 2, solutionShown: true, persist: 'lesson3-graze' });
    expect(await frame.evaluate(() => window.vectorLab.getState())).toEqual(state);
    expect(await frame.$$eval('.vgl-task-hint', (l) => l.length)).toBe(2);
    expect(await frame.$eval('[data-task="check"]', (b) => (b as HTMLButtonElement).disabled)).toBe(true);
    expect(await text(frame, '.vgl-task-verdict')).toBe('No checks left (all 3 used).');
    // Stored data that is not ours is ignored: a fresh start, no error.
    await frame.evaluate(() => {
      for (const k of Object.keys(localStorage)) if (k.startsWith('vector-lab:persist:lesson3-graze:')) localStorage.setItem(k, '{"v":1,"demo":"ray-sphere","task":"graze","state":{"v":"x","r":99},"session":{"attempts":-4}}');
    });
    await reloadFrame();
    expect(await frame.evaluate(() => window.vectorLab.getTask())).toMatchObject({ status: 'open', attempts: 0, hintsShown: 0 });
    expect(await frame.evaluate(() => window.vectorLab.getState())).toMatchObject({ v: [2, 0, 0], r: 5 });
    expectClean(o);
  });

  it('the <vector-lab> element: a real drag solves it and it fires `task` with score 1; the hints by keyboard', async () => {
    await page.locator('#perp-task').scrollIntoViewIfNeeded();
    await page.evaluate(async () => {
      window.taskEvents = [];
      const el = document.getElementById('perp-task') as any;
      el.addEventListener('task', (e: CustomEvent<TaskResultJSON>) => window.taskEvents.push(e.detail));
      await el.idle();
    });
    const handles = () => page.$eval('#perp-task', (e) => (e as any).handles());
    expect((await handles()).map((h: any) => [h.name, !!h.locked])).toEqual([['v', false], ['u', true]]);
    const dot = () => page.$eval('#perp-task', (e) => (e as any).readouts()['u•v'] as number);
    expect(await dot()).toBe(5);
    // A wrong answer first, with the keyboard: Tab to Check, Enter.
    await page.focus('#perp-task [data-task="check"]');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.taskEvents.length === 1);
    expect(await page.evaluate(() => window.taskEvents[0])).toMatchObject({ passed: false, score: 0, goals: [{ passed: false, value: 5, message: 'u•v = 5: the angle is still acute' }] });
    await page.keyboard.press('Tab'); // to the hint button
    expect(await page.evaluate(() => (document.activeElement as HTMLElement).dataset.task)).toBe('hint');
    await page.keyboard.press('Enter');
    expect(await page.$$eval('#perp-task .vgl-task-hint', (l) => l.length)).toBe(1);
    // Where it is now, below the hint, once the figure has been laid out (a frame: its resize
    // comes in a ResizeObserver callback) and drawn at its new size.
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    await page.$eval('#perp-task', (e) => (e as any).idle());
    const v = (await handles()).find((h: any) => h.name === 'v');
    const last = await dragUntilZero(page, { x: v.x, y: v.y }, { x: -6, y: 0 }, dot, 0.05);
    expect(Math.abs(last)).toBeLessThan(0.05);
    await page.click('#perp-task [data-task="check"]');
    await page.waitForFunction(() => window.taskEvents.length === 2);
    const r = await page.evaluate(() => window.taskEvents[1]);
    expect(r).toMatchObject({ demo: 'dot-product', taskId: 'perpendicular', passed: true, score: 1, attempts: 2, hintsShown: 1 });
    expect(verdict(r)).toEqual(verdict(nodeCheck('perpendicular', 'dot-product', r.state)));
    expect(await page.$eval('#perp-task', (e) => [(e as any).getScore(), (e as any).getMaxScore()])).toEqual([1, 1]);
    expect(await text(page, '#perp-result')).toMatch(/^Score 1 \/ 1 — u•v = \S+, as asked \(0 ± 0\.1\)$/);
    // u did not move; a new state attribute applies within the task (u stays locked).
    await page.$eval('#perp-task', (e) => e.setAttribute('state', '{"u": [0, 0, 1], "v": [1, 0, 0]}'));
    await page.waitForFunction(() => (document.getElementById('perp-task') as any).getState().v[0] === 1);
    expect(await page.$eval('#perp-task', (e) => (e as any).getState())).toEqual({ u: [3, 1, 0], v: [1, 0, 0] });
    expect(await page.$eval('#perp-task', (e) => (e as any).getTask().attempts)).toBe(2); // the same task session
    // resetTask(): the start state, no checks, no hints, no feedback; showSolution(): to the solution.
    await page.$eval('#perp-task', (e) => (e as any).resetTask());
    expect(await page.$eval('#perp-task', (e) => [(e as any).getTask(), (e as any).getState(), (e as any).getScore()]))
      .toEqual([expect.objectContaining({ status: 'open', attempts: 0, hintsShown: 0, solutionShown: false }), { u: [3, 1, 0], v: [1, 2, 2] }, 0]);
    expect(await page.$$eval('#perp-task .vgl-task-hint', (l) => l.length)).toBe(0);
    expect(await text(page, '#perp-task .vgl-task-feedback')).toBe('');
    expect(await page.$eval('#perp-task', async (e) => {
      const shown = (e as any).showSolution();
      await (e as any).idle();
      return [shown, (e as any).getState(), (e as any).getTask().status];
    })).toEqual([true, { u: [3, 1, 0], v: [-1, 3, 2] }, 'revealed']);
    expectClean(o);
  });

  it('mount(): check() from the page\'s own button and on("task"); a typed value solves it; locked fields are disabled', async () => {
    await page.locator('#line-task').scrollIntoViewIfNeeded();
    // The page's own button: check() → on('task') → the page shows the score.
    await page.click('#line-check');
    await page.waitForFunction(() => document.getElementById('line-result')!.textContent!.startsWith('Score 0 / 1'));
    expect(await text(page, '#line-task .vgl-task-feedback')).toContain('t = 1.5: t is too large: P(t) is nearer Q');
    // Typing into the t field (a student's other way in): 0.5 solves it.
    const field = page.locator('#line-task [data-input="t"] input').first();
    await field.fill('0.5');
    await field.press('Enter');
    await page.click('#line-check');
    await page.waitForFunction(() => document.getElementById('line-result')!.textContent!.startsWith('Score 1 / 1'));
    // The P and Q fields are disabled: locked.
    expect(await page.$$eval('#line-task [data-input="P"] input', (l) => l.every((i) => (i as HTMLInputElement).disabled))).toBe(true);
    await page.screenshot({ path: `${screenshotDir}/tasks-course-mount.png` });
    expectClean(o);
  });
});

describe('an iframe with lti=1 and origin=; reduced motion; every built-in task of every demo', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;

  beforeAll(async () => {
    const url = hostPage(env, 'tasks-lti.html', html(`
      <iframe id="lti" style="width: 640px; height: 400px; border: 0" src="embed.html#demo=dot-product&task=obtuse&lti=1&origin=${encodeURIComponent(env.server.origin)}"></iframe>
      <iframe id="plain" style="width: 640px; height: 400px; border: 0" src="embed.html#demo=dot-product&task=obtuse&origin=https://elsewhere.example"></iframe>`));
    o = await open(url, { viewport: { width: 1300, height: 500 } });
    page = o.page;
    frame = await embedFrame(page, '#lti');
    await embedFrame(page, '#plain');
  });

  /** The browser itself says it dropped the other frame's messages (the point of origin=); nothing else may be reported. */
  const expectCleanButDropped = () => {
    expect(o.console.problems().filter((p) => !p.includes("target origin provided ('https://elsewhere.example') does not match"))).toEqual([]);
    expect(o.foreign).toEqual([]);
  };

  it('lti=1 posts lti.frameResize with the height; origin= targets every message', async () => {
    const lti = await nextMessage(page, 'lti', 'lti.frameResize', 0);
    const resize = (await messages(page, 'lti', 'vector-lab:resize'))[0];
    expect(lti).toEqual({ subject: 'lti.frameResize', height: resize.height });
    expect(resize.height).toBeGreaterThanOrEqual(400);
    await frame.click('[data-task="hint"]');
    const lti2 = await nextMessage(page, 'lti', 'lti.frameResize', 1);
    expect(lti2.height).toBeGreaterThan(lti.height);
    // The other frame posts to another origin only: this page hears nothing from it.
    expect(await page.evaluate(() => window.taskMsgs.filter((m) => m.from === 'plain').length)).toBe(0);
    await page.screenshot({ path: `${screenshotDir}/tasks-iframe-640x400.png` });
    expectCleanButDropped();
  });

  it('Show solution under prefers-reduced-motion jumps there at once', async () => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    const shown = await frame.evaluate(() => {
      document.querySelector<HTMLButtonElement>('[data-task="solution"]')!.click();
      return window.vectorLab.getState(); // synchronously after the click: no animation
    });
    expect(shown).toEqual({ u: [3, 1, 0], v: [-1, -2, 2] });
    expect(await frame.evaluate(() => window.vectorLab.check()!.refused)).toBe('solution-shown');
    expect(await frame.isVisible('[data-task="tryAgain"]')).toBe(true);
    expect(await frame.evaluate(() => (document.activeElement as HTMLElement).dataset.task)).toBe('tryAgain');
    expectCleanButDropped();
  });

  it('every built-in task of every demo is solved by its solution state set through the page, with the verdict of checkTask in Node', async () => {
    const cases = demos.flatMap((d) => builtInTasks(d).map((t) => ({ demo: d.id, task: t.id, solution: t.solution! })));
    expect(cases.length).toBeGreaterThanOrEqual(demos.length * 2);
    expect(cases.every((c) => c.solution)).toBe(true);
    const results = await frame.evaluate(async (list) => {
      const lab = window.vectorLab;
      const out = [];
      for (const c of list) {
        if (!(await lab.startTask(c.task, { demo: c.demo }))) {
          out.push({ ...c, error: lab.taskError() });
          continue;
        }
        const set = lab.setState(c.solution);
        out.push({ ...c, rejected: set.rejected, result: lab.check()! });
      }
      return out;
    }, cases);
    for (const r of results) {
      const label = `${r.demo}: ${r.task}`;
      expect('error' in r ? r.error : null, label).toBeNull();
      if (!('result' in r)) continue;
      expect(r.rejected, label).toEqual([]);
      expect(r.result.passed, `${label}: ${r.result.goals.map((g) => g.message).join('; ')}`).toBe(true);
      expect(r.result.score, label).toBe(1);
      expect(verdict(r.result), label).toEqual(verdict(nodeCheck(r.task, r.demo, r.result.state)));
      // …and the state the page checked is the task's solution state.
      const demo = demos.find((d) => d.id === r.demo)!;
      expect(r.result.state, label).toEqual(taskSolutionState(builtInTasks(demo).find((t) => t.id === r.task)!, demo));
    }
    expectCleanButDropped();
  });
});


describe('load errors', () => {
  it('a bad spec, an unknown demo and no WebGL post vector-lab:error and say why', async () => {
    const bad = encodeURIComponent(JSON.stringify({ id: 'x', prompt: 'Make it so.', goals: [{ readout: 'nope', equals: 1 }] }));
    const url = hostPage(env, 'tasks-errors.html', html(`
      <iframe id="spec" style="width: 640px; height: 400px" src="embed.html#demo=ray-sphere&task=${bad}"></iframe>
      <iframe id="demo" style="width: 640px; height: 400px" src="embed.html#demo=nosuchdemo&task=graze"></iframe>
      <vector-lab id="el" demo="dot-product" task='{"id": "broken"}' style="height: 300px"></vector-lab>
      <script type="module">import './lib/element.js';</script>`));
    const o = await open(url, { viewport: { width: 1300, height: 1400 } });
    const spec = await embedFrame(o.page, '#spec');
    const err = await nextMessage(o.page, 'spec', 'vector-lab:error', 0);
    expect(err.reason).toBe('task');
    expect(err.message).toContain('“nope” is not a readout of ray-sphere');
    expect(await spec.$eval('.vgl-task-error', (e) => [e.getAttribute('role'), e.textContent])).toEqual(['alert', err.message]);
    expect(err.message).toMatch(/^This task could not be opened: /);
    expect(await spec.isVisible('[data-task="check"]')).toBe(false);
    expect(await spec.evaluate(() => window.vectorLab.demo)).toBe('ray-sphere'); // the figure still works
    await embedFrame(o.page, '#demo');
    expect(await nextMessage(o.page, 'demo', 'vector-lab:error', 0)).toEqual({ type: 'vector-lab:error', reason: 'demo', message: 'There is no demo called “nosuchdemo”.' });
    // A host's check request without a task is answered with an error, not silence.
    await o.page.evaluate(() => (document.getElementById('spec') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'vector-lab:check', requestId: 3 }, '*'));
    const noTask = await nextMessage(o.page, 'spec', 'vector-lab:error', 1);
    expect(noTask).toMatchObject({ reason: 'task', requestId: 3 });
    await o.page.waitForFunction(() => document.querySelector('#el .vgl-task-error') !== null);
    expect(await text(o.page, '#el .vgl-task-error')).toBe('This task could not be opened: prompt: expected text, got nothing; goals: missing: a task needs at least one goal');
    expect(await o.page.$eval('#el', (e) => [(e as any).check(), (e as any).getMaxScore(), (e as any).taskError()?.length > 0])).toEqual([null, 0, true]);
    expectClean(o);

    // No WebGL: the frame says so, and the page hears it.
    const noGl = await open(hostPage(env, 'tasks-nogl.html', html('<iframe id="gl" style="width: 640px; height: 400px" src="embed.html#demo=ray-sphere&task=graze"></iframe>')), {
      init: `HTMLCanvasElement.prototype.getContext = function () { return null; };`,
    });
    const gl = await nextMessage(noGl.page, 'gl', 'vector-lab:error', 0);
    expect(gl.reason).toBe('webgl');
    expect(gl.message).toContain('WebGL unavailable');
    expect(noGl.console.problems().filter((p) => !/WebGL|context/i.test(p))).toEqual([]);
  });
});

describe('the lab page', () => {
  let o: OpenPage;
  let page: Page;

  beforeAll(async () => {
    o = await open(`${env.base}index.html#demo=ray-sphere&task=graze`, { viewport: { width: 1280, height: 800 }, clipboard: true });
    page = o.page;
  });

  it('opens a task from the link, from the Tasks section or from pasted JSON; the address and the embed code carry task=', async () => {
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.getTask() !== null);
    await page.evaluate(() => window.vectorLab.idle());
    expect(await text(page, '.vgl-task-prompt')).toContain('Drag v until the ray just grazes the sphere');
    await page.waitForFunction(() => location.hash.includes('&task=graze'));
    await page.screenshot({ path: `${screenshotDir}/tasks-lab-1280.png` });
    // The Tasks section (loaded lazily) lists the demo's tasks; picking one opens it and the address follows.
    await page.waitForSelector('.vgl-task-picker select option[value="miss"]', { state: 'attached' });
    expect(await text(page, '.vgl-task-picker-current')).toContain('Working on “graze”.');
    await page.selectOption('.vgl-task-picker select', 'miss');
    await page.click('[data-action="start-task"]');
    expect(await page.evaluate(() => window.vectorLab.getTask()!.id)).toBe('miss');
    await page.waitForFunction(() => location.hash.endsWith('&task=miss'));
    // A pasted spec that is wrong is refused with the reason, and nothing changes.
    await page.click('.vgl-task-custom summary');
    await page.fill('.vgl-task-json', '{"id": "mine", "prompt": "Make r 3.", "goals": [{"readout": "radius", "equals": 3}]}');
    await page.click('[data-action="start-custom-task"]');
    expect(await text(page, '.vgl-task-custom .vgl-field-error')).toContain('“radius” is not a readout of ray-sphere');
    expect(await page.evaluate(() => window.vectorLab.getTask()!.id)).toBe('miss');
    const spec = { id: 'mine', prompt: 'Shrink the sphere to radius 3.', goals: [{ readout: '|A|²−r²', equals: 25 }], lock: ['P0', 'v', 'C'] };
    await page.fill('.vgl-task-json', JSON.stringify(spec));
    await page.click('[data-action="start-custom-task"]');
    expect(await page.evaluate(() => window.vectorLab.getTask())).toMatchObject({ id: 'mine', prompt: 'Shrink the sphere to radius 3.', locked: ['P0', 'v', 'C'] });
    await page.waitForFunction(() => location.hash.includes('&task=%7B'));
    // The embed code carries the task too; the link reopens it.
    await page.click('[data-action="copy-embed"]');
    const code = await page.evaluate(() => navigator.clipboard.readText());
    expect(decodeURIComponent(code.match(/task=([^"&]+)/)![1])).toBe(JSON.stringify(spec));
    await page.evaluate(() => window.vectorLab.setState({ r: 3 }));
    await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"r":3'));
    const link = await page.evaluate(() => location.href);
    await page.goto('about:blank');
    await page.goto(link);
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.getTask() !== null);
    expect(await page.evaluate(() => [window.vectorLab.getTask()!.id, window.vectorLab.getState()!.r])).toEqual(['mine', 3]);
    expect(await page.evaluate(() => window.vectorLab.check()!.passed)).toBe(true);
    // Stop the task: the bar goes, the address loses task=, the fields are free again.
    await page.click('[data-action="stop-task"]');
    expect(await page.isVisible('.vgl-task')).toBe(false);
    await page.waitForFunction(() => !location.hash.includes('task='));
    expect(await page.$$eval('.vgl-gui-host input', (l) => l.some((i) => (i as HTMLInputElement).disabled))).toBe(false);
    // Another demo ends a task too.
    await page.evaluate(() => window.vectorLab.startTask('perpendicular', { demo: 'dot-product' }));
    expect(await page.evaluate(() => window.vectorLab.getTask()!.id)).toBe('perpendicular');
    await page.evaluate(() => window.vectorLab.show('projection'));
    expect(await page.evaluate(() => window.vectorLab.getTask())).toBeNull();
    expectClean(o);
  });

  it('reads well on a phone (390 × 844): the prompt above the figure', async () => {
    await page.setViewportSize({ width: 390, height: 844 });
    expect(await page.evaluate(() => window.vectorLab.startTask('sixty', { demo: 'dot-product' }))).toBe(true);
    await page.click('[data-task="check"]');
    await page.evaluate(() => window.vectorLab.idle());
    const bar = (await page.locator('.vgl-task').boundingBox())!;
    const stage = (await page.locator('.vgl-stage').boundingBox())!;
    expect(bar.y + bar.height).toBeLessThanOrEqual(stage.y + 1);
    expect(bar.width).toBeLessThanOrEqual(390);
    // Nothing in the bar is wider than the screen.
    expect(await page.$$eval('.vgl-task *', (l) => l.every((e) => e.getBoundingClientRect().right <= 391))).toBe(true);
    await page.screenshot({ path: `${screenshotDir}/tasks-lab-390.png` });
    expectClean(o);
  });
});

describe("the README's section 'Ask your students'", () => {
  const readme = readFileSync(resolve(import.meta.dirname, '../../README.md'), 'utf8');
  const section = readme.slice(readme.indexOf('## Ask your students'));
  const blocks = (lang: string) => [...section.matchAll(new RegExp('```' + lang + '\\n([\\s\\S]*?)```', 'g'))].map((m) => m[1]);

  it('its Node snippet runs as printed, next to a copy of dist/ named vector-lab/', () => {
    const node = blocks('js').find((b) => b.includes('node check.mjs'))!;
    const dir = mkdtempSync(join(tmpdir(), 'vgl-check-'));
    try {
      symlinkSync(outDir, join(dir, 'vector-lab'), 'dir');
      writeFileSync(join(dir, 'check.mjs'), node);
      const arg = node.match(/node check\.mjs '([^']+)'/)![1];
      const out = execFileSync(process.execPath, ['check.mjs', arg], { cwd: dir, encoding: 'utf8' });
      const printed = node.match(/\/\/ (true 1 .*)$/m)![1];
      expect(out.replace(/\s+/g, ' ').trim()).toBe(printed);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('its iframe, element, mount and height snippets work pasted as they are into a page', async () => {
    const html5 = blocks('html');
    expect(html5).toHaveLength(3);
    const mountBlock = blocks('js').find((b) => b.includes('mount('))!;
    const server = await serveStatic(outDir, '/site/vector-lab/');
    try {
      server.pages.set('/site/lesson.html', html(`<h1>Exercises</h1>${html5.join('\n<p>Some text.</p>\n')}
        <div id="figure" style="height: 480px"></div><button id="hand-in">Hand in</button>
        <script type="module">${mountBlock}</script>`));
      const o = suite.track(await openPage(env, `${server.origin}/site/lesson.html`, { origin: server.origin }));
      const frame = await embedFrame(o.page, 'iframe');
      expect(await frame.evaluate(() => window.vectorLab.getTask()?.id)).toBe('graze');
      // The ten lines: the iframe takes the height the frame posts — its own at first, taller with a hint.
      await o.page.waitForFunction(() => document.querySelector('iframe')!.style.height === '480px');
      await frame.click('[data-task="hint"]');
      await o.page.waitForFunction(() => parseFloat(document.querySelector('iframe')!.style.height) > 480);
      await o.page.waitForFunction(() => document.querySelectorAll('.vgl-task-prompt').length === 2);
      expect(await o.page.$eval('#perp', (e) => (e as any).getTask().id)).toBe('perpendicular');
      expect(await text(o.page, '#figure .vgl-task-prompt')).toBe(builtInTasks('line-ray').find((t) => t.id === 'midpoint')!.prompt);
      await o.page.click('#hand-in');
      expect(await o.page.$eval('#figure .vgl-task-verdict', (e) => e.textContent)).toBe('Not yet: the goal does not hold.');
      expect(server.requests.every((r) => r.startsWith('/site/'))).toBe(true);
      expectClean(o);
    } finally {
      await server.close();
    }
  });
});
