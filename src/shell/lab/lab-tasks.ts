/**
 * The lab's seam for tasks. The task machinery (src/features/tasks: the spec's checks, the
 * session, the task bar, storage) is a part the lab loads the first time a task is opened
 * (a link with `task=`, `openTask`, the lab page's Tasks section): a deep link without a task
 * never loads it before its first frame. Until it is there there is no task: nothing is locked,
 * there is no link parameter, and {@link Parts.get}('task') is undefined — the embedding APIs
 * answer "no task" from that.
 *
 * What the seam does itself: it opens a task once the machinery and the demo's deferred code are
 * in (the latest request wins: a task asked for while another was loading replaces it, a stop
 * drops it), it keeps the task-result listeners (a page subscribes before any task exists), and
 * it puts the task bar above the figure.
 *
 * A construction task (no demo: `#task=<id>` alone, `#construct=…&task=…`, `mount(el, { task })`)
 * opens in Construct mode: the seam loads the task machinery and Construct mode, and hands the
 * task to Construct mode's opener (LabFeatures.constructTasks), which opens its construction and
 * begins it in the machine.
 */
import type { DemoDefinition } from '../../demos/types';
import { isDemoCodeLoaded, loadDemoCode } from '../../demos/load';
import type { ModuleSource } from './module-source';
import type { Part, Parts } from './parts';
import type { MutableState } from '../state/state';
import type { CameraView } from '../links/parse-link';
import { CONSTRUCT_TASK_DEMO } from '../../tasks/construct/task';

/** How a task opens: the state the demo is shown in, and what the notice says. */
export interface TaskOpening {
  readonly state: unknown;
  readonly notice?: string;
}

/** What the shell needs of the task machinery (the task feature implements it). */
export interface TaskMachine extends Part {
  /** The task bar (placed above the figure by the seam). */
  readonly bar: HTMLElement;
  /** The task's link form (a built-in id or the spec's JSON text), or null without a task. */
  readonly linkParam: string | null;
  /** The id of the task being worked on, or null. */
  readonly taskId: string | null;
  /** The state the task starts in, or null without a task. */
  startState(): MutableState | null;
  /** The problems with `task` for `demo` (nothing opens then), or an empty list. */
  problems(task: unknown, demo: DemoDefinition<any>): readonly string[];
  /** Reads `task` for `demo` (and an attempt kept under `persist`): how the demo opens. */
  prepare(demo: DemoDefinition<any>, task: unknown, opts: { state?: unknown; persist?: string; notice?: string }): TaskOpening;
  /** The demo is shown as {@link prepare} said: the task begins (its bar, its locks). */
  begin(): void;
  /** No task any more. */
  stop(): void;
  /** A user edit: a move to the solution in progress stops where it is. */
  interrupt(): void;
}

/** What a task module gives: the machine of one lab. */
export interface TaskModule {
  createTaskMachine(lab: TaskHost): TaskMachine;
}

/** Where a lab gets the task module: lazily on the pages, at once in the library. */
export type TaskSource = ModuleSource<TaskModule>;

/** How a construction task opens: the student's construction to begin with (a link's code or JSON), the kept attempt's key, the view. */
export interface ConstructTaskOptions {
  readonly construction?: unknown;
  readonly persist?: string;
  readonly notice?: string;
  readonly camera?: CameraView;
  readonly push?: boolean;
}

/** Construct mode's part in opening a construction task: it reads the task, shows its construction and begins it in `machine`. */
export interface ConstructTaskModule {
  openConstructTask(lab: TaskHost, machine: TaskMachine, task: unknown, opts: ConstructTaskOptions): void;
}

/** Where the seam gets Construct mode's opener, and the task machinery (LabFeatures' two fields). */
export interface TaskSources {
  readonly tasks: TaskSource;
  readonly constructTasks?: ModuleSource<ConstructTaskModule>;
}

