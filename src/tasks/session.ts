/**
 * A task being worked on: a pure state machine the Task panel renders and the embedding API
 * drives. Every transition returns a new session; nothing here touches the page.
 *
 *   open ──check, all goals hold──▶ solved ──tryAgain──▶ open
 *   open ──check, a goal fails, no checks left──▶ out-of-attempts   (only resetTaskSession leaves it)
 *   open ──showSolution──▶ revealed ──tryAgain──▶ open
 *
 * Hints are shown one at a time in any status. `tryAgain` keeps the checks used, the hints shown
 * and the fact that the solution was seen (so attempts cannot be renewed by trying again);
 * `resetTaskSession` starts over completely (H5P's resetTask). Scores follow H5P: `getScore` is
 * the last check's score (0 before any), `getMaxScore` is 1. A session is plain JSON, so it can
 * be saved (persist=) and restored with {@link restoreTaskSession}.
 *
 * The machine is the same for both kinds of task: a demo task (its state is a demo's state, the
 * functions here) and a construction task (its state is a construction: construct/session.ts
 * starts, checks and shows its solution with the same transitions, {@link recordCheck} and
 * {@link refusedCheck}).
 */
import type { MutableState } from '../demos/state';
import type { TaskSpec } from '../demos/task-spec';
import type { DemoDefinition } from '../demos/types';
import { evaluateTask, requireDemo, resolveTask, taskSolutionState, taskStartState, type TaskResult } from './check';

/** Where a session stands (see the diagram above). */
export type TaskStatus = 'open' | 'solved' | 'out-of-attempts' | 'revealed';

/** What the session machine reads of a spec, of either kind. */
export interface SessionSpec {
  readonly id: string;
  readonly prompt: string;
  readonly hints?: readonly string[];
  readonly attempts?: number;
  readonly solution?: unknown;
}

/** What the session machine reads of a check's result, of either kind. */
export interface SessionResult {
  readonly passed: boolean;
  readonly score: number;
  readonly attemptsLeft: number | null;
}

/** A task being worked on (plain data; every transition returns a new one): a demo task's by default. */
export interface TaskSession<S extends SessionSpec = TaskSpec, R extends SessionResult = TaskResult> {
  /** The demo's id ("construct" for a construction task). */
  readonly demo: string;
  readonly spec: S;
  readonly status: TaskStatus;
  /** Checks made. */
  readonly attempts: number;
  /** Hints shown so far (the first `hintsShown` of `spec.hints`). */
  readonly hintsShown: number;
  /** The solution has been shown at some point (kept by tryAgain, reported in every later result). */
  readonly solutionShown: boolean;
  /** The last check's score (0 before any check): H5P's getScore(). */
  readonly score: number;
  /** The last check's result, null before the first (and after a restore). */
  readonly last: R | null;
}

/** A session of either kind, for the transitions that do not depend on it. */
export type AnySession = TaskSession<SessionSpec, SessionResult>;

/** Why a check was refused. */
export type RefusalReason = 'solved' | 'no-attempts-left' | 'solution-shown';

/** The outcome of {@link checkSession}: the check's result and the new session, or why it was refused (session unchanged). */
export type SessionCheck<T extends AnySession = TaskSession, R extends SessionResult = TaskResult> =
  | { readonly kind: 'checked'; readonly session: T; readonly result: R }
  | { readonly kind: 'refused'; readonly session: T; readonly reason: RefusalReason; readonly message: string };

function demoOf(session: TaskSession): DemoDefinition<any> {
  return requireDemo('task session', session.demo);
}

/**
 * A new session for a task of a demo (a spec from parseTaskSpec, any spec object, or a built-in
 * task id). Throws on misuse (unknown demo or task, invalid spec), naming the argument.
 */
export function startTaskSession(spec: TaskSpec | string, demoId: string): TaskSession {
  const demo = requireDemo('startTaskSession', demoId);
  return { demo: demo.id, spec: resolveTask('startTaskSession', spec, demo), status: 'open', attempts: 0, hintsShown: 0, solutionShown: false, score: 0, last: null };
}

