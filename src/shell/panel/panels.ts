/**
 * The demo panel beside (or, on a phone, below) the scene: the demo's intro, its error, then an
 * ordered list of sections ({@link PanelSection}) — the formula, the values, any companion panels
 * the demo asks for (`panels: [...]`, loaded by name from the lab's features), the inputs with
 * the preset / reset buttons, and on the lab page share & export. A part of the lab; its sections
 * are parts of the panel ({@link Parts}, the lab's one mechanism): those split off the first
 * chunk (the formula panel with KaTeX, the fields with lil-gui, share & export, the companions)
 * join when they arrive and show the snapshot of that moment.
 *
 * During a drag a section out of sight is held back ({@link SectionGate}) and brought up to date
 * when the drag ends or it may come into view.
 */
import type { DemoDefinition, DemoState } from '../../demos/types';
import { el } from '../dom/dom';
import type { LabCore, LabFeatures } from '../lab/lab-types';
import { nextFrame, Parts, type Part } from '../lab/parts';
import type { Snapshot } from '../lab/snapshot';
import { stateScale } from './format';
import type { SharePanel } from '../links/share-panel';
import type { FormulaPanel } from './formula-panel';
import type { SectionGate } from './on-screen';
import type { ContributionInput, PanelContribution, PanelSection } from './panel-section';
import { ReadoutsPanel } from './readouts-panel';

/** A labelled group of the panel (not a landmark: a page with several labs would repeat its name). */
function section(label: string, title?: string): HTMLElement {
  return el('section', { class: 'vgl-section', role: 'group', 'aria-label': label }, title ? [el('h2', { text: title })] : []);
}

/** The formula section once its code is in: the formula panel (KaTeX, the live digits) in it. */
export interface FormulaSection extends PanelSection {
  readonly panel: FormulaPanel;
}

/** Share & export once its code is in. */
export interface ShareSection extends PanelSection {
  readonly panel: SharePanel;
}

export class Panels implements Part {
  readonly element: HTMLElement;
  /** The sections, in the panel's order, and the companions (by name) and late sections once loaded. */
  readonly sections: Parts<PanelSection>;
  /** Where companion sections go (between the values and the inputs), and those placed at the top (before the formula). */
  private readonly companionHost: HTMLElement;
  private readonly topHost: HTMLElement;
  private readonly companionNames = new Set<string>();
  private readonly intro: { part: HTMLElement; title: HTMLElement; text: HTMLElement };
  private readonly errorEl: HTMLElement;
  private readonly presetButton: HTMLButtonElement;
  private demo: DemoDefinition<any> | null = null;

