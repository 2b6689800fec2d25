/**
 * The demo panel beside (or, on a phone, below) the scene: the demo's intro, its error, then an
 * ordered list of sections ({@link PanelSection}, src/shell/panel/panel-section.ts) — the formula, the
 * values, any companion panels the demo asks for (`panels: [...]`, loaded lazily through
 * companions.ts), the inputs with the preset / reset buttons, and on the lab page share & export.
 * A new built-in section is one more entry in the list {@link Panels} builds; a companion is a
 * line in companions.ts.
 */
import type { DemoDefinition, DemoState, Part } from '../../demos/types';
import { afterNextFrame, el } from '../dom/dom';
import { stateScale } from './format';
import { FormulaSlot } from './formula-slot';
import { InputsSection } from './inputs-section';
import type { SectionGate } from './on-screen';
import type { PanelContext, PanelContribution, PanelSection, PanelUpdate } from './panel-section';
import { ReadoutsPanel } from './readouts-panel';
import type { SharePanel, ShareCallbacks } from '../links/share-panel';
import { COMPANION_CONDITIONS, COMPANIONS } from '../../surfaces/companions';
import type { EmbedLayout } from '../links/parse-link';
import type { MutableState } from '../lab/state';

export interface PanelsOptions {
  readonly layout: 'page' | 'embed';
  readonly options: EmbedLayout;
  /** The title of a part of the notes ('' while unknown). */
  partTitle(part: Part): string;
  readonly context: PanelContext;
  /** Field edits (continuous while a slider or a number is dragged; commit ends it). */
  edit(values: MutableState, continuous: boolean): void;
  commit(): void;
  preset(): void;
  reset(): void;
  /** The lab page's share & export section (none in embeds): its callbacks, loaded with it after the first frame. */
  readonly share?: () => Promise<ShareCallbacks>;
  /** Companion panels shown with every demo (the lab page's task picker), besides those a demo asks for. */
  readonly companions?: readonly string[];
}

/** A labelled group of the panel (not a landmark: a page with several labs would repeat its name). */
function section(label: string, title?: string): HTMLElement {
  return el('section', { class: 'vgl-section', role: 'group', 'aria-label': label }, title ? [el('h2', { text: title })] : []);
}

export class Panels {
  readonly element: HTMLElement;
  readonly formula: FormulaSlot;
  readonly inputs: InputsSection;
  /** The share & export buttons (loaded after the first frame; null until then and in embeds). */
  share: SharePanel | null = null;
  private readonly sections: PanelSection[] = [];
  /** Where companion sections go (between the values and the inputs), and those placed at the top (before the formula). */
  private readonly companionSlot: HTMLElement;
  private readonly topSlot: HTMLElement;
  private readonly companions = new Map<string, PanelSection>();
  /** Companions being loaded. */
  private readonly loading = new Map<string, Promise<void>>();
  /** The state last opened or shown (what a companion that finishes loading opens with). */
  private state: DemoState = {};
  private readonly partEl: HTMLElement;
  private readonly titleEl: HTMLElement;
  private readonly explanationEl: HTMLElement;
  private readonly errorEl: HTMLElement;
  private demo: DemoDefinition<any> | null = null;
  private last: PanelUpdate | null = null;
  private disposed = false;
  /** Share & export being loaded (after the first frame). */
  private shareLoad: Promise<void> | null = null;
  /**
   * Holds, during a gesture, the latest update of the sections out of sight (a drag
   * rewrites only what can be seen; see on-screen.ts). Loaded after the first frame (see
   * module-source.ts); until then every section counts as on screen.
   */
  private gate: SectionGate | null = null;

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
    this.formula = new FormulaSlot(formulaEl);
    this.sections.push({ element: formulaEl, update: (u) => this.formula.show(u.formula) });

    const valuesEl = section('Values', 'Values');
    const readouts = new ReadoutsPanel(valuesEl);
    this.sections.push({
      element: valuesEl,
      update: (u) => readouts.show({ readouts: u.readouts, scale: stateScale(u.state), matrices: u.demo.matrixReadouts }),
    });

    this.companionSlot = el('div', { class: 'vgl-companions' });
    this.sections.push({ element: this.companionSlot });

