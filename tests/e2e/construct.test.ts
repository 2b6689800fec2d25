// Construct mode in Chromium (src/features/construct/ui, and the shell and surfaces around it):
// the cross-product figure built with the mouse and the tools only (two vectors, then cross: u
// then v), a drag of u that n follows, its formula's numbers equal to the readouts; undo / redo of
// drags and of structural edits; delete with its confirm; the same figure from the keyboard only;
// a phone (390×844, touch); a share link that reopens the construction identically (a
// 50-object one in < 2,000 characters); JSON export / import and PNG; Edit as construction;
// embed.html#construct= in a 640×400 iframe of a scrolling page, <vector-lab construction>,
// mount({ construction }) and postMessage; hostile or malformed constructions in a link, an
// attribute, a file and a message (an error naming the object, nothing runs, the page usable);
// axe-core. Screenshots in tests/e2e/screenshots/construct-*.png. Three pages in all.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Frame, Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { audit, expectClean, expectCrossFollows, handle, idle, ids, readouts, said, spot, tabTo } from './construct-harness';
import { embedFrame, embedSuite, hostPage, html, openPage, type OpenPage } from './embed-harness';
import { ConsoleCollector, screenshotDir } from './harness';
import { demoConversion, demosWithConstructions } from '../../src/construct';
import { FIFTY, HOSTILE, codeOf, construction } from './construct-fixtures';

const suite = embedSuite();

