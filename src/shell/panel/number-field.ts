/** Strict parsing of a number field's text (lil-gui's own parseFloat accepts "1abc" as 1). */

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** The number in `text`, or why it is not a finite number. A typographic minus (−) is accepted. */
export function parseNumberField(text: string): { ok: true; value: number } | { ok: false; reason: string } {
  const t = text.trim().replace(/\u2212/g, '-');
  const shown = text.trim().slice(0, 24);
  if (t === '') return { ok: false, reason: 'the field is empty' };
  if (!NUMBER.test(t)) return { ok: false, reason: `“${shown}” is not a number` };
  const v = Number(t);
  if (!Number.isFinite(v)) return { ok: false, reason: `“${shown}” is too large` };
  return { ok: true, value: v };
}
