/**
 * The lab: one instance per root element, so a page can mount several. A lab keeps its state on
 * the instance; the one page-wide thing it touches is the task checker's demo lookup
 * (src/tasks/demo-lookup.ts), a module-level registry in which every lab registers the demos it
 * shows, so that the task functions find a demo by its id.
 * It turns ANY DemoDefinition into a live page by composing the shell's parts, each with one job:
 *
 * - {@link DemoSession} (session.ts): the open demo, its state, undo / redo;
 * - {@link Stage} (stage.ts): the scene view, framing, the camera, the world options;
 * - {@link HandleControl} (handle-control.ts): handles, drags, keyboard nudges, announcements;
 * - {@link Panels} (panels.ts): intro, formula, values, companions, inputs, share & export;
 * - {@link UrlSync} (address-bar.ts): the address bar; {@link Activation} (activation.ts): embeds
 *   that leave the page's scrolling alone until used, {@link CameraControl}
 *   (camera-control.ts): the camera keys and buttons, and the toolbar with its help
 *   (shell/stage/toolbar-slot.ts) — all three loaded just after the first frame;
 * - {@link TaskSlot} (task-slot.ts): the task being worked on, if any — the task bar
 *   above the figure, and the inputs it locks; its machinery (task-control.ts) is loaded the
 *   first time a task is opened.
 *
 * Every change runs {@link Lab.update}: the demo's compute → draw → formula → readouts
 * (run-demo.ts, guarded), then the scene, the handles and the panels.
 */
import { isDemoCodeLoaded, loadDemoCode } from '../../demos/load';
import type { DemoDefinition, FormulaView, Part, StateValue } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';
import type { SceneView } from '../../scene/view';
import type { WorldOptions } from '../../scene/world';
import { LiveRegion } from '../dom/live-region';
import { afterNextFrame } from '../dom/dom';
import type { PanelSection } from '../panel/panel-section';
import { Notice } from '../dom/notice';
import { buildPicker } from '../dom/picker';
import { ToolbarSlot } from '../stage/toolbar-slot';
import '../dom/styles.css';
import type { Activation } from '../stage/activation';
import type { CameraControl } from '../stage/camera-control';
import { withContributions } from './contributions';
import { HandleControl } from '../stage/handle-control';
import type { LinkPages } from '../../surfaces/page/share-actions';
import type { Catalogue } from './catalogue';
import type { ChangeEvent, LabCore, LabOptions, OpenTaskOptions, SetStateResult, ShowOptions } from './lab-types';
import { DEFAULT_LAYOUT, taskHashPart, type CameraView, type EmbedLayout } from '../links/parse-link';
import { Panels } from '../panel/panels';
import { SceneDescription, sceneSentence } from './scene-description';
import { errorText, NO_OUTPUTS, plainReadouts, runDemo, type DemoOutputs } from './run-demo';
import { DemoSession } from './session';
import { buildSkeleton, listenHistoryKeys, type Skeleton } from '../dom/lab-page';
import { Stage } from '../stage/stage';
import { copyState, defaultState, describeRejections, sameValue, validatePartial, type MutableState } from './state';
import { registerTaskDemos } from '../../tasks/demo-lookup';
import type { TaskControl } from '../../features/tasks/task-control';
import { TaskSlot, type TaskModule, type TaskSource } from './task-slot';
import { linkTarget, UrlSync } from '../links/address-bar';

export type { ChangeEvent, LabOptions, SetStateResult } from './lab-types';

export class Lab implements LabCore {
  readonly root: HTMLElement;
  readonly options: EmbedLayout;
  readonly notice: Notice;
  readonly live: LiveRegion;
  /** Milliseconds of each update (compute + draw + formula + readouts + scene sync), the last 500. */
  readonly updateTimes: number[] = [];
  /** The last update split into the demo's own calls and the scene sync (ms). */
  lastUpdate = { demo: 0, sync: 0 };