/** What the task machine and the seam need of the lab. */
export interface TaskHost {
  readonly parts: Parts;
  readonly currentDemo: DemoDefinition<any> | null;
  getState(): MutableState | null;
  edit(values: MutableState, continuous: boolean): void;
  commit(): void;
  /** Keeps these inputs fixed (an empty set: none). */
  lock(names: ReadonlySet<string>): void;
  readonly catalogue: { find(id: string): DemoDefinition<any> | undefined };
  readonly navigation: {
    /** Shows the demo as a task opening says (the seam's part of opening). */
    showForTask(id: string, opening: TaskOpening, opts: { camera?: unknown; push?: boolean }): void;
    show(id: string, opts: { keepTask?: boolean; notice?: string }): boolean;
  };
  /** The task is part of the lab page's address. */
  readonly address: { write(mode: 'push' | 'replace'): void };
  /** The home page, with a notice (a construction task in a lab without Construct mode). */
  home(opts: { notice?: string }): void;
}

/** A task check's result, as the machine reports it (the feature's JSON; the seam only passes it on). */
export type TaskReport = Record<string, unknown>;

/** One lab's tasks (see the file's header). */
export class LabTasks {
  /** Counts requests: an open that was waiting for the machinery is dropped when a newer request or a stop came meanwhile. */
  private ticket = 0;
  private opening: Promise<void> = Promise.resolve();
  private loading: Promise<TaskMachine> | null = null;
  private readonly listeners = new Set<(r: TaskReport) => void>();

  private readonly source: TaskSource;

  /** `placeBar` puts a task bar in the page (above the figure). */
  constructor(private readonly lab: TaskHost, private readonly sources: TaskSources, private readonly placeBar: (bar: HTMLElement) => void) {
    this.source = sources.tasks;
  }

  /** The machine, once it has loaded (there is a task only then). */
  get machine(): TaskMachine | undefined {
    return this.lab.parts.get<TaskMachine>('task');
  }

  /** The task's link form, or null. */
  get linkParam(): string | null {
    return this.machine?.linkParam ?? null;
  }

  /** The task being worked on (its id and link form), or null: the lab page's Tasks section shows it. */
  current(): { readonly id: string; readonly param: string } | null {
    const m = this.machine;
    return m?.taskId ? { id: m.taskId, param: m.linkParam ?? m.taskId } : null;
  }

  /** Where Reset goes with a task: its start state (null without one). */
  startState(): MutableState | null {
    return this.machine?.startState() ?? null;
  }

  /**
   * Shows demo `id` with `task` (a built-in id, a spec's JSON text or a spec object), once the
   * task machinery and the demo's deferred code are in; at once when they are. Returns false for
   * an unknown demo.
   */
  open(id: string, task: unknown, opts: { state?: unknown; persist?: string; notice?: string; camera?: unknown; push?: boolean } = {}): boolean {
    const demo = this.lab.catalogue.find(id);
    if (!demo) return false;
    this.stop();
    const ticket = ++this.ticket;
    const go = (m: TaskMachine) => {
      if (ticket !== this.ticket) return;
      m.stop();
      this.lab.navigation.showForTask(demo.id, m.prepare(demo, task, opts), { camera: opts.camera, push: opts.push });
      m.begin();
      this.lab.address.write(opts.push ? 'push' : 'replace');
    };
    const ready = this.machineNow();
    if (ready && isDemoCodeLoaded(demo)) {
      go(ready);
      return true;
    }
    this.opening = Promise.all([this.load(), isDemoCodeLoaded(demo) ? null : loadDemoCode(demo)]).then(([m]) => go(m), (e: unknown) => {
      if (ticket !== this.ticket) return;
      console.error('Vector Geometry Lab: the task could not be loaded', e);
      this.lab.navigation.show(demo.id, { keepTask: true, notice: 'The task could not be loaded (a network problem?). Reload the page to try again.' });
    });
    this.lab.parts.track(this.opening);
    return true;
  }

  /**
   * Poses `task` where it belongs — the one place that decides: a construction task when no demo
   * is named or the demo is Construct mode's own; else demo `demo`'s task (false for an unknown
   * demo).
   */
  request(demo: string | null | undefined, task: unknown, opts: { state?: unknown; construction?: unknown; persist?: string; notice?: string; camera?: CameraView; push?: boolean } = {}): boolean {
    if (!demo || demo === CONSTRUCT_TASK_DEMO) {
      this.openConstruct(task, opts);
      return true;
    }
    return this.open(demo, task, opts);
  }

