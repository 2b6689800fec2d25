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
import type { DemoDefinition } from '../../demos/types';
import { LabPage } from '../dom/lab-page';
import { LiveRegion } from '../dom/live-region';
import { Notice } from '../dom/notice';
import '../dom/styles.css';
import { AddressBar } from '../links/address-bar';
import { DEFAULT_LAYOUT, type EmbedLayout } from '../links/parse-link';
import type { PanelSection } from '../panel/panel-section';
import { Panels } from '../panel/panels';
import { HandleControl } from '../stage/handle-control';
import { Stage } from '../stage/stage';
import { LabView } from '../stage/lab-view';
import { loadStageParts, scenePart } from '../stage/stage-parts';
import { ActionTable, type ActionHost, type ActionName } from './actions';
import { withContributions } from '../state/contributions';
import { DemoList } from './demo-list';
import { handleInputs } from '../state/inputs';
import { LabEdits } from './lab-edits';
import { LabTasks, type TaskHost } from './lab-tasks';
import type { ChangeEvent, LabCore, LabOptions, SetStateResult, ShowOptions } from './lab-types';
import { Navigation, type NavigationHost } from './navigation';
import { Parts } from './parts';
import { runDemo } from '../state/run-demo';
import { SceneDescription } from '../stage/scene-description';
import { DemoSession } from '../state/session';
import type { Snapshot } from './snapshot';
import { copyState, type MutableState } from '../state/state';

export type { ChangeEvent, LabOptions, SetStateResult } from './lab-types';

export class Lab implements LabCore, ActionHost, TaskHost, NavigationHost {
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
  readonly edits = new LabEdits(this); // setState, the fields, Preset and Reset (validated edits)
  readonly panels: Panels;
  readonly handles: HandleControl;
  readonly description: SceneDescription;
  /** Milliseconds of each update (compute + draw + formula + readouts + publishing the snapshot), the last 500. */
  readonly updateTimes: number[] = [];
  /** The last update split into the demo's own calls and the parts showing its snapshot (ms). */
  lastUpdate = { demo: 0, sync: 0 };
  readonly page: LabPage;
  readonly address: AddressBar;
  readonly view = new LabView(this); // the world, the camera, the framing
  readonly navigation: Navigation;
  private readonly listeners = new Set<(e: ChangeEvent) => void>();
  private readonly abort = new AbortController();
  private disposed = false;

  constructor(root: HTMLElement, options: LabOptions) {
    this.root = root;
    this.navigation = new Navigation(this, options.features.construct);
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
    this.catalogue = new DemoList(options, this.page.homeView, (id) => this.navigation.pick(id), () => this.navigation.retitle(),
      options.features.construct && (() => this.navigation.construct('', { push: true, focus: true })));
    this.stage = new Stage(this.page.canvasHost, this.options.preserveDrawingBuffer);
    this.stage.cover([this.notice.element]);
    this.tasks = new LabTasks(this, options.features.tasks, (bar) => this.page.demoView.before(bar));
    this.description = new SceneDescription(this.live);
    this.page.canvasHost.after(this.description.element);
    const toolbarPlace = document.createComment('vgl-toolbar');
    this.page.sceneArea.append(toolbarPlace);
    this.handles = new HandleControl(this, this.page.sceneArea);
    this.panels = new Panels(this, options.features, (d) => this.catalogue.partTitle(d));
    this.page.demoView.append(this.panels.element);
    this.page.demoView.classList.toggle('vgl-no-panel', !this.options.panel);
    this.address = new AddressBar(this, urlSync, signal);
    // In the order they show a snapshot: the picture first, what is read about it after.
    for (const part of [scenePart(this.stage, this.handles), this.handles, this.description, this.panels, this.address]) this.parts.add(part);
    loadStageParts({
      lab: this, stageElement: this.page.sceneArea, toolbarPlace, root, describedBy: this.description.element.id,
      activateOnClick: options.activateOnClick ?? embedded, framedCamera: () => this.navigation.framedCamera,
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
  /** The current demo's id, or null on the home page. */
  get demoId(): string | null {
    return this.session.current?.id ?? null;
  }
  get currentDemo(): DemoDefinition<any> | null {
    return this.session.current;
  }
  get isDisposed(): boolean {
    return this.disposed;
  }
  get taskLink(): string | null {
    return this.tasks.linkParam;
  }

  // ---------------------------------------------------------------- what is shown

  /** Opens what the current URL hash says (call once after construction). */
  start(): void {
    if (this.address.enabled) this.followAddress(location.hash);
    else this.home();
  }

  /** Shows demo `id` with `state` (validated, merged over the defaults). Unknown id → the home page with a notice, and false. */
  show(id: string, opts: ShowOptions = {}): boolean {
    return this.navigation.show(id, opts);
  }

  /** The home page (the picker). */
  home(opts: { push?: boolean; notice?: string } = {}): void {
    this.navigation.home(opts);
  }

  // ---------------------------------------------------------------- state

  /** A copy of the full state (null on the home page). */
  getState(): MutableState | null {
    return this.session.current ? copyState(this.session.state) : null;
  }

  setState(partial: unknown): SetStateResult {
    return this.edits.setState(partial);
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

  section<S extends PanelSection>(name: string): S | undefined {
    return this.panels.section<S>(name);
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

  /** The address changed from outside: open what it says. */
  followAddress(hash: string): void {
    this.navigation.followAddress(hash);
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
    const loadError = this.navigation.loadErrors.get(demo);
    const own = loadError ? { ...run, error: loadError } : run;
    const out = withContributions(own, this.panels.contribute({ demo, state, result: own.result }));
    const tDemo = performance.now();
    const locked = this.session.locked;
    const s: Snapshot = {
      demo, state, ...out, gesture: this.session.inGesture, fit: !!opts.fit, quiet: !!opts.quiet,
      canUndo: this.actions.overridden('undo') ?? this.session.canUndo, canRedo: this.actions.overridden('redo') ?? this.session.canRedo,
      locked, world: this.stage.world, handles: this.options.readonly ? [] : handleInputs(demo, state, locked),
    };
    if (opts.open) this.parts.open(s);
    else this.parts.publish(s);
    const t1 = performance.now();
    this.updateTimes.push(t1 - t0);
    if (this.updateTimes.length > 500) this.updateTimes.shift();
    this.lastUpdate = { demo: tDemo - t0, sync: t1 - tDemo };
    if (!opts.quiet) this.emit();
  }

  /** Tells the change listeners (each its own copy of the state). */
  emit(): void {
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

