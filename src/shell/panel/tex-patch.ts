/**
 * Live numbers in typeset formulas without typesetting again (pure, no DOM: tested in Node).
 *
 * While a handle is dragged the formula panel's substituted and result rows change every frame,
 * but only their numbers do: `\langle 1.25, -2, 3 \rangle` becomes `\langle 1.3, -2, 3 \rangle`.
 * KaTeX's output for such a string depends on its structure, not on which digits a number has
 * (every digit has the same metrics), so the panel typesets a row once and then rewrites the
 * digits in its text nodes — a few `nodeValue`s instead of a KaTeX run, an `innerHTML` parse and
 * a layout of new nodes. A row is typeset in full again when its structure changes (a sign, a
 * parenthesis, a word) and once the edits stop (formula-panel.ts).
 *
 * Where each number went in KaTeX's output (its HTML and MathML, and the TeX annotation) is
 * learnt once per structure from a probe: the same TeX with every number replaced by a distinct
 * five-digit code (`1ddd9`, ddd in base 9), typeset, read back from the probe's text nodes
 * ({@link readProbe}). The probe's map is checked against the real typeset before it is used
 * ({@link bindTemplate}); anything it cannot explain (a digit KaTeX made up, a number split in
 * an unexpected way, a number that shows only as a size) makes the row fall back to typesetting.
 */

/** A TeX string split at its numbers (runs of digits, with a decimal part). */
export interface TexNumbers {
  /** The TeX with each number replaced by `#`: equal skeletons have equal typeset structure. */
  readonly skeleton: string;
  /** The numbers, in the order they appear in the TeX. */
  readonly numbers: readonly string[];
}

/** A piece of one text node of the typeset: literal text, or (part of) number `index`. */
export type Segment =
  | { readonly kind: 'text'; readonly text: string }
  /** `all`: the whole number; a number split by a superscript (`10^{7}` is `1` then `0^{7}`): `head` is all but its last character, `tail` its last character. */
  | { readonly kind: 'number'; readonly index: number; readonly part: 'all' | 'head' | 'tail' };

/** Where the numbers of one skeleton go: the segments of each text node of its typeset, in document order. */
export interface ProbeTemplate {
  readonly nodes: readonly (readonly Segment[])[];
  /** Numbers that appear in no text node (e.g. a size, `\kern 2pt`): they must not change. */
  readonly hidden: readonly number[];
}

/**
 * A number, or digits that are part of the structure: (group 1) the one digit an unbraced
 * script takes (`P_0`, `t^2`: an index; `t^{2}` typesets differently), (group 2) a one-digit
 * group that carries a script (`{2}^{\text{front}}`: KaTeX places the script of a single
 * character otherwise than that of `{3.5}`).
 */
const NUMBER = /([\^_]\s*)\d|(\{)\d(?=\}\s*[\^_])|\d+(?:\.\d+)?/g;
const PROBE = /1[0-8]{3}9/g;
/** Numbers a probe can tell apart: three base-9 digits. */
export const MAX_PROBED = 9 ** 3;

/** `tex` split at its numbers (the digit of an unbraced script stays in the skeleton). */
export function splitNumbers(tex: string): TexNumbers {
  const numbers: string[] = [];
  const skeleton = tex.replace(NUMBER, (m, script: string | undefined, group: string | undefined) => {
    if (script !== undefined || group !== undefined) return m;
    numbers.push(m);
    return '#';
  });
  return { skeleton, numbers };
}

/** How many digits the skeleton keeps as structure (the indices of unbraced scripts). */
export function skeletonDigits(split: TexNumbers): number {
  let n = 0;
  for (let i = 0; i < split.skeleton.length; i++) if (split.skeleton.charCodeAt(i) >= 48 && split.skeleton.charCodeAt(i) <= 57) n++;
  return n;
}

/** The probe code of number `i`: `1ddd9` with ddd = i in base 9 (no digit 9), so no two codes can be confused, even run together. */
export function probeCode(i: number): string {
  const d = i.toString(9).padStart(3, '0');
  return `1${d}9`;
}

/**
 * The TeX of the probe: `split`'s skeleton with number i replaced by {@link probeCode}(i) — in
 * braces right after `^` or `_`, which take one character (`t^2` → `t^{10009}`); null when
 * there are too many numbers.
 */