  private demos: DemoDefinition<any>[];
  private partTitles: Readonly<Partial<Record<Part, string>>>;
  /** Demos added at run time (registerDemo): kept when the catalogue is replaced. */
  private readonly added: DemoDefinition<any>[] = [];
  /** The rest of the catalogue, while it is still loading after a deep link. */
  private pendingCatalogue: Promise<void> | null = null;
  private readonly setTitle: boolean;
  private readonly layout: 'page' | 'embed';
  private readonly links: LinkPages | null;
  private readonly dom: Skeleton;
  private readonly session = new DemoSession();
  private readonly stage: Stage;
  /** The toolbar and the help (toolbar-slot.ts): loaded just after the first frame. */
  private readonly toolbar: ToolbarSlot;
  private readonly handles: HandleControl;
  /** The scene's text alternative, read out when the state settles. */
  private readonly description: SceneDescription;
  /** The camera keys and buttons (camera-control.ts): loaded after the first frame, null until then. */
  private camera: CameraControl | null = null;
  private readonly panels: Panels;
  private readonly url: UrlSync;
  /** Embeds leave the page's scrolling alone until used (activation.ts): loaded after the first frame, null until then. */
  private activation: Activation | null = null;
  /** Those three being loaded (idle() waits for them). */
  private readonly afterFirstFrame: Promise<void>;
  /** The task being worked on, if any. */
  readonly tasks: TaskSlot;
  /** Demos' deferred code being loaded after their first frame (DemoDefinition.load; idle() waits for it), and the loads that failed. */
  private loading: Promise<unknown> = Promise.resolve();
  private readonly loadErrors = new Map<DemoDefinition<any>, string>();
  private outputs: DemoOutputs = NO_OUTPUTS;
  /** The camera as the framing of the demo last opened left it (null before one opened). */
  private framedCamera: CameraView | null = null;
  private readonly listeners = new Set<(e: ChangeEvent) => void>();
  private readonly abort = new AbortController();
  private disposed = false;

