/** Undo / redo of whole states (they are small): one entry per drag gesture, field edit or nudge. */
import type { DemoState } from '../../demos/types';
import { copyState, sameState, type MutableState } from './state';

const LIMIT = 200;

export class UndoStack {
  private past: MutableState[] = [];
  private future: MutableState[] = [];

  /** Records `before` as the state to go back to (clears the redo branch). */
  push(before: DemoState): void {
    const last = this.past[this.past.length - 1];
    if (last && sameState(last, before)) return;
    this.past.push(copyState(before));
    if (this.past.length > LIMIT) this.past.shift();
    this.future = [];
  }

  /** The state to restore for undo (given the current one), or null. */
  undo(current: DemoState): MutableState | null {
    const s = this.past.pop();
    if (!s) return null;
    this.future.push(copyState(current));
    return s;
  }

  redo(current: DemoState): MutableState | null {
    const s = this.future.pop();
    if (!s) return null;
    this.past.push(copyState(current));
    return s;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  clear(): void {
    this.past = [];
    this.future = [];
  }
}
