// The demo panel at every size — the lab page at 1280×800, on a 390×844 touch phone, and
// embed.html in a 640×400 iframe inside a page that scrolls. One page per size; every demo is
// shown in its default and preset state with vectorLab.show (no reload), and the panel is
// measured: every input inside the panel and usable, no rounding noise, no TeX error, no text
// clipped, matrices shown as rows, and a new demo's panel starts at the top.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { embedFrame, hostPage, html, openPage, startEmbedEnv, type EmbedEnv, type OpenPage } from './embed-harness';

/** What one demo state's panel looks like, measured in the page. */
interface Probe {
  /** Inputs outside the panel, too narrow, unreadable or invisible. */
  controls: string[];
  /** Rounding noise in the panel's text (e−17, ×10^{−17}). */
  noise: string[];
  /** KaTeX errors (red TeX source). */
  katex: string[];
  /** Text cut off: a formula row that overflows without being a focusable scrolling region, a \text wider than its row. */
  clipped: string[];
}

interface Sweep {
  readonly size: string;
  readonly probes: Map<string, Probe>;
}

const SIZES = ['desktop', 'phone', 'embed'] as const;
type Size = (typeof SIZES)[number];

let env: EmbedEnv;
const opened: OpenPage[] = [];
const targets = new Map<Size, Page | Frame>();
const sweeps = new Map<Size, Sweep>();
let demoIds: string[] = [];

/** Measures the panel as it is now (runs in the page). */
function probePanel(): Probe {
  const out: Probe = { controls: [], noise: [], katex: [], clipped: [] };
  const panel = document.querySelector<HTMLElement>('.vgl-panel');
  if (!panel || panel.hidden) return out;
  const pb = panel.getBoundingClientRect();
  const left = pb.left + panel.clientLeft - 0.5;
  const right = pb.left + panel.clientLeft + panel.clientWidth + 0.5;
  for (const c of panel.querySelectorAll<HTMLElement>('.lil-controller')) {
    const label = c.querySelector('.lil-name')?.textContent ?? '?';
    const widgets = [...c.querySelectorAll<HTMLElement>('input, select, .lil-slider, .lil-display')];
    if (widgets.length === 0) out.controls.push(`${label}: no widget`);
    for (const w of widgets) {
      const r = w.getBoundingClientRect();
      const what = `${label} ${w.tagName.toLowerCase()}${w.className ? '.' + String(w.className).split(' ')[0] : ''}`;
      if (r.width < 1 || r.height < 1) out.controls.push(`${what}: not visible (${r.width}×${r.height})`);
      else if (r.left < left || r.right > right) out.controls.push(`${what}: [${Math.round(r.left)}, ${Math.round(r.right)}] outside the panel [${Math.round(left)}, ${Math.round(right)}]`);
      if (w.classList.contains('lil-slider') && r.width < 80) out.controls.push(`${what}: slider ${Math.round(r.width)} px wide`);
      if (w.classList.contains('lil-display') && (w.scrollWidth > w.clientWidth + 1 || w.scrollHeight > w.clientHeight + 1)) {
        out.controls.push(`${what}: the choice “${w.textContent}” does not fit (${w.scrollWidth}×${w.scrollHeight} in ${w.clientWidth}×${w.clientHeight})`);
      }
      if (w instanceof HTMLInputElement && w.type === 'checkbox' && (r.width < 12 || r.height < 12)) out.controls.push(`${what}: checkbox ${r.width}×${r.height}`);
    }
  }
  const text = panel.textContent ?? '';
  for (const m of text.matchAll(/\d(?:\.\d+)?e[−-](?:1\d|[2-9]\d)|10\^\{[−-](?:1\d|[2-9]\d)\}|×10[−-](?:1\d|[2-9]\d)/g)) out.noise.push(m[0]);
  for (const e of panel.querySelectorAll('.katex-error')) out.katex.push(e.textContent ?? '');
  for (const cell of panel.querySelectorAll<HTMLElement>('.vgl-formula-tex')) {
    if (cell.closest('[hidden]')) continue;
    const focusable = cell.tabIndex === 0 && cell.getAttribute('role') === 'region' && !!cell.getAttribute('aria-label');
    if (cell.scrollWidth > cell.clientWidth + 1 && !focusable) out.clipped.push(`formula row overflows (${cell.scrollWidth} > ${cell.clientWidth}): ${cell.textContent?.slice(0, 60)}`);
    const cr = cell.getBoundingClientRect();
    for (const t of cell.querySelectorAll<HTMLElement>('.katex-html .mord.text')) {
      const tr = t.getBoundingClientRect();
      if (tr.right > cr.right + 1 && !focusable) out.clipped.push(`text clipped: “${t.textContent}”`);
    }
  }
  for (const t of panel.querySelectorAll<HTMLElement>('.vgl-formula-message, .vgl-readouts th, .vgl-readout-value, .vgl-explanation, .vgl-gui-desc')) {
    if (t.scrollWidth > t.clientWidth + 1) out.clipped.push(`${t.className}: “${t.textContent?.slice(0, 60)}” overflows`);
  }
  return out;
}

/** Shows every demo in its default and preset state and probes its panel. */
async function sweep(size: Size, target: Page | Frame): Promise<Sweep> {
  const probes = new Map<string, Probe>();
  for (const id of demoIds) {
    for (const which of ['default', 'preset'] as const) {
      const has = await target.evaluate(([i, w]) => {
        window.vectorLab.show(i);
        if (w === 'default') return true;
        const b = document.querySelector<HTMLButtonElement>('[data-action="preset"]');
        if (!b || b.hidden) return false;
        b.click();
        return true;
      }, [id, which] as const);
      if (!has) continue;
      await target.evaluate(() => window.vectorLab.idle());
      probes.set(`${id} (${which})`, await target.evaluate(probePanel));
    }
  }
  return { size, probes };
}

