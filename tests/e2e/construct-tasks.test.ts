// Construction tasks in Chromium (src/features/construct/ui/construct-task.ts and the task machine
// around it): a student opens the projection task (#task=projection-dot-scale), finds only the
// allowed tools and the given objects fixed, builds a wrong construction with the mouse (the
// wrong operation), checks it, builds a vector placed by hand at the right spot, checks it, looks
// at the counterexample (the given objects moved, "expected" beside the answer) and goes back
// (the construction and its history exactly as they were), then builds it right: score = max,
// the page's verdict equal to checkConstructionTask's in Node on the construction the page
// exports. The same task in a 640×400 iframe: the vector-lab:task message with its xAPI
// statement, persist= across a reload. The element and mount. Bad specs: a clear error in the
// task bar, nothing runs. A phone (390×844, touch). axe-core on the task page. Screenshots in
// tests/e2e/screenshots/construct-task-*.png.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Frame, Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { audit, expectClean, handle, idle, ids, readouts } from './construct-harness';
import { embedFrame, embedSuite, hostPage, html, openPage, type OpenPage } from './embed-harness';
import { screenshotDir } from './harness';
import { builtInConstructTask, checkConstructionTask } from '../../src/tasks/index';

const suite = embedSuite();
const TASK = 'projection-dot-scale';
const SPEC = builtInConstructTask(TASK)!;

type Target = Page | Frame;
type Obj = Record<string, unknown>;

/** The construction shown, without the camera (the check reads it so). */
const shown = (t: Target) => t.evaluate(() => {
  const c = { ...window.vectorLab.construction()! } as Record<string, unknown>;
  delete c.camera;
  return c;
}) as Promise<Obj & { objects: Obj[]; answer?: string }>;
const barText = (t: Target, sel: string) => t.$eval(sel, (e) => (e as HTMLElement).innerText.trim());
const undoLine = (t: Target) => t.$eval('.vgl-construct-undo', (e) => e.textContent);
/** The Pick button of an object in the list (the tool in use waits for it). */
const pickInList = (t: Target, id: string) => t.click(`[data-construct="pick"][aria-label="Pick ${id}"]`);
/** Clicks an object's drawn tip in the scene (a locked object has no handle, but it is drawn and picked there). */
async function clickObject(page: Page, name: string): Promise<void> {
  const h = await handle(page, name);
  expect(h.visible).toBe(true);
  await page.mouse.click(h.x, h.y);
}
/**
 * The same construction, and the same camera up to rounding (the orbit controls' update after the
 * camera is put back may move the target by an ulp).
 */
function expectSameConstruction(got: unknown, want: unknown): void {
  const { camera: a, ...gotRest } = got as Obj & { camera?: { position: number[]; target: number[] } };
  const { camera: b, ...wantRest } = want as Obj & { camera?: { position: number[]; target: number[] } };
  expect(gotRest).toEqual(wantRest);
  expect(!!a).toBe(!!b);
  if (!a || !b) return;
  for (const k of ['position', 'target'] as const) a[k].forEach((x, i) => expect(x).toBeCloseTo(b[k][i], 9));
}
/** The page's verdict as Node computes it for the same construction (the same seed: the same positions). */
function nodeVerdict(r: { state: unknown; attempts: number; hintsShown: number; solutionShown: boolean }) {
  return JSON.parse(JSON.stringify(checkConstructionTask(TASK, r.state, { attempt: r.attempts, hintsShown: r.hintsShown, solutionShown: r.solutionShown })));
}

