/**
 * The lab controller: one instance per root element (no module-level state, so a page can mount
 * several). It owns the current demo and its state, the undo stack, the URL hash sync and the
 * panels, and turns ANY DemoDefinition into a live page: point / vector inputs become handles,
 * every input becomes a field, and each change runs compute → draw → formula → readouts →
 * scene sync, with every demo call guarded so a throwing demo shows a message, never a blank page.
 */
import { Vector3 } from 'three';
import type { Vec } from '../core/types';
import type { DemoDefinition, DemoState, FormulaView, InputSpec, Part, Readout, StateValue } from '../demos/types';
import type { Drawable } from '../scene/drawables';
import { tidy } from '../scene/drag';
import { HandleLayer, type HandleSpec } from '../scene/handles';
import { colorHex } from '../scene/palette';
import { SceneView } from '../scene/view';
import { drawableBounds } from '../scene/bounds';
import { DEFAULT_WORLD, type WorldOptions } from '../scene/world';
import { el } from '../ui/dom';
import { FormulaPanel } from '../ui/formula-panel';
import { GuiPanel } from '../ui/gui-panel';
import { HandleKeys } from '../ui/handle-keys';
import { LiveRegion } from '../ui/live-region';
import { Notice } from '../ui/notice';
import { buildPicker } from '../ui/picker';
import { ReadoutsPanel } from '../ui/readouts-panel';
import { Toolbar } from '../ui/toolbar';
import { acceptDrops, pickFile } from '../ui/export';
import { SharePanel } from '../ui/share';
import '../ui/styles.css';
import { formatNumber, formatTuple } from './format';
import { embedCode, exportJson, exportPng, importStateFile, pagesFromLocation, shareLink, type LinkPages } from './lab-io';
import { DEFAULT_LAYOUT, parseCamera, parseLink, type CameraView, type EmbedLayout } from './link-options';
import {
  copyState, copyValue, defaultState, describeRejections, handlePosition, sameState, validatePartial, valueForHandle,
  type MutableState, type Rejection,
} from './state';
import { UndoStack } from './undo';
import { formatHash } from './url-state';

export interface LabOptions {
  readonly demos: readonly DemoDefinition<any>[];
  readonly partTitles: Readonly<Record<Part, string>>;
  /** Keep `location.hash` in sync and follow it (the lab's own page). Default true. */
  readonly urlSync?: boolean;
  /** Undo / redo keys anywhere on the page, not only inside the root element. Default true. */
  readonly globalKeys?: boolean;
  /** Set document.title to the demo's title. Default: the value of urlSync. */
  readonly setTitle?: boolean;
  /**
   * 'page': the lab's own page (header, picker, full panel, share & export). 'embed': one demo
   * inside another page or an iframe — the scene and, per `embed`, the formula panel. Default 'page'.
   */
  readonly layout?: 'page' | 'embed';
  /** Layout options (panel, controls, readonly); they apply to either layout. */
  readonly embed?: Partial<EmbedLayout>;
  /** The lab fills the whole window (the lab page, embed.html). Default: layout === 'page'. */
  readonly fill?: boolean;
  /**
   * The wheel and touch gestures zoom / orbit only after a click or focus inside the lab, so a
   * page that embeds it keeps scrolling over it. Default: layout === 'embed'.
   */
  readonly activateOnClick?: boolean;
  /** Where share links point (URLs of the lab page and of embed.html). Default: from `location`. */
  readonly links?: { readonly lab: string; readonly embed: string };
}

/** What `on('change')` listeners receive. */
export interface ChangeEvent {
  readonly demo: string | null;
  readonly state: MutableState | null;
}

/** The outcome of a state change from outside (API, URL). */
export interface SetStateResult {
  readonly applied: readonly string[];
  readonly rejected: readonly Rejection[];
}

interface Outputs {
  drawables: readonly Drawable[];
  formula: FormulaView | null;
  readouts: Readonly<Record<string, Readout>>;
  error: string | null;
}

const URL_DELAY_MS = 200;

function message(e: unknown): string {
  if (e instanceof Error) return e.message || e.name;
  return String(e);
}

export class Lab {
  readonly root: HTMLElement;
  private demos: DemoDefinition<any>[];
  private readonly partTitles: Readonly<Record<Part, string>>;
  private readonly urlSync: boolean;
  private readonly setTitle: boolean;