  /** `options.tasks`: where the task machinery comes from (task-slot.ts). */
  constructor(root: HTMLElement, options: LabOptions & { readonly tasks: TaskSource }) {
    this.root = root;
    this.demos = [...options.demos];
    registerTaskDemos(this.demos); // the task functions find demos by id (src/tasks/demo-lookup.ts)
    this.partTitles = options.partTitles;
    const urlSync = options.urlSync ?? true;
    this.setTitle = options.setTitle ?? urlSync;
    this.layout = options.layout ?? 'page';
    const embedded = this.layout === 'embed';
    this.options = { ...DEFAULT_LAYOUT, ...options.embed };
    this.links = options.links ?? null;
    const signal = this.abort.signal;

    root.classList.add('vgl');
    root.classList.toggle('vgl-embedded', embedded);
    root.classList.toggle('vgl-fill', options.fill ?? !embedded);
    root.classList.toggle('vgl-readonly', this.options.readonly);
    this.dom = buildSkeleton(root, embedded, () => this.home({ push: true }));
    this.notice = new Notice(this.dom.noticeHost);
    this.live = new LiveRegion(root);

    this.tasks = new TaskSlot({
      current: () => this.session.current,
      state: () => this.session.state,
      edit: (values, continuous) => this.edit(values, continuous),
      commit: () => this.commit(),
      locksChanged: () => this.applyLocks(),
      place: (bar) => this.dom.demoView.before(bar),
    }, options.tasks, signal);

    this.stage = new Stage(this.dom.canvasHost);
    this.description = new SceneDescription(this.live);
    this.dom.canvasHost.after(this.description.element);
    this.toolbar = new ToolbarSlot(this.dom.stage, {
      fit: () => this.fitView(),
      undo: () => this.undo(),
      redo: () => this.redo(),
      world: (w) => this.setWorld(w),
      changed: () => undefined,
      camera: (c) => void this.camera?.run(c),
    });
    this.handles = new HandleControl({
      session: this.session,
      stage: this.stage,
      toolbar: this.toolbar,
      live: this.live,
      readonly: this.options.readonly,
      edit: (values, continuous) => this.edit(values, continuous),
      commit: () => this.commit(),
      refresh: () => this.update(),
      locked: () => this.tasks.locked,
    }, this.dom.stage);
    this.stage.whenCreated((view) => this.placeOccluders(view));
    // Nothing of the camera keys or of an embed's activation is needed to draw the first frame.
    const activateOnClick = options.activateOnClick ?? embedded;
    this.afterFirstFrame = new Promise<void>((resolve) => afterNextFrame(resolve))
      .then(() => Promise.all([import('../stage/camera-control'), import('../stage/activation'), this.toolbar.load()]))
      .then(([{ CameraControl }, { Activation }, toolbar]) => {
        if (this.disposed) return;
        if (toolbar && this.stage.view) {
          // The labels keep clear of the toolbar now; a phone's toolbar row may cover the top of
          // the picture: framed again if so, unless the camera was moved or set (a link's camera).
          this.placeOccluders(this.stage.view);
          if (this.framedCamera && sameCamera(this.framedCamera, this.stage.getCamera())) this.frameIfOutOfView();
        }
        this.camera = new CameraControl({
          stage: this.stage,
          live: this.live,
          shown: () => this.session.current && { dim: this.session.current.dim, title: this.session.current.title },
          fit: () => this.fitView(),
        }, this.description.element.id, signal);
        const activation = new Activation(root, this.dom.stage, activateOnClick, {
          handleAt: (x, y) => this.handles.handles?.handleAt(x, y) != null,
        }, signal);
        this.activation = activation;
        this.stage.whenCreated((view) => {
          activation.attach(view);
          this.placeOccluders(view);
        });
      }, (e: unknown) => console.error('Vector Geometry Lab: the camera keys could not be loaded', e));

    // The lab page's Share & export (share-actions.ts) loads with its panel, after the first frame; files dropped on the lab open from then on.
    const share = embedded ? undefined : () => import('../../surfaces/page/share-actions').then((io) => {
      const callbacks = io.shareCallbacks(this, () => this.links ?? io.pagesFromLocation(), (t) => this.panels.share?.say(t));
      if (!signal.aborted) io.acceptDrops(root, callbacks.importFile, signal);
      return callbacks;
    });
    this.panels = new Panels({
      layout: this.layout,
      options: this.options,
      partTitle: (part) => this.partTitles[part] ?? '',
      context: {
        layout: this.layout,
        readonly: this.options.readonly,
        setState: (partial) => void this.setState(partial),
        announce: (text) => this.live.announce(text),
        refresh: () => this.update({ quiet: true }),
        openTask: (task) => this.pickTask(task),
        currentTask: () => {
          const spec = this.tasks.spec;
          return spec ? { id: spec.id, param: this.tasks.linkParam ?? spec.id } : null;
        },
      },
      companions: embedded ? [] : ['task'],
      edit: (values, continuous) => this.fieldEdit(values, continuous),
      commit: () => this.commit(),
      preset: () => this.applyPreset(),
      reset: () => this.reset(),
      share,
    });
    this.dom.demoView.append(this.panels.element);
    this.dom.demoView.classList.toggle('vgl-no-panel', !this.options.panel);

    this.url = new UrlSync({
      current: () => (this.session.current ? { demo: this.session.current, state: this.session.state } : null),
      world: () => this.stage.world,
      extraHash: () => taskHashPart(this.tasks.linkParam),
      follow: (hash) => {
        this.commit(false); // must not write the old state over the new hash
        this.applyHash(hash);
      },
    }, urlSync, signal);
    const keyTarget: EventTarget = options.globalKeys ?? true ? window : root;
    listenHistoryKeys(keyTarget, () => !!this.session.current && !this.options.readonly, () => this.undo(), () => this.redo(), signal);
    this.renderPicker();
  }

  // ---------------------------------------------------------------- what is shown

  /** The demos the lab knows, in order. */
  get demoList(): readonly DemoDefinition<any>[] {
    return this.demos;
  }

  /** The current demo's id, or null on the home page. */
  get demoId(): string | null {
    return this.session.current?.id ?? null;
  }

  get currentDemo(): DemoDefinition<any> | null {
    return this.session.current;
  }

  /** Opens what the current URL hash says (call once after construction). */
  start(): void {
    if (this.url.enabled) this.applyHash(location.hash);
    else this.home();
  }