export function probeTex(split: TexNumbers): string | null {
  if (split.numbers.length > MAX_PROBED) return null;
  let i = 0;
  return split.skeleton.replace(/([\^_]\s*)?#/g, (_m, script: string | undefined) => (script ? `${script}{${probeCode(i++)}}` : probeCode(i++)));
}

/**
 * The template of a probe's typeset, from the texts of its text nodes in document order; null
 * when they hold a digit that is not part of a probe code (but for `literalDigits`, the digits
 * of the skeleton itself, {@link skeletonDigits}), a code for a number that does not
 * exist, or a code split other than by a superscript on its last digit.
 */
export function readProbe(texts: readonly string[], count: number, literalDigits = 0): ProbeTemplate | null {
  const all = texts.join('');
  const starts: number[] = [];
  let at = 0;
  for (const t of texts) {
    starts.push(at);
    at += t.length;
  }
  // Every digit must belong to a code (KaTeX adds no digits of its own to text), but for the
  // skeleton's own (script indices), each shown at most twice (HTML and MathML).
  let digits = 0;
  for (let i = 0; i < all.length; i++) if (all.charCodeAt(i) >= 48 && all.charCodeAt(i) <= 57) digits++;
  const codes = [...all.matchAll(PROBE)];
  const extra = digits - codes.length * 5;
  if (extra < 0 || extra > 2 * literalDigits) return null;
  // Pieces of codes per node: [start in node, end in node, number, part].
  const pieces: [number, number, number, Segment & { kind: 'number' }][][] = texts.map(() => []);
  const seen = new Set<number>();
  let node = 0;
  for (const m of codes) {
    const index = parseInt(m[0].slice(1, 4), 9);
    if (index >= count) return null;
    seen.add(index);
    const s = m.index!;
    const e = s + 5;
    while (node + 1 < texts.length && starts[node + 1] <= s) node++;
    let last = node;
    while (last + 1 < texts.length && starts[last + 1] < e) last++;
    if (last === node) {
      pieces[node].push([s - starts[node], e - starts[node], index, { kind: 'number', index, part: 'all' }]);
    } else if (last === node + 1 && e - starts[last] === 1) {
      pieces[node].push([s - starts[node], texts[node].length, index, { kind: 'number', index, part: 'head' }]);
      pieces[last].push([0, 1, index, { kind: 'number', index, part: 'tail' }]);
    } else return null;
  }
  const nodes = texts.map((t, j) => {
    const out: Segment[] = [];
    let pos = 0;
    for (const [s, e, , seg] of pieces[j]) {
      if (s > pos) out.push({ kind: 'text', text: t.slice(pos, s) });
      out.push(seg);
      pos = e;
    }
    if (pos < t.length) out.push({ kind: 'text', text: t.slice(pos) });
    return out;
  });
  const hidden: number[] = [];
  for (let i = 0; i < count; i++) if (!seen.has(i)) hidden.push(i);
  return { nodes, hidden };
}

/** The text of number `n` that a segment shows, or null when `n` is too short to split. */
function part(n: string, p: 'all' | 'head' | 'tail'): string | null {
  if (p === 'all') return n;
  if (n.length < 2) return null;
  return p === 'head' ? n.slice(0, -1) : n.slice(-1);
}

/** Space and no-break space compare equal (the panel turns KaTeX's no-break spaces in \text into spaces). */
function sameText(a: string, b: string): boolean {
  return a.length === b.length && (a === b || a.replace(/\u00a0/g, ' ') === b.replace(/\u00a0/g, ' '));
}

/**
 * Checks a template against a real typeset of the same skeleton, whose text nodes are `texts`,
 * typeset for `numbers`: true when the template, filled with those numbers, gives those texts
 * (spaces and no-break spaces alike), so it may be used to rewrite them.
 */
export function bindTemplate(template: ProbeTemplate, numbers: readonly string[], texts: readonly string[]): boolean {
  if (template.nodes.length !== texts.length) return false;
  for (let j = 0; j < texts.length; j++) {
    let pos = 0;
    const t = texts[j];
    for (const seg of template.nodes[j]) {
      const s = seg.kind === 'text' ? seg.text : part(numbers[seg.index] ?? '', seg.part);
      if (s === null || !sameText(t.slice(pos, pos + s.length), s)) return false;
      pos += s.length;
    }
    if (pos !== t.length) return false;
  }
  return true;
}

/**
 * The new texts of the nodes when the numbers go from `before` to `after` (same skeleton), the
 * literal text kept as it is in `texts` (the nodes' current texts); null when the template
 * cannot show `after` (a hidden number changed, a split number became one digit). Nodes whose
 * text does not change keep the same string.
 */
export function patchTexts(template: ProbeTemplate, before: readonly string[], after: readonly string[], texts: readonly string[]): string[] | null {
  if (before.length !== after.length) return null;
  for (const i of template.hidden) if (before[i] !== after[i]) return null;
  const out: string[] = [];
  for (let j = 0; j < texts.length; j++) {
    const t = texts[j];
    const segs = template.nodes[j];
    if (segs.length === 1 && segs[0].kind === 'text') {
      out.push(t);
      continue;
    }
    let pos = 0;
    let next = '';
    for (const seg of segs) {
      if (seg.kind === 'text') {
        next += t.slice(pos, pos + seg.text.length);
        pos += seg.text.length;
      } else {
        const old = part(before[seg.index], seg.part);
        const now = part(after[seg.index], seg.part);
        if (old === null || now === null) return null;
        next += now;
        pos += old.length;
      }
    }
    out.push(next === t ? t : next);
  }
  return out;
}

const ENTITIES: Readonly<Record<string, string>> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' };

const decode = (text: string) => text.replace(/&(#x[0-9a-f]+|#\d+|[a-z]+);/gi, (m, e: string) => {
  if (e[0] === '#') return String.fromCodePoint(e[1] === 'x' || e[1] === 'X' ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10));
  return ENTITIES[e.toLowerCase()] ?? m;
});