/** Checks left (null: unlimited). */
export function attemptsLeft(session: AnySession): number | null {
  return session.spec.attempts === undefined ? null : Math.max(0, session.spec.attempts - session.attempts);
}

/** Whether Check is available now. */
export function canCheck(session: AnySession): boolean {
  return session.status === 'open';
}

/** Why a check is refused now (the session unchanged), or null when it may run. */
export function refusedCheck<T extends AnySession>(session: T): SessionCheck<T, never> | null {
  switch (session.status) {
    case 'solved':
      return { kind: 'refused', session, reason: 'solved', message: 'Solved already: Try again to start over.' };
    case 'revealed':
      return { kind: 'refused', session, reason: 'solution-shown', message: 'The solution is shown: Try again to solve it yourself.' };
    case 'out-of-attempts':
      return { kind: 'refused', session, reason: 'no-attempts-left', message: `No checks left (all ${session.spec.attempts} used).` };
    default:
      return null;
  }
}

/** Check: counts the attempt and evaluates `state` (refused, unchanged, when the session is not open). */
export function checkSession(session: TaskSession, state: unknown): SessionCheck {
  const refused = refusedCheck(session);
  if (refused) return refused;
  const result = evaluateTask(session.spec, demoOf(session), state, checkOptions(session));
  return { kind: 'checked', session: recordCheck(session, result), result };
}

/** The bookkeeping of the next check of `session`: its number, the hints shown, the solution seen. */
export function checkOptions(session: AnySession): { attempt: number; hintsShown: number; solutionShown: boolean } {
  return { attempt: session.attempts + 1, hintsShown: session.hintsShown, solutionShown: session.solutionShown };
}

/** The session after a check that gave `result` (counted: one more attempt, its status and score). */
export function recordCheck<S extends SessionSpec, R extends SessionResult>(session: TaskSession<S, R>, result: R): TaskSession<S, R> {
  const status: TaskStatus = result.passed ? 'solved' : result.attemptsLeft === 0 ? 'out-of-attempts' : 'open';
  return { ...session, attempts: session.attempts + 1, status, score: result.score, last: result };
}

/** The session once the solution is shown: 'revealed' when it was open (checks refused until tryAgain). */
export function revealSolution<T extends AnySession>(session: T): T {
  const status: TaskStatus = session.status === 'open' ? 'revealed' : session.status;
  return { ...session, status, solutionShown: true };
}

/** The hints shown so far, in order. */
export function shownHints(session: AnySession): readonly string[] {
  return (session.spec.hints ?? []).slice(0, session.hintsShown);
}

/** Whether another hint can be shown. */
export function hasMoreHints(session: AnySession): boolean {
  return session.hintsShown < (session.spec.hints?.length ?? 0);
}

/** Shows the next hint (the same session when there is none left). */
export function showNextHint<T extends AnySession>(session: T): T {
  return hasMoreHints(session) ? { ...session, hintsShown: session.hintsShown + 1 } : session;
}

/**
 * Show solution: the session becomes 'revealed' (checks refused until tryAgain) and `state` is
 * the full state to move the figure to (the solution over the task's start). Tasks without a
 * solution: the same session and a null state. An exhausted or solved session may still look.
 */
export function showSolution(session: TaskSession): { session: TaskSession; state: MutableState | null } {
  const state = taskSolutionState(session.spec, demoOf(session));
  if (!state) return { session, state: null };
  return { session: revealSolution(session), state };
}

/**
 * Try again: back to 'open' from 'solved' or 'revealed' (the figure goes back to
 * {@link sessionStartState}); checks used, hints and `solutionShown` are kept. Out of attempts
 * stays out of attempts.
 */
export function tryAgain<T extends AnySession>(session: T): T {
  if (session.status === 'out-of-attempts') return session;
  return { ...session, status: attemptsLeft(session) === 0 ? 'out-of-attempts' : 'open' };
}

