/**
 * The lab's parts, and the one way a part arrives after the first frame.
 *
 * A part is anything that shows the lab: the scene, the handles, the panel and its sections, the
 * toolbar, the camera keys, the task bar. Each reads the lab's {@link Snapshot}; none is pushed
 * calls one by one. A part whose code is split off the first chunk (most of them: a deep link
 * draws its demo before it loads anything else, see module-source.ts) joins with
 * {@link Parts.later}: when it arrives it is shown the current snapshot, so nothing has to keep
 * calls for it while it loads, and {@link Parts.idle} waits for it. A named part is found with
 * {@link Parts.get} (the task machine, a companion), undefined until it is there.
 */
import { afterNextFrame } from '../dom/dom';
import type { Snapshot } from './snapshot';

/** Something that shows the lab's snapshot. */
export interface Part {
  /** A demo opened (another one, or the same again): rebuild for it. {@link show} follows. */
  open?(s: Snapshot): void;
  /** The snapshot after every update (a part that joins late is opened and shown the current one at once). */
  show?(s: Snapshot): void;
  /** No demo any more (the home page). */
  close?(): void;
  /** Resolves when the part shows the last snapshot (typeset, traced, moved to a solution…). */
  idle?(): Promise<void>;
  /** The lab is going away. */
  dispose?(): void;
}

/** Resolves just after the next frame: where parts that are not needed to draw start loading. */
export function nextFrame(): Promise<void> {
  return new Promise<void>((resolve) => afterNextFrame(resolve));
}

/** The parts of one lab (see the file's header). */
export class Parts<P extends Part = Part> {
  private readonly parts: P[] = [];
  private readonly named = new Map<string, P>();
  private readonly loading = new Map<string, Promise<P | null>>();
  private readonly pending = new Set<Promise<unknown>>();
  private readonly waiting = new Map<string, ((part: P) => void)[]>();
  private last: Snapshot | null = null;
  private disposed = false;

  /** `shows` says whether a part is shown snapshots now (a hidden panel section is not). */
  constructor(private readonly shows: (part: P) => boolean = () => true) {}

  /** The snapshot shown last (null on the home page and before the first demo). */
  get snapshot(): Snapshot | null {
    return this.last;
  }

  /** Joins `part` now (opened and shown the current snapshot at once); `name` makes it findable with {@link get}. */
  add<Q extends P>(part: Q, name?: string): Q {
    this.parts.push(part);
    if (this.last && this.shows(part)) {
      part.open?.(this.last);
      part.show?.(this.last);
    }
    if (name) {
      this.named.set(name, part);
      for (const resolve of this.waiting.get(name) ?? []) resolve(part);
      this.waiting.delete(name);
    }
    return part;
  }

  /** Resolves with the part `name` once it has joined (at once when it has). */
  when<Q extends P>(name: string): Promise<Q> {
    const part = this.named.get(name);
    if (part) return Promise.resolve(part as Q);
    return new Promise<Q>((resolve) => {
      const list = this.waiting.get(name) ?? [];
      list.push(resolve as (part: P) => void);
      this.waiting.set(name, list);
    });
  }

  /** The part added under `name`, or undefined (not loaded yet, or none). */
  get<Q extends P>(name: string): Q | undefined {
    return this.named.get(name) as Q | undefined;
  }

  /** Every part, in the order they joined. */
  get all(): readonly P[] {
    return this.parts;
  }

  /**
   * Loads a part when `when` resolves (default: just after the next frame) and joins it: `load`
   * makes it (and puts its elements in the page). Resolves with the part, or null when its code
   * could not be loaded (said in the console: the lab works on without it) or the lab went away.
   * The same `name` is loaded once; asking again gives the same promise.
   */
  later<Q extends P>(name: string, load: () => Promise<Q>, when: Promise<unknown> = nextFrame()): Promise<Q | null> {
    const loading = this.loading.get(name);
    if (loading) return loading as Promise<Q | null>;
    const p = when.then(load).then((part) => {
      if (this.disposed) {
        part.dispose?.();
        return null;
      }
      return this.add(part, name);
    }, (e: unknown) => {
      console.error(`Vector Geometry Lab: the ${name} could not be loaded`, e);
      this.loading.delete(name);
      return null;
    });
    this.loading.set(name, p);
    this.track(p);
    return p;
  }

  /** Work that {@link idle} waits for (a demo's deferred code, the rest of the catalogue). */
  track(work: Promise<unknown>): void {
    const done = work.then(() => undefined, () => undefined).finally(() => this.pending.delete(done));
    this.pending.add(done);
  }

  /** A demo opened: every part shown is opened for it, then shown `s`. */
  open(s: Snapshot): void {
    this.last = s;
    for (const part of this.parts) if (this.shows(part)) part.open?.(s);
    this.publish(s);
  }

  /** Shows `s` in every part, in the order they joined; `hold` keeps some back (out of sight during a drag). */
  publish(s: Snapshot, hold?: (part: P) => boolean): void {
    this.last = s;
    for (const part of this.parts) if (this.shows(part) && !hold?.(part)) part.show?.(s);
  }

  /** The home page: every part closes. */
  close(): void {
    this.last = null;
    for (const part of this.parts) part.close?.();
  }

  /** Resolves when nothing is loading and every part is idle. */
  async idle(): Promise<void> {
    while (this.pending.size) await Promise.all([...this.pending]);
    await Promise.all(this.parts.filter(this.shows).map((p) => p.idle?.()));
    // A part that went idle may have started more work (a late part loading another).
    if (this.pending.size) await this.idle();
  }

  dispose(): void {
    this.disposed = true;
    for (const part of this.parts.splice(0)) part.dispose?.();
    this.named.clear();
    this.waiting.clear();
  }
}
