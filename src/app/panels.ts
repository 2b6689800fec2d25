/**
 * The demo panel beside (or, on a phone, below) the scene: the demo's intro, its error, then an
 * ordered list of sections ({@link PanelSection}, src/ui/panel-section.ts) — the formula, the
 * values, any companion panels the demo asks for (`panels: [...]`, loaded lazily through
 * companions.ts), the inputs with the preset / reset buttons, and on the lab page share & export.
 * A new built-in section is one more entry in the list {@link Panels} builds; a companion is a
 * line in companions.ts.
 */
import type { DemoDefinition, DemoState, Part } from '../demos/types';
import { el } from '../ui/dom';
import { FormulaPanel } from '../ui/formula-panel';
import { GuiPanel } from '../ui/gui-panel';
import type { PanelContext, PanelSection, PanelUpdate } from '../ui/panel-section';
import { ReadoutsPanel } from '../ui/readouts-panel';
import { SharePanel, type ShareCallbacks } from '../ui/share';
import { COMPANIONS } from './companions';
import type { EmbedLayout } from './link-options';
import type { MutableState } from './state';

export interface PanelsOptions {
  readonly layout: 'page' | 'embed';
  readonly options: EmbedLayout;
  readonly partTitles: Readonly<Record<Part, string>>;
  readonly context: PanelContext;
  /** Field edits (continuous while a slider or a number is dragged; commit ends it). */
  edit(values: MutableState, continuous: boolean): void;
  commit(): void;
  preset(): void;
  reset(): void;
  /** The lab page's share & export section (none in embeds). */
  readonly share?: ShareCallbacks;
}

function section(label: string, title?: string): HTMLElement {
  return el('section', { class: 'vgl-section', 'aria-label': label }, title ? [el('h2', { text: title })] : []);
}

export class Panels {
  readonly element: HTMLElement;
  readonly formula: FormulaPanel;
  readonly gui: GuiPanel;
  readonly share: SharePanel | null = null;
  private readonly sections: PanelSection[] = [];
  /** Where companion sections go (between the values and the inputs), and those placed at the top (before the formula). */
  private readonly companionSlot: HTMLElement;
  private readonly topSlot: HTMLElement;
  private readonly companions = new Map<string, PanelSection>();
  private readonly partEl: HTMLElement;
  private readonly titleEl: HTMLElement;
  private readonly explanationEl: HTMLElement;
  private readonly errorEl: HTMLElement;
  private readonly presetButton: HTMLButtonElement;
  private demo: DemoDefinition<any> | null = null;
  private last: PanelUpdate | null = null;
  private disposed = false;

  constructor(private readonly opts: PanelsOptions) {
    const embedded = opts.layout === 'embed';
    const { options } = opts;

    this.partEl = el('p', { class: 'vgl-part-label' });
    this.titleEl = el('h1', { class: 'vgl-title' });
    this.explanationEl = el('p', { class: 'vgl-explanation' });
    const intro = el('div', { class: 'vgl-intro' }, [this.partEl, this.titleEl, this.explanationEl]);
    intro.hidden = embedded;
    this.errorEl = el('div', { class: 'vgl-error', role: 'alert', hidden: true });

    // The sections, in the order the panel shows them.
    this.topSlot = el('div', { class: 'vgl-companions' });
    this.sections.push({ element: this.topSlot });
    const formulaEl = section('Formula', 'Formula');
    this.formula = new FormulaPanel(formulaEl);
    this.sections.push({ element: formulaEl, update: (u) => this.formula.show(u.formula) });

    const valuesEl = section('Values', 'Values');
    const readouts = new ReadoutsPanel(valuesEl);
    this.sections.push({ element: valuesEl, update: (u) => readouts.show(u.readouts) });

    this.companionSlot = el('div', { class: 'vgl-companions' });
    this.sections.push({ element: this.companionSlot });

    this.presetButton = el('button', { type: 'button', class: 'vgl-button vgl-primary', 'data-action': 'preset' });
    const resetButton = el('button', { type: 'button', class: 'vgl-button', text: 'Reset', title: 'Back to the default values', 'data-action': 'reset' });
    this.presetButton.addEventListener('click', () => opts.preset());
    resetButton.addEventListener('click', () => opts.reset());
    const guiHost = el('div', { class: 'vgl-gui-host' });
    const inputsEl = section('Inputs');
    inputsEl.append(el('div', { class: 'vgl-buttons' }, [this.presetButton, resetButton]), guiHost);
    const editable = options.controls && !options.readonly;
    inputsEl.hidden = !editable;
    this.gui = new GuiPanel(guiHost, {
      edit: (name, value, continuous) => opts.edit({ [name]: value }, continuous),
      commit: () => opts.commit(),
    });
    this.sections.push({
      element: inputsEl,
      open: (demo, state) => {
        this.presetButton.hidden = !demo.preset;
        this.presetButton.textContent = demo.preset?.label ?? '';
        this.presetButton.title = demo.preset ? `Load the notes' example: ${demo.preset.label}` : '';
        if (editable) this.gui.build(demo, state);
        else this.gui.destroy();
      },
      update: (u) => this.gui.refresh(u.state),
      close: () => this.gui.destroy(),
      dispose: () => this.gui.destroy(),
    });

    if (opts.share && !embedded) {
      const shareEl = section('Share and export', 'Share & export');
      this.share = new SharePanel(shareEl, opts.share);
      this.sections.push({ element: shareEl, open: () => this.share?.refresh() });
    }

    this.element = el('aside', { class: 'vgl-panel', 'aria-label': 'Demo panel' }, [
      intro, this.errorEl, ...this.sections.map((s) => s.element),
    ]);
    this.element.hidden = !options.panel;
  }

