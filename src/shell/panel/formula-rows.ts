/**
 * The formula panel's rows and how each is typeset. A row shows one TeX string; KaTeX's output
 * for it comes from the cache (one KaTeX run per distinct string), or — for the rows with live
 * numbers, while a structure stays the same — its digits are rewritten in place (tex-patch.ts,
 * exactly the HTML KaTeX would give), or it is filled from its structure's probe, and a row put
 * back from the few earlier typesets it keeps (a case or sign that comes and goes during a drag).
 * The caches are bounded (LruMap). {@link RowTypesetter.check} compares a rewritten row with
 * KaTeX's own typeset, in idle time.
 */
import type { FormulaView } from '../../demos/types';
import { LruMap } from '../../util/lru-map';
import { el } from '../dom/dom';
import { breakableTex } from './formula-fit';
import {
  bindTemplate, fillProbe, htmlPieces, htmlTexts, patchTexts, probeTex, readProbe, skeletonDigits, splitNumbers, type HtmlPieces, type ProbeTemplate, type TexNumbers,
} from './tex-patch';

export type Katex = typeof import('katex').default;

/** Distinct TeX strings whose typeset is kept. */
const CACHE_LIMIT = 600;
/** Distinct structures whose probe is kept. */
const TEMPLATE_LIMIT = 400;

const KATEX_OPTIONS = { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' } as const;

/** The rows of a formula line: the formula in symbols, with the numbers, and the result. */
export const ROWS = [
  ['symbolic', 'formula'],
  ['substituted', 'numbers'],
  ['result', 'result'],
] as const;
export type RowKey = (typeof ROWS)[number][0];

/** A typeset row whose digits can be rewritten: its numbers as shown, its text nodes and where the numbers are in them. */
interface LiveRow {
  readonly skeleton: Skeleton;
  numbers: readonly string[];
  readonly nodes: readonly Text[];
  /** The nodes' texts as last written (reading Text.data back from the DOM costs more than keeping them). */
  texts: string[];
  /** The MathML annotation's text (the TeX source), or null. */
  readonly annotation: Text | null;
  /** Which nodes are in KaTeX's MathML (read by assistive technology, never seen). */
  readonly hidden: readonly boolean[];
  /** The TeX `texts` show (the annotation's text once the MathML catches up). */
  tex: string;
  /** The MathML's numbers (and the annotation) are behind `texts`: see {@link RowTypesetter.flushHidden}. */
  stale: boolean;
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
export interface Row {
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
  readonly kept: LruMap<string, DocumentFragment>;
  /**
   * A live row's earlier structures (a sign that came and went), by skeleton, with their bound
   * text nodes: put back and their digits rewritten, instead of filling a probe's HTML again.
   */
  readonly keptLive: LruMap<Skeleton, { readonly frag: DocumentFragment; readonly live: LiveRow; readonly clean: boolean }>;
}

/** Earlier typesets a symbolic row keeps. */
const KEPT_PER_ROW = 3;


/** The typesetting of one formula panel's rows: KaTeX (once it is in), the caches, the live digits. */
export class RowTypesetter {
  /** KaTeX once it has loaded (null: the rows show their TeX source). */
  katex: Katex | null = null;
  private readonly cache = new LruMap<string, string>(CACHE_LIMIT);
  private readonly skeletons = new LruMap<string, Skeleton>(TEMPLATE_LIMIT);

  /** A new row of `key`, its element in `line`. */
  makeRow(line: HTMLElement, key: RowKey, caption: string): Row {
    const cell = el('span', { class: 'vgl-formula-tex' });
    const element = el('div', { class: `vgl-formula-row vgl-${key}`, 'data-row': key, 'data-caption': caption, hidden: true }, [
      el('span', { class: 'vgl-formula-caption', text: caption, 'aria-hidden': 'true' }),
      cell,
    ]);
    line.append(element);
    return { key, element, cell, tex: '', kind: 'none', clean: true, live: undefined, kept: new LruMap(KEPT_PER_ROW), keptLive: new LruMap(KEPT_PER_ROW) };
  }

  /**
   * Compares `row` (rewritten, not yet known to be right) with KaTeX's typeset of its TeX, and
   * puts KaTeX's there when they differ (its structure is then never rewritten again). True when
   * it had to be replaced.
   */
  check(row: Row): boolean {
    this.flushHidden(row);
    const html = this.katexHtml(row.tex);
    const live = row.live;
    let fixed = false;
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
    return fixed;
  }

  /**
   * Writes the numbers of `row`'s MathML, which a rewrite leaves behind: while the numbers change
   * every frame, only what is seen is rewritten (the MathML is as many nodes again, and a layout
   * of its own), and the panel brings the MathML up to date once the changes stop.
   */
  flushHidden(row: Row): void {
    const live = row.live;
    if (!live?.stale) return;
    for (let j = 0; j < live.nodes.length; j++) if (live.hidden[j] && live.nodes[j].data !== live.texts[j]) live.nodes[j].data = live.texts[j];
    if (live.annotation) live.annotation.data = live.tex;
    live.stale = false;
  }

  /** Readies `row` for rewriting (its probe bound), so that the first frame of a drag only rewrites digits. */
  prepare(row: Row): void {
    row.live = this.bind(row);
  }

  /** KaTeX arrived: a row that shows its TeX source is typeset. */
  typesetSource(row: Row): void {
    if (row.kind === 'source') this.typeset(row, row.tex);
  }

  /** Shows `tex` in `row`: its digits rewritten when the structure allows, else typeset. */
  show(row: Row, texIn: string): void {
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
    if (this.skeletons.peek(next.skeleton) !== live.skeleton) return false;
    const texts = patchTexts(live.skeleton.template, live.numbers, next.numbers, live.texts);
    if (!texts) return false;
    for (let j = 0; j < texts.length; j++) {
      if (texts[j] === live.texts[j]) continue;
      if (live.hidden[j]) live.stale = true;
      else live.nodes[j].data = texts[j];
    }
    live.texts = texts;
    if (live.annotation && tex !== live.tex) live.stale = true;
    live.tex = tex;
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
    row.kept.set(row.tex, frag);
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
      row.keptLive.set(live.skeleton, { frag, live, clean: row.clean });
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
      // TeX comes from the demo modules and from Construct mode, whose object names are short plain
      // ids (parseConstruction's ID_PATTERN) set in TeX by texName; KaTeX escapes text, trust is off.
      html = breakableText(this.katex!.renderToString(tex, KATEX_OPTIONS));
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
      this.skeletons.set(split.skeleton, skeleton);
    }
    return skeleton;
  }

  /** Where the numbers of `row`'s typeset are (its skeleton's probe, checked against its text nodes), or null. */
  bind(row: Row): LiveRow | null {
    const split = splitNumbers(row.tex);
    if (split.numbers.length === 0) return null;
    const skeleton = this.skeletonOf(split);
    if (!skeleton.template) return null;
    const nodes: Text[] = [];
    const hidden: boolean[] = [];
    let annotation: Text | null = null;
    const walker = document.createTreeWalker(row.cell, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode() as Text | null; n; n = walker.nextNode() as Text | null) {
      if (n.parentElement?.localName === 'annotation') annotation = n;
      else {
        nodes.push(n);
        hidden.push(n.parentElement?.closest('.katex-mathml') != null);
      }
    }
    const texts = nodes.map((n) => n.data);
    if (!bindTemplate(skeleton.template, split.numbers, texts)) return null;
    return { skeleton, numbers: split.numbers, nodes, texts, annotation, hidden, tex: row.tex, stale: false };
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
