/**
 * The formula panel: for each line of demo.formula(), the formula in symbols, with the numbers
 * substituted, and the result, typeset with KaTeX; then the demo's message ('warn' styled).
 *
 * KaTeX (and its CSS + fonts, bundled by vite) is loaded lazily with a dynamic import once the
 * first frame is drawn, so the first page does not wait for it; until it arrives the TeX source
 * is shown. The panel is updated once per animation frame (dragging calls show() far more
 * often), and each distinct TeX string is typeset once and cached.
 *
 * While the numbers change (a drag, a slider, keys held down) a row whose structure stays the
 * same is not typeset again: its digits are rewritten in place (tex-patch.ts), which gives
 * exactly the HTML KaTeX would. A row whose structure changes (a sign that comes or goes) is
 * filled from the probe of its new structure — a KaTeX run the first time that structure is
 * met, none after — and a row KaTeX has typeset before comes from the cache. Nothing in a
 * frame reads layout: once the changes have stopped for {@link QUIET_MS}, the rows that overflow
 * are marked, and in idle time every row shown that was rewritten in a structure not checked
 * yet is compared with KaTeX's own typeset (and replaced by it, should they differ).
 * {@link FormulaPanel.idle} does all of that at once.
 *
 * Inline math wraps at its relations and operators, and \text{…} wraps at its spaces (styles.css);
 * what still cannot fit (a wide matrix, a table) scrolls sideways in a region that is then
 * keyboard-focusable and labelled, so it can be scrolled without a mouse.
 */
import type { FormulaView } from '../../demos/types';
import { afterNextFrame, el } from '../dom/dom';
import { breakableTex, fitRows } from './formula-fit';
import { cancelIdle, onIdle } from '../dom/idle';
import {
  bindTemplate, fillProbe, htmlPieces, htmlTexts, patchTexts, probeTex, readProbe, skeletonDigits, splitNumbers, type HtmlPieces, type ProbeTemplate, type TexNumbers,
} from './tex-patch';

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
type RowKey = (typeof ROWS)[number][0];

/** Milliseconds without a new view before the overflowing rows are marked and the rewritten rows checked (in idle time). */
export const QUIET_MS = 150;
const TEMPLATE_LIMIT = 400;