describe('Construct mode on the lab page (1280×800)', () => {
  let o: OpenPage;
  let page: Page;

  beforeAll(async () => {
    o = suite.track(await openPage(suite.env(), `${suite.env().base}index.html`, { viewport: { width: 1280, height: 800 }, clipboard: true }));
    page = o.page;
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
  });

  it('the home page’s Construct entry; the cross-product figure with the mouse and the tools only; a drag of u moves n; undo / redo; delete with a confirm', async () => {
    await page.click('.vgl-home-construct');
    await page.waitForFunction(() => window.vectorLab.demo === 'construct');
    await idle(page);
    expect(await ids(page)).toEqual([]);
    expect(await page.evaluate(() => location.hash)).toMatch(/^#construct=1[\w-]+$/);
    // Two vectors from one point: the vector tool, a click on the ground for the tail, one for the tip; then the tail picked on P.
    await page.click('[data-tool="free:vector"]');
    expect(await said(page)).toMatch(/^vector: pick the first point or place \(tail\)/);
    const a = await spot(page, 0.45, 0.6), b = await spot(page, 0.7, 0.62), c = await spot(page, 0.35, 0.4);
    await page.mouse.click(a.x, a.y);
    await page.mouse.click(b.x, b.y);
    const p = await handle(page, 'P');
    await page.mouse.click(p.x, p.y);
    await page.mouse.click(c.x, c.y);
    await page.click('[data-tool="free:vector"]'); // the tool again: it ends
    expect(await ids(page)).toEqual(['P', 'v', 'v1']);
    const camera = await page.evaluate(() => window.vectorLab.getCamera());
    const json = await page.evaluate(() => window.vectorLab.construction()!.objects);
    expect(json).toMatchObject([{ type: 'point' }, { type: 'vector', tail: 'P' }, { type: 'vector', tail: 'P' }]);
    // cross: pick u (v), then v (v1) on their tips. A plane cannot be picked for it: the list's Pick says why.
    await page.click('summary:has-text("Measure")');
    await page.click('[data-tool="op:cross"]');
    expect(await page.$eval('[data-construct="pick"][aria-label^="Pick P"]', (e) => (e as HTMLButtonElement).disabled)).toBe(false);
    for (const name of ['v', 'v1']) {
      const h = await handle(page, name);
      await page.mouse.click(h.x, h.y);
    }
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => window.vectorLab.construction()!.objects.at(-1))).toEqual({ id: 'v2', op: 'cross', args: ['v', 'v1'] });
    await idle(page);
    await expectCrossFollows(page, 'v', 'v1', 'v2');
    await page.screenshot({ path: resolve(screenshotDir, 'construct-desktop.png') });
    // Drag u's tip: n follows, live; one undo entry for the drag.
    const before = (await readouts(page)).v;
    const tip = await handle(page, 'v');
    await page.mouse.move(tip.x, tip.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(tip.x + 6 * i, tip.y - 5 * i);
    const midway = await page.$eval('.vgl-object:nth-child(4) .vgl-object-value', (e) => e.textContent);
    await page.mouse.up();
    await idle(page);
    const after = (await readouts(page)).v;
    expect(after).not.toEqual(before);
    expect(midway).toContain('cross(v, v1) = ⟨');
    await expectCrossFollows(page, 'v', 'v1', 'v2');
    await page.click('[data-action="undo"]');
    expect((await readouts(page)).v).toEqual(before);
    await page.click('[data-action="redo"]');
    expect((await readouts(page)).v).toEqual(after);
    // Undo takes back a structural edit too (the toolbar and Ctrl+Z): v2 goes, then comes back.
    await page.click('[data-action="undo"]');
    await page.click('[data-action="undo"]');
    expect(await ids(page)).toEqual(['P', 'v', 'v1']);
    await page.keyboard.press('Control+Shift+z');
    await page.keyboard.press('Control+Shift+z');
    expect(await ids(page)).toEqual(['P', 'v', 'v1', 'v2']);
    // Delete v1: the confirm names what goes with it; Keep changes nothing, Delete removes both; undo.
    await page.click('[data-construct="delete"][aria-label="Delete v1"]');
    expect(await page.textContent('.vgl-construct-confirm-text')).toBe('Delete v1 and the object built from it: v2?');
    expect(await audit(page)).toEqual([]);
    await page.click('[data-construct="keep"]');
    expect(await ids(page)).toEqual(['P', 'v', 'v1', 'v2']);
    await page.click('[data-construct="delete"][aria-label="Delete v1"]');
    await page.click('[data-construct="confirm-delete"]');
    expect(await ids(page)).toEqual(['P', 'v']);
    await page.keyboard.press('Control+z');
    expect(await ids(page)).toEqual(['P', 'v', 'v1', 'v2']);
    // The camera stayed where it was through all of it: structural edits do not frame the picture again.
    expect(await page.evaluate(() => window.vectorLab.getCamera())).toEqual(camera);
    expectClean(o);
  });

  it('a share link reopens the construction identically; a 50-object one fits in 2,000 characters; JSON out and in, and a PNG', async () => {
    await page.click('[data-action="copy-link"]');
    const link = await page.inputValue('.vgl-share-field');
    expect(link).toMatch(/index\.html#construct=1[\w-]+&camera=/);
    const objects = await page.evaluate(() => window.vectorLab.construction()!.objects);
    const camera = await page.evaluate(() => window.vectorLab.getCamera());
    await page.goto('about:blank');
    await page.goto(link);
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.demo === 'construct');
    await idle(page);
    expect(await page.evaluate(() => window.vectorLab.construction()!.objects)).toEqual(objects);
    const again = (await page.evaluate(() => window.vectorLab.getCamera()))!;
    again.position.forEach((x, i) => expect(x).toBeCloseTo(camera!.position[i], 3));
    await expectCrossFollows(page, 'v', 'v1', 'v2');
    // 50 objects: the link stays short.
    expect(await page.evaluate((c) => window.vectorLab.setConstruction(c), FIFTY)).toEqual({ ok: true, errors: [] });
    await page.click('[data-action="copy-link"]');
    const long = await page.inputValue('.vgl-share-field');
    expect(long.length).toBeLessThan(2000);
    // JSON out (a download of construction.json) and back in through the file picker; the picture as PNG.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="export-json"]')]);
    expect(download.suggestedFilename()).toBe('construction.json');
    const saved = JSON.parse(readFileSync((await download.path())!, 'utf8'));
    expect(saved.objects).toHaveLength(50);
    expect(await page.evaluate((c) => window.vectorLab.setConstruction(c), construction([{ id: 'w', type: 'vector', value: [1, 1, 1] }]))).toMatchObject({ ok: true });
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('[data-action="import-json"]')]);
    await chooser.setFiles({ name: 'figure.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(saved)) });
    await page.waitForFunction(() => window.vectorLab.construction()?.objects.length === 50);
    const [png] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="export-png"]')]);
    expect(png.suggestedFilename()).toBe('construct.png');
    expect(readFileSync((await png.path())!).subarray(1, 4).toString()).toBe('PNG');
    expectClean(o);
  });

  it('Edit as construction: the 8 demos the model expresses offer it, their figures opened with the demo’s values; the others do not', async () => {
    for (const id of demosWithConstructions()) {
      await page.evaluate((d) => window.vectorLab.show(d), id);
      await idle(page);
      // Its section appears without scrolling the panel to it (only a section the reader turns on is brought into view).
      expect(await page.$eval('.vgl-panel', (e) => e.scrollTop)).toBe(0);
      const demo = await readouts(page);
      const camera = await page.evaluate(() => window.vectorLab.getCamera());
      await page.click('[data-action="edit-construction"]');
      await idle(page);
      expect(await page.evaluate(() => window.vectorLab.demo)).toBe('construct');
      const same = (await page.evaluate(() => window.vectorLab.getCamera()))!;
      [...same.position, ...same.target].forEach((x, i) => expect(x).toBeCloseTo([...camera!.position, ...camera!.target][i], 9));
      const r = await readouts(page);
      const links = Object.entries(demoConversion(id)!.readouts);
      expect(links.length, id).toBeGreaterThan(0);
      for (const [name, link] of links) {
        const want = demo[name];
        const got = r[link.id];
        if (want === null || want === undefined) continue;
        if (typeof want === 'number') expect((got as number) * (link.scale ?? 1), `${id}: ${name}`).toBeCloseTo(want, 9);
        else (want as number[]).forEach((x, i) => expect((got as number[])[i], `${id}: ${name}`).toBeCloseTo(x, 9));
      }
      await page.goBack(); // the demo again (Edit as construction is a new page of the history)
      await page.waitForFunction((d) => window.vectorLab.demo === d, id);
    }
    await page.evaluate(() => window.vectorLab.show('handedness'));
    await idle(page);
    expect(await page.locator('[data-action="edit-construction"]').isVisible()).toBe(false);
    // The construction shown as a demo is no card of the home page, nor one of vectorLab.demos.
    await page.evaluate(() => window.vectorLab.home());
    expect(await page.evaluate(() => ({ cards: document.querySelectorAll('.vgl-card').length, demos: window.vectorLab.demos.map((d) => d.id) })))
      .toMatchObject({ cards: 24, demos: expect.not.arrayContaining(['construct']) });
    expectClean(o);
  });

  it('from the keyboard only: the same figure (u, v, n = cross(u, v)), renamed; nudges of u move n; Ctrl+Z', async () => {
    await page.goto('about:blank');
    await page.goto(`${suite.env().base}index.html`);
    await page.waitForFunction(() => typeof window.vectorLab === 'object');
    await tabTo(page, '.vgl-home-construct');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.vectorLab.demo === 'construct');
    await idle(page);
    await tabTo(page, '[data-tool="free:vector"]');
    await page.keyboard.press('Enter'); // the place field takes the keyboard
    for (const place of ['0, 0, 0', '3, 1, 0']) {
      await page.keyboard.type(place);
      await page.keyboard.press('Enter');
    }
    await tabTo(page, '[data-construct="pick"]:not([disabled])'); // P's row: the tail
    expect(await page.evaluate(() => document.activeElement!.getAttribute('aria-label'))).toBe('Pick P');
    await page.keyboard.press('Enter');
    await page.keyboard.type('1, 2, 2');
    await page.keyboard.press('Enter');
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.activeElement!.getAttribute('data-tool'))).toBe('free:vector');
    for (const [from, to] of [['v', 'u'], ['v1', 'v']]) {
      await tabTo(page, `[data-construct="name"][aria-label="Name of vector ${from}"]`);
      await page.keyboard.press('Control+a');
      await page.keyboard.type(to);
      await page.keyboard.press('Enter');
    }
    await tabTo(page, 'details[data-group="measure"] > summary', 200);
    await page.keyboard.press('Enter');
    await tabTo(page, '[data-tool="op:cross"]');
    await page.keyboard.press('Enter');
    for (const name of ['u', 'v']) {
      await tabTo(page, `[data-construct="pick"][aria-label="Pick ${name}"]`);
      await page.keyboard.press('Enter');
    }
    expect(await said(page)).toMatch(/Added v1 = cross\(u, v\)/); // v1 was renamed: the id is free again
    await page.keyboard.press('Escape');
    await tabTo(page, '[data-construct="name"][aria-label="Name of vector v1"]');
    await page.keyboard.press('Control+a');
    await page.keyboard.type('n');
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => window.vectorLab.construction()!.objects)).toEqual([
      { id: 'P', type: 'point', value: [0, 0, 0] }, { id: 'u', type: 'vector', value: [3, 1, 0], tail: 'P' },
      { id: 'v', type: 'vector', value: [1, 2, 2], tail: 'P' }, { id: 'n', op: 'cross', args: ['u', 'v'] },
    ]);
    await idle(page);
    await expectCrossFollows(page, 'u', 'v', 'n');
    // u's handle in Tab order: the arrow keys nudge it by 0.1, n follows; Ctrl+Z takes one nudge back.
    await tabTo(page, '.vgl-handle-key[data-handle="u"]', 200);
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
    expect((await readouts(page)).u).toEqual([3.3, 1, 0]);
    await idle(page);
    await expectCrossFollows(page, 'u', 'v', 'n');
    await page.keyboard.press('Control+z');
    expect((await readouts(page)).u).toEqual([3.2, 1, 0]);
    expect(await audit(page)).toEqual([]);
    expectClean(o);
  });

  it('a hostile or malformed construction in a link or a file: an error naming the object, nothing runs, the page usable', async () => {
    for (const [hash, named] of HOSTILE.links) {
      await page.goto('about:blank');
      await page.goto(`${suite.env().base}index.html${hash}`);
      await page.waitForFunction(() => typeof window.vectorLab === 'object');
      const state = await page.evaluate(() => ({ demo: window.vectorLab.demo, notice: window.vectorLab.notice(), cards: document.querySelectorAll('.vgl-card').length }));
      expect(state.demo).toBeNull();
      expect(state.notice).toContain(named);
      expect(state.cards).toBe(24);
    }
    // The page is usable: a card opens its demo; a hostile file dropped there is refused by name.
    await page.click('.vgl-card[data-demo="plane"]');
    await page.waitForFunction(() => window.vectorLab.demo === 'plane');
    await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'evil.json', { type: 'application/json' }));
      document.querySelector('.vgl')!.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, HOSTILE.file);
    await page.waitForFunction(() => /evil\.json could not be opened/.test(window.vectorLab.notice() ?? ''));
    expect(await page.evaluate(() => window.vectorLab.notice())).toContain('evil.json could not be opened: objects[0].op “n”: unknown op “<img src=x onerror=');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe('plane');
    // A label with markup opens as text.
    expect(await page.evaluate((c) => window.vectorLab.setConstruction(c), HOSTILE.labelled)).toMatchObject({ ok: true });
    await idle(page);
    expect(await page.evaluate(() => ({ imgs: document.querySelectorAll('.vgl img').length, pwned: (window as { __pwned?: number }).__pwned, value: document.querySelector('.vgl-object-value')!.textContent })))
      .toEqual({ imgs: 0, pwned: undefined, value: '<img src=x onerror=window.__pwned=1>: ⟨1, 0, 0⟩' });
    // An object without a value says why, in words, in the formula panel and in the list.
    await page.evaluate((c) => window.vectorLab.setConstruction(c), construction([{ id: 'z', type: 'vector', value: [0, 0, 0] }, { id: 'd', op: 'normalize', args: ['z'] }]));
    await idle(page);
    const why = await page.evaluate(() => ({ message: window.vectorLab.formula()!.message, row: document.querySelectorAll('.vgl-object-value')[1].textContent, shown: document.querySelector('.vgl-formula')!.textContent }));
    expect(why.message).toMatch(/^d is undefined: /);
    expect(why.row).toMatch(/^undefined: /);
    expect(why.shown).toContain(why.message!.slice(0, 30));
    expectClean(o);
  });
});

