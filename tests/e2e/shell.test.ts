// The shell, in Chromium: the picker, URL state, the automation API, handles and drags,
// keyboard, undo, field validation, guards against throwing demos, GPU memory across demo
// switches, and update time. Demo-specific behaviour is tested elsewhere.
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { baseUrl, launch, openLab, reload, screenshot, type LabPage } from './harness';
import { installKitchenSink, KITCHEN_SINK } from './fixtures/kitchen-sink';

let browser: Browser;
let lab: LabPage;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  lab = await openLab(browser);
  page = lab.page;
});

beforeEach(() => lab?.console.clear());

afterAll(async () => {
  await lab?.context.close();
  await browser?.close();
});

async function show(id: string, state?: Record<string, unknown>): Promise<boolean> {
  const ok = await page.evaluate(([i, s]) => window.vectorLab.show(i as string, s as Record<string, unknown> | undefined), [id, state] as const);
  await page.evaluate(() => window.vectorLab.idle());
  return ok;
}

async function kitchenSink(): Promise<void> {
  await installKitchenSink(page);
  await show(KITCHEN_SINK);
}

function expectClean(): void {
  expect(lab.console.problems()).toEqual([]);
}

/** A real demo with a point or vector input (the demos land over time, so it is looked up). */
async function demoWithTuple(): Promise<{ id: string; name: string; value: number[] } | null> {
  return page.evaluate(() => {
    for (const d of window.vectorLab.demos) {
      if (d.id === 'kitchen-sink') continue;
      window.vectorLab.show(d.id);
      const s = window.vectorLab.getState() ?? {};
      const name = Object.keys(s).find((k) => Array.isArray(s[k]));
      if (name) return { id: d.id, name, value: [...(s[name] as number[])] };
    }
    return null;
  });
}

