// Bad links, in Chromium, on embed.html and on the lab page (served from a sub-folder): unknown
// keys, wrong types, NaN, huge numbers, an unknown demo, broken JSON, and <script> /
// <img onerror> payloads. Each time: the demo opens (in its default state, keeping the good
// values) or, for an unknown demo, the demo list — never a blank page — with a visible notice
// of what was ignored, no console error, and nothing from the URL in the page as HTML or code.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { defaultState } from '../../src/shell/state/state';
import { demos } from '../../src/demos/registry';
import { openPage, startEmbedEnv, type EmbedEnv, type OpenPage } from './embed-harness';

let env: EmbedEnv;
let o: OpenPage;
let page: Page;

const DEFAULTS = defaultState(demos.find((d) => d.id === 'ray-sphere')!);
const enc = encodeURIComponent;
const json = (x: unknown) => enc(JSON.stringify(x));
const IMG = '<img src=x onerror="window.__pwned=1">';
const SCRIPT = '<script>window.__pwned=1</script>';

beforeAll(async () => {
  env = await startEmbedEnv();
  o = await openPage(env, 'about:blank');
  page = o.page;
});

afterAll(async () => {
  await o?.context.close();
  await env?.close();
});

interface Case {
  readonly name: string;
  readonly hash: string;
  /** What the notice must say (each). */
  readonly says: readonly (string | RegExp)[];
  /** The state shown; null: the demo list (unknown demo). */
  readonly state: Record<string, unknown> | null;
}

const CASES: readonly Case[] = [
  { name: 'unknown state keys', hash: `demo=ray-sphere&state=${json({ zzz: 1, r: 2 })}`, says: ['zzz (no such input)'], state: { ...DEFAULTS, r: 2 } },
  { name: 'unknown link keys', hash: `demo=ray-sphere&foo=bar&panel=sometimes`, says: ['unknown option “foo”', 'panel=sometimes'], state: DEFAULTS },
  {
    name: 'wrong types', hash: `demo=ray-sphere&state=${json({ r: 'big', C: [1, 'x', 3], P0: [1, 2], method: 7, pitfall: 'yes' })}`,
    says: ['r (expected a finite number)', 'C (expected finite numbers)', 'P0 (expected 3 numbers, got 2)', 'method (expected one of'], state: DEFAULTS,
  },
  { name: 'NaN (not JSON)', hash: `demo=ray-sphere&state=${enc('{"r": NaN}')}`, says: [/state could not be read \(the state is not valid JSON\)/], state: DEFAULTS },
  {
    name: 'huge numbers', hash: `demo=ray-sphere&state=${enc('{"r": 1e308, "C": [1e300, 0, 0], "P0": [1e999, 0, 0]}')}`,
    says: ['r (too large', 'C (too large', 'P0 (expected finite numbers)'], state: DEFAULTS,
  },
  { name: 'a demo that does not exist', hash: 'demo=no-such-demo&state=%7B%7D', says: ['“no-such-demo”'], state: null },
  { name: 'broken JSON', hash: `demo=ray-sphere&state=${enc('{"r": 2, "C": [1,')}`, says: [/could not be read/], state: DEFAULTS },
  { name: 'not URI-decodable', hash: 'demo=ray-sphere&state=%E0%A4%A&%E0%A4%A=1', says: [/could not be read/, 'not correctly URI-encoded'], state: DEFAULTS },
  { name: 'a <script> demo id', hash: `demo=${enc(SCRIPT)}`, says: [SCRIPT], state: null },
  {
    name: '<img onerror> in keys, values, camera and options',
    hash: `demo=ray-sphere&state=${json({ [IMG]: 1, method: IMG, r: 3 })}&camera=${enc(IMG)}&${enc(IMG)}=${enc(SCRIPT)}&world=${enc(IMG)}`,
    says: [`${IMG.slice(0, 40)}`, 'method (expected one of', 'camera=<img', `world=${IMG}`], state: { ...DEFAULTS, r: 3 },
  },
  { name: 'bad cameras', hash: 'demo=ray-sphere&camera=1,2,3', says: ['camera=1,2,3 (expected 6 numbers'], state: DEFAULTS },
  { name: 'a camera inside its target', hash: 'demo=ray-sphere&camera=1,1,1,1,1,1', says: ['the position equals the target'], state: DEFAULTS },
  { name: 'a camera at 1e300', hash: 'demo=ray-sphere&camera=1e300,0,0,0,0,0', says: ['camera=1e300'], state: DEFAULTS },
];

