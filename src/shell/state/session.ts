/**
 * The lab's state and history: which demo is open, its state, and undo / redo. Every change to
 * the state goes through here — a user edit (field, drag, nudge), an undo, a state from outside —
 * so the rules live in one place: continuous edits (a drag, a slider) become one undo entry when
 * the gesture is committed, discrete edits get their own, inputs declared `planar` are kept
 * in z = 0, and the inputs a task locks keep their values whoever asks (a drag, a field, a
 * script's setState, a message from the host page: this is the one place that refuses them). No DOM and no listeners: each change returns whether the state changed ({@link
 * DemoSession.edit}, undo, redo, commit, cancelGesture), and the Lab redraws when it did.
 */
import type { DemoDefinition } from '../../demos/types';
import { copyState, copyValue, defaultState, enforcePlanar, sameState, sameValue, type MutableState } from './state';
import { UndoStack } from './undo';

export class DemoSession {
  private demo: DemoDefinition<any> | null = null;
  private values: MutableState = {};
  private readonly history = new UndoStack();
  /** The state when the current continuous gesture began, or null outside one. */
  private gestureStart: MutableState | null = null;
  private lockedSet: ReadonlySet<string> = new Set();

  /** The inputs no edit may change (a task's locks); they keep their values until unlocked. */
  get locked(): ReadonlySet<string> {
    return this.lockedSet;
  }

  /** Locks these inputs (replacing the locks before); an empty set unlocks them all. */
  lock(names: ReadonlySet<string>): void {
    this.lockedSet = names;
  }

  /** Whether a continuous gesture (a drag, a slider) is going on. */
  get inGesture(): boolean {
    return this.gestureStart !== null;
  }

  /** The open demo, or null on the home page. */
  get current(): DemoDefinition<any> | null {
    return this.demo;
  }

  /** The live state (do not mutate: use {@link edit}). */
  get state(): MutableState {
    return this.values;
  }

  /** True when there is something to undo (an entry, or a gesture in progress). */
  get canUndo(): boolean {
    return this.history.canUndo || this.gestureStart !== null;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Opens `demo` with `state` (already validated); the history starts empty. */
  open(demo: DemoDefinition<any>, state: MutableState): void {
    this.demo = demo;
    this.lockedSet = new Set();
    this.values = enforcePlanar(demo, state);
    this.history.clear();
    this.gestureStart = null;
  }

  /** Back to no demo. */
  close(): void {
    this.demo = null;
    this.lockedSet = new Set();
    this.values = {};
    this.history.clear();
    this.gestureStart = null;
  }

  /**
   * An edit of some inputs. `continuous` edits are merged into one undo entry, closed by
   * {@link commit}; a discrete edit gets its own. Values of locked inputs are not applied: they
   * are returned in `refused` (when they differ from the locked value). `changed`: whether the
   * state changed.
   */
  edit(values: MutableState, continuous: boolean): { changed: boolean; refused: string[] } {
    const demo = this.demo;
    const refused: string[] = [];
    if (!demo) return { changed: false, refused };
    const before = copyState(this.values);
    const next = copyState(this.values);
    for (const [k, v] of Object.entries(values)) {
      if (!(k in next)) continue;
      if (this.lockedSet.has(k)) {
        if (!sameValue(v, next[k])) refused.push(k);
        continue;
      }
      next[k] = copyValue(v);
    }
    const fixed = enforcePlanar(demo, next);
    if (sameState(fixed, this.values)) return { changed: false, refused };
    this.values = fixed;
    if (continuous) this.gestureStart ??= before;
    else {
      this.commit();
      this.history.push(before);
    }
    return { changed: true, refused };
  }

  /** Starts a gesture (a drag): everything until {@link commit} or {@link cancelGesture} is one entry. */
  beginGesture(): void {
    this.commit();
    this.gestureStart = copyState(this.values);
  }

  /** Ends a continuous edit; returns whether it made an undo entry. */
  commit(): boolean {
    const start = this.gestureStart;
    this.gestureStart = null;
    if (start && this.demo && !sameState(start, this.values)) {
      this.history.push(start);
      return true;
    }
    return false;
  }

  /** Puts back the state of before the gesture (Escape during a drag); false when none was going on. */
  cancelGesture(): boolean {
    const start = this.gestureStart;
    if (!start) return false;
    this.gestureStart = null;
    this.values = start;
    return true;
  }

  /** Goes back one entry; false when there is none. */
  undo(): boolean {
    return this.travel((current) => this.history.undo(current));
  }

  /** Goes forward again one undone entry; false when there is none. */
  redo(): boolean {
    return this.travel((current) => this.history.redo(current));
  }

  private travel(step: (current: MutableState) => MutableState | null): boolean {
    this.commit();
    const s = step(this.values);
    if (!s) return false;
    this.values = s;
    return true;
  }

  /** The demo's defaults, for Reset. */
  defaults(): MutableState {
    return this.demo ? defaultState(this.demo) : {};
  }
}