  private current: DemoDefinition<any> | null = null;
  private state: MutableState = {};
  private world: WorldOptions = DEFAULT_WORLD;
  private readonly undoStack = new UndoStack();
  private gestureStart: MutableState | null = null;
  private outputs: Outputs = { drawables: [], formula: null, readouts: {}, error: null };
  private readonly listeners = new Set<(e: ChangeEvent) => void>();
  /** Milliseconds of each update (compute + draw + formula + readouts + scene sync), the last 500. */
  readonly updateTimes: number[] = [];
  /** The last update split into the demo's own calls and the scene sync (ms). */
  lastUpdate = { demo: 0, sync: 0 };
  private lastHash = '';
  private urlTimer = 0;

  // DOM
  private readonly homeView: HTMLElement;
  private readonly demoView: HTMLElement;
  private readonly stage: HTMLElement;
  private readonly canvasHost: HTMLElement;
  private readonly crumb: HTMLElement;
  private readonly titleEl: HTMLElement;
  private readonly partEl: HTMLElement;
  private readonly explanationEl: HTMLElement;
  private readonly errorEl: HTMLElement;
  private readonly presetButton: HTMLButtonElement;
  private readonly resetButton: HTMLButtonElement;
  readonly notice: Notice;
  readonly live: LiveRegion;
  private readonly toolbar: Toolbar;
  private readonly formulaPanel: FormulaPanel;
  private readonly readoutsPanel: ReadoutsPanel;
  readonly gui: GuiPanel;
  private readonly handleKeys: HandleKeys;
  private view: SceneView | null = null;
  private handles: HandleLayer | null = null;
  private viewError: string | null = null;
  /** The direction the camera looks from when the view is framed afresh (the demo's or its preset's `view`). */
  private viewHint: readonly number[] | undefined;
  private readonly abort = new AbortController();
  private readonly layout: 'page' | 'embed';
  readonly options: EmbedLayout;
  private readonly share: SharePanel | null = null;
  private readonly links: LinkPages | null;
  private readonly wheelHint: HTMLElement;
  /** False while an embed waits for a click or focus before taking wheel / touch gestures. */
  private active = true;
  private hintTimer = 0;
  private disposed = false;

