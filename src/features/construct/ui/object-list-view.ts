/**
 * The object list of Construct mode: a row per object — its name (a field: rename), type,
 * current value (or why it is undefined), shown or hidden, colour and delete — and, while a tool
 * waits for an object, a Pick button on each row (disabled, with the reason, for a type the tool
 * does not take). A delete first says what goes with the object and waits for a confirm. Rows
 * are kept by id and only their changed texts are rewritten, so a drag's values follow at little
 * cost and the keyboard's place survives an edit. Every text goes in as text.
 */
import type { Evaluation } from '../../../construct';
import { PALETTE } from '../../../scene/palette';
import { el } from '../../../shell/dom/dom';
import { deletePlan, objectRows, type DeletePlan, type ObjectRow } from '../object-list';
import type { ToolSession } from '../tools';
import { slotTakes } from './tool-controller';

/** What a row's controls ask for. */
export interface ObjectListActions {
  rename(id: string, to: string): string | null;
  setShown(id: string, shown: boolean): void;
  setColor(id: string, color: string | null): void;
  remove(id: string): void;
  pick(id: string): void;
}

/** The colours offered: the role's (automatic), then the palette's by name. */
const COLORS: readonly (readonly [string, string])[] = [
  ['', 'auto'], ['input', 'blue'], ['input2', 'orange'], ['input3', 'purple'], ['result', 'green'], ['hit', 'red'], ['helper', 'grey'], ['surface', 'light blue'],
];

interface Row {
  readonly li: HTMLLIElement;
  readonly swatch: HTMLElement;
  readonly name: HTMLInputElement;
  readonly type: HTMLElement;
  readonly value: HTMLElement;
  readonly shown: HTMLInputElement;
  readonly color: HTMLSelectElement;
  readonly remove: HTMLButtonElement;
  readonly pick: HTMLButtonElement;
  readonly error: HTMLElement;
  id: string;
}

const set = (e: HTMLElement, text: string) => {
  if (e.textContent !== text) e.textContent = text;
};

export class ObjectListView {
  readonly element: HTMLElement;
  private readonly list: HTMLUListElement;
  private readonly empty: HTMLElement;
  private readonly confirm: HTMLElement;
  private readonly confirmText: HTMLElement;
  private readonly confirmButton: HTMLButtonElement;
  private readonly rows = new Map<string, Row>();
  private plan: DeletePlan | null = null;
  private evaluation: Evaluation | null = null;
  /** Values only: the rows' controls are disabled (a read-only embed). */
  readonly = false;

