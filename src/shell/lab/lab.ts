/**
 * The lab: a headless editor of one demo's state that its parts subscribe to. One instance per
 * root element (a page may mount several; the one page-wide thing it touches is the task
 * checker's demo lookup, see demo-list.ts). It turns any DemoDefinition into a live page.
 *
 * Every change goes through {@link Lab.edit} (or undo, redo, a demo opening) into the session
 * (session.ts: the state, its history, the task's locks) and then {@link Lab.update}: the demo's
 * compute → draw → formula → readouts (run-demo.ts, guarded), what the companion panels add, and
 * one {@link Snapshot} published to every part — the scene, the handles, the scene's sentence, the
 * panel, the address bar, the toolbar, the task bar — then the change listeners. Parts that are
 * not needed for the first frame join later with the snapshot of that moment (parts.ts).
 */
import { isDemoCodeLoaded, loadDemoCode } from '../../demos/load';
import type { DemoDefinition } from '../../demos/types';
import type { WorldOptions } from '../../scene/world';
import { LabPage } from '../dom/lab-page';
import { LiveRegion } from '../dom/live-region';
import { Notice } from '../dom/notice';
import '../dom/styles.css';
import { linkTarget, AddressBar } from '../links/address-bar';
import { DEFAULT_LAYOUT, type CameraView, type EmbedLayout } from '../links/parse-link';
import type { PanelSection } from '../panel/panel-section';
import { Panels } from '../panel/panels';
import { HandleControl } from '../stage/handle-control';
import { Stage } from '../stage/stage';
import { loadStageParts, scenePart } from '../stage/stage-parts';
import { ActionTable, type ActionHost, type ActionName } from './actions';
import { withContributions } from './contributions';
import { DemoList } from './demo-list';
import { handleInputs } from './inputs';
import { LabEdits } from './lab-edits';
import { LabTasks, type TaskHost, type TaskOpening } from './lab-tasks';
import type { ChangeEvent, LabCore, LabOptions, SetStateResult, ShowOptions } from './lab-types';
import { nextFrame, Parts } from './parts';
import { errorText, runDemo } from './run-demo';
import { SceneDescription } from './scene-description';
import { DemoSession } from './session';
import type { Snapshot } from './snapshot';
import { copyState, describeRejections, type MutableState } from './state';

export type { ChangeEvent, LabOptions, SetStateResult } from './lab-types';

export class Lab implements LabCore, ActionHost, TaskHost {
  readonly root: HTMLElement;
  readonly layout: 'page' | 'embed';
  readonly options: EmbedLayout;
  readonly notice: Notice;
  readonly live: LiveRegion;
  readonly session = new DemoSession();
  readonly parts = new Parts();
  readonly actions = new ActionTable(this);
  readonly stage: Stage;
  readonly tasks: LabTasks;
  readonly catalogue: DemoList;
  /** What setState, the fields, Preset and Reset do (validated edits). */
  readonly edits = new LabEdits(this);
  readonly panels: Panels;
  readonly handles: HandleControl;
  readonly description: SceneDescription;
  /** Milliseconds of each update (compute + draw + formula + readouts + publishing the snapshot), the last 500. */
  readonly updateTimes: number[] = [];
  /** The last update split into the demo's own calls and the parts showing its snapshot (ms). */
  lastUpdate = { demo: 0, sync: 0 };
  private readonly page: LabPage;
  private readonly address: AddressBar;
  /** Demos whose deferred code could not be loaded, with the error the panel shows. */
  private readonly loadErrors = new Map<DemoDefinition<any>, string>();
  /** The camera as the framing of the demo last opened left it (null before one opened). */
  private framedCamera: CameraView | null = null;
  private readonly listeners = new Set<(e: ChangeEvent) => void>();
  private readonly abort = new AbortController();
  private disposed = false;

