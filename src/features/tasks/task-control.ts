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
import type { TaskInfoJSON, TaskResultJSON } from '../../surfaces/types';
import { TaskPanel, type TaskFeedback } from './task-panel';
import { copyState, sameState, type MutableState } from '../../shell/lab/state';
import { readAttempt, writeAttempt, type PersistedAttempt } from './task-persist';

/** Opening a task puts the demo in its start state: the lab takes this with the control (task-slot.ts loads both). */
export { taskState } from '../../tasks/api';

/** How long the move to the solution takes (ms). */
const SOLUTION_MS = 700;
/** How long after the last change the attempt is written to storage (ms). */
const SAVE_DELAY_MS = 250;

/** What the task control needs of its lab. */
export interface TaskControlHost {
  /** The open demo, or null. */
  current(): DemoDefinition<any> | null;
  /** The live state. */
  state(): MutableState;
  /** An edit the task makes (Try again, the frames of the move to the solution). */
  edit(values: MutableState, continuous: boolean): void;
  /** Ends a continuous edit (one undo entry). */
  commit(): void;
  /** The locked inputs changed: the fields and the handles follow. */
  locksChanged(): void;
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

function prefersReducedMotion(): boolean {
  try {
    return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  } catch {
    return false;
  }
}

/** Cubic ease in and out, 0 → 1. */
function ease(t: number): number {
  return t < 0.5 ? 4 * t * t * t : 1 - (-2 * t + 2) ** 3 / 2;
}

/** The state `k` of the way from `from` to `to`: numbers and tuples interpolated, other values at `to` at once. */
function between(from: MutableState, to: MutableState, k: number): MutableState {
  const out: MutableState = {};
  for (const [name, b] of Object.entries(to)) {
    const a = from[name];
    if (typeof a === 'number' && typeof b === 'number') out[name] = a + (b - a) * k;
    else if (Array.isArray(a) && Array.isArray(b) && a.length === b.length) out[name] = b.map((x, i) => a[i] + (x - a[i]) * k);
    else out[name] = b;
  }
  return out;
}

/** The task of one lab: its session, its bar, its locks, its storage (see the file's header). */
export class TaskControl {
  /** The task bar (the lab places its element above the figure). */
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
  private readonly listeners = new Set<(r: TaskResultJSON) => void>();
  private frame = 0;
  private applying = false;
  private animationDone: (() => void) | null = null;
  private animation: Promise<void> = Promise.resolve();

  constructor(private readonly host: TaskControlHost, signal: AbortSignal) {
    this.panel = new TaskPanel({
      check: () => void this.check(),
      hint: () => void this.hint(),
      solution: () => void this.showSolution(),
      tryAgain: () => this.tryAgain(),
    });
    if (typeof window !== 'undefined') window.addEventListener('pagehide', () => this.flush(), { signal });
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
  restore(persist: string | null | undefined, demo: string, task: string | null): PersistedAttempt | null {
    this.persistKey = persist ?? null;
    this.persistDemo = demo;
    return persist ? readAttempt(persist, demo, task) : null;
  }

  /** A task begins (the lab already shows its state): a fresh session, or `saved` restored. */
  begin(spec: TaskSpec, param: string, demo: DemoDefinition<any>, saved?: unknown): void {
    this.cancelAnimation();
    this.failure = null;
    this.session = saved ? restoreTaskSession(saved, spec, demo.id) : startTaskSession(spec, demo.id);
    this.param = param;
    this.lockedSet = new Set(spec.lock ?? []);
    this.feedback = this.restoredFeedback(this.session);
    this.checkedState = null;
    this.render();
    this.host.locksChanged();
    this.save();
  }

  /** The task could not be opened: the bar says why (the demo stays usable, nothing locked). */
  fail(message: string): void {
    this.stop();
    this.failure = message;
    this.panel.showError(message);
  }

  /** No task any more (another demo, the home page, the task attribute removed). */
  stop(): void {
    this.cancelAnimation();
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
    if (hadLocks) this.host.locksChanged();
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

  /** Calls `fn` with every check's result (not with refused checks); returns the unsubscribe function. */
  on(fn: (r: TaskResultJSON) => void): () => void {
    this.listeners.add(fn);
    return () => void this.listeners.delete(fn);
  }

  // ---------------------------------------------------------------- actions

  /**
   * Check: counts an attempt and evaluates the current state; the result goes to the bar, the
   * `task` listeners and storage. A refused check counts nothing (see TaskResultJSON.refused).
   */
  check(): TaskResultJSON | null {
    const s = this.session;
    if (!s) return null;
    this.finishAnimation();
    const state = this.host.state();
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
    for (const fn of [...this.listeners]) {
      try {
        fn(plain(out.result));
      } catch (err) {
        console.error('vector-lab task listener threw', err);
      }
    }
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
    this.animateTo(state);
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

  /** The state changed (any edit): the feedback may now be about an older state; storage follows. */
  stateChanged(): void {
    if (this.session) this.render();
    this.scheduleSave();
  }

  /** A user edit: a move to the solution in progress stops where it is. */
  interrupt(): void {
    if (!this.applying) this.finishAnimation(false);
  }

  /** Resolves when no move to the solution is in progress. */
  idle(): Promise<void> {
    return this.animation;
  }

  dispose(): void {
    this.cancelAnimation();
    this.flush();
    this.listeners.clear();
  }

  // ---------------------------------------------------------------- internals

  /** Goes on with session `next` from the task's start state, without feedback. */
  private restart(next: TaskSession): void {
    this.cancelAnimation();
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
    const stale = !!this.checkedState && !sameState(this.checkedState, this.host.state());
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

  private animateTo(target: MutableState): void {
    this.cancelAnimation();
    if (prefersReducedMotion() || typeof requestAnimationFrame !== 'function') {
      this.apply(target, false);
      return;
    }
    const from = copyState(this.host.state());
    const t0 = performance.now();
    this.animation = new Promise<void>((done) => (this.animationDone = done));
    const step = (now: number) => {
      const k = Math.min(1, (now - t0) / SOLUTION_MS);
      if (k >= 1) {
        this.finishAnimation(true, target);
        return;
      }
      this.apply(between(from, target, ease(k)), true);
      this.frame = requestAnimationFrame(step);
    };
    this.apply(between(from, target, 0), true);
    this.frame = requestAnimationFrame(step);
  }

  /** Ends a move in progress: at `target` (its end) or where it is, as one undo entry. */
  private finishAnimation(toEnd = true, target?: MutableState): void {
    if (!this.animationDone) return;
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    if (toEnd && target) this.apply(target, true);
    else if (toEnd) {
      const s = this.session && showSolution(this.session).state;
      if (s) this.apply(s, true);
    }
    this.host.commit();
    const done = this.animationDone;
    this.animationDone = null;
    done();
  }

  private cancelAnimation(): void {
    this.finishAnimation(false);
  }

  private apply(values: MutableState, continuous: boolean): void {
    this.applying = true;
    try {
      this.host.edit(values, continuous);
    } finally {
      this.applying = false;
    }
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
    const demo = this.host.current();
    if (!this.persistKey || !demo || demo.id !== this.persistDemo) return;
    const s = this.session;
    writeAttempt(this.persistKey, { demo: demo.id, task: s?.spec.id ?? null, state: copyState(this.host.state()), session: s ? saveTaskSession(s) : null });
  }
}
