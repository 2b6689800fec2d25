/**
 * A demo task's kind (task-kind.ts): its answer is the demo's state. The task locks inputs of
 * the demo (no handle, disabled fields, refused by setState), its start and solution are states,
 * and Show solution moves the figure there (solution-move.ts: animated unless the reader prefers
 * reduced motion).
 */
import type { DemoDefinition } from '../../demos/types';
import type { TaskHost } from '../../shell/lab/lab-tasks';
import { copyState, sameState, type MutableState } from '../../shell/state/state';
import {
  checkSession, checkTask, parseTaskParam, parseTaskSpec, restoreTaskSession, sessionStartState, showSolution, startTaskSession,
  taskStartState, type AnySession, type SessionCheck, type TaskSession, type TaskSpec,
} from '../../tasks/api';
import type { KindResult, TaskKind } from './task-kind';
import type { TaskExtras } from './task-panel';
import { SolutionMove } from './solution-move';

/** What a demo task needs of its lab: the seam's host and the live state. */
export type DemoKindHost = TaskHost & { readonly session: { readonly state: MutableState } };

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

/** A demo task over the lab's state. */
export class DemoTaskKind implements TaskKind {
  readonly demo: string;
  readonly locked: readonly string[];
  private readonly move: SolutionMove;
  /** The state the feedback is about (null: none). */
  private checked: MutableState | null = null;

  constructor(private readonly host: DemoKindHost, private readonly def: DemoDefinition<any>, readonly spec: TaskSpec, readonly param: string) {
    this.demo = def.id;
    this.locked = [...(spec.lock ?? [])];
    this.move = new SolutionMove({ state: () => host.session.state, edit: (v, c) => host.edit(v, c), commit: () => host.commit() });
  }

  session(saved?: unknown): AnySession {
    return saved ? restoreTaskSession(saved, this.spec, this.demo) : startTaskSession(this.spec, this.demo);
  }

  begin(): void {
    this.host.lock(new Set(this.locked));
  }

  end(): void {
    this.move.finish(false);
    if (this.locked.length) this.host.lock(new Set());
  }

  check(session: AnySession): SessionCheck<AnySession, KindResult> {
    return checkSession(session as TaskSession, this.host.session.state);
  }

  evaluate(s: AnySession): KindResult {
    return checkTask(this.spec, this.demo, this.host.session.state, { attempt: Math.max(1, s.attempts), hintsShown: s.hintsShown, solutionShown: s.solutionShown });
  }

  showSolution(s: AnySession): AnySession | null {
    const { session, state } = showSolution(s as TaskSession);
    if (!state) return null;
    this.move.to(state);
    return session;
  }

  restart(s: AnySession): void {
    this.move.finish(false);
    this.host.edit(sessionStartState(s as TaskSession), false);
  }

  current(): unknown {
    return copyState(this.host.session.state);
  }

  remember(checked: boolean): void {
    this.checked = checked ? copyState(this.host.session.state) : null;
  }

  changed(): boolean {
    return !!this.checked && !sameState(this.checked, this.host.session.state);
  }

  startState(): MutableState | null {
    return taskStartState(this.spec, this.def);
  }

  extras(): TaskExtras | null {
    return null;
  }

  act(): void {
    /* a demo task's bar has no controls of its own */
  }

  finish(complete: boolean): void {
    this.move.finish(complete);
  }

  interrupt(): void {
    if (!this.move.editing) this.move.finish(false);
  }

  idle(): Promise<void> {
    return this.move.idle();
  }
}
