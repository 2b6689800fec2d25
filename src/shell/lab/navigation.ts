/**
 * Where a lab is: the home page, or a demo (opened by id, with a state, a camera, a task). Opening
 * a demo validates its state, opens the session, shows the demo's page and publishes its first
 * snapshot; just after its first frame the demo's deferred code loads (DemoDefinition.load) and
 * it runs again with its complete result. The lab page's address and its task seam open demos
 * through here too.
 */
import { isDemoCodeLoaded, loadDemoCode } from '../../demos/load';
import type { DemoDefinition } from '../../demos/types';
import type { LabPage } from '../dom/lab-page';
import { linkTarget, type AddressBar } from '../links/address-bar';
import type { CameraView } from '../links/parse-link';
import type { Panels } from '../panel/panels';
import type { DemoList } from './demo-list';
import type { LabEdits } from './lab-edits';
import type { LabTasks, TaskOpening } from './lab-tasks';
import type { ConstructOpening, LabCore, LabFeatures, ShowOptions } from './lab-types';
import { nextFrame } from './parts';
import { errorText } from '../state/run-demo';

/** What navigating needs of the lab (its own parts: the lab hands them over). */
export interface NavigationHost extends LabCore {
  readonly catalogue: DemoList;
  readonly page: LabPage;
  readonly panels: Panels;
  readonly address: AddressBar;
  readonly edits: LabEdits;
  readonly tasks: LabTasks;
  /** Runs the demo for the current state and publishes the snapshot (`open`: a demo opened). */
  update(opts: { fit?: boolean; open?: boolean; quiet?: boolean }): void;
  /** Tells the change listeners. */
  emit(): void;
  /** Ends a continuous edit; `writeUrl` false: the address is about to change anyway. */
  commit(writeUrl?: boolean): void;
}

export class Navigation {
  /** The camera as the framing of the demo last opened left it (null before one opened). */
  framedCamera: CameraView | null = null;
  /** Demos whose deferred code could not be loaded, with the error the panel shows. */
  readonly loadErrors = new Map<DemoDefinition<any>, string>();

  /** `openConstruct`: Construct mode, when the lab has it (LabFeatures.construct): it opens construction links. */
  constructor(private readonly lab: NavigationHost, private readonly openConstruct?: LabFeatures['construct']) {}

  /** Shows demo `id` with `state` (validated, merged over the defaults). Unknown id → the home page with a notice, and false. */
  show(id: string, opts: ShowOptions = {}): boolean {
    const { lab } = this;
    const demo = lab.catalogue.find(id);
    const pending = lab.catalogue.pending;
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
    lab.commit(false);
    if (!opts.keepTask) lab.tasks.stop();
    const { state, notes } = lab.edits.opening(demo, opts.state);
    if (opts.notice) notes.unshift(opts.notice);
    const switching = lab.session.current !== demo;
    lab.session.open(demo, state);
    if (notes.length) lab.notice.show(notes.join(' '));
    else lab.notice.clear();
    lab.page.showDemo(demo, lab.catalogue.partTitle(demo), switching);
    if (switching) lab.panels.element.scrollTop = 0;
    lab.stage.open(demo.dim, switching, demo.view);
    lab.update({ fit: true, open: true });
    this.framedCamera = lab.stage.getCamera();
    this.loadDeferredCode(demo);
    if (opts.camera) lab.view.setCamera(opts.camera);
    if (!opts.noAddress) lab.address.write(opts.push ? 'push' : 'replace');
    return true;
  }

  /** The home page (the picker). */
  home(opts: { push?: boolean; notice?: string } = {}): void {
    const { lab } = this;
    lab.commit(false);
    lab.tasks.stop();
    lab.session.close();
    lab.parts.close();
    lab.page.showHome();
    if (opts.notice) lab.notice.show(opts.notice);
    else lab.notice.clear();
    lab.address.write(opts.push ? 'push' : 'replace');
    lab.emit();
  }

