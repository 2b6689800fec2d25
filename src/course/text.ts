/**
 * A step's text: paragraphs separated by a blank line, plain words with inline TeX between `$`
 * and `$` (`\$` is a dollar sign). Split into segments here, without running or parsing any
 * markup: the player puts plain segments in with textContent and hands TeX segments to KaTeX.
 */

/** A run of plain words, or one inline formula (its TeX source, without the dollars). */
export type TextSegment = { readonly kind: 'text'; readonly text: string } | { readonly kind: 'tex'; readonly tex: string };

/** The outcome of {@link splitText}: the paragraphs, or what is wrong with the text. */
export type SplitText =
  | { readonly kind: 'ok'; readonly paragraphs: readonly (readonly TextSegment[])[] }
  | { readonly kind: 'invalid'; readonly message: string };

/**
 * Splits `text` into paragraphs (at blank lines) of segments. An unclosed `$`, an empty
 * formula, or one longer than `maxTex` characters is refused with a message.
 */
export function splitText(text: string, maxTex: number): SplitText {
  const paragraphs: TextSegment[][] = [];
  for (const block of text.split(/\r?\n[ \t]*\r?\n/)) {
    const segments: TextSegment[] = [];
    let plain = '';
    let i = 0;
    while (i < block.length) {
      const c = block[i];
      if (c === '\\' && block[i + 1] === '$') {
        plain += '$';
        i += 2;
        continue;
      }
      if (c !== '$') {
        plain += c;
        i++;
        continue;
      }
      const end = closingDollar(block, i + 1);
      if (end < 0) return { kind: 'invalid', message: 'a $ opens a formula that is never closed (write \\$ for a dollar sign)' };
      const tex = block.slice(i + 1, end).trim();
      if (!tex) return { kind: 'invalid', message: 'an empty formula ($$): write \\$ for a dollar sign' };
      if (tex.length > maxTex) return { kind: 'invalid', message: `a formula is longer than ${maxTex} characters` };
      const before = collapse(plain, segments.length === 0);
      if (before) segments.push({ kind: 'text', text: before });
      plain = '';
      segments.push({ kind: 'tex', tex });
      i = end + 1;
    }
    if (plain.trim()) segments.push({ kind: 'text', text: collapse(plain, segments.length === 0).trimEnd() });
    if (segments.length) paragraphs.push(segments);
  }
  return { kind: 'ok', paragraphs };
}

/** Runs of white space (line breaks included) as one space; none before a paragraph's first word. */
function collapse(plain: string, first: boolean): string {
  const one = plain.replace(/\s+/g, ' ');
  return first ? one.trimStart() : one;
}

/** The index of the `$` that closes a formula opened before `from` (a `\$` inside is TeX's own dollar), or −1. */
function closingDollar(block: string, from: number): number {
  for (let j = from; j < block.length; j++) {
    if (block[j] === '\\') {
      j++;
      continue;
    }
    if (block[j] === '$') return j;
  }
  return -1;
}

/** Every formula of a text (for checking them all at parse time). */
export function formulas(paragraphs: readonly (readonly TextSegment[])[]): string[] {
  return paragraphs.flatMap((p) => p.flatMap((s) => (s.kind === 'tex' ? [s.tex] : [])));
}