describe('home page', () => {
  it('shows the picker: 24 demos grouped in the notes’ 4 parts', async () => {
    await reload(page, '');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBeNull();
    const parts = await page.$$eval('.vgl-part', (els) => els.map((e) => ({
      title: e.querySelector('h2')?.textContent,
      cards: e.querySelectorAll('.vgl-card').length,
    })));
    expect(parts.map((p) => p.title)).toEqual([
      'Part I — Basic definitions', 'Part II — Operations', 'Part III — Applications', 'Part IV — Ray intersections',
    ]);
    expect(parts.reduce((n, p) => n + p.cards, 0)).toBe(24);
    expect(parts.every((p) => p.cards > 0)).toBe(true);
    const first = await page.$eval('.vgl-card', (e) => ({
      href: e.getAttribute('href'), title: e.querySelector('.vgl-card-title')?.textContent, text: e.querySelector('.vgl-card-text')?.textContent,
    }));
    expect(first.href).toMatch(/^#demo=[a-z-]+$/);
    expect(first.title).toBeTruthy();
    expect(first.text).toBeTruthy();
    await screenshot(page, 'home');
    expectClean();
  });

  it('opens a demo from its card, and the back button returns home', async () => {
    await reload(page, '');
    const id = await page.$eval('.vgl-card', (e) => e.getAttribute('data-demo'));
    await page.click('.vgl-card');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
    expect(await page.evaluate(() => location.hash)).toContain(`demo=${id}`);
    expect(await page.isVisible('.vgl-canvas')).toBe(true);
    await page.goBack();
    await page.waitForFunction(() => window.vectorLab.demo === null);
    expect(await page.isVisible('.vgl-card')).toBe(true);
    expectClean();
  });
});

describe('URL state', () => {
  it('#demo=<id> loads that demo, for every demo of the registry', async () => {
    const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
    expect(ids).toHaveLength(24);
    for (const id of ids.slice(0, 3)) {
      await reload(page, `#demo=${id}`);
      expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
      const title = await page.textContent('.vgl-title');
      expect(title).toBe(await page.evaluate((i) => window.vectorLab.demos.find((d) => d.id === i)!.title, id));
      expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
    }
    // The rest through the API, in the same page (also a smoke test of every demo).
    for (const id of ids) {
      expect(await show(id)).toBe(true);
      expect(await page.evaluate(() => window.vectorLab.error()), id).toBeNull();
    }
    expectClean();
  });

  it('a hash with a state loads that state; state changes update the hash without new history entries', async () => {
    const found = await demoWithTuple();
    if (!found) return; // no real demo has a tuple input yet
    const full = await page.evaluate(() => window.vectorLab.getState()!);
    const changed = { ...full, [found.name]: found.value.map((x) => x + 1.5) };
    await reload(page, `#demo=${found.id}&state=${encodeURIComponent(JSON.stringify(changed))}`);
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(changed);
    expect(await page.evaluate(() => window.vectorLab.notice())).toBeNull();

    const before = await page.evaluate(() => history.length);
    const moved = found.value.map((x) => x - 1);
    await page.evaluate(([n, v]) => window.vectorLab.setState({ [n as string]: v }), [found.name, moved] as const);
    // URL writes are coalesced (not at pointer rate): wait until the hash carries the new value.
    await page.waitForFunction(([n, v]) => {
      const m = /&state=([^&]*)/.exec(location.hash);
      return !!m && JSON.stringify(JSON.parse(decodeURIComponent(m[1]))[n as string]) === JSON.stringify(v);
    }, [found.name, moved] as const, { timeout: 10_000 });
    const hash = await page.evaluate(() => location.hash);
    const state = JSON.parse(decodeURIComponent(hash.split('&state=')[1].split('&')[0]));
    expect(state[found.name]).toEqual(moved);
    expect(await page.evaluate(() => history.length)).toBe(before);
    expectClean();
  });

  it('world options come from the hash and go back into it', async () => {
    const id = (await page.evaluate(() => window.vectorLab.demos.find((d) => d.dim === 3)!.id));
    await reload(page, `#demo=${id}&world=left&up=z`);
    expect(await page.evaluate(() => window.vectorLab.getWorld())).toEqual({ handedness: 'left', up: 'z' });
    expect(await page.evaluate(() => location.hash)).toMatch(/&world=left&up=z$/);
    await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'right' }));
    expect(await page.evaluate(() => location.hash)).toMatch(/&up=z$/);
    expectClean();
  });

  it('an unknown demo opens the picker with a notice, never a blank page or an error', async () => {
    await reload(page, '#demo=no-such-demo');
    expect(await page.evaluate(() => window.vectorLab.demo)).toBeNull();
    expect(await page.isVisible('.vgl-card')).toBe(true);
    const notice = await page.textContent('.vgl-notice-text');
    expect(notice).toContain('no-such-demo');
    expect(await page.isVisible('.vgl-notice')).toBe(true);
    expectClean();
  });

  it('broken state JSON falls back to the defaults with a notice', async () => {
    const id = await page.evaluate(() => window.vectorLab.demos[4].id);
    await reload(page, `#demo=${id}&state=%7B%22u%22%3A%5B1%2C`);
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
    expect(await page.evaluate(() => window.vectorLab.notice())).toMatch(/could not be read/);
    await reload(page, `#demo=${id}&state=%E0%A4%A`); // not even URI-decodable
    expect(await page.evaluate(() => window.vectorLab.demo)).toBe(id);
    expect(await page.evaluate(() => window.vectorLab.notice())).toMatch(/could not be read/);
    await reload(page, `#demo=${id}&state=${encodeURIComponent('[1,2]')}`); // JSON, not an object
    expect(await page.evaluate(() => window.vectorLab.notice())).toMatch(/Ignored/);
    expectClean();
  });

  it('validates every value of a state from the URL and ignores the bad ones', async () => {
    const found = await demoWithTuple();
    if (!found) return;
    const defaults = await page.evaluate(() => window.vectorLab.getState()!);
    const bad = { [found.name]: [1, 'x', 3], nonsense: 5 };
    await reload(page, `#demo=${found.id}&state=${encodeURIComponent(JSON.stringify(bad))}`);
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(defaults);
    const notice = await page.evaluate(() => window.vectorLab.notice());
    expect(notice).toContain(found.name);
    expect(notice).toContain('nonsense');
    const wrongLength = { [found.name]: [1, 2, 3, 4, 5] };
    await reload(page, `#demo=${found.id}&state=${encodeURIComponent(JSON.stringify(wrongLength))}`);
    expect(await page.evaluate(() => window.vectorLab.getState())).toEqual(defaults);
    expectClean();
  });

  it('never inserts anything from the URL as HTML', async () => {
    const evil = '<img src=x onerror="window.__pwned=1">';
    await reload(page, `#demo=${encodeURIComponent(evil)}`);
    expect(await page.evaluate(() => document.querySelectorAll('.vgl img').length)).toBe(0);
    expect(await page.textContent('.vgl-notice-text')).toContain('<img');
    const id = await page.evaluate(() => window.vectorLab.demos[0].id);
    await reload(page, `#demo=${id}&state=${encodeURIComponent(JSON.stringify({ [evil]: evil }))}`);
    expect(await page.evaluate(() => document.querySelectorAll('.vgl img').length)).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expectClean();
  });
});