  /**
   * Shows demo `id` with `state` (validated, merged over the defaults). Unknown id → the home
   * page with a notice, and false.
   */
  show(id: string, opts: ShowOptions = {}): boolean {
    const demo = this.demos.find((d) => d.id === id);
    if (!demo && this.pendingCatalogue) {
      // A deep link started with its own demo only: this one opens when the catalogue is in.
      void this.pendingCatalogue.then(() => this.show(id, opts));
      return true;
    }
    if (!demo) {
      const pre = opts.notice ? `${opts.notice} ` : '';
      this.home({ notice: `${pre}There is no demo called “${String(id).slice(0, 80)}”. Pick one below.` });
      return false;
    }
    this.commit(false);
    if (!opts.keepTask) this.tasks.stop();
    const state = defaultState(demo);
    const notes: string[] = opts.notice ? [opts.notice] : [];
    if (opts.state !== undefined) {
      const { values, rejected, clamped } = validatePartial(demo, opts.state);
      Object.assign(state, values);
      if (rejected.length) notes.push(`Ignored ${describeRejections(rejected)}.`);
      if (clamped.length) notes.push(`Clamped ${describeRejections(clamped, 'value')}.`);
    }
    const switching = this.session.current !== demo;
    this.session.open(demo, state);
    if (notes.length) this.notice.show(notes.join(' '));
    else this.notice.clear();

    const { homeView, demoView, crumb } = this.dom;
    homeView.hidden = true;
    demoView.hidden = false;
    this.root.dataset.view = 'demo';
    this.root.dataset.demo = demo.id;
    this.showCrumb(demo);
    if (this.setTitle) document.title = `${demo.title} — Vector Geometry Lab`;
    this.toolbar.setDim(demo.dim);
    this.toolbar.setWorld(this.stage.world);
    this.panels.open(demo, this.session.state);
    if (switching) {
      // A new demo starts at the top of its panel (and, on a phone, of the page).
      this.panels.element.scrollTop = 0;
      this.dom.main.scrollTop = 0;
    }
    this.stage.open(demo.dim, switching, demo.view);
    this.camera?.label();
    this.update({ fit: true });
    this.framedCamera = this.stage.getCamera();
    this.loadAfterFirstFrame(demo);
    this.applyLocks();
    if (opts.camera) this.setCamera(opts.camera);
    if (this.layout === 'embed') {
      this.root.setAttribute('role', 'region');
      this.root.setAttribute('aria-label', `${demo.title} — Vector Geometry Lab`);
    }
    this.url.write(opts.push ? 'push' : 'replace');
    return true;
  }

  /**
   * Shows demo `id` with a task: `task` is a built-in task's id, a spec's JSON text or
   * a spec object. The demo starts in the task's start state with `opts.state` over it (locked
   * inputs keep their task values) — or, with `opts.persist`, in the attempt stored under that
   * key. A task that cannot be read leaves the demo usable and says why in the task bar. Without
   * a task (undefined / null) this is {@link show}, plus `persist` for the state alone.
   *
   * The first task of a page may wait for the task machinery to load (task-slot.ts): the task
   * then opens a moment later, and {@link idle} waits for it. Returns false for an unknown demo.
   */
  openTask(id: string, task: unknown, opts: OpenTaskOptions = {}): boolean {
    const demo = this.demos.find((d) => d.id === id);
    if (!demo) return this.show(id, opts);
    this.tasks.stop();
    // The task's checks need the demo's complete result: its deferred code first (types.ts `load`).
    const needs = isDemoCodeLoaded(demo) ? undefined : loadDemoCode(demo);
    this.tasks.whenReady((control, m) => this.openTaskWith(control, m, demo, task, opts), (e) => {
      console.error('Vector Geometry Lab: the task could not be loaded', e);
      this.show(id, { ...opts, push: false, keepTask: true, notice: 'The task could not be loaded (a network problem?). Reload the page to try again.' });
    }, needs);
    return true;
  }

  /** {@link openTask} once the task machinery is there. */
  private openTaskWith(control: TaskControl, m: TaskModule, demo: DemoDefinition<any>, task: unknown, opts: OpenTaskOptions): void {
    control.stop();
    const resolved = task === undefined || task === null ? null : m.resolveTaskParam(task, demo);
    const spec = resolved?.kind === 'ok' ? resolved.spec : null;
    const saved = control.restore(opts.persist, demo.id, spec?.id ?? null);
    let state = saved?.state ?? opts.state;
    const notes = opts.notice ? [opts.notice] : [];
    if (spec) {
      const t = m.taskState(spec, demo, state ?? {});
      state = t.state;
      const locked = t.problems.filter((p) => p.endsWith('locked, kept at its task value'));
      if (locked.length) notes.push(`Ignored ${locked.length === 1 ? 'a value' : `${locked.length} values`} for what the task locks: ${locked.map((p) => p.split(':')[0]).join(', ')}.`);
    }
    this.show(demo.id, { ...opts, state, push: false, notice: notes.join(' ') || undefined, keepTask: true });
    if (resolved?.kind === 'invalid') control.fail(`This task could not be opened: ${resolved.errors.join('; ')}`);
    else if (resolved?.kind === 'ok') control.begin(resolved.spec, resolved.param, demo, saved?.session);
    this.url.write(opts.push ? 'push' : 'replace');
  }

