/**
 * The task being worked on in one lab: it holds the pure task session (src/tasks),
 * renders it in the task bar (src/features/tasks/task-panel.ts), and is what Check, the hints, Show
 * solution, Try again and the embedding API (`check()`, `getScore()`, `resetTask()`,
 * `showSolution()`, the `task` event) act on. It also says which inputs are locked (the lab
 * keeps them fixed: no handle, disabled fields, refused by setState), moves the figure to the
 * solution (animated unless the reader prefers reduced motion), and with `persist=` keeps the
 * attempt in localStorage (task-persist.ts).
 */
import type { DemoDefinition } from '../../demos/types';
import {
  attemptsLeft, attemptsText, canCheck, checkSession, checkTask, hasMoreHints, parseTaskParam, parseTaskSpec,
  resetTaskSession, restoreTaskSession, saveTaskSession, sessionStartState, showNextHint, showSolution, shownHints,
  startTaskSession, tryAgain, type TaskResult, type TaskSession, type TaskSpec,
} from '../../tasks/api';
import { taskState } from '../../tasks/api';
import type { TaskHost, TaskMachine, TaskOpening } from '../../shell/lab/lab-tasks';
import type { TaskInfoJSON, TaskResultJSON } from './task-json';
import { TaskPanel, type TaskFeedback } from './task-panel';
import { copyState, sameState, type MutableState } from '../../shell/state/state';
import { SolutionMove } from './solution-move';
import { readAttempt, writeAttempt, type PersistedAttempt } from './task-persist';

/** How long after the last change the attempt is written to storage (ms). */
const SAVE_DELAY_MS = 250;

/** What the task control needs of its lab: the seam's host, the live state and the seam itself (it passes the results on). */
export type TaskControlHost = TaskHost & {
  readonly session: { readonly state: MutableState };
  readonly tasks: { report(r: Record<string, unknown>): void };
};

/** The task module's factory (lab-tasks.ts): the machine of one lab. */
export function createTaskMachine(lab: TaskHost): TaskMachine {
  return new TaskControl(lab as TaskControlHost);
}

/** A task parameter resolved against a demo: the spec and its link form, or the problems. */
export type ResolvedTask =
  | { readonly kind: 'ok'; readonly spec: TaskSpec; /** A built-in id, or the spec's JSON text. */ readonly param: string }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

/**
 * A task from outside — a built-in id or a JSON spec as text (a link, an attribute), or a spec
 * object (mount options) — checked against `demo`. Never throws.
 */
export function resolveTaskParam(task: unknown, demo: DemoDefinition<any>): ResolvedTask {
  if (typeof task === 'string') {
    const p = parseTaskParam(task, demo);
    if (p.kind === 'ok') return { kind: 'ok', spec: p.spec, param: p.builtIn ? p.spec.id : JSON.stringify(p.spec) };
    return { kind: 'invalid', errors: p.errors.map((e) => e.replace(/^task: /, '')) };
  }
  if (task !== null && typeof task === 'object' && !Array.isArray(task)) {
    const p = parseTaskSpec(task, demo);
    return p.kind === 'ok' ? { kind: 'ok', spec: p.spec, param: JSON.stringify(p.spec) } : p;
  }
  return { kind: 'invalid', errors: ['expected a task id, a JSON spec or a spec object'] };
}

/** A check's result as plain JSON (a copy: the host may keep or change it). */
function plain(r: TaskResult): TaskResultJSON {
  return JSON.parse(JSON.stringify(r)) as TaskResultJSON;
}

/** The task of one lab: its session, its bar, its locks, its storage (see the file's header). */
export class TaskControl implements TaskMachine {
  /** The task bar (the seam places its element above the figure). */
  readonly panel: TaskPanel;
  private session: TaskSession | null = null;
  private param: string | null = null;
  private failure: string | null = null;
  private lockedSet: ReadonlySet<string> = new Set();
  private feedback: TaskFeedback | null = null;
  /** The state the feedback is about (null: no feedback, or one about no particular state). */
  private checkedState: MutableState | null = null;
  private persistKey: string | null = null;
  private persistDemo: string | null = null;
  private saveTimer = 0;
  private readonly move: SolutionMove;
  /** What {@link prepare} read, for {@link begin}. */
  private opening: { readonly resolved: ResolvedTask | null; readonly demo: DemoDefinition<any>; readonly saved: PersistedAttempt | null } | null = null;
  private readonly abort = new AbortController();

