/**
 * The lab page's address bar: `#demo=<id>&state=…&world=…` (hash.ts; a demo that links itself
 * otherwise, a construction, writes its own `construct=<code>`) follows the lab, and
 * the lab follows it. Writes are trailing and throttled; during a gesture (a drag, a slider) the
 * address is written when it ends (Lab.commit flushes) or pauses for {@link GESTURE_PAUSE_MS}, not
 * while it moves: history.replaceState costs several milliseconds (tens on a phone), more than
 * a drag frame's whole budget. A demo switch or the home link pushes a history entry, everything else replaces
 * the current one; back / forward (hashchange) re-open what the address says.
 */
import type { DemoDefinition, DemoState } from '../../demos/types';
import { DEFAULT_WORLD, type WorldOptions } from '../../scene/world';
import type { Part } from '../lab/parts';
import type { Snapshot } from '../lab/snapshot';
import { parseLink, taskHashPart, type CameraView } from './parse-link';
import { formatHash } from './hash';

const URL_DELAY_MS = 200;
/** A gesture that stops moving (the button still held) for this long writes the address. */
export const GESTURE_PAUSE_MS = 1000;

/** What the address bar reads of the lab, and asks of it. */
export interface AddressHost {
  /** The open demo and its state, or null on the home page. */
  readonly currentDemo: DemoDefinition<any> | null;
  getState(): DemoState | null;
  readonly view: { readonly world: WorldOptions };
  /** The task being worked on, in its link form (it goes into the address), or null. */
  readonly taskLink: string | null;
  /** The address changed from outside (back / forward, an edited hash): open what it says. */
  followAddress(hash: string): void;
}

/** A part of the lab page: the address follows each snapshot (and the lab follows the address). */
export class AddressBar implements Part {
  private lastHash = '';
  private timer = 0;
  /** When the gesture last moved (performance.now()). */
  private lastMove = 0;

  /** `enabled` false: every method is a no-op (embeds, mount). */
  constructor(private readonly host: AddressHost, readonly enabled: boolean, signal: AbortSignal) {
    if (!enabled) return;
    // hashchange only: it also fires on back / forward between our entries (they differ by
    // hash), after the URL changed; Chrome fires popstate for a fragment navigation before.
    window.addEventListener('hashchange', () => {
      const hash = location.hash;
      if (hash !== this.lastHash) host.followAddress(hash);
    }, { signal });
  }

  /** A change of the state is written soon (not a refresh: the address is the same). */
  show(s: Snapshot): void {
    if (!s.quiet) this.schedule(s.gesture);
  }

  /**
   * Writes the address soon: trailing and throttled, or, `inGesture`, once the gesture has not
   * moved for {@link GESTURE_PAUSE_MS} (each move pushes it back; its end flushes).
   */
  schedule(inGesture = false): void {
    if (!this.enabled) return;
    if (inGesture) {
      // One timer per pause, not one per move: it checks when it fires whether the gesture has
      // moved since, and waits the rest of the pause if so.
      this.lastMove = performance.now();
      if (!this.timer) this.timer = window.setTimeout(() => this.pauseEnded(), GESTURE_PAUSE_MS);
      return;
    }
    if (this.timer) return;
    this.timer = window.setTimeout(() => this.flush(), URL_DELAY_MS);
  }

  private pauseEnded(): void {
    const rest = this.lastMove + GESTURE_PAUSE_MS - performance.now();
    if (rest > 1) this.timer = window.setTimeout(() => this.pauseEnded(), rest);
    else this.flush();
  }

  /** Writes a scheduled change now. */
  flush(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
    if (this.enabled) this.write('replace');
  }

  /** Writes the address now, as a new history entry (`push`) or over the current one. */
  write(mode: 'push' | 'replace'): void {
    if (!this.enabled) return;
    window.clearTimeout(this.timer);
    this.timer = 0;
    const demo = this.host.currentDemo;
    const state = this.host.getState();
    const hash = demo && state ? formatHash(demo.id, state, this.host.view.world, demo.link?.(state)) + taskHashPart(this.host.taskLink) : '';
    const url = hash ? hash : location.pathname + location.search;
    if (hash === this.lastHash && (hash !== '' || location.hash === '')) return;
    this.lastHash = hash;
    try {
      if (mode === 'push') history.pushState(null, '', url);
      else history.replaceState(null, '', url);
    } catch {
      /* e.g. a sandboxed frame: the lab still works without the URL */
    }
  }

  dispose(): void {
    window.clearTimeout(this.timer);
    this.timer = 0;
  }
}

/** What a lab page's address asks for: the world, and a demo to show or the home page, with a notice. */
export type LinkTarget =
  | { readonly kind: 'home'; readonly world: WorldOptions; readonly notice?: string; readonly unknown?: string }
  | { readonly kind: 'demo'; readonly world: WorldOptions; readonly id: string; readonly state?: unknown; readonly camera?: CameraView; readonly notice?: string; readonly task?: string }
  /** `#construct=<code>`: a construction for Construct mode (the code unread: '' for an empty one). */
  | { readonly kind: 'construct'; readonly world: WorldOptions; readonly code: string; readonly camera?: CameraView; readonly notice?: string };

/** Reads the lab page's hash against the demos there are (never throws). */
export function linkTarget(hash: string, demos: readonly DemoDefinition<any>[]): LinkTarget {
  const p = parseLink(hash, 'lab');
  const notes: string[] = [];
  const ignored = [...p.worldErrors, ...p.problems];
  if (ignored.length) notes.push(`Ignored ${ignored.join(', ')}.`);
  const world = { ...DEFAULT_WORLD, ...p.world };
  if (p.construct !== undefined) return { kind: 'construct', world, code: p.construct, camera: p.camera, notice: notes.join(' ') || undefined };
  if (!p.demo) return { kind: 'home', world, notice: notes.join(' ') || undefined };
  if (!demos.some((d) => d.id === p.demo)) {
    return { kind: 'home', world, unknown: p.demo, notice: `The link asks for a demo called “${p.demo.slice(0, 80)}”, which does not exist. Pick one below.` };
  }
  if (p.stateError) notes.push(`The link's state could not be read (${p.stateError}); showing the default values.`);
  return { kind: 'demo', world, id: p.demo, state: p.stateError ? undefined : p.state, camera: p.camera, notice: notes.join(' ') || undefined, ...(p.task ? { task: p.task } : {}) };
}
