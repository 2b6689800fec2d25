/**
 * `<vector-lab demo="ray-sphere" state='{"r": 2}'></vector-lab>`: the custom element over
 * {@link createLab}. Attributes: demo, state (JSON), panel="none", controls="none", readonly,
 * camera="px,py,pz,tx,ty,tz", world="left", up="z". It follows attribute changes (several in
 * one task are applied together): demo / state / camera / world / up re-show the demo, panel /
 * controls / readonly rebuild it keeping the state and the view. It fires a `change` event
 * (detail: { demo, state }) after every state change, and has the instance's methods
 * (getState, setState, readouts, …). A bad attribute shows a notice; nothing ever throws.
 * Light DOM (no shadow root): KaTeX's fonts must be declared in the document.
 *
 * Construct mode: `construction='{"version": 1, …}'` (the JSON, or a share link's code) or
 * `construction-src="figure.json"` (read with fetch, as text) opens a construction of the
 * reader's own instead of a demo; a bad one is a notice naming the object, as text.
 *
 * Tasks: `task="graze"` (a built-in id) or `task='{…}'` (a JSON spec) poses a task (without
 * `demo`, a construction task: `task="projection-dot-scale"`, in Construct mode),
 * `persist="key"` keeps the attempt across reloads; a new task / persist / demo starts the task
 * afresh, a new state is applied within it (locked inputs stay). After each check the element
 * fires a `task` event (detail: the result), and it has check(), getScore(), getMaxScore(),
 * resetTask(), showSolution(), getTask() and taskError().
 */
import type {
  ChangeDetail, CameraView as PublicCamera, ConstructionJSON, DemoStateJSON, SetStateResult, StateFileJSON, TaskResultJSON, VectorLabInstance,
} from './types';
import type { Lab } from '../shell/lab/lab';
import { clip, parseLayout } from '../shell/links/parse-link';
import { createLab, normalizeOptions } from './create-lab';
import { LIBRARY_EXTRAS } from './mount';
import { readConstructionFile } from './construction-file';
import { taskMachine } from './lab-queries';

export const ELEMENT_ATTRIBUTES = ['demo', 'state', 'panel', 'controls', 'readonly', 'preserve-drawing-buffer', 'camera', 'world', 'up', 'task', 'persist', 'construction', 'construction-src'] as const;
/** Attributes that open a construction (Construct mode) instead of a demo: they mount afresh when they change. */
const CONSTRUCTION_ATTRIBUTES = ['construction', 'construction-src'];
const LAYOUT_ATTRIBUTES = ['panel', 'controls', 'readonly', 'preserve-drawing-buffer'];
/** Attributes that start the task afresh when they change. */
const TASK_ATTRIBUTES = ['demo', 'task', 'persist'];

export interface ElementHooks {
  /** Runs before each mount (the library injects its stylesheet here). */
  readonly beforeMount?: (element: HTMLElement) => void;
}

/** The interface of a `<vector-lab>` element (besides HTMLElement's): the mounted instance's methods, and the instance. */
export interface VectorLabElementApi extends Omit<VectorLabInstance, 'element' | 'demo' | 'on' | 'destroy'> {
  /** The mounted instance (null while not connected). */
  readonly instance: VectorLabInstance | null;
}

