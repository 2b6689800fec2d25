/**
 * The panel's inputs section: the preset and reset buttons, and the demo's fields (lil-gui,
 * gui-panel.ts). lil-gui is loaded lazily, after the first frame of the first demo has been
 * drawn, so a deep link draws its scene before it downloads the fields; once it is loaded,
 * fields are built at once for every demo opened.
 */
import type { DemoDefinition, DemoState, StateValue } from '../../demos/types';
import { afterNextFrame, el } from '../dom/dom';
import type { GuiPanel } from './gui-panel';
import type { PanelSection, PanelUpdate } from './panel-section';

type GuiModule = typeof import('./gui-panel');

let guiModule: Promise<GuiModule> | null = null;
/** Loads gui-panel.ts (and lil-gui) once per page, after a frame. */
function loadGui(): Promise<GuiModule> {
  guiModule ??= new Promise<void>((resolve) => afterNextFrame(resolve)).then(() => import('./gui-panel'));
  return guiModule;
}

export interface InputsCallbacks {
  edit(name: string, value: StateValue, continuous: boolean): void;
  commit(): void;
  preset(): void;
  reset(): void;
}

export class InputsSection implements PanelSection {
  readonly element: HTMLElement;
  private readonly presetButton: HTMLButtonElement;
  private readonly host: HTMLElement;
  private gui: GuiPanel | null = null;
  private module: GuiModule | null = null;
  /** What the fields should show: the open demo and its latest state (null: none). */
  private wanted: { demo: DemoDefinition<any>; state: DemoState } | null = null;
  private loading: Promise<void> | null = null;
  private disposed = false;
  /** The inputs a task locks (kept for fields built later). */
  private locked: ReadonlySet<string> = new Set();

  /** `editable` false (controls=none, readonly): the section stays hidden and lil-gui is never loaded. */
  constructor(private readonly cb: InputsCallbacks, private readonly editable: boolean) {
    this.presetButton = el('button', { type: 'button', class: 'vgl-button vgl-primary', 'data-action': 'preset' });
    const resetButton = el('button', { type: 'button', class: 'vgl-button', text: 'Reset', title: 'Back to the default values', 'data-action': 'reset' });
    this.presetButton.addEventListener('click', () => cb.preset());
    resetButton.addEventListener('click', () => cb.reset());
    this.host = el('div', { class: 'vgl-gui-host' });
    this.element = el('section', { class: 'vgl-section', role: 'group', 'aria-label': 'Inputs' }, [
      el('div', { class: 'vgl-buttons' }, [this.presetButton, resetButton]),
      this.host,
    ]);
    this.element.hidden = !editable;
  }

  /** Messages under number fields that refused bad text (field → message). */
  get errors(): ReadonlyMap<string, string> {
    return this.gui?.errors ?? new Map();
  }

  open(demo: DemoDefinition<any>, state: DemoState): void {
    this.presetButton.hidden = !demo.preset;
    this.presetButton.textContent = demo.preset?.label ?? '';
    this.presetButton.title = demo.preset ? `Load the notes' example: ${demo.preset.label}` : '';
    if (!this.editable) return;
    this.wanted = { demo, state };
    if (this.module) this.build();
    else this.loading ??= loadGui().then((m) => {
      this.module = m;
      this.build();
    }, () => {
      /* offline without the chunk: the scene, the formula and the values still work */
    });
  }

  update(u: PanelUpdate): void {
    if (this.wanted) this.wanted = { demo: u.demo, state: u.state };
    this.gui?.refresh(u.state);
  }

  close(): void {
    this.wanted = null;
    this.gui?.destroy();
  }

  dispose(): void {
    this.disposed = true;
    this.close();
  }

  /** Disables the fields of `names` (a task's locked inputs), now or once the fields are built. */
  setLocked(names: ReadonlySet<string>): void {
    this.locked = names;
    this.gui?.setLocked(names);
  }

  /** Resolves when the fields of the open demo are built (at once when there are none to build). */
  async idle(): Promise<void> {
    if (this.wanted && !this.module) await this.loading;
  }

  private build(): void {
    const m = this.module;
    if (!m || this.disposed || !this.wanted) return;
    this.gui ??= new m.GuiPanel(this.host, { edit: this.cb.edit, commit: this.cb.commit });
    this.gui.build(this.wanted.demo, this.wanted.state);
    this.gui.setLocked(this.locked);
  }
}