  constructor(root: HTMLElement, options: LabOptions) {
    this.root = root;
    this.layout = options.layout ?? 'page';
    const embedded = this.layout === 'embed';
    this.options = { ...DEFAULT_LAYOUT, ...options.embed };
    const urlSync = options.urlSync ?? true;
    const signal = this.abort.signal;
    root.classList.add('vgl');
    root.classList.toggle('vgl-embedded', embedded);
    root.classList.toggle('vgl-fill', options.fill ?? !embedded);
    root.classList.toggle('vgl-readonly', this.options.readonly);
    this.page = new LabPage(root, embedded, options.setTitle ?? urlSync, () => this.home({ push: true }));
    this.notice = new Notice(this.page.noticeHost);
    this.live = new LiveRegion(root);
    this.catalogue = new DemoList(options, this.page.homeView, (id) => this.pick(id), () => this.retitle());
    this.stage = new Stage(this.page.canvasHost);
    this.stage.cover([this.notice.element]);
    this.tasks = new LabTasks(this, options.features.tasks);
    this.description = new SceneDescription(this.live);
    this.page.canvasHost.after(this.description.element);
    const toolbarPlace = document.createComment('vgl-toolbar');
    this.page.stage.append(toolbarPlace);
    this.handles = new HandleControl(this, this.page.stage);
    this.panels = new Panels(this, options.features, (d) => this.catalogue.partTitle(d));
    this.page.demoView.append(this.panels.element);
    this.page.demoView.classList.toggle('vgl-no-panel', !this.options.panel);
    this.address = new AddressBar(this, urlSync, signal);
    // In the order they show a snapshot: the picture first, what is read about it after.
    for (const part of [scenePart(this.stage, this.handles), this.handles, this.description, this.panels, this.address]) this.parts.add(part);
    loadStageParts({
      lab: this, stageElement: this.page.stage, toolbarPlace, root, describedBy: this.description.element.id,
      activateOnClick: options.activateOnClick ?? embedded, framedCamera: () => this.framedCamera,
      handleAt: (x, y) => this.handles.handles?.handleAt(x, y) != null, signal,
    });
    options.features.drops?.(this, signal);
    this.actions.listen(options.globalKeys ?? true ? window : root, signal);
    this.catalogue.render();
  }

  // ---------------------------------------------------------------- what the parts read

  get snapshot(): Snapshot | null {
    return this.parts.snapshot;
  }
  get demoList(): readonly DemoDefinition<any>[] {
    return this.catalogue.all;
  }
  get demos(): readonly DemoDefinition<any>[] {
    return this.catalogue.all;
  }
  /** The current demo's id, or null on the home page. */
  get demoId(): string | null {
    return this.session.current?.id ?? null;
  }
  get currentDemo(): DemoDefinition<any> | null {
    return this.session.current;
  }
  get sceneView() {
    return this.stage.view;
  }
  get isDisposed(): boolean {
    return this.disposed;
  }
  get taskLink(): string | null {
    return this.tasks.linkParam;
  }
  get hasDemo(): boolean {
    return !!this.session.current;
  }
  get readonly(): boolean {
    return this.options.readonly;
  }
  get canUndo(): boolean {
    return this.session.canUndo;
  }
  get canRedo(): boolean {
    return this.session.canRedo;
  }
  get hasPreset(): boolean {
    return !!this.session.current?.preset;
  }

  // ---------------------------------------------------------------- what is shown

  /** Opens what the current URL hash says (call once after construction). */
  start(): void {
    if (this.address.enabled) this.followAddress(location.hash);
    else this.home();
  }

  /** Shows demo `id` with `state` (validated, merged over the defaults). Unknown id → the home page with a notice, and false. */
  show(id: string, opts: ShowOptions = {}): boolean {
    const demo = this.catalogue.find(id);
    const pending = this.catalogue.pending;
    if (!demo && pending) {
      // A deep link started with its own demo only: this one opens when the catalogue is in.
      void pending.then(() => this.show(id, opts));
      return true;
    }
    if (!demo) {
      const pre = opts.notice ? `${opts.notice} ` : '';
      this.home({ notice: `${pre}There is no demo called “${String(id).slice(0, 80)}”. Pick one below.` });
      return false;
    }
    this.commit(false);
    if (!opts.keepTask) this.tasks.stop();
    const { state, notes } = this.edits.opening(demo, opts.state);
    if (opts.notice) notes.unshift(opts.notice);
    const switching = this.session.current !== demo;
    this.session.open(demo, state);
    if (notes.length) this.notice.show(notes.join(' '));
    else this.notice.clear();
    this.page.showDemo(demo, this.catalogue.partTitle(demo), switching);
    if (switching) this.panels.element.scrollTop = 0;
    this.stage.open(demo.dim, switching, demo.view);
    this.update({ fit: true, open: true });
    this.framedCamera = this.stage.getCamera();
    this.loadDeferredCode(demo);
    if (opts.camera) this.setCamera(opts.camera);
    if (!opts.noAddress) this.address.write(opts.push ? 'push' : 'replace');
    return true;
  }

  /** The home page (the picker). */
  home(opts: { push?: boolean; notice?: string } = {}): void {
    this.commit(false);
    this.tasks.stop();
    this.session.close();
    this.parts.close();
    this.page.showHome();
    if (opts.notice) this.notice.show(opts.notice);
    else this.notice.clear();
    this.address.write(opts.push ? 'push' : 'replace');
    this.emit();
  }

  // ---------------------------------------------------------------- state