  /** Ends the task (its bar goes, its locks are lifted); the state stays. */
  stopTask(): void {
    this.tasks.stop();
    this.url.write('replace');
  }

  /** The home page (the picker). */
  home(opts: { push?: boolean; notice?: string } = {}): void {
    this.commit(false);
    this.tasks.stop();
    this.session.close();
    this.description.cancel();
    this.description.set('');
    this.outputs = NO_OUTPUTS;
    this.stage.view?.clear();
    this.handles.sync();
    this.panels.close();
    const { homeView, demoView, crumb } = this.dom;
    homeView.hidden = false;
    demoView.hidden = true;
    this.root.dataset.view = 'home';
    delete this.root.dataset.demo;
    crumb.textContent = '';
    if (this.setTitle) document.title = 'Vector Geometry Lab';
    if (opts.notice) this.notice.show(opts.notice);
    else this.notice.clear();
    this.url.write(opts.push ? 'push' : 'replace');
    this.emit();
  }

  // ---------------------------------------------------------------- state

  /** A copy of the full state (null on the home page). */
  getState(): MutableState | null {
    return this.session.current ? copyState(this.session.state) : null;
  }

  /** Applies a partial state from outside (validated like the URL); one undo entry. */
  setState(partial: unknown): SetStateResult {
    const demo = this.session.current;
    if (!demo) return { applied: [], rejected: [{ name: '(state)', reason: 'no demo is shown' }] };
    const { values, rejected } = validatePartial(demo, partial, this.session.state);
    for (const name of Object.keys(values)) {
      if (!this.tasks.locked.has(name)) continue;
      // A task's locked input keeps its value, whoever asks (the student's page could otherwise unlock it).
      if (!sameValue(values[name], this.session.state[name])) rejected.push({ name, reason: 'locked by the task' });
      delete values[name];
    }
    this.edit(values, false);
    this.frameIfOutOfView();
    return { applied: Object.keys(values), rejected };
  }

  /**
   * After a state set from outside (setState, postMessage, a state file): when the picture no
   * longer fits the canvas, frame it again, from the same direction. The user's own drags and
   * fields never move the camera.
   */
  frameIfOutOfView(): void {
    if (!this.session.current) return;
    const points = this.handles.points();
    if (!this.stage.contentInView(this.outputs.drawables, points)) this.stage.fit(this.outputs.drawables, points);
  }

  /**
   * A user edit: `continuous` edits (drag, slider) are merged into one undo entry, closed by
   * {@link commit}; discrete edits get their own entry.
   */
  edit(values: MutableState, continuous: boolean): void {
    this.tasks.interrupt();
    if (this.tasks.locked.size) values = this.withoutLocked(values);
    if (!this.session.edit(values, continuous)) return;
    this.update();
    if (!continuous) this.description.settle();
  }

  /**
   * An edit from the inputs panel: typed numbers are held to the same limit as setState's
   * (±1e6, or ±1e15 while the precision lens is on; valueLimit in src/demos/state.ts); what is
   * refused is said in the notice and the fields show the state again.
   */
  private fieldEdit(values: MutableState, continuous: boolean): void {
    const demo = this.session.current;
    if (!demo) return;
    const checked = validatePartial(demo, values, this.session.state);
    if (checked.rejected.length) {
      this.notice.show(`Refused ${describeRejections(checked.rejected)}.`);
      this.update({ quiet: true });
    }
    this.edit(checked.values, continuous);
  }

  /** Ends a continuous edit (one undo entry for the whole gesture); then writes the URL. */
  commit(writeUrl = true): void {
    // What the gesture left out of sight in the panel is shown its last state.
    this.panels.catchUp();
    if (this.session.commit()) {
      this.toolbar.setUndo(this.session.canUndo, this.session.canRedo);
      if (writeUrl) this.description.settle(); // the end of a drag
    }
    if (writeUrl) this.url.flush();
  }