  /** A demo opens: its intro, and every section rebuilt for it. */
  open(demo: DemoDefinition<any>, state: DemoState): void {
    this.demo = demo;
    this.last = null;
    this.partEl.textContent = this.opts.partTitles[demo.part] ?? '';
    this.titleEl.textContent = demo.title;
    this.explanationEl.textContent = demo.explanation;
    this.openCompanions(demo);
    for (const s of this.allSections()) s.open?.(demo, state);
  }

  /** Shows the results of an update in every section. */
  update(u: PanelUpdate): void {
    this.last = u;
    this.errorEl.hidden = !u.error;
    this.errorEl.textContent = u.error ?? '';
    for (const s of this.allSections()) s.update?.(u);
  }

  /** The home page: nothing shown. */
  close(): void {
    this.demo = null;
    this.last = null;
    this.openCompanions(null);
    for (const s of this.sections) s.close?.();
  }

  /** The companion panel `name` once it has loaded (shown or not), else undefined. */
  companion(name: string): PanelSection | undefined {
    return this.companions.get(name);
  }

  /** Resolves when the formula is typeset for the last update. */
  idle(): Promise<void> {
    return this.formula.idle();
  }

  dispose(): void {
    this.disposed = true;
    for (const s of [...this.sections, ...this.companions.values()]) s.dispose?.();
    this.formula.dispose();
  }

  /** The built-in sections and the companions the open demo asked for. */
  private allSections(): PanelSection[] {
    return [...this.sections, ...[...this.companions.values()].filter((s) => !s.element.hidden)];
  }

  /** Shows the companions `demo` asks for (loading each the first time), hides the others. */
  private openCompanions(demo: DemoDefinition<any> | null): void {
    const wanted = new Set((demo?.panels ?? []).filter((n) => n in COMPANIONS));
    for (const [name, s] of this.companions) s.element.hidden = !wanted.has(name);
    for (const name of wanted) {
      if (this.companions.has(name)) continue;
      COMPANIONS[name]().then(({ createPanel }) => {
        if (this.disposed || this.companions.has(name)) return;
        const s = createPanel(this.opts.context);
        this.companions.set(name, s);
        (s.placement === 'top' ? this.topSlot : this.companionSlot).append(s.element);
        const current = this.demo;
        s.element.hidden = !current?.panels?.includes(name);
        if (current && !s.element.hidden) {
          s.open?.(current, this.last?.state ?? {});
          if (this.last) s.update?.(this.last);
        }
      }, (e: unknown) => {
        if (import.meta.env?.DEV) console.error(`companion panel "${name}" could not be loaded`, e);
      });
    }
  }
}