  constructor(private readonly host: TaskControlHost) {
    this.move = new SolutionMove({ state: () => host.session.state, edit: (v, c) => host.edit(v, c), commit: () => host.commit() });
    this.panel = new TaskPanel({
      check: () => void this.check(),
      hint: () => void this.hint(),
      solution: () => void this.showSolution(),
      tryAgain: () => this.tryAgain(),
    });
    if (typeof window !== 'undefined') window.addEventListener('pagehide', () => this.flush(), { signal: this.abort.signal });
  }

  /** The task bar's element. */
  get bar(): HTMLElement {
    return this.panel.element;
  }

  /** The id of the task being worked on, or null. */
  get taskId(): string | null {
    return this.session?.spec.id ?? null;
  }

  /** The problems with `task` for `demo` (the lab page's picker refuses it at once), or none. */
  problems(task: unknown, demo: DemoDefinition<any>): readonly string[] {
    const r = resolveTaskParam(task, demo);
    return r.kind === 'invalid' ? r.errors : [];
  }

  /**
   * Reads `task` for `demo` — and, with `persist`, the attempt kept under that key — and says
   * how the demo opens: the task's start state with `opts.state` over it (its locked inputs at
   * their task values), or the kept attempt's state. {@link begin} follows once it is shown.
   */
  prepare(demo: DemoDefinition<any>, task: unknown, opts: { state?: unknown; persist?: string; notice?: string }): TaskOpening {
    const resolved = task === undefined || task === null ? null : resolveTaskParam(task, demo);
    const spec = resolved?.kind === 'ok' ? resolved.spec : null;
    const saved = this.restore(opts.persist, demo.id, spec?.id ?? null);
    let state = saved?.state ?? opts.state;
    const notes = opts.notice ? [opts.notice] : [];
    if (spec) {
      const t = taskState(spec, demo, state ?? {});
      state = t.state;
      const locked = t.problems.filter((p) => p.endsWith('locked, kept at its task value'));
      if (locked.length) notes.push(`Ignored ${locked.length === 1 ? 'a value' : `${locked.length} values`} for what the task locks: ${locked.map((p) => p.split(':')[0]).join(', ')}.`);
    }
    this.opening = { resolved, demo, saved };
    return { state, notice: notes.join(' ') || undefined };
  }

  /** The demo shows what {@link prepare} said: the task begins (or its bar says why it cannot). */
  begin(): void {
    const o = this.opening;
    this.opening = null;
    if (o?.resolved?.kind === 'invalid') this.fail(`This task could not be opened: ${o.resolved.errors.join('; ')}`);
    else if (o?.resolved?.kind === 'ok') this.start(o.resolved.spec, o.resolved.param, o.demo, o.saved?.session);
  }

  // ---------------------------------------------------------------- what is on

  /** The inputs the student cannot change now (empty without a task). */
  get locked(): ReadonlySet<string> {
    return this.lockedSet;
  }

  /** The task's link form (a built-in id or the spec's JSON text), or null. */
  get linkParam(): string | null {
    return this.session ? this.param : null;
  }

  /** Why the task asked for could not be opened, or null. */
  get error(): string | null {
    return this.failure;
  }

  /** The task's spec, or null. */
  get spec(): TaskSpec | null {
    return this.session?.spec ?? null;
  }

  /** The state the task starts in (its `start` over the defaults), or null without a task. */
  startState(): MutableState | null {
    return this.session ? sessionStartState(this.session) : null;
  }

  /**
   * The attempt stored under `persist` for `demo` and `task` (task id or null), if persisting
   * (remembered for the saves that follow); null otherwise.
   */
  private restore(persist: string | null | undefined, demo: string, task: string | null): PersistedAttempt | null {
    this.persistKey = persist ?? null;
    this.persistDemo = demo;
    return persist ? readAttempt(persist, demo, task) : null;
  }

