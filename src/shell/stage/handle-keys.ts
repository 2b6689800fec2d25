/**
 * Keyboard access to the handles: one button per handle, in Tab order, visually hidden until
 * focused (then shown as a chip over the scene). Arrow keys nudge the focused handle in x / y,
 * PageUp / PageDown in z (3D), by the step (Shift: ten steps).
 */
import type { Vec } from '../../core/types';
import { sameData } from '../../scene/same-data';
import { formatTuple } from '../panel/format';
import { el } from '../dom/dom';

export interface HandleKeyItem {
  readonly name: string;
  readonly description: string;
  readonly position: Vec | null;
}

export interface HandleKeyCallbacks {
  nudge(name: string, axis: 0 | 1 | 2, steps: number): void;
  focus(name: string | null): void;
}

export class HandleKeys {
  readonly element: HTMLElement;
  private buttons: HTMLButtonElement[] = [];
  private names: string[] = [];
  /** What each button shows (its text and label are rewritten only when that changes: a drag moves one handle). */
  private shown: ({ dim: 2 | 3; description: string; position: Vec | null } | undefined)[] = [];
  private dim: 2 | 3 = 3;

  constructor(host: HTMLElement, private readonly cb: HandleKeyCallbacks) {
    this.element = el('ul', { class: 'vgl-handle-keys', 'aria-label': 'Handles (arrow keys move the focused one)' });
    host.append(this.element);
  }

  /** One button per handle; rebuilt when the demo changes, relabelled on every update. */
  set(items: readonly HandleKeyItem[], dim: 2 | 3): void {
    this.dim = dim;
    if (this.buttons.length !== items.length || items.some((item, i) => this.names[i] !== item.name)) {
      this.names = items.map((item) => item.name);
      this.element.replaceChildren();
      this.buttons = items.map((item) => {
        const b = el('button', { type: 'button', class: 'vgl-handle-key', 'data-handle': item.name });
        b.addEventListener('keydown', (e) => this.onKey(e, item.name));
        b.addEventListener('focus', () => this.cb.focus(item.name));
        b.addEventListener('blur', () => this.cb.focus(null));
        this.element.append(el('li', {}, [b]));
        return b;
      });
      this.shown = [];
    }
    const keys = this.dim === 3 ? 'arrow keys: x and y, Page Up / Page Down: z' : 'arrow keys: x and y';
    items.forEach((item, i) => {
      const last = this.shown[i];
      if (last && last.dim === this.dim && last.description === item.description && sameData(last.position, item.position)) return;
      this.shown[i] = { dim: this.dim, description: item.description, position: item.position && [...item.position] };
      const pos = item.position ? formatTuple(item.position) : '(undefined)';
      const text = `${item.name} — ${item.description} ${pos}`;
      const b = this.buttons[i];
      b.textContent = text;
      b.setAttribute('aria-label', `${item.name}, ${item.description}, at ${pos}. Move with the ${keys}.`);
    });
  }

  private onKey(e: KeyboardEvent, name: string): void {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const k = e.key;
    let axis: 0 | 1 | 2;
    let dir: number;
    if (k === 'ArrowLeft') [axis, dir] = [0, -1];
    else if (k === 'ArrowRight') [axis, dir] = [0, 1];
    else if (k === 'ArrowUp') [axis, dir] = [1, 1];
    else if (k === 'ArrowDown') [axis, dir] = [1, -1];
    else if (k === 'PageUp' && this.dim === 3) [axis, dir] = [2, 1];
    else if (k === 'PageDown' && this.dim === 3) [axis, dir] = [2, -1];
    else return;
    e.preventDefault();
    this.cb.nudge(name, axis, dir * (e.shiftKey ? 10 : 1));
  }
}