describe('a construction task on the lab page (1280×800)', () => {
  let o: OpenPage;
  let page: Page;

  beforeAll(async () => {
    o = suite.track(await openPage(suite.env(), `${suite.env().base}index.html#task=${TASK}`, { viewport: { width: 1280, height: 800 } }));
    page = o.page;
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.getTask()?.id === 'projection-dot-scale');
    await page.evaluate(() => {
      (window as any).results = [];
      window.vectorLab.onTask((r) => (window as any).results.push(r));
    });
    await idle(page);
  });

  it('opens in Construct mode with the given objects fixed, only the allowed tools, the prompt in the task bar', async () => {
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe('construct');
    expect(await ids(page)).toEqual(['u', 'v']);
    expect(await barText(page, '.vgl-task-prompt')).toBe(SPEC.prompt);
    expect(await barText(page, '.vgl-task-meta')).toBe('u and v are fixed');
    expect(await page.evaluate(() => location.hash)).toMatch(/^#construct=1[\w-]+&task=projection-dot-scale$/);
    const tools = await page.$$eval('[data-tool]', (es) => es.map((e) => (e as HTMLElement).dataset.tool!));
    expect(tools.filter((t) => t.startsWith('op:')).sort()).toEqual(['op:dot', 'op:ratio', 'op:scale']);
    expect(tools).toEqual(expect.arrayContaining(['free:point', 'free:vector', 'free:scalar']));
    // Given: not deleted, not renamed; locked: not moved (no handle, the fields disabled, setState refused).
    expect(await page.$eval('[aria-label^="Delete u"]', (e) => (e as HTMLButtonElement).disabled)).toBe(true);
    expect(await page.$eval('[aria-label="Name of vector v"]', (e) => (e as HTMLInputElement).readOnly)).toBe(true);
    expect((await page.evaluate(() => window.vectorLab.handles())).map((h) => [h.name, h.locked])).toEqual([['u', true], ['v', true]]);
    expect(await page.evaluate(() => window.vectorLab.setState({ u: [0, 0, 1] }).rejected)).toEqual([{ name: 'u', reason: 'locked by the task' }]);
    expect(await page.$$eval('[data-task="answer"] option', (os) => os.map((x) => (x as HTMLOptionElement).value))).toEqual(['']);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-task-desktop.png') });
    expect(await audit(page)).toEqual([]);
  });

  it('a wrong operation, built with the mouse, checked: the feedback says the value is wrong where it was submitted', async () => {
    // u • v, then u scaled by it: the ratio is missing.
    await page.click('[data-tool="op:dot"]');
    await clickObject(page, 'u');
    await clickObject(page, 'v');
    await page.click('[data-tool="op:scale"]');
    await clickObject(page, 'u');
    await pickInList(page, 'k');
    await page.keyboard.press('Escape');
    expect((await shown(page)).objects).toEqual([
      { id: 'u', type: 'vector', value: [3, 1, 0] }, { id: 'v', type: 'vector', value: [1, 2, 2], color: 'input2' },
      { id: 'k', op: 'dot', args: ['u', 'v'] }, { id: 'v1', op: 'scale', args: ['u', 'k'] },
    ]);
    // Not marked yet: the check says so.
    await page.click('[data-task="check"]');
    expect(await barText(page, '.vgl-task-verdict')).toBe('Not yet: no object is marked as the answer.');
    await page.selectOption('[data-task="answer"]', 'v1');
    expect(await page.$eval('.vgl-answer-object .vgl-object-type', (e) => e.textContent)).toBe('vector · scale · your answer');
    await page.click('[data-task="check"]');
    const r = await page.evaluate(() => (window as any).results.at(-1));
    expect(r).toMatchObject({ demo: 'construct', taskId: TASK, passed: false, score: 0, maxScore: 1, attempts: 2 });
    expect(r.counterexample.position).toBe(0);
    expect(await barText(page, '.vgl-task-verdict')).toBe('Not yet: as you submitted it, v1 = ⟨15, 5, 0⟩, but it should be ⟨1.5, 0.5, 0⟩.');
    expect(r).toEqual(nodeVerdict(r));
  });

  it('a vector placed by hand at the right spot fails once the given objects move; its counterexample is shown, and Back restores the construction and its history exactly', async () => {
    await page.click('[data-tool="free:vector"]');
    for (const place of ['0, 0, 0', '1.5, 0.5, 0']) {
      await page.fill('[data-construct="place"]', place);
      await page.press('[data-construct="place"]', 'Enter');
    }
    await page.click('[data-tool="free:vector"]');
    await page.selectOption('[data-task="answer"]', 'v2');
    await page.click('[data-task="check"]');
    const r = await page.evaluate(() => (window as any).results.at(-1));
    expect(r).toMatchObject({ passed: false, attempts: 3 });
    expect(r.counterexample.position).toBe(1);
    expect(r.goals[2].message).toMatch(/^at position 1 \(u = ⟨.+⟩, v = ⟨.+⟩\), v2 = ⟨1\.5, 0\.5, 0⟩, but it should be ⟨.+⟩$/);
    // The page's verdict is Node's, on the construction the page exports.
    const mine = await shown(page);
    expect(r.state).toEqual(mine);
    expect(r).toEqual(nodeVerdict(r));

    const before = { json: await page.evaluate(() => window.vectorLab.construction()), undo: await undoLine(page), readouts: await readouts(page) };
    await page.click('[data-task="difference"]');
    await idle(page);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-task'))).toBe('back');
    const there = await readouts(page);
    expect(there.u).toEqual(r.counterexample.given.u);
    expect(there.v).toEqual(r.counterexample.given.v);
    expect(there.v2).toEqual([1.5, 0.5, 0]);
    expect(there.expected).toEqual(r.counterexample.reference.value);
    expect(await barText(page, '.vgl-task-difference')).toMatch(/^Moved position 1 of 24: u = ⟨.+⟩, v = ⟨.+⟩\.\n+Yours: v2 = ⟨1\.5, 0\.5, 0⟩\. Expected: ⟨.+⟩\.$/);
    const labels = (await page.evaluate(() => window.vectorLab.debug.labelRects())).filter((l) => !l.hidden).map((l) => l.text);
    expect(labels).toEqual(expect.arrayContaining(['expected', 'v2 (yours)']));
    expect((await page.evaluate(() => window.vectorLab.debug.drawables())).find((d) => d.key === 'construct:expected')).toMatchObject({ color: 'hit' });
    // Nothing of it can be changed: no handle, no tools, no Check; the construction is still the student's.
    expect((await page.evaluate(() => window.vectorLab.handles())).every((h) => h.locked)).toBe(true);
    expect(await page.isVisible('[data-tool="op:dot"]')).toBe(false);
    expect(await page.$eval('[data-task="check"]', (e) => (e as HTMLButtonElement).disabled)).toBe(true);
    // (The camera may have framed the moved objects; Back puts it back.)
    const { camera: _camera, ...objects } = before.json as unknown as Obj;
    expect(await shown(page)).toEqual(objects);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-task-difference.png') });
    expect(await audit(page)).toEqual([]);

    await page.click('[data-task="back"]');
    await idle(page);
    expectSameConstruction(await page.evaluate(() => window.vectorLab.construction()), before.json);
    expect(await readouts(page)).toEqual(before.readouts);
    expect(await undoLine(page)).toBe(before.undo);
    expect(await page.isVisible('[data-tool="op:dot"]')).toBe(true);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-task'))).toBe('difference');
    // The history is intact: undo takes back the last edit (the answer marked), redo makes it again.
    await page.click('[data-action="undo"]');
    expect((await shown(page)).answer).toBe('v1');
    await page.click('[data-action="redo"]');
    expect((await shown(page)).answer).toBe('v2');
    // Undo while the counterexample is shown only goes back to the construction.
    await page.click('[data-task="difference"]');
    await page.click('[data-action="undo"]');
    await idle(page);
    expectSameConstruction(await page.evaluate(() => window.vectorLab.construction()), before.json);
    expect(await page.isVisible('[data-task="back"]')).toBe(false);
  });

  it('built right with the mouse: score = max; the task event says so; the verdict is Node’s; a second check is refused', async () => {
    // k = u • v is there: u • u, their ratio, u scaled by it.
    await page.click('[data-tool="op:dot"]');
    await clickObject(page, 'u');
    await clickObject(page, 'u');
    await page.click('[data-tool="op:ratio"]');
    await pickInList(page, 'k');
    await pickInList(page, 'k1');
    await page.click('[data-tool="op:scale"]');
    await clickObject(page, 'u');
    await pickInList(page, 'k2');
    await page.keyboard.press('Escape');
    expect((await shown(page)).objects.slice(-3)).toEqual([
      { id: 'k1', op: 'dot', args: ['u', 'u'] }, { id: 'k2', op: 'ratio', args: ['k', 'k1'] }, { id: 'v3', op: 'scale', args: ['u', 'k2'] },
    ]);
    await page.selectOption('[data-task="answer"]', 'v3');
    await page.click('[data-task="check"]');
    const r = await page.evaluate(() => (window as any).results.at(-1));
    expect(r).toMatchObject({ passed: true, score: 1, maxScore: 1, attempts: 4, positions: 25, counterexample: null });
    expect(await page.evaluate(() => [window.vectorLab.getScore(), window.vectorLab.getMaxScore()])).toEqual([1, 1]);
    expect(await barText(page, '.vgl-task-verdict')).toBe('Solved: right at all 25 positions: as submitted, and with the given objects moved 24 times.');
    expect(r.state).toEqual(await shown(page));
    expect(r).toEqual(nodeVerdict(r));
    expect(await page.isVisible('[data-task="difference"]')).toBe(false);
    const again = await page.evaluate(() => window.vectorLab.check());
    expect(again).toMatchObject({ refused: 'solved', passed: true, score: 1 });
    expect(await page.evaluate(() => (window as any).results.length)).toBe(4);
    expect(await audit(page)).toEqual([]);
    expectClean(o);
  });

  it('Show solution loads the solution (undone by Undo); Try again the start; the Tasks section offers the eight construction tasks', async () => {
    await page.click('[data-task="solution"]');
    expect((await shown(page)).objects.map((x: Obj) => x.id)).toEqual(['u', 'v', 'uv', 'uu', 'k', 'p']);
    expect(await page.evaluate(() => window.vectorLab.getTask()!.status)).toBe('solved');
    await page.click('[data-task="tryAgain"]');
    expect(await ids(page)).toEqual(['u', 'v']);
    await page.click('[data-action="undo"]');
    expect((await ids(page))!.at(-1)).toBe('p');
    const offered = await page.$$eval('.vgl-task-select option', (os) => os.map((x) => (x as HTMLOptionElement).value).filter(Boolean));
    expect(offered).toEqual(['projection-dot-scale', 'plane-normal', 'reflect-ray-plane', 'closest-point-line', 'ray-sphere-t', 'distance-point-plane', 'perpendicular-to-both', 'which-side']);
    await page.selectOption('.vgl-task-select', 'plane-normal');
    await page.click('[data-action="start-task"]');
    await page.waitForFunction(() => window.vectorLab.getTask()?.id === 'plane-normal');
    expect(await ids(page)).toEqual(['A', 'B', 'C']);
    expect(await page.evaluate(() => location.hash)).toMatch(/&task=plane-normal$/);
    // Stopping the task leaves the construction as it is, free again.
    await page.click('[data-action="stop-task"]');
    expect(await page.evaluate(() => window.vectorLab.getTask())).toBeNull();
    expect(await page.$eval('[aria-label^="Delete A"]', (e) => (e as HTMLButtonElement).disabled)).toBe(false);
    expect((await page.evaluate(() => window.vectorLab.handles())).some((h) => h.locked)).toBe(false);
    expectClean(o);
  });

  it('the README’s construction task spec opens in the page; its solution passes in Node, a vector typed in fails', async () => {
    const readme = readFileSync(resolve(import.meta.dirname, '../../README.md'), 'utf8');
    const section = readme.slice(readme.indexOf('### Construction tasks'));
    const spec = JSON.parse(section.match(/```json\n([\s\S]*?)```/)![1]);
    expect(await page.evaluate((t) => window.vectorLab.startTask(t), JSON.stringify(spec))).toBe(true);
    expect(await page.evaluate(() => window.vectorLab.getTask())).toMatchObject({ demo: 'construct', id: 'my-projection', status: 'open', locked: ['u', 'v'] });
    expect(await ids(page)).toEqual(['u', 'v']);
    const start = spec.start.objects;
    const solved = { version: 1, dimension: 3, answer: 'p', objects: [...start, ...SPEC.solution!] };
    expect(checkConstructionTask(spec, solved)).toMatchObject({ passed: true, positions: 25 });
    expect(checkConstructionTask(spec, { ...solved, objects: [...start, { id: 'p', type: 'vector', value: [1.5, 0.5, 0] }] }).counterexample!.position).toBe(1);
    expectClean(o);
  });

  it('bad specs: an unknown tool, a reference that does not evaluate, ranges that are not finite, over 500 objects, hostile text — a clear error in the task bar, nothing runs', async () => {
    const open = async (task: unknown) => {
      await page.evaluate(() => window.vectorLab.home());
      const ok = await page.evaluate((t) => window.vectorLab.startTask(t), task);
      expect(ok).toBe(false);
      expect(await page.isVisible('[data-task="check"]')).toBe(false);
      expect(await page.evaluate(() => window.vectorLab.demo)).toBe('construct');
      return barText(page, '.vgl-task-error');
    };
    const zero = [{ id: 'z', type: 'vector', value: [0, 0, 0] }, { id: 'p', op: 'project', args: ['v', 'z'] }];
    expect(await open(JSON.stringify({ ...SPEC, tools: ['dot', 'proj'] }))).toBe('This task could not be opened: tools[1]: “proj” is not a tool (an op of the construction model)');
    expect(await open({ ...SPEC, reference: zero })).toBe('This task could not be opened: reference: its answer “p” does not evaluate at the start: cannot project onto z: it is the zero vector and has no direction');
    expect(await open(JSON.stringify({ ...SPEC, ranges: { u: { min: -1, max: 2 } } }).replace('"max":2', '"max":1e999'))).toMatch(/^This task could not be opened: ranges\.u\.max: every number must be finite/);
    const many = Array.from({ length: 499 }, (_, i) => ({ id: `q${i}`, type: 'scalar', value: i }));
    expect(await open({ ...SPEC, reference: [...many, { id: 'p', op: 'project', args: ['v', 'u'] }] })).toBe('This task could not be opened: reference: objects: 502 objects: a construction has at most 500');
    const hostile = await open({ ...SPEC, id: '<img src=x onerror="window.__pwned=1">', prompt: '<img src=x onerror="window.__pwned=1">' });
    expect(hostile).toMatch(/^This task could not be opened: id: expected letters, digits/);
    expect(await open('no-such-task')).toMatch(/^This task could not be opened: “no-such-task” is not a construction task/);
    // A link with a bad task: the same, from the address.
    await page.evaluate(() => (location.hash = `task=${encodeURIComponent('{"kind":"construct"')}`));
    await page.waitForFunction(() => !!window.vectorLab.taskError());
    expect(await page.evaluate(() => window.vectorLab.taskError())).toMatch(/^This task could not be opened: not valid JSON/);
    expect(await page.evaluate(() => ({ imgs: document.querySelectorAll('.vgl-task img').length, pwned: (window as { __pwned?: number }).__pwned }))).toEqual({ imgs: 0, pwned: undefined });
    // Construct mode stays usable.
    await page.click('[data-tool="free:point"]');
    await page.fill('[data-construct="place"]', '1, 2, 3');
    await page.press('[data-construct="place"]', 'Enter');
    expect(await ids(page)).toEqual(['P']);
    expectClean(o);
  });
});

