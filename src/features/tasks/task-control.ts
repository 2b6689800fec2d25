/**
 * The task being worked on in one lab: it holds the pure task session (src/tasks), renders it
 * in the task bar (src/features/tasks/task-panel.ts), and is what Check, the hints, Show
 * solution, Try again and the embedding API (`check()`, `getScore()`, `resetTask()`,
 * `showSolution()`, the `task` event) act on. One machine for both kinds of task (task-kind.ts):
 * a demo task (demo-kind.ts: the demo's state, its locked inputs, the move to the solution),
 * opened by the seam through {@link TaskControl.prepare} and {@link TaskControl.begin}; and a
 * construction task, which Construct mode opens and hands over with {@link TaskControl.beginKind}.
 * With `persist=` it keeps the attempt in localStorage (task-persist.ts).
 */
import type { DemoDefinition } from '../../demos/types';
import {
  attemptsLeft, attemptsText, canCheck, hasMoreHints, resetTaskSession, saveTaskSession, showNextHint, shownHints, taskState, tryAgain,
  type AnySession,
} from '../../tasks/api';
import type { TaskHost, TaskMachine, TaskOpening } from '../../shell/lab/lab-tasks';
import type { MutableState } from '../../shell/state/state';
import { DemoTaskKind, resolveTaskParam, type DemoKindHost, type ResolvedTask } from './demo-kind';
import type { KindResult, TaskKind } from './task-kind';
import type { TaskInfoJSON, TaskResultJSON } from './task-json';
import { TaskPanel, type TaskFeedback } from './task-panel';
import { readAttempt, writeAttempt, type PersistedAttempt } from './task-persist';
import { lockedNotice } from './locked-notice';

export { resolveTaskParam, type ResolvedTask } from './demo-kind';

/** How long after the last change the attempt is written to storage (ms). */
const SAVE_DELAY_MS = 250;

/** What the task control needs of its lab: the seam's host, the live state and the seam itself (it passes the results on). */
export type TaskControlHost = DemoKindHost & {
  readonly tasks: { report(r: Record<string, unknown>): void };
};

/** The task module's factory (lab-tasks.ts): the machine of one lab. */
export function createTaskMachine(lab: TaskHost): TaskMachine {
  return new TaskControl(lab as TaskControlHost);
}

/** A check's result as plain JSON (a copy: the host may keep or change it). */
function plain(r: KindResult): TaskResultJSON {
  return JSON.parse(JSON.stringify(r)) as TaskResultJSON;
}

/** What another kind's opener (Construct mode) uses of the machine: the kept attempt, a refusal in the bar, the start. */
export interface KindMachine {
  /** The attempt kept under `persist` for `demo` and `task` (null without persist, or none kept); later saves go there. */
  restoreAttempt(persist: string | undefined, demo: string, task: string | null): PersistedAttempt | null;
  /** The task could not be opened: the bar says why. */
  fail(message: string): void;
  /** The figure shows the task's start: the task of `kind` begins (a kept session restored). */
  beginKind(kind: TaskKind, saved?: unknown): void;
}

/** The task of one lab: its session, its bar, its storage (see the file's header). */
export class TaskControl implements TaskMachine, KindMachine {
  /** The task bar (the seam places its element above the figure). */
  readonly panel: TaskPanel;
  private session: AnySession | null = null;
  private kind: TaskKind | null = null;
  private failure: string | null = null;
  private feedback: TaskFeedback | null = null;
  private persistKey: string | null = null;
  private persistDemo: string | null = null;
  private saveTimer = 0;
  /** What {@link prepare} read, for {@link begin}. */
  private opening: { readonly resolved: ResolvedTask | null; readonly demo: DemoDefinition<any>; readonly saved: PersistedAttempt | null } | null = null;
  private readonly abort = new AbortController();

