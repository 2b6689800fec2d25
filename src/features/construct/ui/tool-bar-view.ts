/**
 * The tool bar of Construct mode: a button per tool — the new objects in a row, each group of
 * the op table folded in a disclosure (Build, Measure, Project, Intersect…) — the prompt that
 * says what the tool in use waits for, and, for the keyboard, a field to type a place (or a
 * number) with Place, Finish for a polygon and Cancel. Buttons say whether they are pressed; the
 * prompt is a polite live region. Plain DOM; every text goes in as text.
 */
import { el } from '../../../shell/dom/dom';
import { toolGroups, type Tool } from '../tools';
import type { ToolController } from './tool-controller';

/** Reads "1, 2, 3" / "(1 2 3)" as a place, or "2.5" as a number; null when it is neither. */
export function readTyped(text: string, dimension: 2 | 3): { place: [number, number, number] } | { number: number } | null {
  const t = text.replace(/[()⟨⟩[\]]/g, ' ').trim();
  // An empty entry between separators ("1,,2") is a typo, not a number left out.
  if (/[,;]\s*[,;]|^[,;]|[,;]$/.test(t)) return null;
  const parts = t.split(/[\s,;]+/).filter((p) => p !== '');
  if (parts.length === 0 || parts.some((p) => !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(p))) return null;
  const nums = parts.map(Number);
  if (!nums.every((x) => Number.isFinite(x) && Math.abs(x) <= 1e6)) return null;
  if (nums.length === 1) return { number: nums[0] };
  if (nums.length === 2) return { place: [nums[0], nums[1], 0] };
  if (nums.length === 3) return { place: [nums[0], nums[1], dimension === 2 ? 0 : nums[2]] };
  return null;
}

export class ToolBarView {
  readonly element: HTMLElement;
  private readonly buttons = new Map<string, HTMLButtonElement>();
  private readonly groups: HTMLElement;
  private readonly prompt: HTMLElement;
  private readonly said: HTMLElement;
  private readonly form: HTMLFormElement;
  private readonly field: HTMLInputElement;
  private readonly fieldLabel: HTMLElement;
  private readonly finishButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  private dimension: 2 | 3 | 0 = 0;
  /** The ops offered ('' for all), as last built. */
  private offered = '';
  private lastTool: string | null = null;

  /** `started`: a tool was started with a pointer (a click or a tap: the figure is where it goes on). */
  constructor(private readonly tools: ToolController, private readonly started: () => void = () => undefined) {
    this.groups = el('div', { class: 'vgl-construct-groups' });
    this.prompt = el('p', { class: 'vgl-construct-prompt', role: 'status' });
    this.said = el('p', { class: 'vgl-construct-said' });
    this.fieldLabel = el('span', { text: 'Place (x, y, z)' });
    this.field = el('input', { type: 'text', class: 'vgl-construct-field', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', 'data-construct': 'place' });
    const placeButton = el('button', { type: 'submit', class: 'vgl-button', text: 'Place', 'data-construct': 'place-button' });
    this.form = el('form', { class: 'vgl-construct-place', hidden: true }, [el('label', {}, [this.fieldLabel, this.field]), placeButton]);
    this.form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.submit();
    });
    this.finishButton = el('button', { type: 'button', class: 'vgl-button', text: 'Finish', 'data-construct': 'finish', hidden: true });
    this.finishButton.addEventListener('click', () => tools.finish());
    this.cancelButton = el('button', { type: 'button', class: 'vgl-button', text: 'Cancel tool', title: 'End the tool (Esc)', 'data-construct': 'cancel', hidden: true });
    this.cancelButton.addEventListener('click', () => tools.cancel());
    this.element = el('div', { class: 'vgl-construct-tools' }, [
      this.groups, this.prompt, this.form, el('div', { class: 'vgl-buttons' }, [this.finishButton, this.cancelButton]), this.said,
    ]);
  }

