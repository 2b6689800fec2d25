/**
 * The readouts table: demo.readouts() as name → value rows (rows are reused between updates).
 * Numbers are cleaned relative to the state's magnitude, tuples relative to their own
 * (format.ts); readouts the demo declares as matrices (`matrixReadouts`) are shown as rows.
 */
import type { Readout } from '../../demos/types';
import { el } from '../dom/dom';
import { formatReadout, matrixRows } from './format';

export interface ReadoutsView {
  readonly readouts: Readonly<Record<string, Readout>>;
  /** The magnitude of the state the readouts came from (see format.ts's stateScale). */
  readonly scale?: number;
  /** Names of readouts that are square matrices given flat, row by row. */
  readonly matrices?: readonly string[];
}

/** One row of the table and what it shows. */
interface ReadoutRow {
  readonly row: HTMLTableRowElement;
  readonly value: HTMLElement;
  /** The value's text node (a plain readout), or null. */
  node: Text | null;
  /** A matrix readout's entries, row by row, as their text nodes (null: not a matrix). */
  cells: Text[][] | null;
  text: string;
  undefined: boolean;
}

export class ReadoutsPanel {
  readonly element: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly rows = new Map<string, ReadoutRow>();
  /** The names shown, in order. */
  private order: readonly string[] = [];

  constructor(host: HTMLElement) {
    this.body = el('tbody');
    this.element = el('table', { class: 'vgl-readouts' }, [
      el('caption', { class: 'vgl-visually-hidden', text: 'Values' }),
      el('thead', { class: 'vgl-visually-hidden' }, [el('tr', {}, [el('th', { scope: 'col', text: 'quantity' }), el('th', { scope: 'col', text: 'value' })])]),
      this.body,
    ]);
    host.append(this.element);
  }

  show(view: ReadoutsView): void {
    const { readouts, scale = 1, matrices = [] } = view;
    const names = Object.keys(readouts);
    for (const [name, r] of this.rows) {
      if (!(name in readouts)) {
        r.row.remove();
        this.rows.delete(name);
      }
    }
    // The rows are put in order only when the names changed (a drag keeps them): reading the
    // table's children on every update costs more than comparing the names.
    const reorder = names.length !== this.order.length || names.some((n, i) => n !== this.order[i]);
    this.order = names;
    names.forEach((name, i) => {
      let r = this.rows.get(name);
      if (!r) {
        const value = el('td', { class: 'vgl-readout-value' });
        const row = el('tr', { 'data-name': name }, [el('th', { scope: 'row', text: name }), value]);
        r = { row, value, node: null, cells: null, text: '', undefined: false };
        this.rows.set(name, r);
      }
      if (reorder && this.body.children[i] !== r.row) this.body.insertBefore(r.row, this.body.children[i] ?? null);
      const value = readouts[name];
      const rows = matrices.includes(name) ? matrixRows(value) : null;
      const text = rows ? rows.map((row) => row.join('\t')).join('\n') : formatReadout(value, scale);
      if (text !== r.text) {
        r.text = text;
        if (rows) {
          r.node = null;
          // A matrix of the same size (a drag) keeps its table: only the entries that changed are rewritten.
          if (!patchMatrix(r.cells, rows)) {
            const table = matrixTable(rows);
            r.cells = table.cells;
            r.value.replaceChildren(table.element);
          }
        } else {
          r.cells = null;
          if (r.node) r.node.data = text; // one text node rewritten: cheaper than textContent's new node
          else {
            r.node = document.createTextNode(text);
            r.value.replaceChildren(r.node);
          }
        }
        if (r.undefined !== (value === null)) {
          r.undefined = value === null;
          r.value.classList.toggle('vgl-undefined', r.undefined);
        }
      }
    });
    if (this.element.hidden !== (names.length === 0)) this.element.hidden = names.length === 0;
  }
}

/** A matrix as a small table in brackets, one row per matrix row; with the entries' text nodes. */
function matrixTable(rows: readonly (readonly string[])[]): { element: HTMLElement; cells: Text[][] } {
  const cells = rows.map((row) => row.map((x) => document.createTextNode(x)));
  const element = el('table', { class: 'vgl-matrix' }, [
    el('tbody', {}, cells.map((row) => el('tr', {}, row.map((t) => el('td', {}, [t]))))),
  ]);
  return { element, cells };
}

/**
 * Writes `rows` into a matrix table's text nodes (only those whose text changed); false when
 * there is no table or it has another size.
 */
export function patchMatrix(cells: readonly (readonly { data: string }[])[] | null, rows: readonly (readonly string[])[]): boolean {
  if (!cells || cells.length !== rows.length) return false;
  for (let i = 0; i < rows.length; i++) if (cells[i].length !== rows[i].length) return false;
  for (let i = 0; i < rows.length; i++) {
    for (let j = 0; j < rows[i].length; j++) if (cells[i][j].data !== rows[i][j]) cells[i][j].data = rows[i][j];
  }
  return true;
}
