/**
 * The lab's "Share & export" section: copy a link to the current demo, state and camera; copy
 * the iframe snippet that embeds it; save the picture (PNG) or the state (JSON); open a state file.
 *
 * Copying uses the async clipboard API; where it is unavailable or refused (a plain-http page,
 * a sandboxed frame) the text is shown selected in a read-only field for Ctrl+C. The copied
 * text is also left in that field, so it can be checked or copied again.
 */
import { el } from '../dom/dom';

export interface ShareCallbacks {
  /** The URL of the lab showing the current demo, state, world and camera. */
  link(): string;
  /** The iframe snippet for the current demo and state. */
  embedCode(): string;
  exportPng(): void;
  exportJson(): void;
  importFile(file: File): void;
  pickFile(): void;
  /** More things to save for the current demo (e.g. the ray tracer's image), shown after the PNG and JSON buttons. */
  extraExports?(): readonly ShareExtra[];
  /** What the JSON buttons say for the current demo when it saves something else than a state (a construction); null: the default. */
  jsonWords?(): { readonly save: string; readonly open: string; readonly saveTitle: string } | null;
}

const STATE_WORDS = { save: 'Save state (JSON)', open: 'Open state…', saveTitle: 'Save the values as a file you can open again later' };

/** One more export button of a demo. */
export interface ShareExtra {
  /** Its `data-action`, e.g. "export-traced-png". */
  readonly action: string;
  readonly text: string;
  readonly title: string;
  run(): void;
}

/** Copies `text` to the clipboard; false when the browser refused (then the caller shows it). */
export async function copyText(text: string): Promise<boolean> {
  try {
    if (!navigator.clipboard?.writeText) return false;
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

export class SharePanel {
  readonly element: HTMLElement;
  private readonly output: HTMLElement;
  private readonly outputLabel: HTMLElement;
  private readonly field: HTMLTextAreaElement;
  private readonly status: HTMLElement;
  private readonly extras: HTMLElement;
  private extraActions = '';
  private readonly saveJson: HTMLButtonElement;
  private readonly openJson: HTMLButtonElement;

  constructor(host: HTMLElement, private readonly cb: ShareCallbacks) {
    const button = (action: string, text: string, title: string, onClick: () => void) => {
      const b = el('button', { type: 'button', class: 'vgl-button', 'data-action': action, text, title });
      b.addEventListener('click', onClick);
      return b;
    };
    this.status = el('p', { class: 'vgl-share-status', role: 'status' });
    this.outputLabel = el('span', { class: 'vgl-share-label' });
    this.field = el('textarea', { class: 'vgl-share-field', readonly: true, rows: 3, spellcheck: 'false', 'aria-label': 'Copied text' });
    this.field.addEventListener('focus', () => this.field.select());
    this.output = el('label', { class: 'vgl-share-output', hidden: true }, [this.outputLabel, this.field]);
    this.element = el('div', { class: 'vgl-share' }, [
      el('div', { class: 'vgl-buttons' }, [
        button('copy-link', 'Copy link', 'Copy a link to this demo with its current values and view', () => void this.copy('link')),
        button('copy-embed', 'Copy embed code', 'Copy the HTML that puts this demo, in this state, into another page', () => void this.copy('embed')),
      ]),
      el('div', { class: 'vgl-buttons' }, [
        button('export-png', 'Save picture (PNG)', 'Save the scene as you see it, labels included', () => cb.exportPng()),
        (this.saveJson = button('export-json', STATE_WORDS.save, STATE_WORDS.saveTitle, () => cb.exportJson())),
        (this.openJson = button('import-json', STATE_WORDS.open, 'Open a saved state or construction file (or drop it on the lab)', () => cb.pickFile())),
      ]),
      (this.extras = el('div', { class: 'vgl-buttons', hidden: true })),
      this.status,
      this.output,
    ]);
    host.append(this.element);
  }

  /** Shows the current demo's JSON words and extra export buttons ({@link ShareCallbacks.extraExports}); call when a demo opens. */
  refresh(): void {
    const words = this.cb.jsonWords?.() ?? STATE_WORDS;
    if (this.saveJson.textContent !== words.save) {
      this.saveJson.textContent = words.save;
      this.saveJson.title = words.saveTitle;
      this.openJson.textContent = words.open;
    }
    const extras = this.cb.extraExports?.() ?? [];
    const actions = extras.map((x) => x.action).join(' ');
    if (actions === this.extraActions) return;
    this.extraActions = actions;
    this.extras.replaceChildren(...extras.map((x) => {
      const b = el('button', { type: 'button', class: 'vgl-button', 'data-action': x.action, text: x.text, title: x.title });
      b.addEventListener('click', () => x.run());
      return b;
    }));
    this.extras.hidden = extras.length === 0;
  }

  /** Says something in the status line (plain text). */
  say(text: string): void {
    this.status.textContent = text;
  }

  /** The text in the output field (the last copied link or snippet), or null. */
  get lastCopied(): string | null {
    return this.output.hidden ? null : this.field.value;
  }

  private async copy(what: 'link' | 'embed'): Promise<void> {
    const text = what === 'link' ? this.cb.link() : this.cb.embedCode();
    this.outputLabel.textContent = what === 'link' ? 'Link' : 'Embed code';
    this.field.value = text;
    this.field.rows = what === 'link' ? 2 : 4;
    this.output.hidden = false;
    const ok = await copyText(text);
    if (ok) {
      this.say(what === 'link' ? 'Link copied to the clipboard.' : 'Embed code copied to the clipboard.');
    } else {
      this.say('The browser did not allow copying: select the text below and press Ctrl+C (⌘C).');
      this.field.focus();
      this.field.select();
    }
  }
}
