/**
 * The scene's text alternative: the open demo's own sentence for the current state
 * (its `describe`, tested in Node for every demo's default and preset), in a visually hidden
 * paragraph beside the canvas that the canvas names as its description (aria-describedby). It is
 * kept up to date on every update, and read out politely in the lab's live region only once the
 * state settles — after a discrete edit (a field, a preset, undo), at the end of a drag, after a
 * run of keyboard nudges — never on every pointer move: {@link SceneDescription.settle} waits
 * {@link SETTLE_MS} of quiet first.
 */
import type { DemoDefinition, DemoState } from '../../demos/types';
import { el, uid } from '../dom/dom';
import { cancelIdle, onIdle } from '../dom/idle';
import type { LiveRegion } from '../dom/live-region';
import type { Part } from '../lab/parts';
import { errorText, type DemoOutputs } from '../state/run-demo';
import type { Snapshot } from '../lab/snapshot';

/** How long the state must stay still before its description is read out (ms). */
export const SETTLE_MS = 1000;

/**
 * The sentence for `demo` in `state` (its `describe`, guarded): when the demo failed or has no
 * sentence, a plain one that says so — never an exception.
 */
export function sceneSentence(demo: DemoDefinition<any>, state: DemoState, outputs: DemoOutputs): string {
  const fallback = `The ${demo.dim}D view of ${demo.title}.`;
  if (outputs.result === undefined && outputs.error) return `${fallback} ${outputs.error}`;
  if (typeof demo.describe !== 'function') return fallback;
  try {
    const s = demo.describe(state, outputs.result);
    return typeof s === 'string' && s.trim() !== '' ? s : fallback;
  } catch (e) {
    return `${fallback} (Its description failed: ${errorText(e)}.)`;
  }
}

/** A part of the lab: the scene's sentence follows each snapshot. */
export class SceneDescription implements Part {
  /** The paragraph (visually hidden; the canvas's aria-describedby points at its id). */
  readonly element: HTMLElement;
  private timer = 0;
  /** The sentence shown, and the one still to make (a drag's, made in idle time). */
  private shown = '';
  private pending: (() => string) | null = null;
  private idleWork = 0;

  constructor(private readonly live: LiveRegion, private readonly delay = SETTLE_MS) {
    this.element = el('p', { class: 'vgl-visually-hidden vgl-scene-description', id: uid('vgl-scene-description') });
  }

  /** The snapshot's sentence: made at once, or in idle time during a drag. */
  show(s: Snapshot): void {
    this.set(() => sceneSentence(s.demo, s.state, s), s.gesture);
  }

  /** The home page: no sentence, nothing to read out. */
  close(): void {
    this.cancel();
    this.set('');
  }

  dispose(): void {
    this.cancel();
  }

  /** The current sentence ('' on the home page). */
  get text(): string {
    this.flush();
    return this.shown;
  }

  /**
   * Shows `text` as the scene's description (not read out: see {@link settle}). With `later`
   * (a drag is on), the sentence is made and written in idle time — a screen reader is not
   * reading it while the pointer moves — or when it is asked for, whichever comes first.
   */
  set(text: string | (() => string), later = false): void {
    if (later && typeof text === 'function') {
      this.pending = text;
      this.idleWork ||= onIdle(() => {
        this.idleWork = 0;
        this.flush();
      });
      return;
    }
    this.pending = null;
    this.write(typeof text === 'function' ? text() : text);
  }

  /** Writes a sentence made later now. */
  private flush(): void {
    if (this.idleWork) cancelIdle(this.idleWork);
    this.idleWork = 0;
    const f = this.pending;
    this.pending = null;
    if (f) this.write(f());
  }

  private write(text: string): void {
    if (text === this.shown) return;
    this.shown = text;
    this.element.textContent = text;
  }

  /** Reads the description out once nothing has changed for a while (each call restarts the wait). */
  settle(): void {
    this.flush();
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      this.timer = 0;
      if (this.text) this.live.announce(this.text);
    }, this.delay);
  }

  /** Drops a pending read-out (the demo closed). */
  cancel(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
    if (this.idleWork) cancelIdle(this.idleWork);
    this.idleWork = 0;
    this.pending = null;
  }
}
