/**
 * The lab's place for a task, always loaded — a small stand-in for the task machinery
 * (task-control.ts: the spec's validation, the goals, the checks, the session, the task bar,
 * storage), which a deep link without a task never needs before its first frame (see
 * module-source.ts). The real {@link TaskControl} is loaded
 * with `import()` the first time a task is opened — a link with `task=` (main.ts and embed.ts
 * start loading it beside the lab), `openTask`, the lab page's Tasks section (companions.ts
 * loads it with the picker) — and from then on everything here is passed on to it. Until then
 * there is no task: nothing is locked, there is no link parameter, checks return null.
 *
 * Where the machinery comes from is the lab's {@link TaskSource}: the pages' is lazy
 * (lazy-tasks.ts); the library's (mount.ts) imports it statically, so that there every task
 * opens synchronously. (This module imports neither: a bundle that holds task-control.ts both
 * ways would keep it whole and warn.)
 */
import type { TaskInfoJSON, TaskResultJSON } from '../../surfaces/types';
import type { TaskSpec } from '../../tasks/api';
import type { TaskPanel } from '../../features/tasks/task-panel';
import type { ModuleSource } from './module-source';
import type { MutableState } from './state';
import type { TaskControl, TaskControlHost } from '../../features/tasks/task-control';

/** The task machinery's module: the task control and what opening a task needs. */
export type TaskModule = typeof import('../../features/tasks/task-control');

/** Where a lab gets the task machinery. */
export type TaskSource = ModuleSource<TaskModule>;

/** What the slot needs of its lab: the task control's host, and where the task bar goes. */
export interface TaskSlotHost extends TaskControlHost {
  /** Puts the task bar (created with the control) into the page. */
  place(bar: HTMLElement): void;
}

const NONE: ReadonlySet<string> = new Set();

/** One lab's task: nothing until the machinery is needed, then the real control (see the file's header). */
export class TaskSlot {
  private control: TaskControl | null = null;
  /** Counts stops: an open that was waiting for the module is dropped when a stop came meanwhile. */
  private ticket = 0;
  /** The task being opened while the module loads (what idle() waits for). */
  private pending: Promise<void> = Promise.resolve();
  private readonly listeners = new Set<(r: TaskResultJSON) => void>();
  private readonly barWatchers: ((bar: HTMLElement) => void)[] = [];
  private disposed = false;

  constructor(private readonly host: TaskSlotHost, private readonly source: TaskSource, private readonly signal: AbortSignal) {}

  /**
   * Runs `open` with the task control and its module: at once when the module has loaded (the
   * return value is then true), else once it has — unless a stop, another open or dispose comes
   * first. `needs`: something else the open waits for (the demo's deferred code). `failed` runs
   * when the module (or `needs`) could not be loaded.
   */
  whenReady(open: (control: TaskControl, m: TaskModule) => void, failed: (e: unknown) => void, needs?: Promise<unknown>): boolean {
    const ticket = ++this.ticket;
    const m = this.source.module();
    if (m && !needs) {
      open(this.ensure(m), m);
      return true;
    }
    this.pending = Promise.all([this.source.load(), needs]).then(([mod]) => {
      if (ticket === this.ticket && !this.disposed) open(this.ensure(mod), mod);
    }, (e: unknown) => {
      if (ticket === this.ticket && !this.disposed) failed(e);
    });
    return false;
  }

  /** The task machinery if it has loaded (what opening a task needs), else null. */
  get module(): TaskModule | null {
    return this.source.module();
  }

  /** Resolves when the task last asked for is open (at once when the machinery had loaded). */
  opened(): Promise<void> {
    return this.pending;
  }

  /** The task bar, once the control exists (null before). */
  get bar(): TaskPanel | null {
    return this.control?.panel ?? null;
  }

  /** Calls `fn` with the task bar now if it exists, else when it is created. */
  onBar(fn: (bar: HTMLElement) => void): void {
    if (this.control) fn(this.control.panel.element);
    else this.barWatchers.push(fn);
  }

  // ------------------------------------------------------------ TaskControl's queries and actions

  get locked(): ReadonlySet<string> {
    return this.control?.locked ?? NONE;
  }

  get linkParam(): string | null {
    return this.control?.linkParam ?? null;
  }

  get error(): string | null {
    return this.control?.error ?? null;
  }

  get spec(): TaskSpec | null {
    return this.control?.spec ?? null;
  }

  startState(): MutableState | null {
    return this.control?.startState() ?? null;
  }

  info(): TaskInfoJSON | null {
    return this.control?.info() ?? null;
  }

  getScore(): number {
    return this.control?.getScore() ?? 0;
  }

  getMaxScore(): number {
    return this.control?.getMaxScore() ?? 0;
  }

  /** Calls `fn` with every check's result (also of a control created later); returns the unsubscribe function. */
  on(fn: (r: TaskResultJSON) => void): () => void {
    this.listeners.add(fn);
    return () => void this.listeners.delete(fn);
  }

  check(): TaskResultJSON | null {
    return this.control?.check() ?? null;
  }

  hint(): boolean {
    return this.control?.hint() ?? false;
  }

  showSolution(): boolean {
    return this.control?.showSolution() ?? false;
  }

  tryAgain(): void {
    this.control?.tryAgain();
  }

  reset(): void {
    this.control?.reset();
  }

  stateChanged(): void {
    this.control?.stateChanged();
  }

  interrupt(): void {
    this.control?.interrupt();
  }

  /** No task any more; a task still waiting for the module is not opened. */
  stop(): void {
    this.ticket++;
    this.control?.stop();
  }

  /** Resolves when a task being opened is open and no move to the solution is in progress. */
  async idle(): Promise<void> {
    await this.pending;
    await this.control?.idle();
  }

  dispose(): void {
    this.disposed = true;
    this.ticket++;
    this.control?.dispose();
    this.listeners.clear();
  }

  /** The control, created the first time (its bar placed, its results passed on). */
  private ensure(m: TaskModule): TaskControl {
    if (this.control) return this.control;
    const control = new m.TaskControl(this.host, this.signal);
    control.on((r) => {
      for (const fn of [...this.listeners]) {
        try {
          fn(structuredClone(r)); // each listener its own copy, as the control gives its own
        } catch (err) {
          console.error('vector-lab task listener threw', err);
        }
      }
    });
    this.control = control;
    this.host.place(control.panel.element);
    for (const fn of this.barWatchers.splice(0)) fn(control.panel.element);
    return control;
  }
}