  /** A task begins (the lab already shows its state): a fresh session, or `saved` restored. */
  private start(spec: TaskSpec, param: string, demo: DemoDefinition<any>, saved?: unknown): void {
    this.move.finish(false);
    this.failure = null;
    this.session = saved ? restoreTaskSession(saved, spec, demo.id) : startTaskSession(spec, demo.id);
    this.param = param;
    this.lockedSet = new Set(spec.lock ?? []);
    this.feedback = this.restoredFeedback(this.session);
    this.checkedState = null;
    this.render();
    this.host.lock(this.lockedSet);
    this.save();
  }

  /** The task could not be opened: the bar says why (the demo stays usable, nothing locked). */
  private fail(message: string): void {
    this.stop();
    this.failure = message;
    this.panel.showError(message);
  }

  /** No task any more (another demo, the home page, the task attribute removed). */
  stop(): void {
    this.move.finish(false);
    this.flush();
    const hadLocks = this.lockedSet.size > 0;
    this.session = null;
    this.param = null;
    this.failure = null;
    this.lockedSet = new Set();
    this.feedback = null;
    this.checkedState = null;
    // The persist key stays: the state alone is still kept (restore() sets it for the next task).
    this.panel.hide();
    if (hadLocks) this.host.lock(this.lockedSet);
  }

  /** What `getTask()` returns. */
  info(): TaskInfoJSON | null {
    const s = this.session;
    if (!s) return null;
    return {
      demo: s.demo,
      id: s.spec.id,
      prompt: s.spec.prompt,
      status: s.status,
      attempts: s.attempts,
      attemptsLeft: attemptsLeft(s),
      hintsShown: s.hintsShown,
      hints: s.spec.hints?.length ?? 0,
      hasSolution: !!s.spec.solution,
      solutionShown: s.solutionShown,
      score: s.score,
      locked: [...this.lockedSet],
      persist: this.persistKey,
    };
  }

  /** The last check's score (0 before any, and without a task). */
  getScore(): number {
    return this.session?.score ?? 0;
  }

  /** 1 with a task, 0 without. */
  getMaxScore(): number {
    return this.session ? 1 : 0;
  }

  // ---------------------------------------------------------------- actions

  /**
   * Check: counts an attempt and evaluates the current state; the result goes to the bar, the
   * `task` listeners and storage. A refused check counts nothing (see TaskResultJSON.refused).
   */
  check(): TaskResultJSON | null {
    const s = this.session;
    if (!s) return null;
    this.move.finish(true);
    const state = this.host.session.state;
    const out = checkSession(s, state);
    if (out.kind === 'refused') {
      this.feedback = { tone: 'info', title: out.message, lines: [] };
      this.checkedState = null;
      this.render();
      const base = s.last ?? checkTask(s.spec, s.demo, state, { attempt: Math.max(1, s.attempts), hintsShown: s.hintsShown, solutionShown: s.solutionShown });
      return {
        ...plain(base),
        passed: s.status === 'solved' && s.score === 1,
        score: s.score,
        attempts: s.attempts,
        attemptsLeft: attemptsLeft(s),
        hintsShown: s.hintsShown,
        solutionShown: s.solutionShown,
        message: out.message,
        refused: out.reason,
      };
    }
    this.session = out.session;
    this.feedback = this.resultFeedback(out.result, out.session);
    this.checkedState = copyState(state);
    this.render();
    this.save();
    const result = plain(out.result);
    this.host.tasks.report(result as unknown as Record<string, unknown>);
    return result;
  }

  /** Shows the next hint; false when there is none. */
  hint(): boolean {
    const s = this.session;
    if (!s || !hasMoreHints(s)) return false;
    this.session = showNextHint(s);
    this.render();
    this.save();
    return true;
  }