describe('the same task embedded: a 640×400 iframe (vector-lab:task with xAPI, persist=), <vector-lab task>, mount({ task })', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;

  /** Reloads the exercise's frame (what a reload of the page does to it, without reloading the other figures). */
  const reloadFrame = async () => {
    await frame.evaluate(() => {
      (window as Window & { beforeReload?: boolean }).beforeReload = true;
      setTimeout(() => location.reload(), 0);
    });
    await page.waitForFunction(() => {
      const w = (document.getElementById('f') as HTMLIFrameElement).contentWindow as (Window & { vectorLab?: unknown; beforeReload?: boolean }) | null;
      return !!w && !w.beforeReload && typeof w.vectorLab === 'object';
    });
    frame = await embedFrame(page, '#f');
  };

  it('built right in the frame: the vector-lab:task message with its xAPI statement; Node agrees; a reload restores the construction and the task’s progress', async () => {
    const env = suite.env();
    const url = hostPage(env, 'host-construct-task.html', html(`
      <h1>Projections</h1><p>Build it from dot products.</p>
      <iframe id="f" title="Exercise: the projection" src="./embed.html#task=${TASK}&amp;persist=ct-q1" style="width: 640px; height: 400px; border: 1px solid #ccc"></iframe>
      <vector-lab id="el" task="plane-normal" style="width: 560px; height: 420px"></vector-lab>
      <div id="m" style="width: 560px; height: 420px"></div>
      <div id="m2" style="width: 560px; height: 420px"></div>
      <script>window.msgs = []; window.addEventListener('message', (e) => window.msgs.push(e.data));</script>
      <script type="module">import { mount } from './lib/index.js'; window.mounted = mount(document.getElementById('m'), { task: 'which-side' }); window.mountedTask = window.mounted.getTask(); window.namedTask = mount(document.getElementById('m2'), { demo: 'construct', task: 'plane-normal' }).getTask();</script>
      <script type="module" src="./lib/element.js"></script>`));
    o = suite.track(await openPage(env, url, { viewport: { width: 1000, height: 760 } }));
    page = o.page;
    frame = await embedFrame(page, '#f');
    await frame.waitForFunction(() => window.vectorLab.getTask()?.id === 'projection-dot-scale');
    await page.waitForFunction(() => (window as any).msgs.some((m: any) => m?.type === 'vector-lab:ready'));
    expect(await page.evaluate(() => (window as any).msgs.find((m: any) => m?.type === 'vector-lab:ready'))).toMatchObject({ demo: 'construct', task: { id: TASK, prompt: SPEC.prompt } });
    await idle(frame);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-task-embed-640x400.png'), clip: await page.$eval('#f', (e) => { const r = e.getBoundingClientRect(); return { x: r.left, y: r.top, width: r.width, height: r.height }; }) });
    // In a figure in a page the tools and the objects are folded, but a task (the student is to build) unfolds them.
    expect(await frame.$$eval('.vgl-construct-fold', (fs) => fs.map((f) => [f.querySelector('summary')!.textContent, (f as HTMLDetailsElement).open]))).toEqual([['Tools', true], ['Objects', true]]);
    const build = [['op:dot', 'u', 'v'], ['op:dot', 'u', 'u'], ['op:ratio', 'k', 'k1'], ['op:scale', 'u', 'k2']];
    for (const [tool, ...args] of build) {
      // A tool stays selected for the next object (its button again would end it).
      if (await frame.getAttribute(`[data-tool="${tool}"]`, 'aria-pressed') !== 'true') await frame.click(`[data-tool="${tool}"]`);
      for (const a of args) await pickInList(frame, a);
    }
    // The page's keyboard types into the focused frame.
    await page.keyboard.press('Escape');
    await frame.selectOption('[data-task="answer"]', 'v1');
    await frame.click('[data-task="check"]');
    const m = await page.waitForFunction(() => (window as any).msgs.find((x: any) => x?.type === 'vector-lab:task')).then((h) => h.jsonValue() as Promise<any>);
    expect(m).toMatchObject({ reason: 'check', demo: 'construct', taskId: TASK, passed: true, score: 1, maxScore: 1, positions: 25 });
    expect(m.xapi).toMatchObject({
      verb: { id: 'http://adlnet.gov/expapi/verbs/completed' },
      object: { id: `urn:vector-lab:task:construct:${TASK}`, definition: { description: { en: SPEC.prompt } } },
      result: { success: true, completion: true, score: { scaled: 1, raw: 1, max: 1 } },
    });
    expect(JSON.parse(m.xapi.result.response)).toEqual(m.state);
    const { type: _t, reason: _r, xapi: _x, ...result } = m;
    expect(result).toEqual(nodeVerdict(result));
    const built = await shown(frame);
    // A reload: the construction and the task's standing come back from localStorage.
    await reloadFrame();
    await frame.waitForFunction(() => window.vectorLab.getTask()?.status === 'solved');
    expect(await shown(frame)).toEqual(built);
    expect(await frame.evaluate(() => window.vectorLab.getTask())).toMatchObject({ id: TASK, status: 'solved', attempts: 1, score: 1, persist: 'ct-q1' });
    expect(await barText(frame, '.vgl-task-verdict')).toBe('Solved (in an earlier visit).');
    expect(await frame.$eval('[data-task="answer"]', (e) => (e as HTMLSelectElement).value)).toBe('v1');
    expect(await audit(frame)).toEqual([]);
    // Stored data that is not ours is ignored: the task's start, no error.
    await frame.evaluate(() => {
      for (const k of Object.keys(localStorage)) if (k.startsWith('vector-lab:persist:ct-q1:')) localStorage.setItem(k, '{"v":1,"demo":"construct","task":"projection-dot-scale","state":{"objects":7},"session":{"attempts":-4}}');
    });
    await reloadFrame();
    await frame.waitForFunction(() => window.vectorLab.getTask()?.id === 'projection-dot-scale');
    expect(await frame.evaluate(() => window.vectorLab.getTask())).toMatchObject({ status: 'open', attempts: 0, hintsShown: 0 });
    expect(await ids(frame)).toEqual(['u', 'v']);
    expectClean(o);
  });

  it('<vector-lab task> and mount({ task }) without a demo pose a construction task (at once in the library); the task event after a check', async () => {
    await page.waitForFunction(() => (document.getElementById('el') as any).getTask?.()?.id === 'plane-normal');
    expect(await page.evaluate(() => (window as any).mountedTask)).toMatchObject({ demo: 'construct', id: 'which-side', status: 'open', locked: ['π'] });
    // Construct mode's own id as the demo is a construction task too.
    expect(await page.evaluate(() => (window as any).namedTask)).toMatchObject({ demo: 'construct', id: 'plane-normal', status: 'open' });
    const detail = await page.evaluate(() => new Promise<any>((done) => {
      const el = document.getElementById('el') as any;
      el.addEventListener('task', (e: CustomEvent) => done(e.detail), { once: true });
      el.check();
    }));
    expect(detail).toMatchObject({ demo: 'construct', taskId: 'plane-normal', passed: false, score: 0, attempts: 1 });
    expect(detail.goals.at(-1).message).toBe('no object is marked as the answer');
    expect(await page.evaluate(() => (document.getElementById('el') as any).notice())).toBeNull();
    expectClean(o);
  });
});

describe('a construction task on a phone (390×844, touch)', () => {
  it('the task bar fits; a tap shows a hint, Show solution loads the solution; axe-core finds nothing', async () => {
    const env = suite.env();
    const context = await env.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    page.setDefaultTimeout(60_000);
    const o = suite.track({ context, page, console: new (await import('./harness')).ConsoleCollector(page), foreign: [] });
    await page.goto(`${env.base}index.html#task=closest-point-line`);
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.getTask()?.id === 'closest-point-line');
    await idle(page);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-task-phone.png') });
    await page.tap('[data-task="hint"]');
    expect(await barText(page, '.vgl-task-hints')).toBe(builtInConstructTask('closest-point-line')!.hints![0]);
    await page.tap('[data-task="solution"]');
    expect((await ids(page))!.at(-1)).toBe('F');
    expect(await page.evaluate(() => window.vectorLab.check())).toMatchObject({ refused: 'solution-shown' });
    await page.screenshot({ path: resolve(screenshotDir, 'construct-task-phone-solution.png') });
    expect(await audit(page)).toEqual([]);
    expectClean(o);
  });
});
