/**
 * Which parts of the panel are on screen, so that a drag rewrites only those.
 *
 * During a drag of a handle the panel beside the scene is mostly out of sight: on a phone it is
 * below the picture, on a desktop the values and the fields are below the fold of its scroll
 * box. Rewriting their numbers on every move is most of a drag frame's DOM work, and nobody sees
 * it. {@link SectionGate} holds the updates of the sections {@link OnScreen} knows to be off
 * screen, for Panels (src/shell/panel/panels.ts); they are brought up to date when the gesture ends, and
 * at once whenever one may come into view:
 * - a scroll (of the page or of the panel) and a resize: their events run in the frame's
 *   rendering steps, before its animation frames and its paint;
 * - a section changing size (a formula with one case more pushes the next section up):
 *   ResizeObserver runs after layout and before paint, so the sections it brings into view are
 *   caught up in the frame it lays out (their boxes are read there, where layout is clean);
 * - IntersectionObserver saying that a section is now on screen (the safety net: it runs after
 *   the frame, for anything the three above did not foresee).
 *
 * "Off screen" is IntersectionObserver's view (the viewport, clipped by the scroll boxes between),
 * less {@link HEADROOM_PX} at the bottom: a section that only peeks in by its top padding and
 * heading shows none of its numbers yet. An element it has not reported on yet, or where it does
 * not exist (Node), counts as on screen.
 */
import type { Snapshot } from '../lab/snapshot';
import type { PanelSection } from './panel-section';

/**
 * How far a section may peek in at the bottom of the screen and still count as out of sight: no
 * number of the panel starts this close to its section's top (the formula's first row is 35 px
 * down, the values' 25 px, the first field below the preset buttons; the e2e demo-page sweep
 * checks it in every demo).
 */
export const HEADROOM_PX = 20;

/**
 * The panel's gate during a drag: holds the latest update of each section out of sight, and
 * hands them over when one may have come into view ({@link OnScreen}) or {@link catchUp} is called.
 */
export class SectionGate implements PanelSection {
  private readonly behind = new Map<PanelSection, Snapshot>();
  private readonly screen: OnScreen;

  /** `element` is the panel (its children are watched); `shown` says whether a held section still wants updates. */
  constructor(readonly element: HTMLElement, private readonly shown: (s: PanelSection) => boolean) {
    this.screen = new OnScreen(() => this.catchUp(), element);
    for (const e of element.children) this.screen.observe(e);
  }

  /** During a `gesture`, keeps `u` for `s` when `s` is out of sight (true: held); else forgets what it held for `s`. */
  hold(s: PanelSection, u: Snapshot, gesture: boolean): boolean {
    if (gesture && !this.screen.onScreen(s.element)) {
      this.behind.set(s, u);
      return true;
    }
    this.behind.delete(s);
    return false;
  }

  /** Shows each held section its last update. */
  catchUp(): void {
    if (this.behind.size === 0) return;
    const behind = [...this.behind];
    this.behind.clear();
    for (const [s, u] of behind) if (this.shown(s)) s.show?.(u);
  }

  /** Forgets what it held (a demo opened or closed). */
  clear(): void {
    this.behind.clear();
  }

  observe(element: Element): void {
    this.screen.observe(element);
  }

  dispose(): void {
    this.behind.clear();
    this.screen.dispose();
  }
}

/** Tells which watched elements are known to be out of sight, and calls back when one may have come into view. */
export class OnScreen {
  private readonly intersecting = new WeakMap<Element, boolean>();
  private readonly watched = new Set<Element>();
  private readonly io: IntersectionObserver | null = null;
  private readonly ro: ResizeObserver | null = null;
  private readonly onEvent = (): void => this.mayReveal();

  /**
   * `mayReveal` is called whenever an element watched may have come into view; `clip` is the
   * scroll box they are in (the panel: on a desktop it scrolls, on a phone the page does).
   */
  constructor(private readonly mayReveal: () => void, private readonly clip: Element) {
    if (typeof IntersectionObserver === 'undefined' || typeof ResizeObserver === 'undefined') return;
    this.io = new IntersectionObserver((entries) => {
      let shown = false;
      for (const e of entries) {
        this.intersecting.set(e.target, e.isIntersecting);
        shown ||= e.isIntersecting;
      }
      if (shown) mayReveal();
    }, { rootMargin: `0px 0px -${HEADROOM_PX}px 0px` });
    this.ro = new ResizeObserver(() => this.resized());
    // Scroll events do not bubble: a capturing listener on the document hears every scroll box.
    document.addEventListener('scroll', this.onEvent, { capture: true, passive: true });
    window.addEventListener('resize', this.onEvent, { passive: true });
  }

  /** Watches `element` (a panel section). */
  observe(element: Element): void {
    this.watched.add(element);
    this.io?.observe(element);
    this.ro?.observe(element);
  }

  /** False only while `element` is known to be out of sight (hidden, scrolled away, or clipped by its scroll box). */
  onScreen(element: Element): boolean {
    return this.intersecting.get(element) ?? true;
  }

  /** Something changed size: the elements known to be off screen that are now in view are said to be (layout is clean in a ResizeObserver callback). */
  private resized(): void {
    let shown = false;
    const clip = this.clip.getBoundingClientRect();
    for (const e of this.watched) {
      if (this.intersecting.get(e) !== false || !inView(e.getBoundingClientRect(), clip)) continue;
      this.intersecting.set(e, true);
      shown = true;
    }
    if (shown) this.mayReveal();
  }

  dispose(): void {
    this.watched.clear();
    this.io?.disconnect();
    this.ro?.disconnect();
    if (!this.io) return;
    document.removeEventListener('scroll', this.onEvent, { capture: true });
    window.removeEventListener('resize', this.onEvent);
  }
}

/** Whether box `r` shows in the viewport (less the headroom at its bottom), within `clip` (a scroll box). */
function inView(r: DOMRect, clip: DOMRect): boolean {
  const top = Math.max(0, clip.top), bottom = Math.min(window.innerHeight - HEADROOM_PX, clip.bottom);
  const left = Math.max(0, clip.left), right = Math.min(window.innerWidth, clip.right);
  return r.bottom > top && r.top < bottom && r.right > left && r.left < right;
}