  constructor(private readonly lab: LabCore, private readonly features: LabFeatures, partTitle: (d: DemoDefinition<any>) => string) {
    const embedded = lab.layout === 'embed';
    const { options } = lab;
    this.sections = new Parts<PanelSection>((s) => !s.element.hidden);
    this.partTitle = partTitle;

    this.intro = { part: el('p', { class: 'vgl-part-label' }), title: el('h1', { class: 'vgl-title' }), text: el('p', { class: 'vgl-explanation' }) };
    const intro = el('div', { class: 'vgl-intro', hidden: embedded }, [this.intro.part, this.intro.title, this.intro.text]);
    this.errorEl = el('div', { class: 'vgl-error', role: 'alert', hidden: true });

    this.topHost = el('div', { class: 'vgl-companions' });
    const formulaEl = section('Formula', 'Formula');
    const valuesEl = section('Values', 'Values');
    const readouts = new ReadoutsPanel(valuesEl);
    this.companionHost = el('div', { class: 'vgl-companions' });
    const fieldsHost = el('div', { class: 'vgl-gui-host' });
    this.presetButton = el('button', { type: 'button', class: 'vgl-button vgl-primary', 'data-action': 'preset' });
    const resetButton = el('button', { type: 'button', class: 'vgl-button', text: 'Reset', title: 'Back to the default values', 'data-action': 'reset' });
    this.presetButton.addEventListener('click', () => void lab.run('preset'));
    resetButton.addEventListener('click', () => void lab.run('reset'));
    const inputsEl = el('section', { class: 'vgl-section', role: 'group', 'aria-label': 'Inputs', hidden: !options.controls || options.readonly }, [
      el('div', { class: 'vgl-buttons' }, [this.presetButton, resetButton]),
      fieldsHost,
    ]);
    const shareEl = section('Share and export', 'Share & export');
    shareEl.hidden = embedded || !features.share;

    this.element = el('aside', { class: 'vgl-panel', 'aria-label': 'Demo panel', hidden: !options.panel }, [
      intro, this.errorEl, this.topHost, formulaEl, valuesEl, this.companionHost, inputsEl, shareEl,
    ]);
    this.sections.add({
      element: valuesEl,
      show: (s) => readouts.show({ readouts: s.readouts, scale: stateScale(s.state), matrices: s.demo.matrixReadouts }),
    });
    // Split off the first chunk: each joins when it arrives, showing the snapshot of that moment.
    void this.sections.later('formula panel', () => import('./formula-panel').then(({ FormulaPanel }) => {
      const panel = new FormulaPanel(formulaEl);
      const formula: FormulaSection = { element: formulaEl, panel, show: (s) => panel.show(s.formula), idle: () => panel.idle(), dispose: () => panel.dispose() };
      return formula;
    }));
    if (!inputsEl.hidden) void this.sections.later('fields', () => import('./gui-panel').then(({ GuiPanel }) => new GuiPanel(inputsEl, fieldsHost, lab)));
    const share = features.share;
    if (share && !shareEl.hidden) {
      void this.sections.later('share', () => Promise.all([import('../links/share-panel'), share(lab)]).then(([{ SharePanel }, callbacks]) => {
        const panel = new SharePanel(shareEl, callbacks);
        const shareSection: ShareSection = { element: shareEl, panel, open: () => panel.refresh() };
        return shareSection;
      }));
    }
    void this.sections.later('section gate', () => import('./on-screen').then(({ SectionGate }) => {
      // Watches the sections, and what above them may change size and move them into view (the error).
      return new SectionGate(this.element, (s) => !s.element.hidden && this.sections.all.includes(s));
    }));
  }

  private readonly partTitle: (d: DemoDefinition<any>) => string;

  /** A demo opens: its intro, the companions it wants, and every section opened for it. */
  open(s: Snapshot): void {
    const demo = s.demo;
    this.demo = demo;
    this.gate?.clear();
    this.intro.part.textContent = this.partTitle(demo);
    this.intro.title.textContent = demo.title;
    // The panel is the lab's landmark: named after its demo, so that several labs on a page differ.
    this.element.setAttribute('aria-label', `Demo panel: ${demo.title}`);
    this.intro.text.textContent = demo.explanation;
    this.presetButton.hidden = !demo.preset;
    this.presetButton.textContent = demo.preset?.label ?? '';
    this.presetButton.title = demo.preset ? `Load the notes' example: ${demo.preset.label}` : '';
    this.showCompanions(demo, s.state, false);
    this.sections.open(s);
  }

  /** The intro's part label again (the parts' titles arrived after the demo opened). */
  retitle(demo: DemoDefinition<any>): void {
    this.intro.part.textContent = this.partTitle(demo);
  }

  /**
   * What the companions shown for this state add to the demo's outputs (their
   * {@link PanelSection.contribute}; a throwing one is skipped). The companions this state wants
   * are shown (loaded the first time) here, once per update, before the snapshot is made.
   */
  contribute(u: ContributionInput): PanelContribution[] {
    this.showCompanions(u.demo, u.state, true);
    const out: PanelContribution[] = [];
    for (const name of this.companionNames) {
      const s = this.sections.get(name);
      if (!s || s.element.hidden || !s.contribute) continue;
      try {
        const c = s.contribute(u);
        if (c) out.push(c);
      } catch (e) {
        if (import.meta.env?.DEV) console.error(`companion panel "${name}" failed to contribute`, e);
      }
    }
    return out;
  }

  /** Shows a snapshot in every section; during a drag, those out of sight wait ({@link catchUp}). */
  show(s: Snapshot): void {
    const error = s.error ?? '';
    if (this.errorEl.textContent !== error) {
      this.errorEl.hidden = !error;
      this.errorEl.textContent = error;
    }
    const gate = this.gate;
    this.sections.publish(s, gate ? (part) => part !== gate && gate.hold(part, s, s.gesture) : undefined);
  }