const KATEX_OPTIONS = { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' } as const;

/** A typeset row whose digits can be rewritten: its numbers as shown, its text nodes and where the numbers are in them. */
interface LiveRow {
  readonly skeleton: Skeleton;
  numbers: readonly string[];
  readonly nodes: readonly Text[];
  /** The nodes' texts as last written (reading Text.data back from the DOM costs more than keeping them). */
  texts: string[];
  /** The MathML annotation's text (the TeX source), or null. */
  readonly annotation: Text | null;
}

/** What is known of one structure (a skeleton, tex-patch.ts): its probe's template and typeset. */
interface Skeleton {
  /** Null: its numbers cannot be rewritten (rows of this structure are typeset). */
  readonly template: ProbeTemplate | null;
  readonly probe: HtmlPieces | null;
  /** A row of this structure, rewritten or filled, was compared with KaTeX's own typeset and was the same. */
  verified: boolean;
}

/** One row (symbolic, substituted or result) of one formula line. */
interface Row {
  readonly key: RowKey;
  readonly element: HTMLElement;
  /** Where the formula goes. */
  readonly cell: HTMLElement;
  /** The TeX shown ('' when hidden). */
  tex: string;
  /** What the cell holds: nothing, the TeX source (KaTeX not loaded), or KaTeX's output. */
  kind: 'none' | 'source' | 'katex';
  /** The cell is KaTeX's typeset of `tex`, or numbers rewritten in a structure already checked against it; false: to check (when idle). */
  clean: boolean;
  /** Undefined: not looked at yet; null: its digits cannot be rewritten (they are typeset). */
  live: LiveRow | null | undefined;
  /**
   * A symbolic row's earlier typesets (KaTeX's own), by TeX, most recent last: a case that comes
   * and goes during a drag (a hit, then skew lines, then a hit) puts its nodes back instead of
   * parsing KaTeX's HTML again.
   */
  readonly kept: Map<string, DocumentFragment>;
  /**
   * A live row's earlier structures (a sign that came and went), by skeleton, with their bound
   * text nodes: put back and their digits rewritten, instead of filling a probe's HTML again.
   */
  readonly keptLive: Map<Skeleton, { readonly frag: DocumentFragment; readonly live: LiveRow; readonly clean: boolean }>;
}

/** Earlier typesets a symbolic row keeps. */
const KEPT_PER_ROW = 3;

export class FormulaPanel {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly message: HTMLElement;
  private katex: Katex | null = null;
  private pending: FormulaView | null = null;
  private frame = 0;
  /** The pass after the changes stopped (a timer id), 0 when none is due. */
  private quiet = 0;
  /** When the last view was shown (performance.now()), for the quiet pass. */
  private lastShown = 0;
  private readonly whenQuiet = (): void => {
    const rest = this.lastShown + QUIET_MS - performance.now();
    if (rest > 1) this.quiet = window.setTimeout(this.whenQuiet, rest);
    else this.settle(false);
  };
  /** The idle callback that checks rewritten rows and readies rows for rewriting, 0 when none is due. */
  private idleWork = 0;
  /** The rows of every formula line made so far; the first {@link shownLines} are in the list, the others kept for when a line comes back. */
  private readonly lines: Row[][] = [];
  private readonly lineElements: HTMLElement[] = [];
  private shownLines = 0;
  private messageText = '';
  private readonly cache = new Map<string, string>();
  private readonly skeletons = new Map<string, Skeleton>();
  private waiters: (() => void)[] = [];
  private readonly resizeObserver: ResizeObserver | null;
  private disposed = false;
  /** KaTeX could not be loaded (offline without the chunk): the TeX source stays. */
  private katexFailed = false;
  /** Milliseconds of each pass of an animation frame (typesetting or rewriting digits), the last 200. */
  readonly typesetTimes: number[] = [];
  /** When each of those passes started (performance.now()), in step with typesetTimes: the bench assigns them to drag frames. */
  readonly typesetStarts: number[] = [];

  constructor(host: HTMLElement) {
    this.list = el('ol', { class: 'vgl-formula-lines' });
    this.message = el('p', { class: 'vgl-formula-message', hidden: true, role: 'status' });
    this.element = el('div', { class: 'vgl-formula' }, [this.list, this.message]);
    host.append(this.element);
    // Observers run after layout: reading the rows' widths there costs no extra layout.
    this.resizeObserver = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.markScrollable());
    this.resizeObserver?.observe(this.list);
    document.fonts?.ready.then(() => this.markScrollable(), () => undefined);
    loadKatex().then((k) => {
      this.katex = k;
      if (!this.pending && this.lines.length) this.typesetSources();
    }, () => {
      this.katexFailed = true;
      this.release();
    });
  }

  /** Shows a formula view (null: nothing) at the next animation frame. */
  show(view: FormulaView | null): void {
    this.pending = view ?? { lines: [] };
    if (!this.frame) this.frame = requestAnimationFrame(() => this.flush());
  }

  /**
   * Resolves when the panel shows the last view given, typeset (when KaTeX is loaded), its
   * rewritten rows checked against KaTeX and the overflowing rows marked.
   */
  async idle(): Promise<void> {
    await loadKatex().catch(() => undefined);
    if (this.frame || this.pending) await new Promise<void>((resolve) => this.waiters.push(resolve));
    if (this.disposed) return;
    if (this.quiet) {
      window.clearTimeout(this.quiet);
      this.settle(true);
    } else this.check(Infinity);
  }

  dispose(): void {
    this.disposed = true;
    if (this.frame) cancelAnimationFrame(this.frame);
    window.clearTimeout(this.quiet);
    if (this.idleWork) cancelIdle(this.idleWork);
    this.resizeObserver?.disconnect();
    this.element.remove();
    for (const w of this.waiters) w();
    this.waiters = [];
  }

  /** Resolves the idle() waiters once the frame's pass is done. */
  private release(): void {
    if (this.frame || this.pending || (!this.katex && !this.katexFailed)) return;
    const w = this.waiters;
    this.waiters = [];
    for (const f of w) f();
  }

  /** The frame's pass: the pending view, digits rewritten where the structure allows. Reads no layout. */
  private flush(): void {
    this.frame = 0;
    const view = this.pending;
    this.pending = null;
    if (view) {
      const t0 = performance.now();
      this.render(view);
      this.typesetTimes.push(performance.now() - t0);
      this.typesetStarts.push(t0);
      if (this.typesetTimes.length > 200) {
        this.typesetTimes.shift();
        this.typesetStarts.shift();
      }
    }
    // The quiet pass once the changes stop: every new view pushes it back — by the time it was
    // shown, not by a new timer per frame (one timer waits, and waits again for the rest).
    this.lastShown = performance.now();
    if (!this.quiet) this.quiet = window.setTimeout(this.whenQuiet, QUIET_MS);
    this.release();
  }

  /**
   * After the changes stopped: the overflowing rows marked (the layout is clean by now), then,
   * in idle time (`now`: at once), the rewritten rows checked against KaTeX's own typeset.
   */
  private settle(now: boolean): void {
    this.quiet = 0;
    if (this.disposed) return;
    this.markScrollable();
    if (now) this.check(Infinity);
    else this.scheduleIdle();
  }

  private scheduleIdle(): void {
    if (!this.idleWork) {
      this.idleWork = onIdle((deadline) => {
        this.idleWork = 0;
        if (this.disposed || this.frame || this.quiet) return;
        if (!this.check(deadline) || !this.prepareRows(deadline)) this.scheduleIdle();
      });
    }
  }

  /**
   * Compares each row not yet known to be right with KaTeX's typeset of its TeX, and puts
   * KaTeX's there when they differ (its structure is then never rewritten again). Stops when
   * the idle period runs out; returns whether every row was checked.
   */
  private check(deadline: IdleDeadline | number): boolean {
    if (!this.katex) return true;
    let fixed = false;
    for (let i = 0; i < this.shownLines; i++) {
      for (const row of this.lines[i]) {
        if (row.kind !== 'katex' || row.clean || row.element.hidden) continue;
        if (typeof deadline !== 'number' && deadline.timeRemaining() < 4) return false;
        const html = this.katexHtml(row.tex);
        const live = row.live;
        if (serialized(html) !== row.cell.innerHTML) {
          if (import.meta.env?.DEV) console.warn('formula panel: a rewritten row differs from KaTeX\'s typeset', row.tex);
          const split = splitNumbers(row.tex);
          this.skeletons.set(split.skeleton, { template: null, probe: null, verified: false });
          row.cell.innerHTML = html;
          row.live = undefined;
          fixed = true;
        } else if (live) live.skeleton.verified = true;
        else this.skeletonOf(splitNumbers(row.tex)).verified = true;
        row.clean = true;
      }
    }
    if (fixed) this.markScrollable();
    return true;
  }

  private render(view: FormulaView): void {
    const lines = view.lines ?? [];
    // Lines that go (a case with fewer steps) are taken out of the list but kept, with their
    // typeset rows, for when they come back (the case changes back and forth during a drag).
    while (this.shownLines > lines.length) this.lineElements[--this.shownLines].remove();
    lines.forEach((line, i) => {
      if (i >= this.shownLines) {
        if (i < this.lines.length) this.list.append(this.lineElements[i]);
        else this.addLine();
        this.shownLines = i + 1;
      }
      for (const row of this.lines[i]) this.showRow(row, line[row.key] ?? '');
    });
    const text = view.message ?? '';
    if (text !== this.messageText) {
      this.messageText = text;
      this.message.hidden = text === '';
      this.message.textContent = text;
    }
    const warn = view.tone === 'warn';
    if (this.message.classList.contains('vgl-warn') !== warn) {
      this.message.classList.toggle('vgl-warn', warn);
      this.element.classList.toggle('vgl-warn', warn);
    }
  }

  private addLine(): Row[] {
    const li = el('li', { class: 'vgl-formula-line' });
    const rows = ROWS.map(([key, caption]) => {
      const cell = el('span', { class: 'vgl-formula-tex' });
      const element = el('div', { class: `vgl-formula-row vgl-${key}`, 'data-row': key, 'data-caption': caption, hidden: true }, [
        el('span', { class: 'vgl-formula-caption', text: caption, 'aria-hidden': 'true' }),
        cell,
      ]);
      li.append(element);
      return { key, element, cell, tex: '', kind: 'none', clean: true, live: undefined, kept: new Map(), keptLive: new Map() } satisfies Row;
    });
    this.list.append(li);
    this.lines.push(rows);
    this.lineElements.push(li);
    return rows;
  }

  /** Shows `tex` in `row`: its digits rewritten when the structure allows, else typeset. */
  private showRow(row: Row, texIn: string): void {
    const tex = breakableTex(texIn);
    if (tex === row.tex && (row.kind === 'katex' || !this.katex)) {
      if (tex !== '' && row.element.hidden) row.element.hidden = false;
      return;
    }
    if (tex === '') {
      row.tex = '';
      row.element.hidden = true;
      return;
    }
    if (row.element.hidden) row.element.hidden = false;
    if (!this.katex) {
      row.tex = tex;
      row.kind = 'source';
      row.live = undefined;
      row.cell.replaceChildren(el('code', { class: 'vgl-tex-source', text: tex }));
      return;
    }
    // The symbolic row changes with the case shown (a miss, a degenerate input), not with the numbers.
    if (row.kind === 'katex' && row.key !== 'symbolic' && this.rewrite(row, tex)) return;
    this.typeset(row, tex);
  }

  /** Rewrites the digits of `row` to show `tex`; false when its structure differs (or cannot be rewritten). */
  private rewrite(row: Row, tex: string): boolean {
    if (row.live === undefined) row.live = this.bind(row);
    const live = row.live;
    if (!live || !live.skeleton.template) return false;
    const next = splitNumbers(tex);
    if (this.skeletons.get(next.skeleton) !== live.skeleton) return false;
    const texts = patchTexts(live.skeleton.template, live.numbers, next.numbers, live.texts);
    if (!texts) return false;
    for (let j = 0; j < texts.length; j++) if (texts[j] !== live.texts[j]) live.nodes[j].data = texts[j];
    live.texts = texts;
    if (live.annotation) live.annotation.data = tex;
    live.numbers = next.numbers;
    row.tex = tex;
    row.clean &&= live.skeleton.verified;
    return true;
  }

  /**
   * Puts `tex` into `row`: KaTeX's typeset (cached per TeX string), or — for the rows with live
   * numbers, when KaTeX's typeset is not cached — the probe of its structure filled with its
   * numbers, so a structure met again during a drag (a sign that comes and goes) costs no KaTeX run.
   */
  private typeset(row: Row, tex: string): void {
    if (row.key === 'symbolic') {
      this.keep(row);
      const kept = row.kept.get(tex);
      if (kept) {
        row.kept.delete(tex);
        row.tex = tex;
        row.kind = 'katex';
        row.live = undefined;
        row.cell.replaceChildren(kept);
        row.clean = true;
        return;
      }
    } else if (this.restoreLive(row, tex)) return;
    row.tex = tex;
    row.kind = 'katex';
    row.live = undefined;
    const cached = this.cache.get(tex);
    if (cached === undefined && row.key !== 'symbolic') {
      const split = splitNumbers(tex);
      const skeleton = split.numbers.length ? this.skeletonOf(split) : null;
      const html = skeleton?.template && skeleton.probe ? fillProbe(skeleton.probe, skeleton.template, split.numbers, tex) : null;
      if (html !== null) {
        row.cell.innerHTML = html;
        row.clean = skeleton!.verified;
        row.live = this.bind(row);
        return;
      }
    }
    row.cell.innerHTML = cached ?? this.katexHtml(tex);
    row.clean = true;
  }

  /** Keeps a symbolic row's typeset (KaTeX's own, clean) before it is replaced; the oldest kept goes beyond {@link KEPT_PER_ROW}. */
  private keep(row: Row): void {
    if (row.kind !== 'katex' || !row.clean || row.tex === '' || !row.cell.firstChild) return;
    const frag = document.createDocumentFragment();
    while (row.cell.firstChild) frag.appendChild(row.cell.firstChild);
    row.kept.delete(row.tex);
    row.kept.set(row.tex, frag);
    if (row.kept.size > KEPT_PER_ROW) row.kept.delete(row.kept.keys().next().value as string);
  }

  /**
   * Keeps a live row's nodes (its structure is about to change) and puts back those of `tex`'s
   * structure when the row had it before, its digits rewritten to `tex`'s; false when it had not.
   */
  private restoreLive(row: Row, tex: string): boolean {
    const live = row.live;
    if (row.kind === 'katex' && live && live.skeleton.template && row.cell.firstChild) {
      const frag = document.createDocumentFragment();
      while (row.cell.firstChild) frag.appendChild(row.cell.firstChild);
      row.keptLive.delete(live.skeleton);
      row.keptLive.set(live.skeleton, { frag, live, clean: row.clean });
      if (row.keptLive.size > KEPT_PER_ROW) row.keptLive.delete(row.keptLive.keys().next().value as Skeleton);
      row.live = undefined;
    }
    const skeleton = this.skeletons.get(splitNumbers(tex).skeleton);
    const kept = skeleton && row.keptLive.get(skeleton);
    if (!kept) return false;
    row.keptLive.delete(skeleton);
    row.cell.replaceChildren(kept.frag);
    row.kind = 'katex';
    row.live = kept.live;
    row.clean = kept.clean;
    if (this.rewrite(row, tex)) return true;
    row.live = undefined;
    return false;
  }

  /** KaTeX's typeset of `tex`, cached. */
  private katexHtml(tex: string): string {
    let html = this.cache.get(tex);
    if (html === undefined) {
      // TeX comes from the demo modules (never from the URL); KaTeX escapes text and trust is off.
      html = breakableText(this.katex!.renderToString(tex, KATEX_OPTIONS));
      if (this.cache.size > CACHE_LIMIT) this.cache.delete(this.cache.keys().next().value as string);
      this.cache.set(tex, html);
    }
    return html;
  }

  /** The structure of `split`: its probe typeset and read once. */
  private skeletonOf(split: TexNumbers): Skeleton {
    let skeleton = this.skeletons.get(split.skeleton);
    if (skeleton === undefined) {
      const probe = probeTex(split);
      const html = probe === null ? null : this.katex!.renderToString(probe, KATEX_OPTIONS);
      const template = html === null ? null : readProbe(htmlTexts(html), split.numbers.length, skeletonDigits(split));
      skeleton = { template, probe: template && html !== null ? htmlPieces(breakableText(html)) : null, verified: false };
      if (this.skeletons.size > TEMPLATE_LIMIT) this.skeletons.delete(this.skeletons.keys().next().value as string);
      this.skeletons.set(split.skeleton, skeleton);
    }
    return skeleton;
  }

  /** Where the numbers of `row`'s typeset are (its skeleton's probe, checked against its text nodes), or null. */
  private bind(row: Row): LiveRow | null {
    const split = splitNumbers(row.tex);
    if (split.numbers.length === 0) return null;
    const skeleton = this.skeletonOf(split);
    if (!skeleton.template) return null;
    const nodes: Text[] = [];
    let annotation: Text | null = null;
    const walker = document.createTreeWalker(row.cell, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode() as Text | null; n; n = walker.nextNode() as Text | null) {
      if (n.parentElement?.localName === 'annotation') annotation = n;
      else nodes.push(n);
    }
    const texts = nodes.map((n) => n.data);
    if (!bindTemplate(skeleton.template, split.numbers, texts)) return null;
    return { skeleton, numbers: split.numbers, nodes, texts, annotation };
  }

  /** In idle time: the probes of the rows shown, so that the first frame of a drag only rewrites digits. False when the idle period ran out first. */
  private prepareRows(deadline: IdleDeadline): boolean {
    if (!this.katex) return true;
    for (let i = 0; i < this.shownLines; i++) {
      for (const row of this.lines[i]) {
        if (row.kind !== 'katex' || row.key === 'symbolic' || row.live !== undefined || row.element.hidden) continue;
        if (deadline.timeRemaining() < 4) return false;
        row.live = this.bind(row);
      }
    }
    return true;
  }

  /** Makes each formula row that overflows a focusable, labelled scrolling region (and only those). */
  private markScrollable(): void {
    const cells: HTMLElement[] = [];
    const where = new Map<HTMLElement, string>();
    this.lines.forEach((line, i) => {
      if (i >= this.shownLines) return;
      for (const row of line) {
        if (row.element.hidden) continue;
        cells.push(row.cell);
        where.set(row.cell, `Line ${i + 1}, ${row.element.dataset.caption ?? 'formula'} (scrolls sideways)`);
      }
    });
    const scrolling = new Set(fitRows(cells));
    for (const line of this.lines) {
      for (const { cell } of line) {
        const scrolls = scrolling.has(cell);
        if (scrolls === (cell.getAttribute('role') === 'region')) continue;
        if (scrolls) {
          cell.tabIndex = 0;
          cell.setAttribute('role', 'region');
          cell.setAttribute('aria-label', where.get(cell)!);
        } else {
          cell.removeAttribute('tabindex');
          cell.removeAttribute('role');
          cell.removeAttribute('aria-label');
        }
      }
    }
  }

  /** KaTeX arrived: the rows that show TeX source are typeset. */
  private typesetSources(): void {
    for (const line of this.lines) for (const row of line) if (row.kind === 'source') this.typeset(row, row.tex);
    this.markScrollable();
    this.release();
  }
}

/** `html` as the DOM serializes it (to compare it with a cell's innerHTML). */
function serialized(html: string): string {
  const t = document.createElement('template');
  t.innerHTML = html;
  return t.innerHTML;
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