  /** A copy of the full state (null on the home page). */
  getState(): MutableState | null {
    return this.session.current ? copyState(this.session.state) : null;
  }

  setState(partial: unknown): SetStateResult {
    return this.edits.setState(partial);
  }

  editFields(values: MutableState, continuous: boolean): void {
    this.edits.fields(values, continuous);
  }

  /**
   * A user edit: `continuous` edits (drag, slider) are merged into one undo entry, closed by
   * {@link commit}; discrete edits get their own. Locked inputs are refused by the session.
   */
  edit(values: MutableState, continuous: boolean): readonly string[] {
    this.tasks.interrupt();
    const { changed, refused } = this.session.edit(values, continuous);
    if (!changed) return refused;
    this.update();
    if (!continuous) this.description.settle();
    return refused;
  }

  /** Ends a continuous edit (one undo entry for the whole gesture); then writes the URL. */
  commit(writeUrl = true): void {
    // What the gesture left out of sight in the panel is shown its last state.
    this.panels.catchUp();
    if (this.session.commit()) {
      this.refresh(); // the toolbar's undo button, and what waited for the gesture's end
      if (writeUrl) this.description.settle();
    }
    if (writeUrl) this.address.flush();
  }

  undo(): boolean {
    return this.travel(() => this.session.undo(), 'Undone');
  }

  redo(): boolean {
    return this.travel(() => this.session.redo(), 'Redone');
  }

  applyPreset(): void {
    this.edits.preset();
  }

  reset(): void {
    this.edits.reset();
  }

  /** Runs the update again for the same state (no undo entry, no change event, no address write). */
  refresh(): void {
    this.update({ quiet: true });
  }

  run(action: ActionName): boolean {
    return this.actions.run(action);
  }

  lock(names: ReadonlySet<string>): void {
    this.session.lock(names);
    this.refresh();
  }

  /**
   * After a state set from outside (setState, postMessage, a state file): when the picture no
   * longer fits the canvas, frame it again, from the same direction. The user's own drags and
   * fields never move the camera.
   */
  frameIfOutOfView(): void {
    const s = this.snapshot;
    if (!s) return;
    const points = this.handles.points(s);
    if (!this.stage.contentInView(s.drawables, points)) this.stage.fit(s.drawables, points);
  }

  // ---------------------------------------------------------------- view

  getWorld(): WorldOptions {
    return this.stage.world;
  }

  /** Shows the world right- / left-handed and y- / z-up (the math does not change). */
  setWorld(w: Partial<WorldOptions>): WorldOptions {
    const s = this.snapshot;
    if (this.stage.setWorld(w, s ? { dim: s.demo.dim, drawables: s.drawables, points: this.handles.points(s) } : null)) {
      this.refresh();
      this.address.write('replace');
    }
    return this.stage.world;
  }

  /** Frames every drawable and handle. */
  fitView(): void {
    const s = this.snapshot;
    if (s) this.stage.fit(s.drawables, this.handles.points(s));
  }

  /** The camera: position and orbit target (display coordinates), or null without a view. */
  getCamera(): CameraView | null {
    return this.session.current ? this.stage.getCamera() : null;
  }

  /** Puts the camera at a saved view (validated; false when refused or without a view). */
  setCamera(camera: unknown): boolean {
    return !!this.session.current && this.stage.setCamera(camera);
  }

  /** The companion panel `name` once it has loaded, else undefined. */
  companion(name: string): PanelSection | undefined {
    return this.panels.companion(name);
  }

  section<S extends PanelSection>(name: string): S | undefined {
    return this.panels.sections.get<S>(name);
  }