  constructor(private readonly actions: ObjectListActions) {
    this.list = el('ul', { class: 'vgl-construct-objects', role: 'list' });
    this.empty = el('p', { class: 'vgl-construct-empty', text: 'No objects yet: start with a point or a vector.' });
    this.confirmText = el('p', { class: 'vgl-construct-confirm-text' });
    this.confirmButton = el('button', { type: 'button', class: 'vgl-button vgl-danger', text: 'Delete', 'data-construct': 'confirm-delete' });
    const keep = el('button', { type: 'button', class: 'vgl-button', text: 'Keep', 'data-construct': 'keep' });
    this.confirm = el('div', { class: 'vgl-construct-confirm', role: 'group', 'aria-label': 'Confirm delete', hidden: true }, [
      this.confirmText, el('div', { class: 'vgl-buttons' }, [this.confirmButton, keep]),
    ]);
    this.confirmButton.addEventListener('click', () => this.decide(true));
    keep.addEventListener('click', () => this.decide(false));
    this.confirm.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        e.preventDefault();
        e.stopPropagation();
        this.decide(false);
      }
    });
    this.element = el('div', { class: 'vgl-construct-list' }, [el('h3', { text: 'Objects', tabindex: -1 }), this.confirm, this.empty, this.list]);
  }

  /** Shows the rows of `e`; `tool`: the tool waiting for a pick (the rows' Pick buttons), or null. */
  show(e: Evaluation, tool: ToolSession | null): void {
    this.evaluation = e;
    const rows = objectRows(e);
    const seen = new Set<string>();
    let before: Element | null = this.list.firstElementChild;
    for (const r of rows) {
      seen.add(r.id);
      const row = this.rows.get(r.id) ?? this.make(r.id);
      if (row.li !== before) this.list.insertBefore(row.li, before);
      else before = before.nextElementSibling;
      this.fill(row, r, tool);
    }
    for (const [id, row] of this.rows) {
      if (seen.has(id)) continue;
      row.li.remove();
      this.rows.delete(id);
    }
    this.empty.hidden = rows.length > 0;
    if (this.plan && !seen.has(this.plan.id)) this.decide(false);
  }

  /** Moves the keyboard to the name field of `id` (after a rename). */
  focusName(id: string): void {
    this.rows.get(id)?.name.focus();
  }

  private make(id: string): Row {
    const swatch = el('span', { class: 'vgl-swatch', 'aria-hidden': 'true' });
    const name = el('input', { type: 'text', class: 'vgl-object-name', size: 6, maxlength: 24, spellcheck: 'false', autocomplete: 'off', 'data-construct': 'name' });
    const type = el('span', { class: 'vgl-object-type' });
    const pick = el('button', { type: 'button', class: 'vgl-button vgl-object-pick', text: 'Pick', 'data-construct': 'pick', hidden: true });
    const shown = el('input', { type: 'checkbox', 'data-construct': 'shown' });
    const color = el('select', { class: 'vgl-object-color', 'data-construct': 'color' }, COLORS.map(([v, t]) => el('option', { value: v, text: t })));
    const remove = el('button', { type: 'button', class: 'vgl-tool vgl-object-delete', text: '✕', 'data-construct': 'delete' });
    const value = el('p', { class: 'vgl-object-value' });
    const error = el('p', { class: 'vgl-object-error', role: 'alert', hidden: true });
    const li = el('li', { class: 'vgl-object' }, [
      el('div', { class: 'vgl-object-head' }, [swatch, name, type, el('label', { class: 'vgl-object-shown', title: 'Shown in the figure' }, [shown, el('span', { class: 'vgl-visually-hidden', text: 'shown' })]), color, remove]),
      el('div', { class: 'vgl-object-body' }, [value, pick]),
      error,
    ]);
    const row: Row = { li, swatch, name, type, value, shown, color, remove, pick, error, id };
    name.addEventListener('change', () => {
      const to = name.value.trim();
      if (to === row.id) return;
      const problem = this.actions.rename(row.id, to);
      error.hidden = !problem;
      set(error, problem ?? '');
      if (problem) name.value = row.id;
    });
    name.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        name.value = row.id;
        error.hidden = true;
      }
    });
    shown.addEventListener('change', () => this.actions.setShown(row.id, shown.checked));
    color.addEventListener('change', () => this.actions.setColor(row.id, color.value || null));
    remove.addEventListener('click', () => this.ask(row.id));
    pick.addEventListener('click', () => this.actions.pick(row.id));
    this.rows.set(id, row);
    return row;
  }

  private fill(row: Row, r: ObjectRow, tool: ToolSession | null): void {
    if (document.activeElement !== row.name && row.name.value !== r.id) row.name.value = r.id;
    row.name.setAttribute('aria-label', `Name of ${r.type} ${r.id}`);
    set(row.type, r.free ? r.type : `${r.type} · ${r.op?.name}`);
    const value = r.value === null ? `undefined: ${r.reason ?? ''}` : r.free ? r.value : `${r.op?.name}(${r.op?.args.join(', ')}) = ${r.value}`;
    set(row.value, r.label !== r.id ? `${r.label}: ${value}` : value);
    row.li.classList.toggle('vgl-undefined', r.value === null);
    row.li.classList.toggle('vgl-hidden-object', !r.shown);
    row.shown.checked = r.shown;
    row.shown.setAttribute('aria-label', `Show ${r.id}`);
    const own = this.evaluation?.construction.objects.find((o) => o.id === r.id)?.color ?? '';
    row.color.value = COLORS.some(([v]) => v === own) ? own : '';
    row.color.setAttribute('aria-label', `Colour of ${r.id}`);
    row.swatch.style.background = r.color.hex ?? `#${PALETTE[r.color.name].toString(16).padStart(6, '0')}`;
    row.remove.setAttribute('aria-label', `Delete ${r.id}`);
    row.remove.title = `Delete ${r.id}`;
    row.id = r.id;
    row.name.readOnly = this.readonly;
    row.shown.disabled = row.color.disabled = row.remove.disabled = this.readonly;
    if (tool) {
      const ok = slotTakes(tool, r.type);
      row.pick.hidden = false;
      row.pick.disabled = ok !== true;
      row.pick.title = ok === true ? `Pick ${r.id}` : ok;
      row.pick.setAttribute('aria-label', ok === true ? `Pick ${r.id}` : `Pick ${r.id} (${ok})`);
    } else row.pick.hidden = true;
  }

  private ask(id: string): void {
    const e = this.evaluation;
    const plan = e && deletePlan(e.construction, id);
    if (!plan) return;
    this.plan = plan;
    this.confirmText.textContent = plan.message;
    this.confirm.hidden = false;
    this.confirmButton.focus();
  }

  private decide(yes: boolean): void {
    const plan = this.plan;
    this.plan = null;
    this.confirm.hidden = true;
    if (!plan) return;
    if (yes) {
      this.actions.remove(plan.id);
      (this.element.querySelector('h3') as HTMLElement | null)?.focus();
    } else this.rows.get(plan.id)?.remove.focus();
  }
}