/** Defines `<name>` (default vector-lab) once per page; returns its class (undefined without custom elements). */
export function defineVectorLabElement(name = 'vector-lab', hooks: ElementHooks = {}): CustomElementConstructor | undefined {
  if (typeof customElements === 'undefined' || typeof HTMLElement === 'undefined') return undefined;
  const existing = customElements.get(name);
  if (existing) return existing;

  class VectorLabElement extends HTMLElement implements VectorLabElementApi {
    static get observedAttributes(): readonly string[] {
      return ELEMENT_ATTRIBUTES;
    }

    #instance: VectorLabInstance | null = null;
    #lab: Lab | null = null;
    #off: (() => void) | null = null;
    #offTask: (() => void) | null = null;
    #pending = new Set<string>();
    /** Counts construction-src reads: an answer for an older one is dropped. */
    #fetches = 0;
    #scheduled = false;

    connectedCallback(): void {
      this.#schedule();
    }

    disconnectedCallback(): void {
      // Moving the element (remove + insert in one task) keeps it mounted.
      queueMicrotask(() => {
        if (!this.isConnected) this.#unmount();
      });
    }

    attributeChangedCallback(name: string, old: string | null, value: string | null): void {
      if (old === value || !this.#instance) return;
      this.#pending.add(name);
      this.#schedule();
    }

    get instance(): VectorLabInstance | null {
      return this.#instance;
    }

    getState() { return this.#instance?.getState() ?? null; }
    setState(partial: Record<string, unknown>): SetStateResult {
      return this.#instance?.setState(partial) ?? { applied: [], rejected: [{ name: '(state)', reason: 'the element is not connected' }] };
    }
    readouts() { return this.#instance?.readouts() ?? null; }
    notice() { return this.#instance?.notice() ?? null; }
    getCamera() { return this.#instance?.getCamera() ?? null; }
    setCamera(c: PublicCamera | string) { return this.#instance?.setCamera(c) ?? false; }
    toPNG() { return this.#instance?.toPNG() ?? Promise.resolve(null); }
    exportState() { return this.#instance?.exportState() ?? null; }
    importState(file: string | object) { return this.#instance?.importState(file) ?? false; }
    idle() { return this.#instance?.idle() ?? Promise.resolve(); }
    handles() { return this.#instance?.handles() ?? []; }
    check() { return this.#instance?.check() ?? null; }
    getScore() { return this.#instance?.getScore() ?? 0; }
    getMaxScore() { return this.#instance?.getMaxScore() ?? 0; }
    resetTask() { this.#instance?.resetTask(); }
    showSolution() { return this.#instance?.showSolution() ?? false; }
    getTask() { return this.#instance?.getTask() ?? null; }
    taskError() { return this.#instance?.taskError() ?? null; }
    getConstruction() { return this.#instance?.getConstruction() ?? null; }
    setConstruction(c: ConstructionJSON | Record<string, unknown> | string) {
      return this.#instance?.setConstruction(c) ?? Promise.resolve({ ok: false, errors: ['the element is not connected'] });
    }

    #schedule(): void {
      if (this.#scheduled) return;
      this.#scheduled = true;
      queueMicrotask(() => {
        this.#scheduled = false;
        try {
          this.#flush();
        } catch (e) {
          // Never let a page see an exception from an attribute; say it in the element instead.
          this.#unmount();
          const p = this.ownerDocument.createElement('p');
          p.className = 'vgl-error';
          p.textContent = `This demo could not start: ${clip(e instanceof Error ? e.message : String(e), 200)}`;
          this.replaceChildren(p);
        }
      });
    }

    /** The mount options the attributes say, and what was ignored. */
    #options(): { options: Record<string, unknown>; notes: string[] } {
      const problems: string[] = [];
      const layout = parseLayout((k) => this.getAttribute(k), problems);
      const options: Record<string, unknown> = { demo: this.getAttribute('demo') ?? '', ...layout };
      const construction = this.getAttribute('construction');
      if (construction !== null) options.construction = construction;
      const state = this.getAttribute('state');
      if (state !== null) options.state = state;
      for (const key of ['camera', 'world', 'up', 'task', 'persist'] as const) {
        const v = this.getAttribute(key);
        if (v !== null) options[key] = v;
      }
      if (options.demo === '' && !this.#constructing() && options.task === undefined) problems.push('an empty demo attribute (expected demo="<id>")');
      return { options, notes: problems.length ? [`Ignored ${problems.join(', ')}.`] : [] };
    }

    #flush(): void {
      if (!this.isConnected) return;
      const pending = [...this.#pending];
      this.#pending.clear();
      if (!this.#instance) {
        this.#mount();
        return;
      }
      const constructing = this.#constructing();
      if (pending.some((k) => CONSTRUCTION_ATTRIBUTES.includes(k) || (constructing && !LAYOUT_ATTRIBUTES.includes(k) && k !== 'world' && k !== 'up'))) {
        // Another construction (or back to a demo): mount afresh.
        this.#unmount();
        this.#mount();
        return;
      }
      if (constructing && pending.some((k) => LAYOUT_ATTRIBUTES.includes(k))) {
        // A new layout: rebuild with the construction as the reader left it, from the same view.
        const kept = this.#instance.getConstruction();
        const camera = this.#instance.getCamera() ?? undefined;
        this.#unmount();
        if (kept) this.#mountWith(undefined, camera, JSON.stringify(kept));
        else this.#mount(undefined, camera);
        return;
      }
      if (pending.some((k) => LAYOUT_ATTRIBUTES.includes(k))) {
        // A new layout: rebuild, keeping what the reader did (the state and the view).
        const keepState = pending.includes('demo') || pending.includes('state') ? undefined : this.#instance.getState();
        const keepCamera = pending.includes('demo') || pending.includes('camera') ? undefined : this.#instance.getCamera();
        this.#unmount();
        this.#mount(keepState ?? undefined, keepCamera ?? undefined);
        return;
      }
      const lab = this.#lab!;
      const { options, notes } = this.#options();
      // The same checks, and the same notices, as a mount's options.
      const n = normalizeOptions(options);
      const notice = [...notes, ...n.notes].join(' ') || undefined;
      if (pending.includes('world') || pending.includes('up')) {
        lab.view.setWorld({ handedness: n.world.handedness ?? 'right', up: n.world.up ?? 'y' });
        if (notice && !pending.some((k) => k === 'demo' || k === 'state' || k === 'camera' || k === 'task' || k === 'persist')) lab.notice.show(notice);
      }
      if (pending.some((k) => k === 'demo' || k === 'state' || k === 'camera' || k === 'task' || k === 'persist')) {
        // A camera attribute, or the view as the reader left it (a new demo frames itself).
        const camera = n.camera ?? (options.camera === undefined && !pending.includes('demo') ? lab.view.getCamera() ?? undefined : undefined);
        const taskChanged = pending.some((k) => TASK_ATTRIBUTES.includes(k));
        if (n.demo && taskMachine(lab)?.spec && !taskChanged) {
          // The same task: the new state within it (locked inputs keep their task values).
          const state = n.state;
          lab.setState({ ...lab.tasks.startState(), ...(state && typeof state === 'object' ? state : {}) });
          if (camera) lab.view.setCamera(camera);
          if (notice) lab.notice.show(notice);
        } else if (n.task !== undefined) {
          if (!lab.tasks.request(n.demo, n.task, { state: n.state, camera, notice, persist: n.persist }) && n.demo) lab.show(n.demo, { notice });
        } else if (n.demo && taskChanged && n.persist) {
          if (!lab.tasks.open(n.demo, undefined, { state: n.state, camera, notice, persist: n.persist })) lab.show(n.demo, { notice });
        } else if (n.demo) lab.show(n.demo, { state: n.state, camera, notice });
        else lab.home({ notice });
      }
    }

    /** Whether the attributes ask for a construction. */
    #constructing(): boolean {
      return this.hasAttribute('construction') || this.hasAttribute('construction-src');
    }

    #mount(state?: DemoStateJSON, camera?: PublicCamera): void {
      const src = this.getAttribute('construction-src');
      if (src !== null && !this.hasAttribute('construction')) {
        void this.#mountFile(src, camera);
        return;
      }
      this.#mountWith(state, camera);
    }

    /** Reads the construction file at `src` (construction-file.ts), then mounts with it; a file that cannot be read is a notice. */
    async #mountFile(src: string, camera?: PublicCamera): Promise<void> {
      const ticket = ++this.#fetches;
      const read = await readConstructionFile(src, this.ownerDocument.baseURI);
      if (ticket !== this.#fetches || !this.isConnected || this.#instance) return;
      if ('text' in read) this.#mountWith(undefined, camera, read.text);
      else this.#mountWith(undefined, camera, undefined, read.problem);
    }

    #mountWith(state?: DemoStateJSON, camera?: PublicCamera, file?: string, problem = ''): void {
      hooks.beforeMount?.(this);
      const { options, notes } = this.#options();
      if (state) options.state = state;
      if (camera) options.camera = camera;
      if (file !== undefined) options.construction = file;
      if (problem) notes.push(problem);
      const { lab, instance } = createLab(this, options, { ...LIBRARY_EXTRAS, notes });
      this.#lab = lab;
      this.#instance = instance;
      this.#off = instance.on('change', (detail: ChangeDetail) => {
        this.dispatchEvent(new CustomEvent<ChangeDetail>('change', { detail, bubbles: true }));
      });
      this.#offTask = instance.on('task', (detail: TaskResultJSON) => {
        this.dispatchEvent(new CustomEvent<TaskResultJSON>('task', { detail, bubbles: true }));
      });
    }

    #unmount(): void {
      this.#fetches++;
      this.#off?.();
      this.#off = null;
      this.#offTask?.();
      this.#offTask = null;
      this.#instance?.destroy();
      this.#instance = null;
      this.#lab = null;
    }
  }

  customElements.define(name, VectorLabElement);
  return VectorLabElement;
}