describe('the vectorLab API', () => {
  it('has the documented shape', async () => {
    await reload(page, '');
    const shape = await page.evaluate(() => {
      const api = window.vectorLab;
      const fns = ['show', 'home', 'getState', 'setState', 'on', 'readouts', 'formula', 'message', 'error', 'notice',
        'handles', 'getWorld', 'setWorld', 'undo', 'redo', 'fitView', 'idle'] as const;
      const dbg = ['memory', 'updateTimes', 'typesetTimes', 'renderCount', 'objectCount', 'drawables', 'snapshot',
        'announcement', 'fieldErrors', 'registerDemo'] as const;
      return {
        fns: fns.filter((f) => typeof api[f] !== 'function'),
        dbg: dbg.filter((f) => typeof api.debug[f] !== 'function'),
        demos: api.demos.every((d) => typeof d.id === 'string' && typeof d.title === 'string' && [1, 2, 3, 4].includes(d.part)),
        demo: api.demo,
        state: api.getState(),
        readouts: api.readouts(),
        handles: api.handles(),
      };
    });
    expect(shape).toEqual({ fns: [], dbg: [], demos: true, demo: null, state: null, readouts: null, handles: [] });
  });

  it('show, getState, setState (validated), on("change") with unsubscribe, readouts, handles', async () => {
    await kitchenSink();
    const r = await page.evaluate(() => {
      const api = window.vectorLab;
      const events: string[] = [];
      const off = api.on('change', (e) => events.push(`${e.demo}:${JSON.stringify(e.state?.A)}`));
      const res = api.setState({ A: [2, 2, 2], k: 99, v: [1, 'a', 2], mode: 'nope', warn: 1, zzz: 1 });
      off();
      api.setState({ A: [3, 3, 3] });
      return { events, res, state: api.getState(), readouts: api.readouts(), demo: api.demo, message: api.message() };
    });
    expect(r.demo).toBe(KITCHEN_SINK);
    expect(r.events).toEqual(['kitchen-sink:[2,2,2]']);
    expect(r.res.applied).toEqual(['A', 'k']);
    expect(r.res.rejected.map((x: { name: string }) => x.name).sort()).toEqual(['mode', 'v', 'warn', 'zzz']);
    expect(r.state).toEqual({ A: [3, 3, 3], v: [2, 0, 0], w: [0, 2, 0], k: 2, mode: 'ok', warn: false });
    expect(r.readouts).toEqual({ 'A + v': [5, 3, 3], '|k v|': 4, k: 2, nothing: null });
    expect(r.message).toBe('all fine');

    await page.evaluate(() => window.vectorLab.idle());
    const handles = await page.evaluate(() => window.vectorLab.handles());
    expect(handles.map((h) => h.name)).toEqual(['A', 'v', 'w']);
    const box = (await page.locator('.vgl-canvas').boundingBox())!;
    for (const h of handles) {
      expect(h.visible).toBe(true);
      expect(h.x).toBeGreaterThan(box.x);
      expect(h.x).toBeLessThan(box.x + box.width);
      expect(h.y).toBeGreaterThan(box.y);
      expect(h.y).toBeLessThan(box.y + box.height);
    }
    const mem = await page.evaluate(() => window.vectorLab.debug.memory());
    expect(mem!.geometries).toBeGreaterThan(0);
    await screenshot(page, 'kitchen-sink');
    expectClean();
  });

  it('draws every drawable kind (including labels) into the canvas, NaN drawables hidden without warnings', async () => {
    await kitchenSink();
    const count = await page.evaluate(() => window.vectorLab.debug.objectCount());
    expect(count).toBe(18);
    const png = await page.evaluate(() => window.vectorLab.debug.snapshot());
    expect(png).toMatch(/^data:image\/png;base64,/);
    await page.evaluate(() => window.vectorLab.setState({ mode: 'nan' }));
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
    expectClean();
  });
});

