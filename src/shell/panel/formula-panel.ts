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
 * exactly the HTML KaTeX would (what is seen at once, the MathML for assistive technology once
 * the changes stop: as many nodes again, with a layout of their own). A row whose structure
 * changes (a sign that comes or goes) is filled from the probe of its new structure — a KaTeX run the first time that structure is
 * met, none after — and a row KaTeX has typeset before comes from the cache. Nothing in a
 * frame reads layout: once the changes have stopped for {@link QUIET_MS}, the rows that overflow
 * are marked, and in idle time every row shown that was rewritten in a structure not checked
 * yet is compared with KaTeX's own typeset (and replaced by it, should they differ).
 * {@link FormulaPanel.idle} does all of that at once.
 *
 * How each row is typeset (the cache, the live digits, the probes) is formula-rows.ts. Inline
 * math wraps at its relations and operators, and \text{…} wraps at its spaces (styles.css); what
 * still cannot fit (a wide matrix, a table) is typeset smaller (formula-fit.ts), and only what is
 * too wide even then scrolls sideways, in a region that is then keyboard-focusable and labelled.
 */
import type { FormulaView } from '../../demos/types';
import { afterNextFrame, el } from '../dom/dom';
import { cancelIdle, onIdle } from '../dom/idle';
import { fitRows } from './formula-fit';
import { ROWS, RowTypesetter, type Katex, type Row } from './formula-rows';
import { lazyModule } from '../lab/module-source';

/**
 * KaTeX, loaded once per page (shared by every mounted lab; it is a pure typesetter) — only after
 * a frame has been drawn, so a deep link shows its scene before it downloads the typesetter; a
 * failed load is tried again by the next panel.
 */
const KATEX = lazyModule<Katex>(() => new Promise<void>((resolve) => afterNextFrame(resolve))
  .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
  .then(([m]) => m.default));

/** Milliseconds without a new view before the overflowing rows are marked and the rewritten rows checked (in idle time). */
export const QUIET_MS = 150;

export class FormulaPanel {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly message: HTMLElement;
  /** The rows' typesetting (KaTeX, its caches, the live digits). */
  private readonly rows = new RowTypesetter();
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
    KATEX.load().then((k) => {
      if (this.disposed) return;
      this.rows.katex = k;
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
    await KATEX.load().catch(() => undefined);
    if (this.frame || this.pending) await new Promise<void>((resolve) => this.waiters.push(resolve));
    if (this.disposed) return;
    if (this.quiet) {
      window.clearTimeout(this.quiet);
      this.settle(true);
    } else {
      this.flushHidden();
      this.check(Infinity);
    }
  }

  /** Brings the MathML of every row shown up to date (rewrites leave it for when the changes stop). */
  private flushHidden(): void {
    for (let i = 0; i < this.shownLines; i++) for (const row of this.lines[i]) this.rows.flushHidden(row);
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
    if (this.frame || this.pending || (!this.rows.katex && !this.katexFailed)) return;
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
    this.flushHidden();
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
    if (!this.rows.katex) return true;
    let fixed = false;
    for (let i = 0; i < this.shownLines; i++) {
      for (const row of this.lines[i]) {
        if (row.kind !== 'katex' || row.clean || row.element.hidden) continue;
        if (typeof deadline !== 'number' && deadline.timeRemaining() < 4) return false;
        fixed = this.rows.check(row) || fixed;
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
      for (const row of this.lines[i]) this.rows.show(row, line[row.key] ?? '');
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
    const rows = ROWS.map(([key, caption]) => this.rows.makeRow(li, key, caption));
    this.list.append(li);
    this.lines.push(rows);
    this.lineElements.push(li);
    return rows;
  }

  /** In idle time: the probes of the rows shown, so that the first frame of a drag only rewrites digits. False when the idle period ran out first. */
  private prepareRows(deadline: IdleDeadline): boolean {
    if (!this.rows.katex) return true;
    for (let i = 0; i < this.shownLines; i++) {
      for (const row of this.lines[i]) {
        if (row.kind !== 'katex' || row.key === 'symbolic' || row.live !== undefined || row.element.hidden) continue;
        if (deadline.timeRemaining() < 4) return false;
        this.rows.prepare(row);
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
    for (const line of this.lines) for (const row of line) this.rows.typesetSource(row);
    this.markScrollable();
    this.release();
  }
}

