/** A dismissible notice banner (bad links, refused values). Text only, never HTML. */
import { el } from './dom';

export class Notice {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;

  constructor(host: HTMLElement) {
    this.text = el('span', { class: 'vgl-notice-text' });
    const close = el('button', { type: 'button', class: 'vgl-notice-close', 'aria-label': 'Dismiss', text: '×' });
    close.addEventListener('click', () => this.clear());
    this.element = el('div', { class: 'vgl-notice', role: 'status', hidden: true }, [this.text, close]);
    host.append(this.element);
  }

  show(message: string): void {
    this.text.textContent = message;
    this.element.hidden = false;
  }

  clear(): void {
    this.text.textContent = '';
    this.element.hidden = true;
  }

  get message(): string | null {
    return this.element.hidden ? null : this.text.textContent;
  }
}