describe('guards', () => {
  it('a demo that throws shows an error in the panel and the page keeps working', async () => {
    await kitchenSink();
    for (const mode of ['throw-compute', 'throw-draw']) {
      await page.evaluate((m) => window.vectorLab.setState({ mode: m }), mode);
      await page.evaluate(() => window.vectorLab.idle());
      const err = await page.evaluate(() => window.vectorLab.error());
      expect(err).toMatch(/kitchen sink (compute|draw) failure/);
      expect(await page.isVisible('.vgl-error')).toBe(true);
      expect(await page.textContent('.vgl-error')).toContain('failure');
    }
    await page.evaluate(() => window.vectorLab.setState({ mode: 'ok' }));
    expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
    expect(await page.isVisible('.vgl-error')).toBe(false);
    expectClean();
  });

  it('a demo with deferred code (load): drawn first, loaded just after its first frame, then run again — idle() waits; a failed load is an error in the panel', async () => {
    const r = await page.evaluate(async () => {
      const lab = window.vectorLab;
      let loaded = false, calls = 0, fails = 0;
      let release = () => {};
      const gate = new Promise<void>((done) => (release = done));
      const base = { part: 1, topics: [0], explanation: 'Deferred code.', dim: 3, inputs: [], draw: () => [] };
      const register = lab.debug.registerDemo as (d: unknown) => void;
      register({
        ...base, id: 'deferred', title: 'Deferred code (test demo)',
        load: () => (calls++, gate.then(() => void (loaded = true))),
        compute: () => loaded,
        formula: (_s: unknown, done: boolean) => ({ lines: [], message: done ? 'complete' : 'loading…' }),
        readouts: (_s: unknown, done: boolean) => ({ x: done ? 1 : null }),
        describe: (_s: unknown, done: boolean) => (done ? 'Complete.' : 'Loading…'),
      });
      register({
        ...base, id: 'deferred-fails', title: 'Deferred code that fails (test demo)',
        load: () => (fails++ === 0 ? Promise.reject(new Error('offline')) : Promise.resolve()), // fails once (later tests show it too)
        compute: () => null, formula: () => ({ lines: [] }), readouts: () => ({ x: null }), describe: () => 'Loading…',
      });
      lab.show('deferred');
      const first = { x: lab.readouts()!.x, calls };
      await new Promise((done) => requestAnimationFrame(() => setTimeout(done, 50)));
      const afterFrame = calls;
      const idle = lab.idle().then(() => ({ x: lab.readouts()!.x, message: lab.formula()?.message, text: lab.sceneDescription() }));
      const waited = await Promise.race([idle.then(() => 'resolved'), new Promise((done) => setTimeout(() => done('waiting'), 150))]);
      release();
      const after = await idle;
      lab.show('deferred');
      await lab.idle();
      const again = calls;
      lab.show('deferred-fails');
      await lab.idle();
      const error = lab.error(), shown = document.querySelector<HTMLElement>('.vgl-error')?.checkVisibility() ?? false;
      lab.show('deferred');
      lab.show('deferred-fails'); // tried again
      await lab.idle();
      return { first, afterFrame, waited, after, again, error, shown, retried: lab.error() };
    });
    expect(r.first).toEqual({ x: null, calls: 0 }); // drawn before the load starts
    expect(r.afterFrame).toBe(1);
    expect(r.waited).toBe('waiting'); // idle() waits for the load…
    expect(r.after).toEqual({ x: 1, message: 'complete', text: 'Complete.' }); // …and the demo ran again
    expect(r.again).toBe(1); // loaded once per page
    expect(r.error).toMatch(/could not load the rest of its code .*offline/);
    expect(r.shown).toBe(true);
    expect(r.retried).toBeNull();
    expect(lab.console.problems().join('\n')).toContain('deferred-fails could not load its code');
    lab.console.clear();
  });

  it('a warning message is shown, styled as a warning', async () => {
    await kitchenSink();
    await page.evaluate(() => window.vectorLab.setState({ warn: true }));
    await page.evaluate(() => window.vectorLab.idle());
    expect(await page.textContent('.vgl-formula-message')).toBe('a warning message');
    expect(await page.getAttribute('.vgl-formula-message', 'class')).toContain('vgl-warn');
    expect(await page.locator('.vgl-formula .katex').count()).toBeGreaterThan(0);
    expectClean();
  });
});

