/**
 * A step's text in the page: paragraphs of plain words (textContent) and inline formulas,
 * typeset by KaTeX into their own elements with the parser's options (no `\href`, no HTML
 * extensions, bounded sizes). Nothing of the text is ever parsed as HTML.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { splitText } from '../text';
import { COURSE_LIMITS } from '../format';
import { COURSE_KATEX_OPTIONS } from '../tex-check';
import { el } from '../../util/el';

/** `text` as paragraphs, appended to `host` (replacing what it held). */
export function renderRichText(host: HTMLElement, text: string): void {
  host.replaceChildren();
  const split = splitText(text, COURSE_LIMITS.tex);
  if (split.kind === 'invalid') {
    // The parser refuses such a text; shown as plain words if it gets here another way.
    host.append(el('p', { text }));
    return;
  }
  for (const paragraph of split.paragraphs) {
    const p = el('p');
    for (const segment of paragraph) {
      if (segment.kind === 'text') {
        p.append(segment.text);
        continue;
      }
      const span = el('span', { class: 'vgc-tex' });
      try {
        katex.render(segment.tex, span, { ...COURSE_KATEX_OPTIONS, displayMode: false });
      } catch {
        span.textContent = segment.tex;
      }
      p.append(span);
    }
    host.append(p);
  }
}