  on(event: 'change', fn: (e: ChangeEvent) => void): () => void {
    if (event !== 'change') throw new Error(`vectorLab.on: unknown event "${String(event)}" (only "change")`);
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Resolves when every part is idle: loaded, drawn, typeset, traced (after a move to a task's solution too). */
  async idle(): Promise<void> {
    await this.parts.idle();
    await this.stage.view?.idle();
  }

  /** Frees everything: listeners, timers, the GPU resources and the WebGL context itself. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.commit(false);
    this.abort.abort();
    this.address.dispose();
    this.tasks.dispose();
    this.parts.dispose();
    this.stage.dispose();
    this.root.replaceChildren();
    this.root.classList.remove('vgl', 'vgl-embedded', 'vgl-fill', 'vgl-readonly', 'vgl-active', 'vgl-drop-target');
    delete this.root.dataset.view;
    delete this.root.dataset.demo;
    this.listeners.clear();
  }

  // ---------------------------------------------------------------- the task seam's calls

  showForTask(id: string, opening: TaskOpening, opts: { camera?: unknown; push?: boolean }): void {
    this.show(id, { state: opening.state, notice: opening.notice, camera: opts.camera as CameraView | undefined, push: opts.push, keepTask: true, noAddress: true });
  }
  writeAddress(push: boolean): void {
    this.address.write(push ? 'push' : 'replace');
  }
  placeTaskBar(bar: HTMLElement): void {
    this.page.demoView.before(bar);
  }
  taskFailed(id: string, notice: string): void {
    this.show(id, { keepTask: true, notice });
  }

  /** Opens what the lab page's address says (back / forward, an edited hash, the first load). */
  followAddress(hash: string): void {
    this.commit(false); // must not write the old state over the new hash
    const target = linkTarget(hash, this.catalogue.all);
    const pending = this.catalogue.pending;
    if (target.kind === 'home' && target.unknown && pending) {
      void pending.then(() => this.followAddress(hash));
      return;
    }
    this.stage.world = target.world;
    if (target.kind === 'home') this.home({ notice: target.notice });
    else if (target.task !== undefined) this.tasks.open(target.id, target.task, target);
    else this.show(target.id, target);
  }

  // ---------------------------------------------------------------- internals

  /** Undo or redo: `step` moves the session; the lab shows it and says `said`. */
  private travel(step: () => boolean, said: string): boolean {
    this.commit();
    if (!step()) return false;
    this.update();
    this.live.announce(said);
    this.description.settle();
    return true;
  }

  /**
   * Runs the demo for the current state (with what the companion panels contribute) and
   * publishes the snapshot. `open`: a demo opened (every part rebuilds for it); `fit`: a new
   * picture; `quiet`: the state did not change (no change event, no address write).
   */
  update(opts: { fit?: boolean; quiet?: boolean; open?: boolean } = {}): void {
    const demo = this.session.current;
    if (!demo) return;
    const state = this.session.state;
    const t0 = performance.now();
    const run = runDemo(demo, state);
    const loadError = this.loadErrors.get(demo);
    const own = loadError ? { ...run, error: loadError } : run;
    const out = withContributions(own, this.panels.contribute({ demo, state, result: own.result }));
    const tDemo = performance.now();
    const locked = this.session.locked;
    const s: Snapshot = {
      demo, state, ...out, gesture: this.session.inGesture, fit: !!opts.fit, quiet: !!opts.quiet,
      canUndo: this.session.canUndo, canRedo: this.session.canRedo, locked, world: this.stage.world,
      handles: this.options.readonly ? [] : handleInputs(demo, state, locked),
    };
    if (opts.open) this.parts.open(s);
    else this.parts.publish(s);
    const t1 = performance.now();
    this.updateTimes.push(t1 - t0);
    if (this.updateTimes.length > 500) this.updateTimes.shift();
    this.lastUpdate = { demo: tDemo - t0, sync: t1 - tDemo };
    if (!opts.quiet) this.emit();
  }

  /**
   * Just after the demo's first frame, its deferred code (DemoDefinition.load); then the demo
   * runs again if it is still shown, now with its complete result. A failed load is the demo's
   * error in the panel (tried again the next time the demo is shown).
   */
  private loadDeferredCode(demo: DemoDefinition<any>): void {
    if (isDemoCodeLoaded(demo)) return;
    this.loadErrors.delete(demo);
    this.parts.track(nextFrame().then(() => loadDemoCode(demo)).catch((e: unknown) => {
      console.error(`Vector Geometry Lab: ${demo.id} could not load its code`, e);
      this.loadErrors.set(demo, `This demo could not load the rest of its code (a network problem?): ${errorText(e)}. Reload the page to try again.`);
    }).then(() => {
      if (!this.disposed && this.session.current === demo) this.refresh();
    }));
  }

  /** A card of the home page was picked: its demo opens, and the keyboard goes on from the scene. */
  private pick(id: string): void {
    this.show(id, { push: true });
    const canvas = this.stage.view?.canvas;
    if (canvas && this.session.current?.id === id) canvas.focus({ preventScroll: true });
  }

  /** The list of demos changed (the whole catalogue arrived): the open demo's titles follow. */
  private retitle(): void {
    const demo = this.session.current;
    if (!demo) return;
    this.page.retitle(demo, this.catalogue.partTitle(demo));
    this.panels.retitle(demo);
  }

  private emit(): void {
    const e: ChangeEvent = { demo: this.demoId, state: this.session.current ? copyState(this.session.state) : null };
    for (const fn of [...this.listeners]) {
      try {
        fn(e);
      } catch (err) {
        console.error('vectorLab change listener threw', err);
      }
    }
  }
}

export { describeRejections };
