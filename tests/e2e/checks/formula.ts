/**
 * The formula panel is live and current: every visible row shows exactly KaTeX's typeset of the
 * demo's current formula — the numbers shown are the current ones, though during a drag the
 * panel only rewrites their digits (src/shell/panel/tex-patch.ts), and only those seen: the
 * MathML for assistive technology catches up once the drag ends. KaTeX runs here in Node with
 * the panel's options; the page serializes both sides, so escaping cannot differ.
 */
import katex from 'katex';
import type { Page } from 'playwright-core';
import { HEADROOM_PX } from '../../../src/shell/panel/on-screen';
import { breakableTex } from '../../../src/shell/panel/formula-fit';

const MOVES = 4;
const KATEX_OPTIONS = { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' } as const;
const ROW_KEYS = ['symbolic', 'substituted', 'result'] as const;

/**
 * Rows that differ from KaTeX's typeset of the current formula view (empty when all agree):
 * the panel's visible rows, in order, against the view's non-empty rows — the whole row, or
 * (`part: 'seen'`, during a drag) its visible HTML alone.
 */
export async function mismatches(page: Page, part: 'all' | 'seen' = 'all'): Promise<string[]> {
  const view = await page.evaluate(() => window.vectorLab.formula());
  const expected: { tex: string; html: string }[] = [];
  for (const line of view?.lines ?? []) {
    for (const key of ROW_KEYS) {
      const tex = line[key];
      // The panel typesets each row with its list commas breakable (formula-fit.ts).
      if (tex) expected.push({ tex, html: katex.renderToString(breakableTex(tex), KATEX_OPTIONS) });
    }
  }
  return page.evaluate(([want, part]) => {
    const cells = [...document.querySelectorAll<HTMLElement>('.vgl-formula .vgl-formula-row:not([hidden]) .vgl-formula-tex')];
    const out: string[] = [];
    if (cells.length !== want.length) out.push(`${cells.length} rows shown, ${want.length} in the view`);
    want.forEach((w, i) => {
      // The panel's one change to KaTeX's output: \text's no-break spaces become spaces outside tables.
      const t = document.createElement('template');
      t.innerHTML = w.html;
      for (const span of t.content.querySelectorAll('.katex-html .mord.text')) {
        if (span.closest('.mtable')) continue;
        const walker = document.createTreeWalker(span, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) n.nodeValue = (n.nodeValue ?? '').replace(/\u00a0/g, ' ');
      }
      const shown = part === 'seen' ? cells[i]?.querySelector('.katex-html')?.outerHTML : cells[i]?.innerHTML;
      const typeset = part === 'seen' ? t.content.querySelector('.katex-html')?.outerHTML : t.innerHTML;
      if (shown !== typeset) out.push(`row ${i} (${w.tex}) shows ${cells[i]?.textContent?.slice(0, 120)}`);
    });
    return out;
  }, [expected, part] as const);
}

/**
 * The panel's sections whose first number (a digit in the formula or the values, a field of the
 * inputs) starts less than {@link HEADROOM_PX} below the section's top: a section peeking in by
 * that much counts as out of sight during a drag (src/shell/panel/on-screen.ts), so none may show a number there.
 */
export function headroomProblems(page: Page): Promise<string[]> {
  return page.evaluate((headroom) => {
    const out: string[] = [];
    for (const s of document.querySelectorAll<HTMLElement>('.vgl-panel > .vgl-section')) {
      if (s.hidden) continue;
      const top = s.getBoundingClientRect().top;
      let first = Infinity;
      const walker = document.createTreeWalker(s, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const box = n.parentElement?.closest('button') ? null : n.parentElement?.getBoundingClientRect();
        if (box && box.height > 0 && /\d/.test((n as Text).data)) first = Math.min(first, box.top);
      }
      for (const f of s.querySelectorAll('input, select, textarea')) {
        const box = f.getBoundingClientRect();
        if (box.height > 0) first = Math.min(first, box.top);
      }
      if (first - top < headroom) out.push(`${s.getAttribute('aria-label')}: a number ${Math.round(first - top)} px below its top`);
    }
    return out;
  }, HEADROOM_PX);
}

export const nextFrames = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

/** Where a drag starts: the demo's first visible handle, or (a demo without one, handedness) its first slider. */
async function dragStart(page: Page): Promise<{ name: string; x: number; y: number } | null> {
  const handle = (await page.evaluate(() => window.vectorLab.handles())).find((h) => h.visible);
  if (handle) return handle;
  const slider = page.locator('.lil-gui [data-input] .lil-slider').first();
  if ((await slider.count()) === 0) return null;
  await slider.scrollIntoViewIfNeeded();
  const box = (await slider.boundingBox())!;
  const name = await slider.evaluate((e) => e.closest<HTMLElement>('[data-input]')!.dataset.input!);
  return { name, x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/**
 * During a real pointer drag of the demo's first visible handle, or of its first slider (a wide
 * arc, so that signs and digit counts change on the way), after each move and one frame, and
 * after the drag: the rows are KaTeX's typeset of the current formula; before it, no section
 * shows a number in its top. The drag moves the input and changes the formula.
 */
export async function formulaDuringDrag(page: Page): Promise<string[]> {
  const handle = await dragStart(page);
  if (!handle) return ['nothing to drag: no visible handle and no slider'];
  const problems: string[] = [];
  const note = (what: string, found: string[]) => problems.push(...found.map((f) => `${what}: ${f}`));
  note('before the drag', await mismatches(page));
  note('no number in the top of a section', await headroomProblems(page));
  const before = JSON.stringify(await page.evaluate(() => window.vectorLab.getState()));
  await page.mouse.move(handle.x, handle.y);
  await page.mouse.down();
  const seen = new Set<string>();
  try {
    for (let i = 1; i <= MOVES; i++) {
      const a = (i / MOVES) * Math.PI * 1.5;
      await page.mouse.move(handle.x + 70 * Math.sin(a), handle.y - 50 * (1 - Math.cos(a)));
      await nextFrames(page);
      seen.add(JSON.stringify(await page.evaluate(() => window.vectorLab.formula())));
      note(`after move ${i}`, await mismatches(page, 'seen'));
    }
  } finally {
    await page.mouse.up();
  }
  await page.evaluate(() => window.vectorLab.idle());
  // The MathML too, now that the drag is over.
  note('after the drag', await mismatches(page));
  if (JSON.stringify(await page.evaluate(() => window.vectorLab.getState())) === before) problems.push(`the drag of ${handle.name} did not move it`);
  if (seen.size <= 1) problems.push(`the formula did not change during the drag of ${handle.name}`);
  return problems;
}
