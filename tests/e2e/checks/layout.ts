/**
 * The demo panel measured in the page: every input inside the panel and usable, no rounding
 * noise, no TeX error, no text clipped, no number broken across lines, formula rows that fit,
 * and a lab page that never scrolls as a whole.
 */
import type { Frame, Page } from 'playwright-core';

/** What one demo state's panel looks like, measured in the page. */
export interface Probe {
  /** Inputs outside the panel, too narrow, unreadable or invisible. */
  controls: string[];
  /** Rounding noise in the panel's text (e−17, ×10^{−17}). */
  noise: string[];
  /** KaTeX errors (red TeX source). */
  katex: string[];
  /** Text cut off: a formula row that overflows without being a focusable scrolling region, a \text wider than its row. */
  clipped: string[];
  /** Formula rows wider than the panel, even when they scroll (the lab page must fit them all). */
  wide: string[];
  /** Numbers in the values table that break across lines. */
  broken: string[];
  /** The lab page taller than its window (it must never scroll as a whole). */
  page: string[];
}

/** Measures the panel as it is now (runs in the page: pass it to `evaluate`). */
export function probePanel(): Probe {
  const out: Probe = { controls: [], noise: [], katex: [], clipped: [], wide: [], broken: [], page: [] };
  if (!document.querySelector('.vgl-embedded')) {
    const extra = document.documentElement.scrollHeight - innerHeight;
    if (extra > 0) out.page.push(`the page is ${extra} px taller than the window`);
  }
  const panel = document.querySelector<HTMLElement>('.vgl-panel');
  if (!panel || panel.hidden) return out;
  for (const value of panel.querySelectorAll<HTMLElement>('.vgl-readout-value')) {
    const walker = document.createTreeWalker(value, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      for (const m of (n.textContent ?? '').matchAll(/[−-]?\d[\d.]*(?:e[−-]?\d+)?/g)) {
        const range = document.createRange();
        range.setStart(n, m.index!);
        range.setEnd(n, m.index! + m[0].length);
        const tops = new Set([...range.getClientRects()].filter((r) => r.width > 0).map((r) => Math.round(r.top)));
        if (tops.size > 1) out.broken.push(`“${m[0]}” in ${value.closest('tr')?.dataset.name ?? '?'} breaks over ${tops.size} lines`);
      }
    }
  }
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
    if (cell.scrollWidth > cell.clientWidth + 1) out.wide.push(`formula row ${cell.scrollWidth} px wide in ${cell.clientWidth}: ${cell.textContent?.slice(0, 60)}`);
    const cr = cell.getBoundingClientRect();
    for (const t of cell.querySelectorAll<HTMLElement>('.katex-html .mord.text')) {
      // Words must wrap; only text inside a table (which scrolls as a whole) may reach past the edge.
      const tr = t.getBoundingClientRect();
      if (tr.right > cr.right + 1 && !(focusable && t.closest('.mtable'))) out.clipped.push(`text clipped: “${t.textContent}”`);
    }
  }
  for (const t of panel.querySelectorAll<HTMLElement>('.vgl-formula-message, .vgl-readouts th, .vgl-readout-value, .vgl-explanation, .vgl-gui-desc')) {
    if (t.scrollWidth > t.clientWidth + 1) out.clipped.push(`${t.className}: “${t.textContent?.slice(0, 60)}” overflows`);
  }
  return out;
}

/** What each part of the probe means, as the check's name in a failure. */
const RULES: Record<keyof Probe, string> = {
  controls: 'every input inside the panel and usable (sliders ≥ 80 px, choices readable, checkboxes visible)',
  noise: 'no rounding noise in the panel text',
  katex: 'no TeX error in a formula',
  clipped: 'long text wraps; a formula that must scroll sideways is a focusable, labelled region',
  broken: 'no number of the values table breaks across lines',
  wide: 'every formula row fits the panel (wraps at its operators or is typeset smaller)',
  page: 'the page never scrolls as a whole (its panel scrolls inside itself)',
};

/**
 * The panel's problems now, each prefixed with its rule (empty when none). In the embed, rows
 * may scroll sideways and the page is the host's: `wide` and `page` are the lab page's rules.
 */
export async function layoutProblems(target: Page | Frame, embed = false): Promise<string[]> {
  const probe = await target.evaluate(probePanel);
  const keys = (Object.keys(RULES) as (keyof Probe)[]).filter((k) => !embed || (k !== 'wide' && k !== 'page'));
  return keys.flatMap((k) => probe[k].map((x) => `${RULES[k]}: ${x}`));
}
