/**
 * The lab's edits that come with values to check: a state from outside (setState, a link, a
 * message, a state file), typed fields, the notes' preset, Reset. Every value is checked against
 * the demo's inputs here (state.ts); what is refused is said, never thrown. The locks of a task
 * are not checked here: the session refuses edits of locked inputs whoever makes them.
 */
import type { DemoDefinition } from '../../demos/types';
import type { LabCore, SetStateResult } from './lab-types';
import { defaultState, describeRejections, validatePartial, type MutableState, type Rejection } from '../state/state';

/** What the edits need of the lab. */
export type EditsHost = Pick<LabCore, 'session' | 'stage' | 'notice' | 'live' | 'tasks' | 'edit' | 'refresh' | 'view'> & {
  /** Runs the demo again; `fit`: a new picture, framed. */
  update(opts: { fit?: boolean }): void;
};

export class LabEdits {
  constructor(private readonly lab: EditsHost) {}

  /** The state `demo` opens in (`given` over its defaults, validated), and what the notice says of `given`. */
  opening(demo: DemoDefinition<any>, given: unknown): { state: MutableState; notes: string[] } {
    const state = defaultState(demo);
    const notes: string[] = [];
    if (given !== undefined) {
      const { values, rejected, clamped } = validatePartial(demo, given);
      Object.assign(state, values);
      if (rejected.length) notes.push(`Ignored ${describeRejections(rejected)}.`);
      if (clamped.length) notes.push(`Clamped ${describeRejections(clamped, 'value')}.`);
    }
    return { state, notes };
  }

  /** Applies a partial state from outside (validated like the URL; a task's locked inputs refused); one undo entry. */
  setState(partial: unknown): SetStateResult {
    const { session } = this.lab;
    const demo = session.current;
    if (!demo) return { applied: [], rejected: [{ name: '(state)', reason: 'no demo is shown' }] };
    const { values, rejected } = validatePartial(demo, partial, session.state);
    const refused = this.lab.edit(values, false);
    const locked: Rejection[] = refused.map((name) => ({ name, reason: 'locked by the task' }));
    this.lab.view.frameIfOutOfView();
    return { applied: Object.keys(values).filter((k) => !session.locked.has(k)), rejected: [...rejected, ...locked] };
  }

  /**
   * An edit from the inputs panel: typed numbers are held to the same limit as setState's
   * (±1e6, or ±1e15 while the precision lens is on; valueLimit in src/demos/state.ts); what is
   * refused is said in the notice and the fields show the state again.
   */
  fields(values: MutableState, continuous: boolean): void {
    const demo = this.lab.session.current;
    if (!demo) return;
    const checked = validatePartial(demo, values, this.lab.session.state);
    if (checked.rejected.length) {
      this.lab.notice.show(`Refused ${describeRejections(checked.rejected)}.`);
      this.lab.refresh();
    }
    this.lab.edit(checked.values, continuous);
  }

  /** The notes' worked example: a new picture, framed (its numbers may be far from the defaults). */
  preset(): void {
    const demo = this.lab.session.current;
    if (!demo?.preset) return;
    const next = defaultState(demo);
    Object.assign(next, validatePartial(demo, demo.preset.state).values);
    this.lab.edit(next, false);
    this.lab.stage.viewHint = demo.preset.view ?? demo.view;
    this.lab.update({ fit: true });
    this.lab.live.announce(`Loaded ${demo.preset.label}`);
  }

  /** Back to the defaults — with a task, to where the task starts. */
  reset(): void {
    const demo = this.lab.session.current;
    if (!demo) return;
    this.lab.edit(this.lab.tasks.startState() ?? defaultState(demo), false);
    this.lab.stage.viewHint = demo.view;
    this.lab.update({ fit: true });
    this.lab.live.announce('Reset to the defaults');
  }
}