function report(size: Size, key: keyof Probe): string[] {
  const s = sweeps.get(size)!;
  return [...s.probes].flatMap(([state, p]) => p[key].map((x) => `${state}: ${x}`));
}

beforeAll(async () => {
  env = await startEmbedEnv();
  const desktop = await openPage(env, `${env.base}index.html#demo=handedness`, { viewport: { width: 1280, height: 800 } });
  const phoneContext = await env.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, hasTouch: true, isMobile: true });
  const phonePage = await phoneContext.newPage();
  phonePage.setDefaultTimeout(60_000);
  await phonePage.goto(`${env.base}index.html#demo=handedness`);
  const host = hostPage(env, 'layout-host.html', html(`
    <p style="height: 300px">Course text above the figure.</p>
    <iframe id="f" src="./embed.html#demo=handedness" style="width: 640px; height: 400px; border: 0"></iframe>
    <p style="height: 2000px">More course text.</p>`));
  const embed = await openPage(env, host, { viewport: { width: 800, height: 700 } });
  opened.push(desktop, embed);
  for (const p of [desktop.page, phonePage]) {
    await p.waitForFunction(() => typeof window.vectorLab === 'object');
    await p.evaluate(() => window.vectorLab.idle());
  }
  targets.set('desktop', desktop.page);
  targets.set('phone', phonePage);
  targets.set('embed', await embedFrame(embed.page, '#f'));
  demoIds = await desktop.page.evaluate(() => window.vectorLab.demos.map((d) => d.id));
  // The three pages are independent: sweep them at the same time (most of the time is spent waiting for frames).
  await Promise.all(SIZES.map(async (size) => sweeps.set(size, await sweep(size, targets.get(size)!))));
}, 600_000);

afterAll(async () => {
  for (const o of opened) await o.context.close();
  await env?.close();
});

describe.each(SIZES)('the panel, %s', (size) => {
  it('shows every demo in its default and preset state', () => {
    expect(sweeps.get(size)!.probes.size).toBeGreaterThanOrEqual(demoIds.length + 15);
  });

  it('every input of every demo is inside the panel and usable: sliders ≥ 80 px, choices readable, checkboxes visible', () => {
    expect(report(size, 'controls')).toEqual([]);
  });

  it('no rounding noise anywhere in the panel text', () => {
    expect(report(size, 'noise')).toEqual([]);
  });

  it('no TeX error in any formula', () => {
    expect(report(size, 'katex')).toEqual([]);
  });

  it('long text wraps; a formula that must scroll sideways is a focusable, labelled region', () => {
    expect(report(size, 'clipped')).toEqual([]);
  });
});

describe('panel details', () => {
  it('opening a demo starts its panel at the top (desktop and phone)', async () => {
    for (const size of ['desktop', 'phone'] as const) {
      const page = targets.get(size)!;
      const top = await page.evaluate(() => {
        window.vectorLab.show('ray-sphere');
        for (const s of document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')) s.scrollTop = s.scrollHeight;
        const scrolled = Math.max(...[...document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')].map((s) => s.scrollTop));
        window.vectorLab.show('line-line');
        const after = [...document.querySelectorAll<HTMLElement>('.vgl-panel, .vgl-main')].map((s) => s.scrollTop);
        return { scrolled, after };
      });
      expect(top.scrolled, size).toBeGreaterThan(100);
      expect(top.after, size).toEqual([0, 0]);
    }
  });

  it('matrices are shown as rows; the readouts API keeps the flat numbers', async () => {
    const page = targets.get('desktop')!;
    const r = await page.evaluate(() => {
      window.vectorLab.show('matrix-transform');
      const cell = document.querySelector('.vgl-readouts tr[data-name="T1"] .vgl-readout-value');
      const rows = [...(cell?.querySelectorAll('.vgl-matrix tr') ?? [])].map((tr) => [...tr.children].map((td) => td.textContent));
      return { rows, api: window.vectorLab.readouts()?.T1 };
    });
    expect(r.rows).toHaveLength(4);
    expect(r.rows.every((row) => row.length === 4)).toBe(true);
    expect(r.rows[3]).toEqual(['0', '0', '0', '1']);
    expect(r.api).toHaveLength(16);
  });

  it('readouts are cleaned relative to the state’s magnitude, tuples to their own', async () => {
    const page = targets.get('desktop')!;
    // handedness: a yaw of 90° gives cos 90° = 6.1e−17 in x′ (a unit tuple) and in det (a scalar).
    const r = await page.evaluate(() => {
      window.vectorLab.show('handedness', { yaw: 90, pitch: 0, roll: 0 });
      const raw = window.vectorLab.readouts()!;
      const shown = Object.fromEntries([...document.querySelectorAll('.vgl-readouts tr')].map((tr) => [tr.getAttribute('data-name'), tr.querySelector('td')?.textContent]));
      return { raw, shown };
    });
    const noisy = Object.entries(r.raw).filter(([, v]) => Array.isArray(v) && v.some((x) => x !== 0 && Math.abs(x) < 1e-12));
    expect(noisy.length, 'the raw readouts keep the rounding noise').toBeGreaterThan(0);
    for (const [name] of noisy) expect(r.shown[name], name).not.toMatch(/e[−-]/);
  });
});