  constructor(root: HTMLElement, options: LabOptions) {
    this.root = root;
    this.demos = [...options.demos];
    this.partTitles = options.partTitles;
    this.urlSync = options.urlSync ?? true;
    this.setTitle = options.setTitle ?? this.urlSync;
    this.layout = options.layout ?? 'page';
    const embedded = this.layout === 'embed';
    this.options = { ...DEFAULT_LAYOUT, ...options.embed };
    this.links = options.links ?? null;

    root.classList.add('vgl');
    root.classList.toggle('vgl-embedded', embedded);
    root.classList.toggle('vgl-fill', options.fill ?? !embedded);
    root.classList.toggle('vgl-readonly', this.options.readonly);
    root.replaceChildren();
    const brand = el('a', { class: 'vgl-brand', href: '#', text: 'Vector Geometry Lab' });
    brand.addEventListener('click', (e) => {
      if (e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey) return;
      e.preventDefault();
      this.home({ push: true });
    });
    this.crumb = el('span', { class: 'vgl-crumb' });
    const header = el('header', { class: 'vgl-header' }, [brand, this.crumb]);
    const noticeHost = el('div', { class: 'vgl-notice-host' });
    this.notice = new Notice(noticeHost);

    this.homeView = el('section', { class: 'vgl-home', 'aria-label': 'Demos' });

    this.canvasHost = el('div', { class: 'vgl-canvas-host' });
    this.stage = el('div', { class: 'vgl-stage' }, [this.canvasHost]);
    this.toolbar = new Toolbar(this.stage, {
      fit: () => this.fitView(),
      undo: () => this.undo(),
      redo: () => this.redo(),
      world: (w) => this.setWorld(w),
      changed: () => undefined,
    });
    this.handleKeys = new HandleKeys(this.stage, {
      nudge: (name, axis, steps) => this.nudge(name, axis, steps),
      focus: (name) => this.handles?.focus(name),
    });
    this.wheelHint = el('div', { class: 'vgl-wheel-hint', hidden: true, 'aria-hidden': 'true', text: 'Click the scene first to zoom with the wheel' });
    this.stage.append(this.wheelHint);

    this.partEl = el('p', { class: 'vgl-part-label' });
    this.titleEl = el('h1', { class: 'vgl-title' });
    this.explanationEl = el('p', { class: 'vgl-explanation' });
    this.errorEl = el('div', { class: 'vgl-error', role: 'alert', hidden: true });
    const formulaSection = el('section', { class: 'vgl-section', 'aria-label': 'Formula' }, [el('h2', { text: 'Formula' })]);
    this.formulaPanel = new FormulaPanel(formulaSection);
    const readoutSection = el('section', { class: 'vgl-section', 'aria-label': 'Values' }, [el('h2', { text: 'Values' })]);
    this.readoutsPanel = new ReadoutsPanel(readoutSection);
    this.presetButton = el('button', { type: 'button', class: 'vgl-button vgl-primary', 'data-action': 'preset' });
    this.resetButton = el('button', { type: 'button', class: 'vgl-button', text: 'Reset', title: 'Back to the default values', 'data-action': 'reset' });
    this.presetButton.addEventListener('click', () => this.applyPreset());
    this.resetButton.addEventListener('click', () => this.reset());
    const guiHost = el('div', { class: 'vgl-gui-host' });
    const inputSection = el('section', { class: 'vgl-section', 'aria-label': 'Inputs' }, [
      el('div', { class: 'vgl-buttons' }, [this.presetButton, this.resetButton]),
      guiHost,
    ]);
    inputSection.hidden = !this.options.controls || this.options.readonly;
    this.gui = new GuiPanel(guiHost, {
      edit: (name, value, continuous) => this.edit({ [name]: value }, continuous),
      commit: () => this.commit(),
    });
    const intro = el('div', { class: 'vgl-intro' }, [this.partEl, this.titleEl, this.explanationEl]);
    intro.hidden = embedded;
    const panel = el('aside', { class: 'vgl-panel', 'aria-label': 'Demo panel' }, [
      intro,
      this.errorEl,
      formulaSection,
      readoutSection,
      inputSection,
    ]);
    if (!embedded) {
      const shareSection = el('section', { class: 'vgl-section', 'aria-label': 'Share and export' }, [el('h2', { text: 'Share & export' })]);
      const pages = () => this.links ?? pagesFromLocation();
      const share = new SharePanel(shareSection, {
        link: () => shareLink(this, pages()),
        embedCode: () => embedCode(this, pages()),
        exportPng: () => void exportPng(this).then((t) => share.say(t)),
        exportJson: () => share.say(exportJson(this)),
        importFile: (f) => this.importFile(f),
        pickFile: () => pickFile((f) => this.importFile(f)),
      });
      this.share = share;
      panel.append(shareSection);
    }
    panel.hidden = !this.options.panel;
    this.demoView = el('section', { class: 'vgl-demo', hidden: true }, [this.stage, panel]);
    this.demoView.classList.toggle('vgl-no-panel', !this.options.panel);
    const main = el('div', { class: 'vgl-main' }, [noticeHost, this.homeView, this.demoView]);
    if (embedded) root.append(main);
    else root.append(header, main);
    this.live = new LiveRegion(root);

    const signal = this.abort.signal;
    const keyTarget: EventTarget = options.globalKeys ?? true ? window : root;
    keyTarget.addEventListener('keydown', (e) => this.onKey(e as KeyboardEvent), { signal });
    if (this.urlSync) {
      // hashchange only: it also fires on back / forward between our entries (they differ by
      // hash), after the URL changed; Chrome fires popstate for a fragment navigation before.
      window.addEventListener('hashchange', () => this.followHash(), { signal });
    }
    if (!embedded) acceptDrops(root, (f) => this.importFile(f), signal);
    if (options.activateOnClick ?? embedded) this.watchActivation(signal);
    this.renderPicker();
  }

  // ---------------------------------------------------------------- public

  /** The demos the lab knows, in order. */
  get demoList(): readonly DemoDefinition<any>[] {
    return this.demos;
  }

  /** The current demo's id, or null on the home page. */
  get demoId(): string | null {
    return this.current?.id ?? null;
  }

  get currentDemo(): DemoDefinition<any> | null {
    return this.current;
  }

  /** Opens what the current URL hash says (call once after construction). */
  start(): void {
    if (this.urlSync) this.applyHash(location.hash);
    else this.home();
  }