describe('Construct mode on a phone (390×844, touch)', () => {
  it('taps build the figure (the figure comes into view for a tool), a touch drag of u moves n; axe-clean', async () => {
    const context = await suite.env().browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
    const page = context.pages()[0] ?? await context.newPage();
    page.setDefaultTimeout(60_000);
    const o = suite.track({ context, page, console: new ConsoleCollector(page), foreign: [] });
    await page.goto(`${suite.env().base}index.html#construct=`);
    await page.waitForFunction(() => typeof window.vectorLab === 'object' && window.vectorLab.demo === 'construct');
    await idle(page);
    const tapAt = (p: { x: number; y: number }) => page.touchscreen.tap(p.x, p.y);
    await page.tap('[data-tool="free:vector"]');
    await tapAt(await spot(page, 0.45, 0.62));
    await tapAt(await spot(page, 0.75, 0.66));
    await tapAt(await handle(page, 'P'));
    await tapAt(await spot(page, 0.3, 0.4));
    await page.tap('[data-tool="free:vector"]');
    await page.tap('summary:has-text("Measure")');
    await page.tap('[data-tool="op:cross"]');
    const figure = await page.evaluate(() => ({ top: document.querySelector('.vgl-canvas')!.getBoundingClientRect().top, window: innerHeight }));
    expect(figure.top).toBeGreaterThanOrEqual(0);
    expect(figure.top).toBeLessThan(figure.window / 2);
    expect(await page.isVisible('.vgl-construct-hint')).toBe(true);
    for (const name of ['v', 'v1']) await tapAt(await handle(page, name));
    expect(await ids(page)).toEqual(['P', 'v', 'v1', 'v2']);
    // The tool stays for the next object; Done over the figure ends it (a drag then moves, not picks).
    await page.tap('[data-construct="done"]');
    expect(await page.isVisible('.vgl-construct-hint')).toBe(false);
    await idle(page);
    const before = (await readouts(page)).v;
    const tip = await handle(page, 'v');
    const cdp = await context.newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: tip.x, y: tip.y, id: 1 }] });
    for (let i = 1; i <= 8; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: tip.x - 4 * i, y: tip.y - 5 * i, id: 1 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await page.waitForTimeout(350); // a tap right after a touch's end may be taken for a double tap
    await idle(page);
    expect((await readouts(page)).v).not.toEqual(before);
    await expectCrossFollows(page, 'v', 'v1', 'v2');
    await page.tap('[data-tool="free:point"]');
    await page.waitForFunction(() => document.querySelector('[data-tool="free:point"]')!.getAttribute('aria-pressed') === 'true');
    expect(await page.isVisible('.vgl-construct-hint')).toBe(true);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-phone.png') });
    await page.evaluate(() => document.querySelector('.vgl-construct-list')!.scrollIntoView());
    await page.screenshot({ path: resolve(screenshotDir, 'construct-phone-list.png') });
    expect(await audit(page)).toEqual([]);
    expectClean(o);
  });
});