  /** Shows the last snapshot in the sections a gesture left behind. */
  catchUp(): void {
    this.gate?.catchUp();
  }

  /** The home page: nothing shown. */
  close(): void {
    this.demo = null;
    this.gate?.clear();
    this.showCompanions(null, {}, false);
    this.sections.close();
  }

  /**
   * The section `name` (a companion, 'formula panel', 'fields', 'share') once it has loaded
   * (shown or not), else undefined — brought up to date first if a drag left it behind out of
   * sight (whoever asks for it reads the current state).
   */
  section<S extends PanelSection>(name: string): S | undefined {
    this.catchUp();
    return this.sections.get<S>(name);
  }

  /** Resolves when every section shows the last snapshot (typeset, fields built, companions loaded and done). */
  idle(): Promise<void> {
    this.catchUp();
    return this.sections.idle();
  }

  dispose(): void {
    this.sections.dispose();
  }

  private get gate(): SectionGate | undefined {
    return this.sections.get<SectionGate>('section gate');
  }

  /** Whether the companion `name` is shown for `demo` in `state`: the demo (or the lab, for every demo) asks for it and its condition, if any, holds. */
  private wants(name: string, demo: DemoDefinition<any> | null, state: DemoState): boolean {
    const { companions, conditions, everyDemo } = this.features;
    if (!demo || !(demo.panels?.includes(name) || everyDemo?.includes(name)) || !(name in companions)) return false;
    return conditions?.[name]?.(state, demo) ?? true;
  }

  /**
   * Shows the companions wanted for `demo` in `state` (loading each the first time), hides the
   * others. `reopen` (an update of the demo shown, not a demo opening — the update that opens a
   * demo comes before the opening, with the last demo's snapshot): a companion shown again is opened anew, and
   * one the reader just turned on is scrolled into view.
   */
  private showCompanions(demo: DemoDefinition<any> | null, state: DemoState, update: boolean): void {
    const reopen = update && !!demo && this.sections.snapshot?.demo === demo;
    for (const name of this.companionNames) {
      const s = this.sections.get(name);
      if (!s) continue;
      const show = this.wants(name, demo, state);
      if (show === !s.element.hidden) continue;
      s.element.hidden = !show;
      const last = this.sections.snapshot;
      if (show && reopen && last) {
        s.open?.({ ...last, state });
        if (this.features.conditions?.[name]) this.reveal(s);
      }
    }
    for (const name of [...this.features.everyDemo ?? [], ...demo?.panels ?? []]) {
      if (!this.wants(name, demo, state) || this.companionNames.has(name)) continue;
      this.companionNames.add(name);
      // A companion of every demo (the lab page's Tasks) loads after the first frame, like the
      // share panel: a deep link draws its demo before anything else is requested.
      const when = demo?.panels?.includes(name) ? Promise.resolve() : nextFrame();
      void this.sections.later(name, () => this.features.companions[name]().then(({ createPanel }) => {
        const s = createPanel(this.lab);
        (s.placement === 'top' ? this.topHost : this.companionHost).append(s.element);
        s.element.hidden = !this.wants(name, this.demo, this.lab.session.state);
        this.gate?.observe(s.element);
        if (!s.element.hidden && reopen && this.features.conditions?.[name]) this.reveal(s);
        return s;
      }), when).then((s) => {
        if (!s) this.companionNames.delete(name);
        // Its contribution to the scene and the readouts joins in a new round.
        else if (s.contribute && !s.element.hidden) this.lab.refresh();
      });
    }
  }

  /**
   * A companion the reader just turned on (the lens, far above its toggle in the inputs) is
   * scrolled into view once laid out: shown above the part of the panel in sight, the panel
   * would keep the toggle in place and the companion would appear nowhere the reader looks.
   */
  private reveal(s: PanelSection): void {
    void nextFrame().then(() => {
      if (!s.element.hidden) s.element.scrollIntoView({ block: 'start' });
    });
  }
}