  /** Opens what the lab page's address says (back / forward, an edited hash, the first load). */
  followAddress(hash: string): void {
    const { lab } = this;
    lab.commit(false); // must not write the old state over the new hash
    const target = linkTarget(hash, lab.catalogue.all);
    const pending = lab.catalogue.pending;
    if (target.kind === 'home' && target.unknown && pending) {
      void pending.then(() => this.followAddress(hash));
      return;
    }
    lab.stage.world = target.world;
    if (target.kind === 'construct' && target.task !== undefined) {
      lab.tasks.request(null, target.task, { construction: target.code.trim() || undefined, camera: target.camera, notice: target.notice });
    } else if (target.kind === 'construct') this.construct(target.code, { camera: target.camera, notice: target.notice });
    else if (target.kind === 'home') this.home({ notice: target.notice });
    else if (target.task !== undefined) lab.tasks.request(target.id, target.task, target);
    else this.show(target.id, target);
  }

  /**
   * Opens a construction link's code in Construct mode (`push`: a new history entry), or the home
   * page with a notice when the lab has no Construct mode.
   */
  construct(code: string, opts: ConstructOpening = {}): void {
    const open = this.openConstruct;
    if (open) open(this.lab, code, opts);
    else this.home({ notice: 'This lab has no Construct mode: the link’s construction cannot be opened here.' });
  }

  /**
   * Replaces the open demo's definition with `demo` (the same id) in `state`: a construction
   * whose objects changed. Opened, not switched — the camera, the panel's scroll position, the
   * parts' own state stay; the picture is not framed again; the session starts afresh (the mode
   * keeps its own history) with `locked` inputs fixed (a task's). False when no demo with that id is open.
   */
  redefine(demo: DemoDefinition<any>, state: unknown, locked: ReadonlySet<string> = new Set()): boolean {
    const { lab } = this;
    const current = lab.session.current;
    if (!current || current.id !== demo.id) return false;
    lab.commit(false);
    const { state: values, notes } = lab.edits.opening(demo, state);
    lab.session.open(demo, values);
    if (locked.size) lab.session.lock(locked);
    if (notes.length) lab.notice.show(notes.join(' '));
    lab.page.showDemo(demo, lab.catalogue.partTitle(demo), false);
    lab.stage.open(demo.dim, false, demo.view);
    lab.update({ open: true });
    return true;
  }

  /** The task seam shows the demo a task opens in (the seam writes the address when the task has begun). */
  showForTask(id: string, opening: TaskOpening, opts: { camera?: unknown; push?: boolean }): void {
    this.show(id, { state: opening.state, notice: opening.notice, camera: opts.camera as CameraView | undefined, push: opts.push, keepTask: true, noAddress: true });
  }

  /** A card of the home page was picked: its demo opens, and the keyboard goes on from the scene. */
  pick(id: string): void {
    this.show(id, { push: true });
    const canvas = this.lab.stage.view?.canvas;
    if (canvas && this.lab.session.current?.id === id) canvas.focus({ preventScroll: true });
  }

  /** The list of demos changed (the whole catalogue arrived): the open demo's titles follow. */
  retitle(): void {
    const demo = this.lab.session.current;
    if (!demo) return;
    this.lab.page.retitle(demo, this.lab.catalogue.partTitle(demo));
    this.lab.panels.retitle(demo);
  }

  /**
   * Just after the demo's first frame, its deferred code (DemoDefinition.load); then the demo
   * runs again if it is still shown, now with its complete result. A failed load is the demo's
   * error in the panel (tried again the next time the demo is shown).
   */
  private loadDeferredCode(demo: DemoDefinition<any>): void {
    if (isDemoCodeLoaded(demo)) return;
    this.loadErrors.delete(demo);
    this.lab.parts.track(nextFrame().then(() => loadDemoCode(demo)).catch((e: unknown) => {
      console.error(`Vector Geometry Lab: ${demo.id} could not load its code`, e);
      this.loadErrors.set(demo, `This demo could not load the rest of its code (a network problem?): ${errorText(e)}. Reload the page to try again.`);
    }).then(() => {
      if (!this.lab.isDisposed && this.lab.session.current === demo) this.lab.refresh();
    }));
  }
}