  undo(): boolean {
    this.commit();
    if (!this.session.undo()) return false;
    this.update();
    this.live.announce('Undone');
    this.description.settle();
    return true;
  }

  redo(): boolean {
    this.commit();
    if (!this.session.redo()) return false;
    this.update();
    this.live.announce('Redone');
    this.description.settle();
    return true;
  }

  applyPreset(): void {
    const demo = this.session.current;
    if (!demo?.preset) return;
    const next = defaultState(demo);
    Object.assign(next, validatePartial(demo, demo.preset.state).values);
    this.edit(next, false);
    // A preset is a new picture: frame it (its numbers may be far from the defaults).
    this.stage.viewHint = demo.preset.view ?? demo.view;
    this.update({ fit: true });
    this.live.announce(`Loaded ${demo.preset.label}`);
  }

  reset(): void {
    const demo = this.session.current;
    if (!demo) return;
    // With a task, Reset goes back to where the task starts.
    this.edit(this.tasks.startState() ?? defaultState(demo), false);
    this.stage.viewHint = demo.view;
    this.update({ fit: true });
    this.live.announce('Reset to the defaults');
  }

  // ---------------------------------------------------------------- view

  getWorld(): WorldOptions {
    return this.stage.world;
  }

  /** Shows the world right- / left-handed and y- / z-up (the math does not change). */
  setWorld(w: Partial<WorldOptions>): WorldOptions {
    const demo = this.session.current;
    const shown = demo ? { dim: demo.dim, drawables: this.outputs.drawables, points: this.handles.points() } : null;
    if (this.stage.setWorld(w, shown)) {
      this.toolbar.setWorld(this.stage.world);
      this.url.write('replace');
    }
    return this.stage.world;
  }

  /** Frames every drawable and handle. */
  fitView(): void {
    if (this.session.current) this.stage.fit(this.outputs.drawables, this.handles.points());
  }

  /** The camera: position and orbit target (display coordinates), or null without a view. */
  getCamera(): CameraView | null {
    return this.session.current ? this.stage.getCamera() : null;
  }

  /** Puts the camera at a saved view (validated; false when refused or without a view). */
  setCamera(camera: unknown): boolean {
    return !!this.session.current && this.stage.setCamera(camera);
  }

  get sceneView(): SceneView | null {
    return this.stage.view;
  }

  // ---------------------------------------------------------------- outputs

  /** The current readouts as plain JSON (copies; numbers stay numbers, even NaN). */
  readouts(): Record<string, number | number[] | null> | null {
    return this.session.current ? plainReadouts(this.outputs.readouts) : null;
  }

  formula(): FormulaView | null {
    return this.session.current ? this.outputs.formula : null;
  }

  drawables(): readonly Drawable[] {
    return this.session.current ? this.outputs.drawables : [];
  }

  /** The task being worked on, in its link form (a built-in id or a spec's JSON text), or null. */
  get taskLink(): string | null {
    return this.tasks.linkParam;
  }

  /** The scene's text alternative: the demo's sentence for the current state ('' on the home page). */
  sceneDescription(): string {
    return this.session.current ? this.description.text : '';
  }

  /** Why the 3D view could not start (no WebGL), or null. */
  get viewError(): string | null {
    return this.stage.error;
  }

  /** The error the demo raised in its last update, or null. */
  error(): string | null {
    return this.session.current ? this.outputs.error ?? this.stage.error : null;
  }

  /** Every handle's screen position (CSS pixels, relative to the viewport). */
  handleScreenPositions(): { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] {
    return this.handles.screenPositions();
  }

  /** Messages under number fields that refused bad text (field → message). */
  fieldErrors(): ReadonlyMap<string, string> {
    return this.panels.inputs.errors;
  }

  /** The companion panel `name` (src/surfaces/companions.ts) once it has loaded, else undefined. */
  companion(name: string): PanelSection | undefined {
    return this.panels.companion(name);
  }

  /** ms of each KaTeX typesetting pass. */
  get typesetTimes(): readonly number[] {
    return this.panels.formula.typesetTimes;
  }

  /** When each of those passes started (performance.now()). */
  get typesetStarts(): readonly number[] {
    return this.panels.formula.typesetStarts;
  }