  /**
   * Builds the buttons for a construction of this dimension (once per dimension and offer):
   * `ops`, a task's, limits the op tools to those (every free object's tool stays).
   */
  build(dimension: 2 | 3, ops: ReadonlySet<string> | null = null): void {
    const offered = ops ? [...ops].sort().join(' ') || '-' : '';
    if (dimension === this.dimension && offered === this.offered) return;
    this.dimension = dimension;
    this.offered = offered;
    this.buttons.clear();
    const groups = toolGroups(dimension)
      .map((g) => ({ ...g, tools: g.tools.filter((t) => t.kind === 'free' || !ops || ops.has(t.op!)) }))
      .filter((g) => g.tools.length > 0);
    this.groups.replaceChildren(...groups.map((g) => {
      const row = el('div', { class: 'vgl-construct-row', role: 'group', 'aria-label': `${g.label} tools` }, g.tools.map((t) => this.button(t)));
      // The new objects, and a task's few ops, are in sight at once (not folded).
      if (g.id === 'create' || ops) {
        return el('div', { class: 'vgl-construct-create', 'data-group': g.id === 'create' ? undefined : g.id }, [el('h3', { text: g.label }), row]);
      }
      return el('details', { class: 'vgl-construct-group', 'data-group': g.id }, [el('summary', { text: `${g.label} (${g.tools.length})` }), row]);
    }));
  }

  /** Shows where the tool in use stands. */
  refresh(): void {
    const active = this.tools.active;
    for (const [id, b] of this.buttons) {
      const on = active?.tool.id === id;
      if (b.getAttribute('aria-pressed') !== String(on)) b.setAttribute('aria-pressed', String(on));
    }
    const picked = this.tools.picked();
    const prompt = active && picked.length ? `${this.tools.prompt} — picked ${picked.join(', ')}` : this.tools.prompt;
    if (this.prompt.textContent !== prompt) this.prompt.textContent = prompt;
    if (this.said.textContent !== this.tools.message) this.said.textContent = this.tools.message;
    const typing = !!active && (this.tools.takesPlace || this.tools.takesNumber);
    const wasTyping = !this.form.hidden && this.form.contains(document.activeElement);
    this.form.hidden = !typing;
    if (active) this.lastTool = active.tool.id;
    // The field the keyboard was in went away (the tool ended): the keyboard goes back to the tool's button.
    if (wasTyping && !typing && this.lastTool) this.buttons.get(this.lastTool)?.focus();
    const fieldLabel = this.tools.takesPlace ? (this.dimension === 2 ? 'Place (x, y)' : 'Place (x, y, z)') : 'Number';
    if (this.fieldLabel.textContent !== fieldLabel) this.fieldLabel.textContent = fieldLabel;
    this.finishButton.hidden = !this.tools.canFinish;
    this.cancelButton.hidden = !active;
    if (active) {
      // The tool's group stays open while it is in use.
      const group = this.buttons.get(active.tool.id)?.closest('details');
      if (group && !group.open) group.open = true;
    }
  }

  /** Moves the keyboard to the place field (after a tool was started from the keyboard). */
  focusField(): boolean {
    if (this.form.hidden) return false;
    this.field.focus();
    return true;
  }

  private button(t: Tool): HTMLButtonElement {
    const b = el('button', { type: 'button', class: 'vgl-tool-button', text: t.label, title: t.title, 'aria-pressed': 'false', 'data-tool': t.id });
    b.addEventListener('click', (e) => {
      this.tools.use(t.id);
      // From the keyboard (a click with no pointer position), typing the first place comes next.
      if (e.detail === 0) this.focusField();
      else if (this.tools.active) this.started();
    });
    this.buttons.set(t.id, b);
    return b;
  }

  private submit(): void {
    const typed = readTyped(this.field.value, this.dimension || 3);
    if (!typed) {
      this.tools.miss(this.tools.takesPlace ? 'type a place as x, y, z (numbers)' : 'type a number');
      return;
    }
    if ('place' in typed) {
      if (!this.tools.takesPlace) return this.tools.miss('type a number');
      this.tools.pick(typed.place);
    } else if (this.tools.takesNumber) this.tools.pick(typed.number);
    else if (this.tools.takesPlace) return this.tools.miss('type a place as x, y, z (numbers)');
    this.field.value = '';
    if (!this.focusField()) this.prompt.focus?.();
  }
}
