/**
 * A construction task in the lab: the kind (src/features/tasks/task-kind.ts) the one task machine
 * runs when the answer is a construction, and its opener (`#task=<id>` with no demo,
 * `#construct=…&task=…`, `mount(el, { task })`). The task's construction opens in Construct mode
 * with its rules (the given objects stay, the locked ones do not move, only the allowed ops are
 * offered); the bar marks the answer; Check runs checkConstructionTask on the construction —
 * the very function a server runs, with the same seed; a failed check offers its counterexample,
 * shown in the figure beside the expected object, and the way back to the student's own
 * construction (its history untouched). Loaded with Construct mode, never with a demo.
 */
import { emptyConstruction, opRow, isDerived, serialize, setAnswer, type Construction } from '../../../construct';
import type { ConstructTaskModule, ConstructTaskOptions, TaskHost, TaskMachine } from '../../../shell/lab/lab-tasks';
import type { LabCore } from '../../../shell/lab/lab-types';
import {
  checkConstructionTask, checkConstructSession, CONSTRUCT_TASK_DEMO, constructSessionSolution, constructTaskOpening, constructTaskRules,
  constructTaskStart, differenceScene, parseConstructTaskParam, restoreConstructSession, startConstructSession,
  type AnySession, type ConstructTaskResult, type ConstructTaskSession, type ConstructTaskSpec, type DifferenceScene, type SessionCheck,
} from '../../../tasks/api';
import type { KindMachine } from '../../tasks/task-control';
import type { KindResult, TaskKind } from '../../tasks/task-kind';
import type { TaskExtras } from '../../tasks/task-panel';
import { problemsText, readConstructionInput } from '../read-input';
import { sessionOf } from './open';
import { answerOf, type ConstructRules, type ConstructSession } from './session';
import { lockedNotice } from '../../tasks/locked-notice';

/** A construction task over the lab's Construct session. */
export class ConstructTaskKind implements TaskKind {
  readonly demo = CONSTRUCT_TASK_DEMO;
  readonly locked: readonly string[];
  private readonly rules: ConstructRules;
  /** The construction the last check was about (null: none remembered). */
  private checked: Construction | null = null;
  /** The counterexample in the figure, or null. */
  private scene: DifferenceScene | null = null;
  /** The last check's result, as the bar last showed it. */
  private last: ConstructTaskResult | null = null;

  constructor(private readonly lab: LabCore, private readonly construct: ConstructSession, readonly spec: ConstructTaskSpec, readonly param: string) {
    const r = constructTaskRules(spec);
    this.locked = r.locked;
    this.rules = { given: new Set(r.given), locked: new Set(r.locked), tools: new Set(r.tools), answer: spec.answer };
  }

  session(saved?: unknown): AnySession {
    return saved ? restoreConstructSession(saved, this.spec) : startConstructSession(this.spec);
  }

  begin(): void {
    this.construct.setRules(this.rules);
  }

  end(): void {
    this.scene = null;
    if (this.construct.rules === this.rules) this.construct.setRules(null);
  }

  check(session: AnySession): SessionCheck<AnySession, KindResult> {
    return checkConstructSession(session as ConstructTaskSession, this.submission());
  }

  evaluate(s: AnySession): KindResult {
    return checkConstructionTask(this.spec, this.submission(), { attempt: Math.max(1, s.attempts), hintsShown: s.hintsShown, solutionShown: s.solutionShown });
  }

  showSolution(s: AnySession): AnySession | null {
    const { session, construction } = constructSessionSolution(s as ConstructTaskSession);
    if (!construction) return null;
    this.back();
    // One entry of the history: Undo gives the student's own construction back.
    this.construct.apply(construction, 'show the solution');
    return session;
  }

  restart(): void {
    this.back();
    this.construct.apply(constructTaskStart(this.spec), 'start the task again');
  }

  current(): unknown {
    return this.submission();
  }

  remember(checked: boolean): void {
    this.checked = checked ? this.construct.construction : null;
  }

  changed(): boolean {
    return !!this.checked && this.construct.construction !== this.checked;
  }

  startState(): null {
    return null;
  }

