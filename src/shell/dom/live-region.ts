/** An ARIA live region: screen readers read out what {@link LiveRegion.announce} says (politely). */
import { el } from './dom';

export class LiveRegion {
  readonly element: HTMLElement;
  private timer = 0;

  constructor(parent: HTMLElement) {
    this.element = el('div', { class: 'vgl-visually-hidden', 'aria-live': 'polite', 'aria-atomic': 'true', role: 'status' });
    parent.appendChild(this.element);
  }

  /** Reads out `text` (repeating the same text still announces it). */
  announce(text: string): void {
    window.clearTimeout(this.timer);
    if (this.element.textContent === text) {
      this.element.textContent = '';
      this.timer = window.setTimeout(() => (this.element.textContent = text), 60);
    } else {
      this.element.textContent = text;
    }
  }

  /** The last announcement (for tests). */
  get text(): string {
    return this.element.textContent ?? '';
  }
}