/** Escapes text for HTML as KaTeX does. */
function escapeHtml(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&#x27;');
}

/** An HTML string cut into tags and texts, with where its texts are (decoded) and where the MathML annotation's text is. */
export interface HtmlPieces {
  readonly pieces: readonly string[];
  /** The decoded texts of the text nodes, in document order, the annotation left out. */
  readonly texts: readonly string[];
  /** The index in `pieces` of each of `texts`. */
  readonly at: readonly number[];
  /** The index in `pieces` of the annotation's text, or -1. */
  readonly annotation: number;
}

/**
 * Cuts KaTeX's output (no comments, scripts or raw-text elements) into tags and texts; the TeX
 * source KaTeX keeps in the MathML's `<annotation>` is set apart (the panel writes the new TeX
 * there as it is).
 */
export function htmlPieces(html: string): HtmlPieces {
  const pieces = html.split(/(<[^>]*>)/);
  const texts: string[] = [];
  const at: number[] = [];
  let annotation = -1;
  let inAnnotation = false;
  pieces.forEach((piece, i) => {
    if (piece === '') return;
    if (piece[0] === '<') {
      if (/^<annotation[\s>]/.test(piece)) inAnnotation = true;
      else if (piece === '</annotation>') inAnnotation = false;
      return;
    }
    if (inAnnotation) annotation = i;
    else {
      texts.push(decode(piece));
      at.push(i);
    }
  });
  return { pieces, texts, at, annotation };
}

/** The texts of the text nodes an HTML string (KaTeX's output) parses into, in document order, but for the MathML annotation's. */
export function htmlTexts(html: string): string[] {
  return [...htmlPieces(html).texts];
}

/**
 * The HTML of a probe's typeset (`probe`, cut by {@link htmlPieces}) with the numbers `numbers`
 * instead of its codes and `tex` in its annotation: what KaTeX gives for `tex`, without running
 * KaTeX (a row whose structure changed during a drag, to one seen before). Null when the
 * template cannot show them (a hidden number, a split number of one digit).
 */
export function fillProbe(probe: HtmlPieces, template: ProbeTemplate, numbers: readonly string[], tex: string): string | null {
  if (template.nodes.length !== probe.texts.length) return null;
  const codes = numbers.map((_, i) => probeCode(i));
  const texts = patchTexts(template, codes, numbers, probe.texts);
  if (!texts) return null;
  const out = [...probe.pieces];
  texts.forEach((t, j) => {
    out[probe.at[j]] = escapeHtml(t);
  });
  if (probe.annotation >= 0) out[probe.annotation] = escapeHtml(tex);
  return out.join('');
}
