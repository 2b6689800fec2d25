/**
 * The formula panel: for each line of demo.formula(), the formula in symbols, with the numbers
 * substituted, and the result, typeset with KaTeX; then the demo's message ('warn' styled).
 *
 * KaTeX (and its CSS + fonts, bundled by vite) is loaded lazily with a dynamic import once the
 * first frame is drawn, so the first page does not wait for it; until it arrives the TeX source
 * is shown. Typesetting is
 * throttled to one pass per animation frame (dragging calls show() far more often), and each
 * distinct TeX string is typeset once and cached.
 *
 * Inline math wraps at its relations and operators, and \text{…} wraps at its spaces (styles.css);
 * what still cannot fit (a wide matrix, a table) scrolls sideways in a region that is then
 * keyboard-focusable and labelled, so it can be scrolled without a mouse.
 */
import type { FormulaView } from '../demos/types';
import { afterNextFrame, el } from './dom';

type Katex = typeof import('katex').default;

const CACHE_LIMIT = 600;

/**
 * Loads KaTeX once per page (shared by every mounted lab; it is a pure typesetter) — only after
 * a frame has been drawn, so a deep link shows its scene before it downloads the typesetter.
 */
let katexPromise: Promise<Katex> | null = null;
function loadKatex(): Promise<Katex> {
  katexPromise ??= new Promise<void>((resolve) => afterNextFrame(resolve))
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(([m]) => m.default);
  return katexPromise;
}

const ROWS = [
  ['symbolic', 'formula'],
  ['substituted', 'numbers'],
  ['result', 'result'],
] as const;

export class FormulaPanel {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly message: HTMLElement;
  private katex: Katex | null = null;
  private pending: FormulaView | null = null;
  private frame = 0;
  private readonly cache = new Map<string, string>();
  private waiters: (() => void)[] = [];
  private readonly resizeObserver: ResizeObserver | null;
  /** Milliseconds of each typesetting pass (the last 200). */
  readonly typesetTimes: number[] = [];