  /** Moves the figure to the solution (checks are refused until Try again); false when the task has none. */
  showSolution(): boolean {
    const s = this.session;
    if (!s) return false;
    const { session, state } = showSolution(s);
    if (!state) return false;
    this.session = session;
    this.feedback = {
      tone: 'info',
      title: session.status === 'revealed' ? 'The solution is shown: Try again to solve it yourself.' : 'The solution is shown.',
      lines: [],
    };
    this.checkedState = null;
    this.render();
    this.move.to(state);
    this.save();
    return true;
  }

  /** Try again: back to the start state, Check available again (checks used and hints are kept). */
  tryAgain(): void {
    if (this.session) this.restart(tryAgain(this.session));
  }

  /** Starts the task over: the start state, no checks, no hints, nothing shown (H5P's resetTask). */
  reset(): void {
    if (this.session) this.restart(resetTaskSession(this.session));
  }

  // ---------------------------------------------------------------- the lab tells

  /** A snapshot (any edit): the feedback may now be about an older state; storage follows. */
  show(): void {
    if (this.session) this.render();
    this.scheduleSave();
  }

  /** A user edit: a move to the solution in progress stops where it is. */
  interrupt(): void {
    if (!this.move.editing) this.move.finish(false);
  }

  /** Resolves when no move to the solution is in progress. */
  idle(): Promise<void> {
    return this.move.idle();
  }

  dispose(): void {
    this.move.finish(false);
    this.flush();
    this.abort.abort();
  }

  // ---------------------------------------------------------------- internals

  /** Goes on with session `next` from the task's start state, without feedback. */
  private restart(next: TaskSession): void {
    this.move.finish(false);
    this.session = next;
    this.feedback = null;
    this.checkedState = null;
    this.host.edit(sessionStartState(next), false);
    this.render();
    this.save();
  }

  private render(): void {
    const s = this.session;
    if (!s) return;
    const left = attemptsLeft(s);
    const stale = !!this.checkedState && !sameState(this.checkedState, this.host.session.state);
    this.panel.show({
      prompt: s.spec.prompt,
      attempts: left === null ? '' : attemptsText(s),
      locked: [...this.lockedSet],
      canCheck: canCheck(s),
      hints: shownHints(s),
      hintCount: s.spec.hints?.length ?? 0,
      hasSolution: !!s.spec.solution,
      canShowSolution: !!s.spec.solution && s.status !== 'revealed',
      canTryAgain: s.status === 'solved' || s.status === 'revealed',
      feedback: this.feedback,
      stale,
    });
  }

  private resultFeedback(r: TaskResult, session: TaskSession): TaskFeedback {
    const lines = (r.passed ? r.goals : r.goals.filter((g) => !g.passed)).map((g) => g.message);
    lines.push(...r.problems);
    if (!r.passed && session.status === 'out-of-attempts') {
      lines.push(session.spec.solution ? 'No checks left: Show solution to see an answer.' : 'No checks left.');
    }
    return { tone: r.passed ? 'ok' : 'bad', title: r.message, lines };
  }

  /** After a reload (persist=): say where the task stands, since the last result itself is not kept. */
  private restoredFeedback(s: TaskSession): TaskFeedback | null {
    if (s.status === 'solved') return { tone: 'ok', title: 'Solved (in an earlier visit).', lines: [] };
    if (s.status === 'out-of-attempts') return { tone: 'info', title: `No checks left (all ${s.spec.attempts} used).`, lines: [] };
    if (s.status === 'revealed') return { tone: 'info', title: 'The solution is shown: Try again to solve it yourself.', lines: [] };
    return null;
  }

  private scheduleSave(): void {
    if (!this.persistKey || this.saveTimer) return;
    this.saveTimer = window.setTimeout(() => this.save(), SAVE_DELAY_MS);
  }

  private flush(): void {
    if (this.saveTimer) this.save();
  }

  private save(): void {
    if (this.saveTimer) window.clearTimeout(this.saveTimer);
    this.saveTimer = 0;
    const demo = this.host.currentDemo;
    if (!this.persistKey || !demo || demo.id !== this.persistDemo) return;
    const s = this.session;
    writeAttempt(this.persistKey, { demo: demo.id, task: s?.spec.id ?? null, state: copyState(this.host.session.state), session: s ? saveTaskSession(s) : null });
  }
}