  extras(session: AnySession): TaskExtras {
    // Undo while the counterexample was shown took the student back.
    if (this.scene && !this.construct.previewing) this.scene = null;
    const last = session.last as ConstructTaskResult | null;
    this.last = last && !last.passed && last.counterexample ? last : null;
    const c = this.construct.construction;
    const options = [{ value: '', text: 'choose an object' }, ...c.objects.filter((o) => !this.rules.given.has(o.id)).map((o) => ({
      value: o.id, text: `${o.id} (${isDerived(o) ? opRow(o.op)?.result ?? o.op : o.type})`,
    }))];
    return {
      answer: { options, value: answerOf(c, this.spec.answer) ?? '', disabled: !!this.scene },
      difference: this.last ? { showing: this.scene ? { where: this.scene.where, values: this.scene.values } : null } : null,
    };
  }

  act(action: 'answer' | 'difference' | 'back', value?: string): void {
    if (action === 'back') this.back();
    else if (action === 'difference') this.showDifference();
    else if (!this.scene) {
      const id = value || null;
      const r = setAnswer(this.construct.construction, id);
      if (r.kind !== 'ok') return;
      this.construct.apply(r.construction, id ? `mark ${id} as the answer` : 'unmark the answer');
      this.lab.live.announce(id ? `${id} is your answer` : 'No object is marked as the answer');
    }
  }

  finish(): void {
    this.back();
  }

  interrupt(): void {
    /* nothing moves by itself */
  }

  idle(): Promise<void> {
    return Promise.resolve();
  }

  /** The construction as the check reads it. */
  private submission(): Record<string, unknown> {
    return serialize(this.construct.construction);
  }

  /** The last check's counterexample in the figure: the given objects there, the answer and the expected object. */
  private showDifference(): void {
    const r = this.last;
    if (!r?.counterexample || this.scene) return;
    const answer = (r.state?.answer as string | undefined) ?? this.spec.answer;
    this.scene = differenceScene(this.spec, r.counterexample, answer);
    // The preview keeps the camera it had and puts it back when it ends (by Back or by Undo).
    this.construct.preview(this.scene.construction);
    // The given objects have moved, and the two answers may lie apart: both are brought into view.
    this.lab.view.frameIfOutOfView();
    this.lab.live.announce(`${this.scene.where} ${this.scene.values}`);
  }

  private back(): void {
    if (!this.scene) return;
    this.scene = null;
    this.construct.endPreview();
  }
}

/** Lines of the opening's notice: what of a kept or linked construction was changed, and the locked objects put back. */
function openingNotes(opening: { readonly problems: readonly string[]; readonly lockedKept: readonly string[] }): string[] {
  const notes = opening.problems.map((p) => `${p.charAt(0).toUpperCase()}${p.slice(1)}.`);
  const locked = lockedNotice(opening.lockedKept);
  if (locked) notes.push(locked);
  return notes;
}

/**
 * Opens a construction task (a built-in id, a spec's JSON text or a spec object) in Construct mode
 * and begins it in `machine`: a kept attempt (persist=) or the link's construction when it still
 * fits the task, else the task's start. A task that cannot be read opens nothing: Construct mode
 * shows the link's construction (or an empty one) and the task bar says why.
 */
export const openConstructTask: ConstructTaskModule['openConstructTask'] = (host: TaskHost, machine: TaskMachine, task: unknown, opts: ConstructTaskOptions) => {
  // The seam's host is the Lab, which Construct mode sees as its LabCore.
  const lab = host as unknown as LabCore;
  const control = machine as TaskMachine & KindMachine;
  const session = sessionOf(lab);
  const parsed = parseConstructTaskParam(task);
  const linked = opts.construction === undefined ? null : readConstructionInput(opts.construction);
  const notes = opts.notice ? [opts.notice] : [];
  if (linked?.kind === 'invalid') notes.push(`The link’s construction could not be opened: ${problemsText(linked.errors)}.`);
  const show = (c: Construction) => session.load(c, { keepTask: true, camera: opts.camera, notice: notes.join(' ') || undefined, push: opts.push });
  if (parsed.kind === 'invalid') {
    show(linked?.kind === 'ok' ? linked.construction : emptyConstruction());
    control.fail(`This task could not be opened: ${parsed.errors.join('; ')}`);
    return;
  }
  const spec = parsed.spec;
  const saved = control.restoreAttempt(opts.persist, CONSTRUCT_TASK_DEMO, spec.id);
  const opening = constructTaskOpening(spec, saved?.state ?? (linked?.kind === 'ok' ? serialize(linked.construction) : undefined));
  notes.push(...openingNotes(opening));
  show(opening.construction);
  control.beginKind(new ConstructTaskKind(lab, session, spec, parsed.builtIn ? spec.id : JSON.stringify(spec)), saved?.session);
};