describe('handles, drags and undo', () => {
  async function handle(name: string) {
    const hs = await page.evaluate(() => window.vectorLab.handles());
    return hs.find((h) => h.name === name)!;
  }

  it('dragging a handle changes its input; one undo entry per drag; Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y', async () => {
    await kitchenSink();
    const before = await page.evaluate(() => window.vectorLab.getState()!);
    const a = await handle('A');
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(a.x + i * 6, a.y - i * 3);
    await page.mouse.up();
    const after = await page.evaluate(() => window.vectorLab.getState()!);
    expect(after.A).not.toEqual(before.A);
    // The vector v hangs from A: its value is unchanged, its tip moved along.
    expect(after.v).toEqual(before.v);
    await page.click('.vgl-panel .vgl-title'); // focus leaves any field
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual(before.A);
    await page.keyboard.press('Control+Shift+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual(after.A);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+y');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual(after.A);
    expect(await page.evaluate(() => window.vectorLab.undo())).toBe(true);
    expect(await page.evaluate(() => window.vectorLab.undo())).toBe(false);
    expectClean();
  });

  it('holding X constrains a drag to the x axis; Escape cancels a drag', async () => {
    await kitchenSink();
    const before = (await page.evaluate(() => window.vectorLab.getState()!.A)) as number[];
    const a = await handle('A');
    await page.mouse.move(a.x, a.y);
    await page.keyboard.down('x');
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(a.x + i * 8, a.y - i * 8);
    await page.mouse.up();
    await page.keyboard.up('x');
    const after = (await page.evaluate(() => window.vectorLab.getState()!.A)) as number[];
    expect(after[0]).not.toBeCloseTo(before[0], 3);
    expect(after[1]).toBe(before[1]);
    expect(after[2]).toBe(before[2]);

    const b = await handle('A');
    await page.mouse.move(b.x, b.y);
    await page.mouse.down();
    await page.mouse.move(b.x + 40, b.y + 30);
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).not.toEqual(after);
    await page.keyboard.press('Escape');
    await page.mouse.up();
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual(after);
    expectClean();
  });

  it('the toolbar axis mode and grid snapping apply to drags; a vector handle sets from + vector', async () => {
    await kitchenSink();
    await page.click('.vgl-tool[data-mode="y"]');
    await page.selectOption('.vgl-toolbar select[aria-label="Snap to grid"]', '0.5');
    const before = (await page.evaluate(() => window.vectorLab.getState()!)) as Record<string, number[]>;
    const v = await handle('v');
    await page.mouse.move(v.x, v.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(v.x + i * 5, v.y - i * 12);
    await page.mouse.up();
    const after = (await page.evaluate(() => window.vectorLab.getState()!)) as Record<string, number[]>;
    expect(after.A).toEqual(before.A);
    expect(after.v[0]).toBe(before.v[0]);
    expect(after.v[2]).toBe(before.v[2]);
    expect(after.v[1]).toBeGreaterThan(before.v[1]);
    // Snapped: the tip's y (A.y + v.y) is a multiple of 0.5.
    expect(((after.A[1] + after.v[1]) * 2) % 1).toBeCloseTo(0, 9);
    await page.click('.vgl-tool[data-mode="view"]');
    await page.selectOption('.vgl-toolbar select[aria-label="Snap to grid"]', '0');
    expectClean();
  });

  for (const world of [
    { handedness: 'right', up: 'y' }, { handedness: 'left', up: 'y' }, { handedness: 'right', up: 'z' }, { handedness: 'left', up: 'z' },
  ] as const) {
    it(`a free drag keeps the handle under the pointer (${world.handedness}-handed, ${world.up} up)`, async () => {
      await kitchenSink();
      await page.evaluate((w) => window.vectorLab.setWorld(w), world);
      await page.evaluate(() => window.vectorLab.idle());
      for (const name of ['A', 'v']) {
        const h = await handle(name);
        await page.mouse.move(h.x, h.y);
        await page.mouse.down();
        for (let i = 1; i <= 5; i++) await page.mouse.move(h.x + i * 9, h.y + i * 5);
        await page.mouse.up();
        await page.evaluate(() => window.vectorLab.idle());
        const after = await handle(name);
        expect(Math.abs(after.x - (h.x + 45))).toBeLessThan(1.5);
        expect(Math.abs(after.y - (h.y + 25))).toBeLessThan(1.5);
      }
      // The math is the same in every world: the readouts follow the state only.
      const s = (await page.evaluate(() => window.vectorLab.getState()!)) as Record<string, number[]>;
      expect(await page.evaluate(() => window.vectorLab.readouts()!['A + v'])).toEqual(s.A.map((x, i) => x + s.v[i]));
      await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'right', up: 'y' }));
      expectClean();
    });
  }

  it('draws the same amount of picture in every world (no culled lines under the mirror)', async () => {
    await page.evaluate(() => window.vectorLab.debug.registerDemo({
      id: 'lines-only', title: 'Lines only (test demo)', part: 1, topics: [0], explanation: 'Fat lines only.', dim: 3, inputs: [],
      compute: () => null,
      draw: () => [-2, -1, 0, 1, 2].flatMap((k) => [
        { kind: 'segment' as const, from: [-4, k, 0], to: [4, k, 0], color: 'input' as const },
        { kind: 'segment' as const, from: [k, -3, 1], to: [k, 3, 1], color: 'input2' as const, dashed: true },
      ]),
      formula: () => ({ lines: [] }),
      readouts: () => ({}),
      describe: () => 'Ten lines.',
    }));
    await show('lines-only');
    const inked = async () => page.evaluate(async () => {
      const img = new Image();
      img.src = window.vectorLab.debug.snapshot()!;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 248) + Math.abs(d[i + 1] - 250) + Math.abs(d[i + 2] - 252) > 40) n++;
      return n;
    });
    const counts: number[] = [];
    for (const w of [{ handedness: 'right', up: 'y' }, { handedness: 'left', up: 'y' }, { handedness: 'left', up: 'z' }] as const) {
      await page.evaluate((x) => window.vectorLab.setWorld(x), w);
      counts.push(await inked());
    }
    await page.evaluate(() => window.vectorLab.setWorld({ handedness: 'right', up: 'y' }));
    for (const c of counts) expect(c / counts[0]).toBeGreaterThan(0.75);
    expect(counts[0]).toBeGreaterThan(5000);
    expectClean();
  });

  it('2D demos: drags stay in z = 0 and the view does not orbit', async () => {
    const id = await page.evaluate(() => {
      for (const d of window.vectorLab.demos) {
        if (d.dim !== 2) continue;
        window.vectorLab.show(d.id);
        if (window.vectorLab.handles().length) return d.id;
      }
      return null;
    });
    if (!id) return;
    await page.evaluate(() => window.vectorLab.idle());
    const [h] = await page.evaluate(() => window.vectorLab.handles());
    const before = await page.evaluate(() => window.vectorLab.getState());
    await page.mouse.move(h.x, h.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(h.x + i * 8, h.y - i * 6);
    await page.mouse.up();
    const after = (await page.evaluate(() => window.vectorLab.getState()!)) as Record<string, unknown>;
    expect(after[h.name]).not.toEqual(before![h.name]);
    expect((after[h.name] as number[]).length).toBe(2);
    const moved = await page.evaluate((n) => window.vectorLab.handles().find((x) => x.name === n)!, h.name);
    expect(Math.abs(moved.x - (h.x + 40))).toBeLessThan(1.5);
    expect(Math.abs(moved.y - (h.y - 30))).toBeLessThan(1.5);
    // Dragging the background pans (no rotation): a handle moves by the drag, exactly.
    const box = (await page.locator('.vgl-canvas').boundingBox())!;
    const start = { x: box.x + box.width - 60, y: box.y + box.height - 60 };
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x - 30, start.y - 20, { steps: 4 });
    await page.mouse.up();
    await page.evaluate(() => window.vectorLab.idle());
    const panned = await page.evaluate((n) => window.vectorLab.handles().find((x) => x.name === n)!, h.name);
    expect(Math.abs(panned.x - (moved.x - 30))).toBeLessThan(1.5);
    expect(Math.abs(panned.y - (moved.y - 20))).toBeLessThan(1.5);
    await screenshot(page, '2d-demo');
    expectClean();
  });

  it('handles are in Tab order; arrow keys nudge; the live region reads the new value', async () => {
    await kitchenSink();
    await page.focus('.vgl-handle-key[data-handle="A"]');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-handle'))).toBe('A');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('PageUp');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual([1.1, 1.1, 0.1]);
    expect(await page.evaluate(() => window.vectorLab.debug.announcement())).toContain('A (a point) = (1.1, 1.1, 0.1)');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-handle'))).toBe('v');
    await page.keyboard.press('Shift+ArrowLeft');
    expect(await page.evaluate(() => window.vectorLab.getState()!.v)).toEqual([1, 0, 0]);
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.v)).toEqual([2, 0, 0]);
    await screenshot(page, 'keyboard-focus');
    expectClean();
  });
});