  /**
   * Shows demo `id` with `state` (validated, merged over the defaults). Unknown id → the home
   * page with a notice, and false.
   */
  show(id: string, opts: { state?: unknown; push?: boolean; notice?: string; camera?: CameraView } = {}): boolean {
    const demo = this.demos.find((d) => d.id === id);
    if (!demo) {
      const pre = opts.notice ? `${opts.notice} ` : '';
      this.home({ notice: `${pre}There is no demo called “${String(id).slice(0, 80)}”. Pick one below.` });
      return false;
    }
    this.commit(false);
    const state = defaultState(demo);
    const notes: string[] = opts.notice ? [opts.notice] : [];
    if (opts.state !== undefined) {
      const { values, rejected, clamped } = validatePartial(demo, opts.state);
      Object.assign(state, values);
      if (rejected.length) notes.push(`Ignored ${describeRejections(rejected)}.`);
      if (clamped.length) notes.push(`Clamped ${describeRejections(clamped, 'value')}.`);
    }
    const switching = this.current !== demo;
    this.current = demo;
    this.state = state;
    this.undoStack.clear();
    this.gestureStart = null;
    if (notes.length) this.notice.show(notes.join(' '));
    else this.notice.clear();

    this.homeView.hidden = true;
    this.demoView.hidden = false;
    this.root.dataset.view = 'demo';
    this.root.dataset.demo = demo.id;
    this.partEl.textContent = this.partTitles[demo.part] ?? '';
    this.titleEl.textContent = demo.title;
    this.explanationEl.textContent = demo.explanation;
    this.crumb.textContent = `${this.partTitles[demo.part] ?? ''} › ${demo.title}`;
    if (this.setTitle) document.title = `${demo.title} — Vector Geometry Lab`;
    this.presetButton.hidden = !demo.preset;
    this.presetButton.textContent = demo.preset?.label ?? '';
    this.presetButton.title = demo.preset ? `Load the notes' example: ${demo.preset.label}` : '';
    this.toolbar.setDim(demo.dim);
    this.toolbar.setWorld(this.world);
    if (this.options.controls && !this.options.readonly) this.gui.build(demo, this.state);
    else this.gui.destroy();

    this.ensureView();
    if (this.view) {
      if (switching) this.view.clear();
      this.view.setMode(demo.dim, this.world);
    }
    this.viewHint = demo.view;
    this.update({ fit: true });
    if (opts.camera) this.setCamera(opts.camera);
    if (this.layout === 'embed') {
      this.root.setAttribute('role', 'region');
      this.root.setAttribute('aria-label', `${demo.title} — Vector Geometry Lab`);
    }
    this.writeUrl(opts.push ? 'push' : 'replace');
    return true;
  }

  /** The home page (the picker). */
  home(opts: { push?: boolean; notice?: string } = {}): void {
    this.commit(false);
    this.current = null;
    this.state = {};
    this.undoStack.clear();
    this.view?.clear();
    this.handles?.set([]);
    this.gui.destroy();
    this.homeView.hidden = false;
    this.demoView.hidden = true;
    this.root.dataset.view = 'home';
    delete this.root.dataset.demo;
    this.crumb.textContent = '';
    if (this.setTitle) document.title = 'Vector Geometry Lab';
    if (opts.notice) this.notice.show(opts.notice);
    else this.notice.clear();
    this.writeUrl(opts.push ? 'push' : 'replace');
    this.emit();
  }

  /** A copy of the full state (null on the home page). */
  getState(): MutableState | null {
    return this.current ? copyState(this.state) : null;
  }

  /** Applies a partial state from outside (validated like the URL); one undo entry. */
  setState(partial: unknown): SetStateResult {
    if (!this.current) return { applied: [], rejected: [{ name: '(state)', reason: 'no demo is shown' }] };
    const { values, rejected } = validatePartial(this.current, partial);
    this.edit(values, false);
    return { applied: Object.keys(values), rejected };
  }

  /** Opens a state file (picked or dropped): see lab-io.ts. */
  private importFile(file: File): void {
    void importStateFile(this, file).then((t) => {
      if (t) this.share?.say(t);
    });
  }