    this.inputs = new InputsSection({
      edit: (name, value, continuous) => opts.edit({ [name]: value }, continuous),
      commit: () => opts.commit(),
      preset: () => opts.preset(),
      reset: () => opts.reset(),
    }, options.controls && !options.readonly);
    this.sections.push(this.inputs);

    const share = opts.share;
    if (share && !embedded) {
      const shareEl = section('Share and export', 'Share & export');
      // Nobody shares before the picture is there: its code loads after the first frame.
      this.shareLoad = new Promise<void>((resolve) => afterNextFrame(resolve))
        .then(() => Promise.all([import('../links/share-panel'), share()]))
        .then(([{ SharePanel }, callbacks]) => {
          if (!this.disposed) this.share = new SharePanel(shareEl, callbacks);
        }, () => undefined);
      this.sections.push({ element: shareEl, open: () => this.share?.refresh() });
    }

    this.element = el('aside', { class: 'vgl-panel', 'aria-label': 'Demo panel' }, [
      intro, this.errorEl, ...this.sections.map((s) => s.element),
    ]);
    this.element.hidden = !options.panel;
    new Promise<void>((resolve) => afterNextFrame(resolve)).then(() => import('./on-screen')).then(({ SectionGate }) => {
      if (this.disposed) return;
      // Watches the sections, and what above them may change size and move them into view (the error).
      this.gate = new SectionGate(this.element, (s) => !s.element.hidden || this.sections.includes(s));
      for (const c of this.companions.values()) if (c.update) this.gate.observe(c.element);
    }, () => undefined);
  }

  /** A demo opens: its intro, and every section rebuilt for it. */
  open(demo: DemoDefinition<any>, state: DemoState): void {
    this.demo = demo;
    this.last = null;
    this.gate?.clear();
    this.partEl.textContent = this.opts.partTitle(demo.part);
    this.titleEl.textContent = demo.title;
    // The panel is the lab's landmark: named after its demo, so that several labs on a page differ.
    this.element.setAttribute('aria-label', `Demo panel: ${demo.title}`);
    this.explanationEl.textContent = demo.explanation;
    this.state = state;
    this.openCompanions(demo, state);
    for (const s of this.allSections()) s.open?.(demo, state);
  }

  /** The intro's part label again (the parts' titles arrived after the demo opened). */
  retitle(demo: DemoDefinition<any>): void {
    this.partEl.textContent = this.opts.partTitle(demo.part);
  }

  /**
   * What the companions shown for this state add to the demo's outputs (their
   * {@link PanelSection.contribute}; a throwing one is skipped). Called before {@link update}.
   */
  contribute(u: Pick<PanelUpdate, 'demo' | 'state' | 'result'>): PanelContribution[] {
    this.state = u.state;
    this.openCompanions(u.demo, u.state, true);
    const out: PanelContribution[] = [];
    for (const [name, s] of this.companions) {
      if (s.element.hidden || !s.contribute) continue;
      try {
        const c = s.contribute(u);
        if (c) out.push(c);
      } catch (e) {
        if (import.meta.env?.DEV) console.error(`companion panel "${name}" failed to contribute`, e);
      }
    }
    return out;
  }

  /**
   * Shows the results of an update in every section. During a `gesture` (a drag), a section out
   * of sight is left as it is, to be brought up to date by {@link catchUp}: when the gesture ends,
   * or as soon as it may come into view.
   */
  update(u: PanelUpdate, gesture = false): void {
    this.last = u;
    this.state = u.state;
    this.openCompanions(u.demo, u.state, true);
    const error = u.error ?? '';
    if (this.errorEl.textContent !== error) {
      this.errorEl.hidden = !error;
      this.errorEl.textContent = error;
    }
    for (const s of this.allSections()) if (s.update && !this.gate?.hold(s, u, gesture)) s.update(u);
  }

  /** Shows the last update in the sections a gesture left behind (see {@link update}). */
  catchUp(): void {
    this.gate?.catchUp();
  }

  /** The home page: nothing shown. */
  close(): void {
    this.demo = null;
    this.last = null;
    this.gate?.clear();
    this.openCompanions(null, {});
    for (const s of this.sections) s.close?.();
  }

  /**
   * The companion panel `name` once it has loaded (shown or not), else undefined — brought up to
   * date first if a drag left it behind out of sight (whoever asks for it reads the current state).
   */
  companion(name: string): PanelSection | undefined {
    this.catchUp();
    return this.companions.get(name);
  }

  /** Resolves when the formula is typeset and the fields are built for the last update (and Share & export and the companions being loaded or working are done). */
  async idle(): Promise<void> {
    this.catchUp();
    await this.shareLoad;
    await Promise.all(this.loading.values());
    await Promise.all([...this.companions.values()].filter((s) => !s.element.hidden).map((s) => s.idle?.()));
    await this.inputs.idle();
    await this.formula.idle();
  }

  dispose(): void {
    this.disposed = true;
    this.gate?.dispose();
    for (const s of [...this.sections, ...this.companions.values()]) s.dispose?.();
    this.formula.dispose();
  }

  /**
   * A companion the reader just turned on (the lens's toggle, far below it in the inputs) is
   * scrolled into view once laid out: shown above the part of the panel in sight, the panel
   * would keep the toggle in place and the companion would appear nowhere the reader looks.
   */
  private reveal(s: PanelSection): void {
    afterNextFrame(() => {
      if (!this.disposed && !s.element.hidden) s.element.scrollIntoView({ block: 'start' });
    });
  }

  /** The built-in sections and the companions the open demo asked for. */
  private allSections(): PanelSection[] {
    return [...this.sections, ...[...this.companions.values()].filter((s) => !s.element.hidden)];
  }

  /** Whether the companion `name` is shown for `demo` in `state`: the demo (or the lab, for every demo) asks for it and its condition (companions.ts), if any, holds. */
  private wants(name: string, demo: DemoDefinition<any> | null, state: DemoState): boolean {
    if (!demo || !(demo.panels?.includes(name) || this.opts.companions?.includes(name)) || !(name in COMPANIONS)) return false;
    return COMPANION_CONDITIONS[name]?.(state) ?? true;
  }

  /**
   * Shows the companions wanted for `demo` in `state` (loading each the first time), hides the
   * others. With `reopen` (an update, not a demo opening) a companion shown again is opened anew.
   */
  private openCompanions(demo: DemoDefinition<any> | null, state: DemoState, reopen = false): void {
    for (const [name, s] of this.companions) {
      const show = this.wants(name, demo, state);
      if (show && s.element.hidden && reopen && demo) {
        s.element.hidden = false;
        s.open?.(demo, state);
        if (name in COMPANION_CONDITIONS) this.reveal(s);
      } else if (s.element.hidden !== !show) s.element.hidden = !show;
    }
    for (const name of [...(demo ? this.opts.companions ?? [] : []), ...(demo?.panels ?? [])]) {
      if (!this.wants(name, demo, state) || this.companions.has(name) || this.loading.has(name)) continue;
      // A companion of every demo (the lab page's Tasks) loads after the first frame, like the
      // share panel: a deep link draws its demo before anything else is requested.
      const labWide = !demo?.panels?.includes(name);
      const load = labWide ? new Promise<void>((resolve) => afterNextFrame(resolve)).then(() => COMPANIONS[name]()) : COMPANIONS[name]();
      this.loading.set(name, load.then(({ createPanel }) => {
        if (this.disposed || this.companions.has(name)) return;
        const s = createPanel(this.opts.context);
        this.companions.set(name, s);
        if (s.update) this.gate?.observe(s.element);
        (s.placement === 'top' ? this.topSlot : this.companionSlot).append(s.element);
        const current = this.demo;
        s.element.hidden = !this.wants(name, current, this.state);
        if (current && !s.element.hidden) {
          s.open?.(current, this.state);
          if (this.last) s.update?.(this.last);
          if (reopen && name in COMPANION_CONDITIONS) this.reveal(s);
          // Its contribution to the scene and the readouts joins in a new round.
          if (s.contribute) this.opts.context.refresh?.();
        }
      }, (e: unknown) => {
        if (import.meta.env?.DEV) console.error(`companion panel "${name}" could not be loaded`, e);
      }).finally(() => this.loading.delete(name)));
    }
  }
}