describe('panels', () => {
  it('number fields refuse bad text with a visible message and keep the last good value', async () => {
    await kitchenSink();
    const field = page.locator('.vgl-gui-tuple[data-input="A"] input').first();
    for (const bad of ['abc', '1abc', '', 'NaN', '1e999']) {
      await field.fill(bad);
      await field.press('Enter');
      expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual([1, 1, 0]);
      const msg = page.locator('.vgl-field-error:not([hidden])').first();
      expect(await msg.isVisible()).toBe(true);
      expect(await msg.textContent()).toMatch(/kept 1/);
      expect(await field.inputValue()).toBe('1');
    }
    await field.fill('2.5');
    await field.press('Enter');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual([2.5, 1, 0]);
    expect(await page.locator('.vgl-field-error:not([hidden])').count()).toBe(0);
    await page.click('.vgl-panel .vgl-title');
    await page.keyboard.press('Control+z');
    expect(await page.evaluate(() => window.vectorLab.getState()!.A)).toEqual([1, 1, 0]);
    expectClean();
  });

  it('scalar slider, dropdown and checkbox edit the state; preset and reset buttons', async () => {
    await kitchenSink();
    // lil-gui's options carry labels only (it maps the selected index back to the value).
    await page.selectOption('.lil-gui [data-input="mode"] select', { label: 'draw NaN' });
    expect(await page.evaluate(() => window.vectorLab.getState()!.mode)).toBe('nan');
    await page.click('.lil-gui [data-input="warn"] input[type="checkbox"]');
    expect(await page.evaluate(() => window.vectorLab.getState()!.warn)).toBe(true);
    const k = page.locator('.lil-gui [data-input="k"] input');
    await k.fill('1.5');
    await k.press('Enter');
    expect(await page.evaluate(() => window.vectorLab.getState()!.k)).toBe(1.5);
    expect(await page.textContent('[data-action="preset"]')).toBe('Preset: A at the origin');
    await page.click('[data-action="preset"]');
    expect(await page.evaluate(() => window.vectorLab.getState())).toMatchObject({ A: [0, 0, 0], k: 2, mode: 'ok', warn: false });
    await page.click('[data-action="reset"]');
    expect(await page.evaluate(() => window.vectorLab.getState())).toMatchObject({ A: [1, 1, 0], k: 1 });
    const rows = await page.$$eval('.vgl-readouts tbody tr', (trs) => trs.map((tr) => tr.textContent));
    expect(rows).toContain('nothing— (not defined)');
    expectClean();
  });
});

