/**
 * The move of the figure to a task's solution: the state eased from where it is to the solution
 * over {@link SOLUTION_MS} (at once for a reader who prefers reduced motion), as one undo entry.
 * A user edit stops it where it is; a check finishes it first.
 */
import type { MutableState } from '../../shell/state/state';

/** How long the move to the solution takes (ms). */
export const SOLUTION_MS = 700;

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
export function between(from: MutableState, to: MutableState, k: number): MutableState {
  const out: MutableState = {};
  for (const [name, b] of Object.entries(to)) {
    const a = from[name];
    if (typeof a === 'number' && typeof b === 'number') out[name] = a + (b - a) * k;
    else if (Array.isArray(a) && Array.isArray(b) && a.length === b.length) out[name] = b.map((x, i) => a[i] + (x - a[i]) * k);
    else out[name] = b;
  }
  return out;
}

/** What the move edits. */
export interface MoveHost {
  state(): MutableState;
  edit(values: MutableState, continuous: boolean): void;
  commit(): void;
}

/** One lab's move to a solution (at most one at a time). */
export class SolutionMove {
  private frame = 0;
  private applying = false;
  private done: (() => void) | null = null;
  private target: MutableState | null = null;
  private moving: Promise<void> = Promise.resolve();

  constructor(private readonly host: MoveHost) {}

  /** Whether the move itself is editing the state now (its edits must not stop it). */
  get editing(): boolean {
    return this.applying;
  }

  /** Moves to `target` (cancelling a move in progress). */
  to(target: MutableState): void {
    this.finish(false);
    if (prefersReducedMotion() || typeof requestAnimationFrame !== 'function') {
      this.apply(target, false);
      return;
    }
    const from = { ...this.host.state() };
    const t0 = performance.now();
    this.target = target;
    this.moving = new Promise<void>((resolve) => (this.done = resolve));
    const step = (now: number) => {
      const k = Math.min(1, (now - t0) / SOLUTION_MS);
      if (k >= 1) {
        this.finish(true);
        return;
      }
      this.apply(between(from, target, ease(k)), true);
      this.frame = requestAnimationFrame(step);
    };
    this.apply(between(from, target, 0), true);
    this.frame = requestAnimationFrame(step);
  }

  /** Ends a move in progress: at its end (`toEnd`) or where it is, as one undo entry. */
  finish(toEnd: boolean): void {
    if (!this.done) return;
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    if (toEnd && this.target) this.apply(this.target, true);
    this.host.commit();
    const done = this.done;
    this.done = null;
    this.target = null;
    done();
  }

  /** Resolves when no move is in progress. */
  idle(): Promise<void> {
    return this.moving;
  }

  private apply(values: MutableState, continuous: boolean): void {
    this.applying = true;
    try {
      this.host.edit(values, continuous);
    } finally {
      this.applying = false;
    }
  }
}