/** Starts the same task over: no checks, no hints, nothing shown (H5P's resetTask). */
export function resetTaskSession<T extends AnySession>(session: T): T {
  return { ...session, status: 'open', attempts: 0, hintsShown: 0, solutionShown: false, score: 0, last: null };
}

/** The state the figure starts (and restarts) in: the task's start over the demo's defaults. */
export function sessionStartState(session: TaskSession): MutableState {
  return taskStartState(session.spec, demoOf(session));
}

/** H5P's getScore(): the last check's score, 0 before any check. */
export function getScore(session: AnySession): number {
  return session.score;
}

/** H5P's getMaxScore(): 1 (a task is solved or not). */
export function getMaxScore(_session: AnySession): number {
  return 1;
}

/** "2 of 3 checks left" / "unlimited checks", for the panel. */
export function attemptsText(session: AnySession): string {
  const left = attemptsLeft(session);
  if (left === null) return 'unlimited checks';
  return `${left} of ${session.spec.attempts} ${session.spec.attempts === 1 ? 'check' : 'checks'} left`;
}

const STATUSES: readonly TaskStatus[] = ['open', 'solved', 'out-of-attempts', 'revealed'];

function count(v: unknown, max: number): number | null {
  return typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= max ? v : null;
}

/**
 * A saved session (e.g. from localStorage, for persist=) restored for this task: its counters and
 * status are taken when they are plausible for the task, otherwise the session starts fresh. The
 * last result is not restored (the next check recomputes it from the restored state); the score is. Never
 * throws for bad saved data; throws like {@link startTaskSession} for a bad task or demo.
 */
export function restoreTaskSession(saved: unknown, spec: TaskSpec | string, demoId: string): TaskSession {
  return restoredSession(saved, startTaskSession(spec, demoId));
}

/**
 * A saved session's counters, status and score over `fresh` (a new session of the same task),
 * when they are plausible for it; else `fresh` itself. Never throws.
 */
export function restoredSession<T extends AnySession>(saved: unknown, fresh: T): T {
  if (saved === null || typeof saved !== 'object' || Array.isArray(saved)) return fresh;
  const s = saved as Record<string, unknown>;
  if (s.demo !== fresh.demo || s.taskId !== fresh.spec.id) return fresh;
  const attempts = count(s.attempts, fresh.spec.attempts ?? Number.MAX_SAFE_INTEGER);
  const hintsShown = count(s.hintsShown, fresh.spec.hints?.length ?? 0);
  const status = STATUSES.find((x) => x === s.status);
  if (attempts === null || hintsShown === null || !status || typeof s.solutionShown !== 'boolean') return fresh;
  const left = fresh.spec.attempts === undefined ? null : fresh.spec.attempts - attempts;
  const score = s.score === 1 && status === 'solved' ? 1 : 0;
  const consistent = (status !== 'out-of-attempts' || left === 0) && (status !== 'solved' || attempts > 0) && (status !== 'revealed' || s.solutionShown);
  if (!consistent) return fresh;
  return { ...fresh, attempts, hintsShown, status: left === 0 && status === 'open' ? 'out-of-attempts' : status, solutionShown: s.solutionShown, score };
}

/** What {@link saveTaskSession} writes and {@link restoreTaskSession} reads back (plain JSON). */
export interface SavedTaskSession {
  readonly demo: string;
  readonly taskId: string;
  readonly status: TaskStatus;
  readonly attempts: number;
  readonly hintsShown: number;
  readonly solutionShown: boolean;
  readonly score: number;
}

/** The session's ids, counters, status and score, for localStorage (persist=); the state is saved by the caller. */
export function saveTaskSession(session: AnySession): SavedTaskSession {
  const { demo, status, attempts, hintsShown, solutionShown, score } = session;
  return { demo, taskId: session.spec.id, status, attempts, hintsShown, solutionShown, score };
}