  constructor(private readonly host: TaskControlHost) {
    this.panel = new TaskPanel({
      check: () => void this.check(),
      hint: () => void this.hint(),
      solution: () => void this.showSolution(),
      tryAgain: () => this.tryAgain(),
      answer: (id) => this.act('answer', id),
      difference: () => this.act('difference'),
      back: () => this.act('back'),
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
    const saved = this.restoreAttempt(opts.persist, demo.id, spec?.id ?? null);
    let state = saved?.state ?? opts.state;
    const notes = opts.notice ? [opts.notice] : [];
    if (spec) {
      const t = taskState(spec, demo, state ?? {});
      state = t.state;
      const locked = lockedNotice(t.lockedKept);
      if (locked) notes.push(locked);
    }
    this.opening = { resolved, demo, saved };
    return { state, notice: notes.join(' ') || undefined };
  }

  /** The demo shows what {@link prepare} said: the task begins (or its bar says why it cannot). */
  begin(): void {
    const o = this.opening;
    this.opening = null;
    if (o?.resolved?.kind === 'invalid') this.fail(`This task could not be opened: ${o.resolved.errors.join('; ')}`);
    else if (o?.resolved?.kind === 'ok') this.beginKind(new DemoTaskKind(this.host, o.demo, o.resolved.spec, o.resolved.param), o.saved?.session);
  }

  /** The figure shows the task's start: the task of `kind` begins, a fresh session or `saved` restored. */
  beginKind(kind: TaskKind, saved?: unknown): void {
    this.kind?.end();
    this.failure = null;
    this.kind = kind;
    this.session = kind.session(saved);
    this.feedback = this.restoredFeedback(this.session);
    kind.remember(false);
    kind.begin();
    this.render();
    this.save();
  }

  // ---------------------------------------------------------------- what is on

  /** The task's link form (a built-in id or the spec's JSON text), or null. */
  get linkParam(): string | null {
    return this.session ? this.kind!.param : null;
  }

  /** Why the task asked for could not be opened, or null. */
  get error(): string | null {
    return this.failure;
  }

  /** The task's spec, or null. */
  get spec(): AnySession['spec'] | null {
    return this.session?.spec ?? null;
  }

  /** The state the task starts in (a demo task's `start` over the defaults), or null (no task, or a construction task). */
  startState(): MutableState | null {
    return this.session ? this.kind!.startState() : null;
  }

  /**
   * The attempt stored under `persist` for `demo` and `task` (task id or null), if persisting
   * (remembered for the saves that follow); null otherwise.
   */
  restoreAttempt(persist: string | null | undefined, demo: string, task: string | null): PersistedAttempt | null {
    this.persistKey = persist ?? null;
    this.persistDemo = demo;
    return persist ? readAttempt(persist, demo, task) : null;
  }

  /** The task could not be opened: the bar says why (the figure stays usable, nothing locked). */
  fail(message: string): void {
    this.stop();
    this.failure = message;
    this.panel.showError(message);
  }

  /** No task any more (another demo, the home page, the task attribute removed). */
  stop(): void {
    this.flush();
    const kind = this.kind;
    this.session = null;
    this.kind = null;
    this.failure = null;
    this.feedback = null;
    // The persist key stays: the state alone is still kept (restoreAttempt() sets it for the next task).
    this.panel.hide();
    kind?.end();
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
      locked: [...this.kind!.locked],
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
   * Check: counts an attempt and evaluates the figure now; the result goes to the bar, the
   * `task` listeners and storage. A refused check counts nothing (see TaskResultJSON.refused).
   */
  check(): TaskResultJSON | null {
    const s = this.session;
    const kind = this.kind;
    if (!s || !kind) return null;
    kind.finish(true);
    const out = kind.check(s);
    if (out.kind === 'refused') {
      this.feedback = { tone: 'info', title: out.message, lines: [] };
      kind.remember(false);
      this.render();
      return {
        ...plain((s.last as KindResult | null) ?? kind.evaluate(s)),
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
    kind.remember(true);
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

  /** Shows the solution in the figure (checks are refused until Try again); false when the task has none. */
  showSolution(): boolean {
    const s = this.session;
    if (!s || !this.kind) return false;
    const session = this.kind.showSolution(s);
    if (!session) return false;
    this.session = session;
    this.feedback = {
      tone: 'info',
      title: session.status === 'revealed' ? 'The solution is shown: Try again to solve it yourself.' : 'The solution is shown.',
      lines: [],
    };
    this.kind.remember(false);
    this.render();
    this.save();
    return true;
  }

  /** Try again: back to the start, Check available again (checks used and hints are kept). */
  tryAgain(): void {
    if (this.session) this.restart(tryAgain(this.session));
  }

  /** Starts the task over: the start, no checks, no hints, nothing shown (H5P's resetTask). */
  reset(): void {
    if (this.session) this.restart(resetTaskSession(this.session));
  }

  // ---------------------------------------------------------------- the lab tells

  /** A snapshot (any edit): the feedback may now be about an older figure; storage follows. */
  show(): void {
    if (this.session) this.render();
    this.scheduleSave();
  }

  /** A user edit: a move to the solution in progress stops where it is. */
  interrupt(): void {
    this.kind?.interrupt();
  }

  /** Resolves when no move to the solution is in progress. */
  idle(): Promise<void> {
    return this.kind?.idle() ?? Promise.resolve();
  }

  dispose(): void {
    this.kind?.finish(false);
    this.flush();
    this.abort.abort();
  }

  // ---------------------------------------------------------------- internals

  /** One of the kind's own controls in the bar. */
  private act(action: 'answer' | 'difference' | 'back', value?: string): void {
    if (!this.session || !this.kind) return;
    this.kind.act(action, value);
    this.render();
  }

  /** Goes on with session `next` from the task's start, without feedback. */
  private restart(next: AnySession): void {
    this.session = next;
    this.feedback = null;
    this.kind!.remember(false);
    this.kind!.restart(next);
    this.render();
    this.save();
  }

  private render(): void {
    const s = this.session;
    const kind = this.kind;
    if (!s || !kind) return;
    const left = attemptsLeft(s);
    const extras = kind.extras(s);
    this.panel.show({
      prompt: s.spec.prompt,
      attempts: left === null ? '' : attemptsText(s),
      locked: kind.locked,
      // While a counterexample is shown, the figure is not the student's: nothing to check.
      canCheck: canCheck(s) && !extras?.difference?.showing,
      hints: shownHints(s),
      hintCount: s.spec.hints?.length ?? 0,
      hasSolution: !!s.spec.solution,
      canShowSolution: !!s.spec.solution && s.status !== 'revealed',
      canTryAgain: s.status === 'solved' || s.status === 'revealed',
      feedback: this.feedback,
      stale: kind.changed(),
      extras,
    });
  }

  private resultFeedback(r: KindResult, session: AnySession): TaskFeedback {
    // A verdict that is one goal's message already (a construction task's) is not said twice.
    const lines = (r.passed ? r.goals : r.goals.filter((g) => !g.passed)).map((g) => g.message).filter((m) => !r.message.includes(m));
    lines.push(...r.problems);
    if (!r.passed && session.status === 'out-of-attempts') {
      lines.push(session.spec.solution ? 'No checks left: Show solution to see an answer.' : 'No checks left.');
    }
    return { tone: r.passed ? 'ok' : 'bad', title: r.message, lines };
  }

  /** After a reload (persist=): say where the task stands, since the last result itself is not kept. */
  private restoredFeedback(s: AnySession): TaskFeedback | null {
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
    if (!this.persistKey) return;
    const s = this.session;
    const kind = this.kind;
    if (kind && s) {
      if (kind.demo === this.persistDemo) writeAttempt(this.persistKey, { demo: kind.demo, task: s.spec.id, state: kind.current(), session: saveTaskSession(s) });
      return;
    }
    // No task: the demo's state alone is kept.
    const demo = this.host.currentDemo;
    if (demo && demo.id === this.persistDemo) writeAttempt(this.persistKey, { demo: demo.id, task: null, state: this.host.getState(), session: null });
  }
}
