/**
 * Formula rows that fit their panel. Inline math wraps at its relations, operators and
 * {@link breakableTex}'s list commas; what still cannot wrap (a matrix, a table, one long vector)
 * is typeset smaller, down to {@link MIN_FIT}, rather than hidden past the panel's edge (phones and
 * macOS hide overlay scrollbars, so a row that scrolls sideways just looks cut off). Only a row
 * too wide even at {@link MIN_FIT} scrolls.
 *
 * {@link fitRows} reads layout, so the formula panel calls it only when the numbers have stopped
 * changing, or the panel's width has changed; it writes all the rows, then reads them all, then
 * writes them again: two layouts, whatever the number of rows.
 */

/** The smallest a row is typeset, relative to its normal size. */
export const MIN_FIT = 0.6;

/** The custom property a row's typeset is scaled by (styles.css: `.vgl-formula-tex .katex`). */
const FIT = '--vgl-fit';

/**
 * `tex` with a line-break opportunity after each `,\;` — the separator of the items of a list (a
 * frame's three axes, two roots): KaTeX breaks inline math only after relations and operators.
 */
export function breakableTex(tex: string): string {
  return tex.includes(',\\;') ? tex.replaceAll(',\\;', ',\\allowbreak\\;') : tex;
}

/** The scale that makes a row `natural` px wide fit `available` px (1 when it fits). */
function fitScale(natural: number, available: number): number {
  if (!(natural > available + 1) || !(available > 0)) return 1;
  return Math.max(MIN_FIT, Math.floor((available / natural) * 100) / 100);
}

/**
 * Fits each cell's typeset to its width, and returns the cells that overflow even so (they
 * scroll sideways). Hidden cells (no layout box) are left as they are.
 */
export function fitRows(cells: readonly HTMLElement[]): HTMLElement[] {
  const shown = cells.filter((c) => c.offsetParent !== null || c.getClientRects().length > 0);
  for (const c of shown) c.style.removeProperty(FIT);
  const scales = shown.map((c) => fitScale(c.scrollWidth, c.clientWidth));
  shown.forEach((c, i) => {
    if (scales[i] < 1) c.style.setProperty(FIT, String(scales[i]));
  });
  return shown.filter((c, i) => scales[i] < 1 && c.scrollWidth > c.clientWidth + 1);
}