/**
 * Opens `page#hash`: the first time (and for every `fresh` case) as a new page load; else by
 * changing the hash of the open page, which both pages follow (embed.html rebuilds its demo, the
 * lab re-reads its link) through the same parsing and validation — and much faster.
 */
async function visit(pageUrl: string, hash: string, fresh: boolean): Promise<void> {
  const loaded = page.url().split('#')[0] === pageUrl;
  if (fresh || !loaded) {
    await page.goto('about:blank');
    await page.goto(`${pageUrl}#${hash}`);
  } else {
    // Our listener runs after the page's own (registered first): the new link is applied then.
    await page.evaluate((h) => new Promise<void>((ok) => {
      window.addEventListener('hashchange', () => ok(), { once: true });
      location.hash = h;
    }), hash);
  }
  await page.waitForFunction(() => typeof window.vectorLab === 'object');
  await page.evaluate(() => window.vectorLab.idle());
}

async function check(pageUrl: string, c: Case, lab: boolean, fresh: boolean): Promise<void> {
  o.console.clear();
  await visit(pageUrl, c.hash, fresh);
  const r = await page.evaluate(() => ({
    notice: window.vectorLab.notice(),
    visible: !!document.querySelector('.vgl-notice:not([hidden])'),
    state: window.vectorLab.getState(),
    error: window.vectorLab.error(),
    canvas: (() => {
      const cv = document.querySelector('canvas.vgl-canvas') as HTMLCanvasElement | null;
      return !!cv && cv.offsetParent !== null && cv.width > 100;
    })(),
    cards: document.querySelectorAll('.vgl-card').length,
    imgs: document.querySelectorAll('img').length,
    scripts: document.querySelectorAll('script').length,
    pwned: (window as unknown as { __pwned?: number }).__pwned,
    text: document.body.innerText.length,
  }));
  const where = `${lab ? 'lab' : 'embed'}: ${c.name}`;
  expect(r.visible, where).toBe(true);
  for (const s of c.says) {
    if (typeof s === 'string') expect(r.notice, where).toContain(s);
    else expect(r.notice, where).toMatch(s);
  }
  if (c.state) {
    expect(r.state, where).toEqual(c.state);
    expect(r.canvas, where).toBe(true);
    expect(r.error, where).toBeNull();
  } else {
    expect(r.state, where).toBeNull();
    expect(r.cards, where).toBe(24); // the demo list, never a blank page
  }
  expect(r.imgs, where).toBe(0);
  expect(r.scripts, where).toBe(1); // the module entry only
  expect(r.pwned, where).toBeUndefined();
  expect(r.text, where).toBeGreaterThan(20);
  expect(o.console.problems(), where).toEqual([]);
  expect(o.foreign, where).toEqual([]);
}

describe('bad links to embed.html', () => {
  CASES.forEach((c, i) => {
    it(c.name, async () => {
      await check(`${env.base}embed.html`, c, false, i % 4 === 0);
    });
  });
});

describe('bad links to the lab page', () => {
  // The lab page knows no embed options: panel= is an unknown key there, like foo=.
  for (const c of CASES.filter((x) => ['unknown link keys', 'huge numbers', 'a <script> demo id', '<img onerror> in keys, values, camera and options', 'bad cameras'].includes(x.name))) {
    it(c.name, async () => {
      const says = c.name === 'unknown link keys' ? ['unknown option “foo”', 'unknown option “panel”'] : c.says;
      await check(`${env.base}index.html`, { ...c, says }, true, false);
    });
  }
});