  /** The camera: position and orbit target (display coordinates), or null without a view. */
  getCamera(): CameraView | null {
    const v = this.view;
    if (!v || !this.current) return null;
    const p = v.camera.position;
    const t = v.controls.target;
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z] };
  }

  /** Puts the camera at a saved view (validated; false when refused or without a view). */
  setCamera(camera: unknown): boolean {
    const v = this.view;
    const c = parseCamera(camera);
    if (!v || !this.current || !c.ok) return false;
    const { position, target } = c.value;
    v.controls.target.set(target[0], target[1], target[2]);
    v.camera.position.set(position[0], position[1], position[2]);
    v.camera.up.set(0, 1, 0);
    const dist = v.camera.position.distanceTo(v.controls.target);
    // The same clipping planes and zoom limits as SceneView.fit for this distance.
    v.camera.near = Math.max(dist / 500, 0.005);
    v.camera.far = dist * 20 + v.ctx.lineExtent * 4;
    v.camera.updateProjectionMatrix();
    v.controls.minDistance = Math.min(v.controls.minDistance, v.camera.near * 4);
    v.controls.maxDistance = Math.max(v.controls.maxDistance, dist * 4);
    v.controls.update();
    v.requestRender();
    for (const f of v.cameraListeners) f();
    return true;
  }

  /**
   * A user edit: `continuous` edits (drag, slider) are merged into one undo entry, closed by
   * {@link commit}; discrete edits get their own entry.
   */
  edit(values: MutableState, continuous: boolean): void {
    if (!this.current) return;
    const before = copyState(this.state);
    let changed = false;
    for (const [k, v] of Object.entries(values)) {
      if (!(k in this.state)) continue;
      const prev = this.state[k];
      if (Array.isArray(prev) && Array.isArray(v) ? prev.every((x, i) => x === v[i]) && prev.length === v.length : prev === v) continue;
      this.state[k] = copyValue(v);
      changed = true;
    }
    if (!changed) return;
    if (continuous) this.gestureStart ??= before;
    else {
      this.commit();
      this.undoStack.push(before);
    }
    this.update();
  }

  /** Ends a continuous edit (one undo entry for the whole gesture); then writes the URL. */
  commit(writeUrl = true): void {
    const start = this.gestureStart;
    this.gestureStart = null;
    if (start && this.current && !sameState(start, this.state)) {
      this.undoStack.push(start);
      this.toolbar.setUndo(this.undoStack.canUndo, this.undoStack.canRedo);
    }
    if (writeUrl) this.flushUrl();
  }

  undo(): boolean {
    this.commit();
    const s = this.undoStack.undo(this.state);
    if (!s) return false;
    this.state = s;
    this.update();
    this.live.announce('Undone');
    return true;
  }

  redo(): boolean {
    this.commit();
    const s = this.undoStack.redo(this.state);
    if (!s) return false;
    this.state = s;
    this.update();
    this.live.announce('Redone');
    return true;
  }

  applyPreset(): void {
    const demo = this.current;
    if (!demo?.preset) return;
    const next = defaultState(demo);
    Object.assign(next, validatePartial(demo, demo.preset.state).values);
    this.edit(next, false);
    // A preset is a new picture: frame it (its numbers may be far from the defaults).
    this.viewHint = demo.preset.view ?? demo.view;
    this.update({ fit: true });
    this.live.announce(`Loaded ${demo.preset.label}`);
  }

  reset(): void {
    if (!this.current) return;
    this.edit(defaultState(this.current), false);
    this.viewHint = this.current.view;
    this.update({ fit: true });
    this.live.announce('Reset to the defaults');
  }

  getWorld(): WorldOptions {
    return this.world;
  }

  /** Shows the world right- / left-handed and y- / z-up (the math does not change). */
  setWorld(w: Partial<WorldOptions>): WorldOptions {
    const next: WorldOptions = {
      handedness: w.handedness === 'left' || w.handedness === 'right' ? w.handedness : this.world.handedness,
      up: w.up === 'y' || w.up === 'z' ? w.up : this.world.up,
    };
    if (next.handedness === this.world.handedness && next.up === this.world.up) return this.world;
    this.world = next;
    this.toolbar.setWorld(next);
    if (this.current && this.view) {
      this.view.setMode(this.current.dim, next);
      this.view.fit(this.outputs.drawables, this.handlePoints(), true, this.viewHint);
    }
    this.writeUrl('replace');
    return next;
  }

  /** Frames every drawable and handle. */
  fitView(): void {
    if (this.view && this.current) this.view.fit(this.outputs.drawables, this.handlePoints());
  }

  /** The current readouts as plain JSON (copies; numbers stay numbers, even NaN). */
  readouts(): Record<string, number | number[] | null> | null {
    if (!this.current) return null;
    const out: Record<string, number | number[] | null> = {};
    for (const [k, v] of Object.entries(this.outputs.readouts)) {
      out[k] = v === null || v === undefined ? null : typeof v === 'number' ? v : [...v];
    }
    return out;
  }

  formula(): FormulaView | null {
    return this.current ? this.outputs.formula : null;
  }

  drawables(): readonly Drawable[] {
    return this.current ? this.outputs.drawables : [];
  }

  /** The error the demo raised in its last update, or null. */
  error(): string | null {
    return this.current ? this.outputs.error ?? this.viewError : null;
  }

  /** Every handle's screen position (CSS pixels, relative to the viewport). */
  handleScreenPositions(): { name: string; x: number; y: number; visible: boolean }[] {
    return this.handles?.screenPositions() ?? [];
  }

  /** ms of each KaTeX typesetting pass. */
  get typesetTimes(): readonly number[] {
    return this.formulaPanel.typesetTimes;
  }

  get sceneView(): SceneView | null {
    return this.view;
  }

  on(event: 'change', fn: (e: ChangeEvent) => void): () => void {
    if (event !== 'change') throw new Error(`vectorLab.on: unknown event "${String(event)}" (only "change")`);
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Resolves when the scene has been drawn and the formula typeset for the current state. */
  async idle(): Promise<void> {
    await this.formulaPanel.idle();
    await this.view?.idle();
  }

  /** Adds a demo at run time (tests, later embeds). Replaces one with the same id. */
  registerDemo(demo: DemoDefinition<any>): void {
    this.demos = this.demos.filter((d) => d.id !== demo.id).concat([demo]);
    this.renderPicker();
  }

  /** Frees everything: listeners, timers, the GPU resources and the WebGL context itself. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.commit(false);
    this.abort.abort();
    window.clearTimeout(this.urlTimer);
    window.clearTimeout(this.hintTimer);
    this.handles?.dispose();
    const renderer = this.view?.renderer;
    this.view?.dispose();
    // dispose() frees three.js's GPU objects; the context itself is freed only when lost (else
    // the browser keeps it until garbage collection, and ~16 live contexts evict the oldest).
    renderer?.forceContextLoss();
    this.view = null;
    this.handles = null;
    this.gui.destroy();
    this.formulaPanel.dispose();
    this.root.replaceChildren();
    this.root.classList.remove('vgl', 'vgl-embedded', 'vgl-fill', 'vgl-readonly', 'vgl-active', 'vgl-drop-target');
    delete this.root.dataset.view;
    delete this.root.dataset.demo;
    this.listeners.clear();
  }

  get isDisposed(): boolean {
    return this.disposed;
  }

  // ---------------------------------------------------------------- update

  private ensureView(): void {
    if (this.view || this.viewError) return;
    try {
      this.view = new SceneView(this.canvasHost);
    } catch (e) {
      this.viewError = `The 3D view could not start (WebGL unavailable: ${message(e)}). The formulas and values still work.`;
      this.canvasHost.append(el('p', { class: 'vgl-error vgl-no-webgl', text: this.viewError }));
      return;
    }
    this.setActive(this.active);
    if (this.options.readonly) return; // camera only: no handles to drag
    this.handles = new HandleLayer(this.view, {
      start: () => {
        this.commit();
        this.gestureStart = copyState(this.state);
      },
      move: (name, p) => this.moveHandle(name, p),
      end: (name, cancelled) => {
        if (cancelled && this.gestureStart) {
          this.state = this.gestureStart;
          this.gestureStart = null;
          this.update();
          this.live.announce(`Drag of ${name} cancelled`);
        } else {
          this.commit();
          this.announceHandle(name);
        }
      },
    }, { mode: () => this.toolbar.mode, snap: () => this.toolbar.snap });
  }

  /** Runs the demo for the current state and shows the results everywhere. */
  private update(opts: { fit?: boolean } = {}): void {
    const demo = this.current;
    if (!demo) return;
    const t0 = performance.now();
    const out = this.runDemo(demo);
    this.outputs = out;
    const tDemo = performance.now();
    const view = this.view;
    if (view) {
      if (opts.fit) view.setUnit(unitFor(out.drawables, this.handlePoints()));
      view.sync(out.drawables);
      this.handles?.set(this.handleSpecs());
      if (opts.fit) view.fit(out.drawables, this.handlePoints(), true, this.viewHint);
    }
    const t1 = performance.now();
    this.updateTimes.push(t1 - t0);
    if (this.updateTimes.length > 500) this.updateTimes.shift();
    this.lastUpdate = { demo: tDemo - t0, sync: t1 - tDemo };

    this.errorEl.hidden = !out.error;
    this.errorEl.textContent = out.error ?? '';
    this.formulaPanel.show(out.formula);
    this.readoutsPanel.show(out.readouts);
    this.gui.refresh(this.state);
    this.handleKeys.set(this.options.readonly ? [] : this.handleInputs().map((i) => ({
      name: i.name, description: i.description, position: handlePosition(demo, i, this.state),
    })), demo.dim);
    this.toolbar.setUndo(this.undoStack.canUndo || this.gestureStart !== null, this.undoStack.canRedo);
    this.scheduleUrl();
    this.emit();
  }

  private runDemo(demo: DemoDefinition<any>): Outputs {
    const state = this.state as DemoState;
    const out: Outputs = { drawables: [], formula: null, readouts: {}, error: null };
    let result: unknown;
    try {
      result = demo.compute(state);
    } catch (e) {
      out.error = `This demo failed to compute its result: ${message(e)}`;
      this.logDemoError(demo, 'compute', e);
      return out;
    }
    const errors: string[] = [];
    try {
      const d = demo.draw(state, result);
      out.drawables = Array.isArray(d) ? d : [];
    } catch (e) {
      errors.push(`draw: ${message(e)}`);
      this.logDemoError(demo, 'draw', e);
    }
    try {
      const f = demo.formula(state, result);
      out.formula = f && Array.isArray(f.lines) ? f : { lines: [] };
    } catch (e) {
      errors.push(`formula: ${message(e)}`);
      this.logDemoError(demo, 'formula', e);
    }
    try {
      const r = demo.readouts(state, result);
      out.readouts = r && typeof r === 'object' ? r : {};
    } catch (e) {
      errors.push(`readouts: ${message(e)}`);
      this.logDemoError(demo, 'readouts', e);
    }
    if (errors.length) out.error = `This demo raised an error (${errors.join('; ')}).`;
    return out;
  }

  private logDemoError(demo: DemoDefinition<any>, where: string, e: unknown): void {
    // Shown in the panel; in development also in the console, with its stack.
    if (import.meta.env?.DEV) console.error(`[${demo.id}] ${where}() threw`, e);
  }

  // ---------------------------------------------------------------- handles

  private handleInputs(): InputSpec[] {
    const state = this.state as DemoState;
    const inactive = (i: InputSpec) => {
      try {
        return i.inactive?.(state) === true;
      } catch {
        return false; // a throwing declaration keeps its handle
      }
    };
    return this.current ? this.current.inputs.filter((i) => (i.kind === 'point' || i.kind === 'vector') && !inactive(i)) : [];
  }

  private handleSpecs(): HandleSpec[] {
    const demo = this.current!;
    const specs: HandleSpec[] = [];
    for (const i of this.handleInputs()) {
      const p = handlePosition(demo, i, this.state);
      if (!p) continue;
      const color = i.kind === 'point' || i.kind === 'vector' ? i.color : undefined;
      const vector = i.kind === 'vector' && Array.isArray(this.state[i.name]) ? this.state[i.name] as Vec : undefined;
      specs.push({ name: i.name, position: p, color: colorHex(color, 'input'), title: `${i.name} — ${i.description}`, vector });
    }
    return specs;
  }

  private handlePoints(): Vector3[] {
    if (this.options.readonly) return [];
    return this.handleSpecs().map((s) => new Vector3(s.position[0], s.position[1], s.position[2] ?? 0));
  }

  private moveHandle(name: string, p: Vector3): void {
    const demo = this.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    const value = valueForHandle(demo, input, this.state, [p.x, p.y, p.z], tidy);
    this.edit({ [name]: value }, true);
  }

  private nudge(name: string, axis: 0 | 1 | 2, steps: number): void {
    const demo = this.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input || axis >= demo.dim) return;
    const v = this.state[name];
    if (!Array.isArray(v)) return;
    const step = this.toolbar.snap > 0 ? this.toolbar.snap : 0.1;
    const next = [...v];
    next[axis] = tidy(next[axis] + steps * step);
    this.edit({ [name]: next }, false);
    this.announceHandle(name);
  }

  private announceHandle(name: string): void {
    const demo = this.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    const v = this.state[name];
    const pos = handlePosition(demo, input, this.state);
    const what = Array.isArray(v) ? formatTuple(v) : String(v);
    const tip = input.kind === 'vector' && pos ? `, tip at ${formatTuple(pos)}` : '';
    this.live.announce(`${name} (${input.description}) = ${what}${tip}`);
  }

  // ---------------------------------------------------------------- keys

  private onKey(e: KeyboardEvent): void {
    if (!this.current || e.defaultPrevented || this.options.readonly) return;
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const k = e.key.toLowerCase();
    if (k === 'z' && !e.shiftKey) {
      e.preventDefault();
      this.undo();
    } else if ((k === 'z' && e.shiftKey) || (k === 'y' && !e.shiftKey)) {
      e.preventDefault();
      this.redo();
    }
  }

  // ---------------------------------------------------------------- URL

  private applyHash(hash: string): void {
    const p = parseLink(hash, 'lab');
    const notes: string[] = [];
    const ignored = [...p.worldErrors, ...p.problems];
    if (ignored.length) notes.push(`Ignored ${ignored.join(', ')}.`);
    this.world = { ...DEFAULT_WORLD, ...p.world };
    this.toolbar.setWorld(this.world);
    if (!p.demo) {
      this.home({ notice: notes.join(' ') || undefined });
      return;
    }
    if (!this.demos.some((d) => d.id === p.demo)) {
      this.home({ notice: `The link asks for a demo called “${p.demo.slice(0, 80)}”, which does not exist. Pick one below.` });
      return;
    }
    if (p.stateError) notes.push(`The link's state could not be read (${p.stateError}); showing the default values.`);
    this.show(p.demo, { state: p.stateError ? undefined : p.state, notice: notes.join(' ') || undefined, camera: p.camera });
  }

  private followHash(): void {
    const hash = location.hash;
    if (hash === this.lastHash) return;
    this.commit(false); // must not write the old state over the new hash
    this.applyHash(hash);
  }

  private currentHash(): string {
    return this.current ? formatHash(this.current.id, this.state, this.world) : '';
  }

  private scheduleUrl(): void {
    if (!this.urlSync || this.urlTimer) return;
    // Trailing, throttled: a drag does not call replaceState at pointer rate.
    this.urlTimer = window.setTimeout(() => this.flushUrl(), URL_DELAY_MS);
  }

  private flushUrl(): void {
    window.clearTimeout(this.urlTimer);
    this.urlTimer = 0;
    if (this.urlSync) this.writeUrl('replace');
  }

  private writeUrl(mode: 'push' | 'replace'): void {
    if (!this.urlSync) return;
    window.clearTimeout(this.urlTimer);
    this.urlTimer = 0;
    const hash = this.currentHash();
    const url = hash ? hash : location.pathname + location.search;
    if (hash === this.lastHash && (hash !== '' || location.hash === '')) return;
    this.lastHash = hash;
    try {
      if (mode === 'push') history.pushState(null, '', url);
      else history.replaceState(null, '', url);
    } catch {
      /* e.g. a sandboxed frame: the lab still works without the URL */
    }
  }

  // ---------------------------------------------------------------- activation

  /**
   * Embeds: until the user clicks or focuses inside, the wheel and one-finger touch scroll the
   * page as if the lab were not there (OrbitControls only calls preventDefault when zoom is on).
   */
  private watchActivation(signal: AbortSignal): void {
    this.active = false;
    const root = this.root;
    root.addEventListener('pointerdown', () => this.setActive(true), { capture: true, signal });
    root.addEventListener('focusin', () => this.setActive(true), { signal });
    root.addEventListener('focusout', (e) => {
      const next = (e as FocusEvent).relatedTarget as Node | null;
      if (!next || !root.contains(next)) this.setActive(false);
    }, { signal });
    document.addEventListener('pointerdown', (e) => {
      if (!root.contains(e.target as Node)) this.setActive(false);
    }, { capture: true, signal });
    window.addEventListener('blur', () => this.setActive(false), { signal });
    this.stage.addEventListener('wheel', () => {
      if (this.active || !this.view) return;
      this.wheelHint.hidden = false;
      window.clearTimeout(this.hintTimer);
      this.hintTimer = window.setTimeout(() => (this.wheelHint.hidden = true), 1400);
    }, { passive: true, signal });
  }

  private setActive(on: boolean): void {
    this.active = on;
    this.root.classList.toggle('vgl-active', on);
    if (on) this.wheelHint.hidden = true;
    const v = this.view;
    if (!v) return;
    v.controls.enableZoom = on;
    // While inactive a touch pans the page; the first tap activates (touch-action is read at touchstart).
    v.canvas.style.touchAction = on ? 'none' : 'pan-x pan-y';
  }

  // ---------------------------------------------------------------- misc

  private emit(): void {
    const e: ChangeEvent = { demo: this.demoId, state: this.current ? copyState(this.state) : null };
    for (const fn of [...this.listeners]) {
      try {
        fn(e);
      } catch (err) {
        console.error('vectorLab change listener threw', err);
      }
    }
  }

  private renderPicker(): void {
    buildPicker(this.homeView, {
      demos: this.demos,
      partTitles: this.partTitles,
      onPick: (id) => this.show(id, { push: true }),
    });
  }
}

/** The length unit of a demo's picture: 1 for the usual few-units scenes, scaled otherwise. */
function unitFor(drawables: readonly Drawable[], points: readonly Vector3[]): number {
  const box = drawableBounds(drawables);
  for (const p of points) box.expandByPoint(p);
  if (box.isEmpty()) return 1;
  const r = Math.max(box.max.length(), box.min.length(), box.max.distanceTo(box.min) / 2);
  if (!Number.isFinite(r)) return 1;
  if (r < 2.5) return Math.max(0.3, r / 2.5);
  if (r <= 9) return 1;
  return r / 9;
}

export { formatNumber };
export type { StateValue };
