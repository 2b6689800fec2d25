/**
 * The two kinds of task the one task machine (task-control.ts) runs: a demo task, whose answer
 * is the demo's state (demo-kind.ts), and a construction task, whose answer is a construction
 * built in Construct mode (src/features/construct/ui/construct-task.ts, which loads with Construct
 * mode). The machine owns what they share — the session's statuses, checks, hints, the task
 * bar, the results it reports, persist= — and asks the kind about the figure: what to check,
 * where the start and the solution are, what it locks, what the bar shows besides.
 */
import type { MutableState } from '../../shell/state/state';
import type { AnySession, ConstructTaskResult, SessionCheck, SessionSpec, TaskResult } from '../../tasks/api';
import type { TaskExtras } from './task-panel';

/** A check's result, of either kind. */
export type KindResult = TaskResult | ConstructTaskResult;

/** A task's kind, over one lab's figure (see the file's header). */
export interface TaskKind {
  /** The demo the task is reported under ("construct" for a construction task). */
  readonly demo: string;
  readonly spec: SessionSpec;
  /** The task in its link form: a built-in id, or the spec's JSON text. */
  readonly param: string;
  /** What the student cannot change, as the bar names it ("u and v are fixed"). */
  readonly locked: readonly string[];
  /** A new session of the task, or `saved` (a kept one) restored when it fits. */
  session(saved?: unknown): AnySession;
  /** The task begins in the figure, which shows its start already: its locks, its rules. */
  begin(): void;
  /** The task ends: the figure is the student's again (nothing locked). */
  end(): void;
  /** Check: counts an attempt of what the figure shows now (or why it is refused). */
  check(session: AnySession): SessionCheck<AnySession, KindResult>;
  /** What a check of the figure would say now, counting nothing (a refused check before any other). */
  evaluate(session: AnySession): KindResult;
  /** Shows the solution in the figure: the session it leaves, or null when the task has none. */
  showSolution(session: AnySession): AnySession | null;
  /** Puts the figure back at the task's start. */
  restart(session: AnySession): void;
  /** The student's answer now, as plain JSON (a demo's state, a construction): what persist= keeps. */
  current(): unknown;
  /** The figure the last check was about is remembered (null: forgotten). */
  remember(checked: boolean): void;
  /** True when the figure changed since the check remembered. */
  changed(): boolean;
  /** The state the task starts in (Reset goes there), or null when Reset is the figure's own. */
  startState(): MutableState | null;
  /** The kind's own part of the bar (a construction task's answer and counterexample), or null. */
  extras(session: AnySession): TaskExtras | null;
  /** The extras' controls: `answer` marks an object, `difference` shows the counterexample, `back` leaves it. */
  act(action: 'answer' | 'difference' | 'back', value?: string): void;
  /** A move of the figure in progress (to a solution) ends: where it is, or at its end (`complete`). */
  finish(complete: boolean): void;
  /** A user edit: a move in progress stops where it is. */
  interrupt(): void;
  /** Resolves when no move of the figure is in progress. */
  idle(): Promise<void>;
}