  constructor(host: HTMLElement) {
    this.list = el('ol', { class: 'vgl-formula-lines' });
    this.message = el('p', { class: 'vgl-formula-message', hidden: true, role: 'status' });
    this.element = el('div', { class: 'vgl-formula' }, [this.list, this.message]);
    host.append(this.element);
    this.resizeObserver = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.markScrollable());
    this.resizeObserver?.observe(this.list);
    document.fonts?.ready.then(() => this.markScrollable(), () => undefined);
    loadKatex().then((k) => {
      this.katex = k;
      if (!this.pending && this.list.childElementCount) this.retypeset();
    }, () => {
      /* offline without the chunk: the TeX source stays visible */
    });
  }

  /** Shows a formula view (null: nothing) at the next animation frame. */
  show(view: FormulaView | null): void {
    this.pending = view ?? { lines: [] };
    if (!this.frame) this.frame = requestAnimationFrame(() => this.flush());
  }

  /** Resolves when the panel shows the last view given (typeset when KaTeX is loaded). */
  async idle(): Promise<void> {
    await loadKatex().catch(() => undefined);
    if (!this.frame && this.katex && !this.pending) {
      if (this.list.querySelector('code.vgl-tex-source')) this.retypeset();
      return;
    }
    await new Promise<void>((resolve) => this.waiters.push(resolve));
  }

  dispose(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.resizeObserver?.disconnect();
    this.element.remove();
    for (const w of this.waiters) w();
  }

  private flush(): void {
    this.frame = 0;
    const view = this.pending;
    this.pending = null;
    if (view) {
      const t0 = performance.now();
      this.render(view);
      this.typesetTimes.push(performance.now() - t0);
      if (this.typesetTimes.length > 200) this.typesetTimes.shift();
    }
    if (this.katex) {
      const w = this.waiters;
      this.waiters = [];
      for (const f of w) f();
    }
  }

  private render(view: FormulaView): void {
    const lines = view.lines ?? [];
    while (this.list.childElementCount > lines.length) this.list.lastElementChild!.remove();
    lines.forEach((line, i) => {
      let li = this.list.children[i] as HTMLElement | undefined;
      if (!li) {
        li = el('li', { class: 'vgl-formula-line' });
        for (const [key, caption] of ROWS) {
          li.append(el('div', { class: `vgl-formula-row vgl-${key}`, 'data-row': key, 'data-caption': caption }, [
            el('span', { class: 'vgl-formula-caption', text: caption, 'aria-hidden': 'true' }),
            el('span', { class: 'vgl-formula-tex' }),
          ]));
        }
        this.list.append(li);
      }
      for (const [key] of ROWS) {
        const row = li.querySelector<HTMLElement>(`[data-row="${key}"]`)!;
        const tex = line[key];
        row.hidden = tex === undefined || tex === '';
        if (!row.hidden) this.setTex(row.lastElementChild as HTMLElement, tex!);
      }
    });
    this.markScrollable();
    const text = view.message ?? '';
    this.message.hidden = text === '';
    this.message.textContent = text;
    this.message.classList.toggle('vgl-warn', view.tone === 'warn');
    this.element.classList.toggle('vgl-warn', view.tone === 'warn');
  }

  private setTex(target: HTMLElement, tex: string): void {
    const k = this.katex;
    const key = (k ? 'k:' : 's:') + tex;
    if (target.dataset.key === key) return;
    target.dataset.key = key;
    if (!k) {
      target.replaceChildren(el('code', { class: 'vgl-tex-source', text: tex }));
      return;
    }
    let html = this.cache.get(tex);
    if (html === undefined) {
      // TeX comes from the demo modules (never from the URL); KaTeX escapes text and trust is off.
      html = breakableText(k.renderToString(tex, { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' }));
      if (this.cache.size > CACHE_LIMIT) this.cache.delete(this.cache.keys().next().value as string);
      this.cache.set(tex, html);
    }
    target.innerHTML = html;
  }

  /** Makes each formula row that overflows a focusable, labelled scrolling region (and only those). */
  private markScrollable(): void {
    this.list.querySelectorAll<HTMLElement>('.vgl-formula-line').forEach((li, i) => {
      for (const row of li.querySelectorAll<HTMLElement>('.vgl-formula-row')) {
        const cell = row.lastElementChild as HTMLElement;
        const scrolls = !row.hidden && cell.scrollWidth > cell.clientWidth + 1;
        if (scrolls === (cell.getAttribute('role') === 'region')) continue;
        if (scrolls) {
          cell.tabIndex = 0;
          cell.setAttribute('role', 'region');
          cell.setAttribute('aria-label', `Line ${i + 1}, ${row.dataset.caption ?? 'formula'} (scrolls sideways)`);
        } else {
          cell.removeAttribute('tabindex');
          cell.removeAttribute('role');
          cell.removeAttribute('aria-label');
        }
      }
    });
  }

  private retypeset(): void {
    for (const code of this.list.querySelectorAll<HTMLElement>('code.vgl-tex-source')) {
      const target = code.parentElement as HTMLElement;
      delete target.dataset.key;
      this.setTex(target, code.textContent ?? '');
    }
    this.markScrollable();
    const w = this.waiters;
    this.waiters = [];
    for (const f of w) f();
  }
}

/**
 * KaTeX writes the spaces of \text{…} as no-break spaces, so a long verdict could never wrap:
 * in the visible (HTML) part, outside tables, they become ordinary spaces (the MathML for
 * screen readers is left as it is).
 */
function breakableText(html: string): string {
  if (!html.includes('mord text')) return html;
  const t = document.createElement('template');
  t.innerHTML = html;
  for (const span of t.content.querySelectorAll('.katex-html .mord.text')) {
    if (span.closest('.mtable')) continue;
    const walker = document.createTreeWalker(span, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) n.nodeValue = (n.nodeValue ?? '').replace(/\u00a0/g, ' ');
  }
  return t.innerHTML;
}
