/**
 * Whether KaTeX reads a formula of a course text, with the options the player renders it with
 * (so that a formula the parser accepts is one the page can show). No DOM: renderToString.
 */
import katex from 'katex';

/** KaTeX's options for course text: no `\href` or `\htmlClass` (`trust` off), bounded sizes and macro expansion. */
export const COURSE_KATEX_OPTIONS = { throwOnError: true, trust: false, strict: 'ignore', maxSize: 20, maxExpand: 200, output: 'htmlAndMathml' } as const;

/** Null when KaTeX typesets `tex`; else its message (without KaTeX's own prefix). */
export function checkTex(tex: string): string | null {
  try {
    katex.renderToString(tex, { ...COURSE_KATEX_OPTIONS, displayMode: false });
    return null;
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    return message.replace(/^KaTeX parse error: /, '').slice(0, 200);
  }
}