  on(event: 'change', fn: (e: ChangeEvent) => void): () => void {
    if (event !== 'change') throw new Error(`vectorLab.on: unknown event "${String(event)}" (only "change")`);
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Resolves when the scene has been drawn and the formula typeset for the current state (after a move to a task's solution). */
  async idle(): Promise<void> {
    await this.afterFirstFrame;
    await this.loading;
    await this.pendingCatalogue;
    await this.tasks.idle();
    await this.panels.idle();
    await this.stage.view?.idle();
  }

  /** Adds a demo at run time (tests, later embeds). Replaces one with the same id. */
  registerDemo(demo: DemoDefinition<any>): void {
    registerTaskDemos([demo]);
    this.demos = this.demos.filter((d) => d.id !== demo.id).concat([demo]);
    this.added.push(demo);
    this.renderPicker();
  }

  /**
   * Replaces the demo list and the parts' titles (the picker, what show() finds); demos added
   * with registerDemo stay. The shown demo stays open.
   */
  setCatalogue(catalogue: Catalogue): void {
    const ids = new Set(catalogue.demos.map((d) => d.id));
    this.demos = [...catalogue.demos, ...this.added.filter((d) => !ids.has(d.id))];
    registerTaskDemos(this.demos);
    this.partTitles = catalogue.partTitles;
    this.renderPicker();
    const demo = this.session.current;
    if (demo) {
      this.showCrumb(demo);
      this.panels.retitle(demo);
    }
  }

  /**
   * A lab that starts with part of its demos (a deep link: just the linked one) takes the whole
   * catalogue when `catalogue` resolves; until then a link or show() of another demo waits for
   * it, and idle() too.
   */
  completeCatalogue(catalogue: Promise<Catalogue>): void {
    const pending: Promise<void> = catalogue.then((c) => {
      if (!this.disposed) this.setCatalogue(c);
    }, (e: unknown) => {
      console.error('Vector Geometry Lab: the list of demos could not be loaded', e);
    }).finally(() => {
      if (this.pendingCatalogue === pending) this.pendingCatalogue = null;
    });
    this.pendingCatalogue = pending;
  }

  /** Frees everything: listeners, timers, the GPU resources and the WebGL context itself. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.commit(false);
    this.description.cancel();
    this.abort.abort();
    this.url.dispose();
    this.tasks.dispose();
    this.activation?.dispose();
    this.handles.dispose();
    this.stage.dispose();
    this.panels.dispose();
    this.root.replaceChildren();
    this.root.classList.remove('vgl', 'vgl-embedded', 'vgl-fill', 'vgl-readonly', 'vgl-active', 'vgl-drop-target');
    delete this.root.dataset.view;
    delete this.root.dataset.demo;
    this.listeners.clear();
  }

  get isDisposed(): boolean {
    return this.disposed;
  }

  // ---------------------------------------------------------------- internals

  /**
   * Runs the demo for the current state (with what the companion panels contribute) and shows
   * the results everywhere. `quiet`: the state did not change (a companion's refresh), so no
   * change event and no URL write.
   */
  private update(opts: { fit?: boolean; quiet?: boolean } = {}): void {
    const demo = this.session.current;
    if (!demo) return;
    const state = this.session.state;
    const t0 = performance.now();
    const run = runDemo(demo, state);
    const loadError = this.loadErrors.get(demo);
    const own = loadError ? { ...run, error: loadError } : run;
    const out = withContributions(own, this.panels.contribute({ demo, state, result: own.result }));
    this.outputs = out;
    const tDemo = performance.now();
    this.stage.sync(out.drawables, opts.fit ? this.handles.points() : false);
    this.toolbar.setHandles(this.handles.sync() > 0);
    const t1 = performance.now();
    this.updateTimes.push(t1 - t0);
    if (this.updateTimes.length > 500) this.updateTimes.shift();
    this.lastUpdate = { demo: tDemo - t0, sync: t1 - tDemo };

    this.description.set(() => sceneSentence(demo, state, out), this.session.inGesture);
    this.panels.update({ demo, state, result: out.result, readouts: out.readouts, formula: out.formula, error: out.error }, this.session.inGesture);
    this.tasks.stateChanged();
    this.toolbar.setUndo(this.session.canUndo, this.session.canRedo);
    if (opts.quiet) return;
    this.url.schedule(this.session.inGesture);
    this.emit();
  }

  /**
   * Just after the demo's first frame, its deferred code (DemoDefinition.load, types.ts); then
   * the demo runs again if it is still shown, now with its complete result. A failed load is the
   * demo's error in the panel (tried again the next time the demo is shown).
   */
  private loadAfterFirstFrame(demo: DemoDefinition<any>): void {
    if (isDemoCodeLoaded(demo)) return;
    this.loadErrors.delete(demo);
    const loaded = new Promise<void>((resolve) => afterNextFrame(resolve)).then(() => loadDemoCode(demo)).catch((e: unknown) => {
      console.error(`Vector Geometry Lab: ${demo.id} could not load its code`, e);
      this.loadErrors.set(demo, `This demo could not load the rest of its code (a network problem?): ${errorText(e)}. Reload the page to try again.`);
    }).then(() => {
      if (!this.disposed && this.session.current === demo) this.update({ quiet: true });
    });
    this.loading = Promise.all([this.loading, loaded]);
  }

  /** The scene keeps its labels clear of what covers the canvas: the toolbar, the notice, an embed's Done button. */
  private placeOccluders(view: SceneView): void {
    // A method of newer scenes.
    const scene = view as SceneView & { setOccluders?: (items: readonly Element[]) => void };
    scene.setOccluders?.([...this.toolbar.occluders, ...this.activation ? [this.activation.doneButton] : [], this.notice.element]);
  }

  /** The breadcrumb: the notes' part (once the catalogue has its title) › the demo. */
  private showCrumb(demo: DemoDefinition<any>): void {
    const part = this.partTitles[demo.part];
    this.dom.crumb.textContent = part ? `${part} › ${demo.title}` : demo.title;
  }

  /** Opens what the lab page's address says. */
  private applyHash(hash: string): void {
    const target = linkTarget(hash, this.demos);
    if (target.kind === 'home' && target.unknown && this.pendingCatalogue) {
      void this.pendingCatalogue.then(() => this.applyHash(hash));
      return;
    }
    this.stage.world = target.world;
    this.toolbar.setWorld(target.world);
    if (target.kind === 'home') this.home({ notice: target.notice });
    else if (target.task !== undefined) this.openTask(target.id, target.task, target);
    else this.show(target.id, target);
  }

  /** The inputs `values` may change: a task's locked inputs are dropped (the lab never moves them). */
  private withoutLocked(values: MutableState): MutableState {
    const out: MutableState = {};
    for (const [k, v] of Object.entries(values)) if (!this.tasks.locked.has(k)) out[k] = v;
    return out;
  }

  /** A task's locks changed (or the fields were rebuilt): the fields are disabled, the handles go. */
  private applyLocks(): void {
    this.panels.inputs.setLocked(this.tasks.locked);
    this.handles.sync();
  }

  /** The lab page's task picker: opens a task of the current demo (null: none); the problems when refused. */
  private pickTask(task: string | null): readonly string[] {
    const demo = this.session.current;
    if (!demo) return ['no demo is shown'];
    if (task === null) {
      this.stopTask();
      return [];
    }
    // The lab page loads the task machinery after its first frame (main.ts): the problems are
    // then known at once; before that the task opens when it has loaded (and its bar says them).
    const resolved = isDemoCodeLoaded(demo) ? this.tasks.module?.resolveTaskParam(task, demo) : undefined;
    if (resolved?.kind === 'invalid') return resolved.errors;
    this.openTask(demo.id, task, { push: true });
    return [];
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

  private renderPicker(): void {
    buildPicker(this.dom.homeView, {
      demos: this.demos,
      partTitles: this.partTitles,
      onPick: (id) => {
        this.show(id, { push: true });
        // The picked card is gone: the keyboard goes on from the scene (its name and description are read).
        const canvas = this.stage.view?.canvas;
        if (canvas && this.session.current?.id === id) canvas.focus({ preventScroll: true });
      },
    });
  }
}

export type { StateValue };

/** Whether two cameras are the same (position and orbit target). */
function sameCamera(a: CameraView, b: CameraView | null): boolean {
  return !!b && a.position.every((x, i) => x === b.position[i]) && a.target.every((x, i) => x === b.target[i]);
}