  /**
   * The lab page's task picker: opens `task` for the demo shown (null: none); the problems when
   * it is refused (known at once when the machinery is in; else the task bar says them).
   */
  pick(task: string | null): readonly string[] {
    const demo = this.lab.currentDemo;
    if (!demo) return ['no demo is shown'];
    if (task === null) {
      this.stop();
      this.lab.address.write('replace');
      return [];
    }
    // In Construct mode the tasks are construction tasks: they start from their own construction (their problems show in the bar).
    const problems = demo.id !== CONSTRUCT_TASK_DEMO && isDemoCodeLoaded(demo) ? this.machine?.problems(task, demo) ?? [] : [];
    if (problems.length) return problems;
    this.request(demo.id, task, { push: true });
    return [];
  }

  /**
   * Opens a construction task (a built-in id, a spec's JSON text or a spec object) in Construct
   * mode once it and the task machinery are in; at once when they are. The home page with a
   * notice when the lab has no Construct mode.
   */
  openConstruct(task: unknown, opts: ConstructTaskOptions = {}): void {
    const source = this.sources.constructTasks;
    if (!source) {
      this.lab.home({ notice: 'This lab has no Construct mode: the construction task cannot be opened here.' });
      return;
    }
    this.stop();
    const ticket = ++this.ticket;
    const go = (m: TaskMachine, mod: ConstructTaskModule) => {
      if (ticket !== this.ticket) return;
      m.stop();
      mod.openConstructTask(this.lab, m, task, opts);
      this.lab.address.write(opts.push ? 'push' : 'replace');
    };
    const ready = this.machineNow();
    const mod = source.module();
    if (ready && mod) {
      go(ready, mod);
      return;
    }
    this.opening = Promise.all([this.load(), source.load()]).then(([m, loaded]) => go(m, loaded), (e: unknown) => {
      if (ticket !== this.ticket) return;
      console.error('Vector Geometry Lab: the construction task could not be loaded', e);
      this.lab.home({ notice: 'The construction task could not be loaded (a network problem?). Reload the page to try again.' });
    });
    this.lab.parts.track(this.opening);
  }

  /** Resolves when the task last asked for is open. */
  opened(): Promise<void> {
    return this.opening;
  }

  /** No task any more; a task still waiting for the machinery is not opened. */
  stop(): void {
    this.ticket++;
    this.machine?.stop();
  }

  /** A user edit. */
  interrupt(): void {
    this.machine?.interrupt();
  }

  /** Calls `fn` with every check's result (also of a machine loaded later); returns the unsubscribe function. */
  onResult(fn: (r: TaskReport) => void): () => void {
    this.listeners.add(fn);
    return () => void this.listeners.delete(fn);
  }

  /** The machine checked the task: each listener gets its own copy. */
  report(r: TaskReport): void {
    for (const fn of [...this.listeners]) {
      try {
        fn(structuredClone(r));
      } catch (err) {
        console.error('vector-lab task listener threw', err);
      }
    }
  }

  dispose(): void {
    this.ticket++;
    this.listeners.clear();
  }

  /** The machine if its module is there (made and joined now, the first time), else undefined. */
  private machineNow(): TaskMachine | undefined {
    const m = this.source.module();
    return this.machine ?? (m ? this.lab.parts.add(this.made(m), 'task') : undefined);
  }

  /** The machine: its module loaded (once per page, by the source), made and joined to the lab's parts. */
  private load(): Promise<TaskMachine> {
    const now = this.machineNow();
    if (now) return Promise.resolve(now);
    this.loading ??= this.source.load().then(() => this.machineNow()!, (e: unknown) => {
      this.loading = null;
      throw e;
    });
    return this.loading;
  }

  /** A new machine, its bar placed. */
  private made(mod: TaskModule): TaskMachine {
    const machine = mod.createTaskMachine(this.lab);
    this.placeBar(machine.bar);
    return machine;
  }
}