describe('resources and speed', () => {
  it('switching demos 100 times leaves GPU geometries and textures flat', async () => {
    await installKitchenSink(page);
    const ids = await page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
    const cycle = [KITCHEN_SINK, ...ids.filter((i) => i !== KITCHEN_SINK)];
    const memAfter = async (n: number) => page.evaluate(async ([list, count]) => {
      const api = window.vectorLab;
      for (let i = 0; i < (count as number); i++) {
        api.show((list as string[])[i % (list as string[]).length]);
        if (i % 10 === 0) await api.idle();
      }
      api.show('kitchen-sink');
      await api.idle();
      return api.debug.memory()!;
    }, [cycle, n] as const);
    const first = await memAfter(cycle.length);
    const later = await memAfter(100);
    expect(later).toEqual(first);
    expectClean();
  });

  it('a drag update (compute + draw + formula + readouts + scene sync) stays cheap', async () => {
    await kitchenSink();
    const times = await page.evaluate(() => {
      const api = window.vectorLab;
      const start = api.debug.updateTimes().length;
      for (let i = 0; i < 60; i++) api.setState({ A: [Math.cos(i / 10) * 2, Math.sin(i / 10) * 2, 0], k: (i % 20) / 10 - 1 });
      return api.debug.updateTimes().slice(start);
    });
    times.sort((x, y) => x - y);
    const median = times[Math.floor(times.length / 2)];
    console.log(`kitchen-sink update: median ${median.toFixed(2)} ms, max ${times[times.length - 1].toFixed(2)} ms`);
    expect(median).toBeLessThan(8);
    expectClean();
  });
});

describe('layout', () => {
  it('the scene fills the area beside the panel, also after a resize', async () => {
    await kitchenSink();
    const canvas = (await page.locator('.vgl-canvas').boundingBox())!;
    const panel = (await page.locator('.vgl-panel').boundingBox())!;
    expect(canvas.x + canvas.width).toBeLessThanOrEqual(panel.x + 1);
    expect(canvas.width).toBeGreaterThan(600);
    await page.setViewportSize({ width: 700, height: 900 });
    await page.evaluate(() => window.vectorLab.idle());
    await page.waitForTimeout(100);
    const small = (await page.locator('.vgl-canvas').boundingBox())!;
    expect(small.width).toBeGreaterThan(600);
    expect(await page.evaluate(() => window.vectorLab.debug.contextLost())).toBe(false);
    await screenshot(page, 'narrow');
    await page.setViewportSize({ width: 1280, height: 800 });
    expect(baseUrl()).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/$/);
    expectClean();
  });
});