describe('embedded constructions: embed.html#construct=, <vector-lab construction>, mount({ construction }), postMessage', () => {
  let o: OpenPage;
  let page: Page;
  let frame: Frame;
  const attr = (json: unknown) => JSON.stringify(json).replace(/&/g, '&amp;').replace(/'/g, '&#39;');
  const small = construction([
    { id: 'u', type: 'vector', value: [3, 1, 0] }, { id: 'v', type: 'vector', value: [1, 2, 2], color: 'input2' }, { id: 'n', op: 'cross', args: ['u', 'v'] },
  ]);

  it('embed.html#construct= in a 640×400 iframe of a scrolling page: drawn and draggable; get- and set-construction answered, a bad one refused by name', async () => {
    const env = suite.env();
    const code = codeOf(small);
    hostPage(env, 'figure.json', JSON.stringify(small));
    const url = hostPage(env, 'host-construct.html', html(`
      <h1>Cross products</h1><p style="height: 500px">Some course text above the figure.</p>
      <iframe id="f" title="A construction" src="./embed.html#construct=${code}" style="width: 640px; height: 400px; border: 1px solid #ccc"></iframe>
      <p style="height: 300px">Some course text below it.</p>
      <vector-lab id="good" construction='${attr(small)}' style="width: 480px; height: 340px"></vector-lab>
      <vector-lab id="file" construction-src="./figure.json" style="width: 480px; height: 340px"></vector-lab>
      <vector-lab id="bad" construction='${attr(HOSTILE.wrongType)}' style="width: 480px; height: 340px"></vector-lab>
      <vector-lab id="markup" construction='${attr(JSON.parse(HOSTILE.file))}' style="width: 480px; height: 340px"></vector-lab>
      <vector-lab id="missing" construction-src="./missing.json" style="width: 480px; height: 340px"></vector-lab>
      <div id="m" style="width: 480px; height: 340px"></div>
      <script>window.msgs = []; window.addEventListener('message', (e) => window.msgs.push(e.data));</script>
      <script type="module">import { mount } from './lib/index.js'; window.mounted = mount(document.getElementById('m'), { construction: ${JSON.stringify(small)} });</script>
      <script type="module" src="./lib/element.js"></script>`));
    o = suite.track(await openPage(env, url, { viewport: { width: 1000, height: 760 } }));
    page = o.page;
    frame = await embedFrame(page, '#f');
    expect(await frame.evaluate(() => window.vectorLab.demo)).toBe('construct');
    expect(await ids(frame)).toEqual(['u', 'v', 'n']);
    await page.evaluate(() => document.getElementById('f')!.scrollIntoView({ block: 'center' }));
    await idle(frame);
    await page.screenshot({ path: resolve(screenshotDir, 'construct-embed-640x400.png') });
    // A drag in the frame: n follows there.
    const inFrame = await handle(frame, 'u');
    const box = (await page.$eval('#f', (e) => { const r = e.getBoundingClientRect(); return { x: r.left + e.clientLeft, y: r.top + e.clientTop }; }));
    const tip = { x: inFrame.x + box.x, y: inFrame.y + box.y };
    await page.mouse.move(tip.x, tip.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(tip.x + 5 * i, tip.y + 3 * i);
    await page.mouse.up();
    await idle(frame);
    expect((await readouts(frame)).u).not.toEqual([3, 1, 0]);

    await expectCrossFollows(frame, 'u', 'v', 'n');
    // postMessage: get, set (good, then hostile: refused naming the object, the construction kept).
    const post = (m: unknown) => page.evaluate((msg) => (document.getElementById('f') as HTMLIFrameElement).contentWindow!.postMessage(msg, '*'), m);
    const answer = (id: string) => page.waitForFunction((r) => window.msgs.find((m: any) => m?.requestId === r), id).then((h) => h.jsonValue() as Promise<any>);
    await post({ type: 'vector-lab:get-construction', requestId: 'g1' });
    expect((await answer('g1')).construction.objects.map((x: { id: string }) => x.id)).toEqual(['u', 'v', 'n']);
    await post({ type: 'vector-lab:set-construction', construction: FIFTY, requestId: 's1' });
    expect(await answer('s1')).toMatchObject({ type: 'vector-lab:construction', reason: 'set', ok: true, errors: [] });
    await post({ type: 'vector-lab:set-construction', construction: HOSTILE.wrongType, requestId: 's2' });
    const refused = await answer('s2');
    expect(refused).toMatchObject({ ok: false });
    expect(refused.errors).toContain(HOSTILE.wrongTypeText);
    expect(refused.construction.objects).toHaveLength(50);
    await post({ type: 'vector-lab:set-construction', construction: '<script>window.__pwned=1</script>', requestId: 's3' });
    expect((await answer('s3')).errors[0]).toMatch(/expected a construction/);
    await post({ type: 'vector-lab:set-construction', construction: [1, 2], requestId: 's4' }); // malformed: ignored without a word
    await post({ type: 'vector-lab:get-construction', requestId: 'g2' });
    await answer('g2');
    expect(await page.evaluate(() => window.msgs.some((m: any) => m?.requestId === 's4'))).toBe(false);
    expect(await frame.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(o.console.problems().filter((p) => !/404/.test(p))).toEqual([]); // the missing construction file of the next test
  });

  it('<vector-lab construction / construction-src> and mount({ construction }); bad ones are notices naming the object, as text, and nothing runs', async () => {
    await page.waitForFunction(() => document.querySelectorAll('vector-lab .vgl-canvas').length >= 2 && !!(window as any).mounted);
    await page.waitForFunction(() => (document.getElementById('file') as any).getConstruction?.() && (document.getElementById('missing') as any).notice?.());
    const info = (id: string) => page.$eval(`#${id}`, (e: any) => ({ demo: e.instance?.demo ?? null, ids: e.getConstruction()?.objects.map((x: { id: string }) => x.id) ?? null, notice: e.notice() }));
    expect(await info('good')).toEqual({ demo: 'construct', ids: ['u', 'v', 'n'], notice: null });
    expect(await info('file')).toEqual({ demo: 'construct', ids: ['u', 'v', 'n'], notice: null });
    const bad = await info('bad');
    expect(bad.demo).toBeNull();
    expect(bad.notice).toContain(HOSTILE.wrongTypeText);
    const markup = await info('markup');
    expect(markup.notice).toContain('objects[0].op “n”: unknown op “<img src=x onerror=');
    expect((await info('missing')).notice).toMatch(/The construction file “\.\/missing\.json” could not be read: the server answered 404/);
    expect(await page.evaluate(() => (window as any).mounted.getConstruction().objects.length)).toBe(3);
    expect(await page.evaluate(async (c) => (window as any).mounted.setConstruction(c), HOSTILE.wrongType)).toEqual({ ok: false, errors: [HOSTILE.wrongTypeText] });
    expect(await page.evaluate(() => (window as any).mounted.getConstruction().objects.length)).toBe(3);
    // The element follows a new construction attribute.
    await page.$eval('#bad', (e) => e.setAttribute('construction', '{"version":1,"dimension":2,"objects":[{"id":"P","type":"point","value":[1,2]}]}'));
    await page.waitForFunction(() => (document.getElementById('bad') as any).getConstruction()?.dimension === 2);
    expect(await page.evaluate(() => ({ imgs: document.querySelectorAll('img').length, pwned: (window as { __pwned?: number }).__pwned }))).toEqual({ imgs: 0, pwned: undefined });
    expect(await audit(frame)).toEqual([]);
    // The missing file is a failed request of the page's own making: the only console line allowed.
    expect(o.console.problems().filter((p) => !/missing\.json|404/.test(p))).toEqual([]);
    expect(o.foreign).toEqual([]);
  });
});
