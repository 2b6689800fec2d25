/** The readouts table: demo.readouts() as name → value rows (rows are reused between updates). */
import type { Readout } from '../demos/types';
import { formatReadout } from './format';
import { el } from './dom';

export class ReadoutsPanel {
  readonly element: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly rows = new Map<string, { row: HTMLTableRowElement; value: HTMLElement; text: string }>();

  constructor(host: HTMLElement) {
    this.body = el('tbody');
    this.element = el('table', { class: 'vgl-readouts' }, [
      el('caption', { class: 'vgl-visually-hidden', text: 'Values' }),
      el('thead', { class: 'vgl-visually-hidden' }, [el('tr', {}, [el('th', { scope: 'col', text: 'quantity' }), el('th', { scope: 'col', text: 'value' })])]),
      this.body,
    ]);
    host.append(this.element);
  }

  show(readouts: Readonly<Record<string, Readout>>): void {
    const names = Object.keys(readouts);
    for (const [name, r] of this.rows) {
      if (!(name in readouts)) {
        r.row.remove();
        this.rows.delete(name);
      }
    }
    names.forEach((name, i) => {
      let r = this.rows.get(name);
      if (!r) {
        const value = el('td', { class: 'vgl-readout-value' });
        const row = el('tr', { 'data-name': name }, [el('th', { scope: 'row', text: name }), value]);
        r = { row, value, text: '' };
        this.rows.set(name, r);
      }
      if (this.body.children[i] !== r.row) this.body.insertBefore(r.row, this.body.children[i] ?? null);
      const text = formatReadout(readouts[name]);
      if (text !== r.text) {
        r.text = text;
        r.value.textContent = text;
        r.value.classList.toggle('vgl-undefined', readouts[name] === null);
      }
    });
    this.element.hidden = names.length === 0;
  }
}
