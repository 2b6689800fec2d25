/**
 * Embed activation: a demo inside a course page must not take the page's scrolling.
 *
 * Until the figure is activated, the wheel scrolls the page (OrbitControls only calls
 * preventDefault when zoom is on) and so does a one-finger swipe over it (the canvas keeps
 * `touch-action: pan-x pan-y`, and the touch never reaches OrbitControls) — unless the swipe
 * starts on a handle: that touch drags the handle (its touchstart is cancelled, so the page
 * does not scroll). Two fingers move the camera at once. The figure is activated by a tap on
 * it, a mouse or pen press anywhere in it, or keyboard focus; it is released by a tap or click
 * outside, leaving the window, or its "Done" button. While active, one finger orbits and the
 * wheel zooms.
 */
import type { SceneView } from '../../scene/view';
import { el } from '../dom/dom';

/** A touch that moves less than this (CSS px) and lifts within TAP_MS is a tap. */
const TAP_PX = 12;
const TAP_MS = 700;
const HINT_MS = 1600;
/** The touch hint shows on the first few swipes over an inactive figure only. */
const TOUCH_HINTS = 2;

export interface ActivationHost {
  /** Whether a press at this client position grabs a handle. */
  handleAt(clientX: number, clientY: number): boolean;
  /** The activation changed (e.g. to show or hide what depends on it). */
  changed?(active: boolean): void;
}

interface Press {
  readonly id: number;
  readonly x: number;
  readonly y: number;
  readonly t: number;
  readonly init: PointerEventInit;
}

/** Marks the pointer events this module replays to the canvas (so it lets them through). */
const REPLAYED = new WeakSet<Event>();

export class Activation {
  /** False while the lab waits for a tap, click or focus before taking wheel / touch gestures. */
  active = true;
  private view: SceneView | null = null;
  private readonly hint: HTMLElement;
  private readonly done: HTMLButtonElement;
  private hintTimer = 0;
  /** Touches that went down on the canvas while inactive (not on a handle). */
  private readonly presses = new Map<number, Press>();
  /** A two-finger gesture of an inactive figure is going on. */
  private twoFinger = false;
  /** How often the "tap to turn it" hint has shown (a few times are enough). */
  private touchHints = 0;

  constructor(private readonly root: HTMLElement, private readonly stage: HTMLElement, readonly enabled: boolean,
    private readonly host: ActivationHost, private readonly signal: AbortSignal) {
    this.hint = el('div', { class: 'vgl-wheel-hint', hidden: true, 'aria-hidden': 'true' });
    this.done = el('button', { type: 'button', class: 'vgl-button vgl-done', text: 'Done', hidden: true, title: 'Give the page its scrolling back', 'data-action': 'done' });
    this.done.addEventListener('click', () => {
      this.set(false);
      this.done.blur();
    }, { signal });
    stage.append(this.hint, this.done);
    if (enabled) this.watch();
  }

  /** The "Done" button (an occluder of the scene while it shows). */
  get doneButton(): HTMLElement {
    return this.done;
  }

  /** The scene view appeared: apply the current state to it, and watch its canvas. */
  attach(view: SceneView): void {
    this.view = view;
    this.set(this.active);
    if (!this.enabled) return;
    const canvas = view.canvas;
    const signal = this.signal;
    // Capture on the root, before the handles and OrbitControls see the press.
    this.root.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true, signal });
    canvas.addEventListener('pointerup', (e) => this.onUp(e), { signal });
    canvas.addEventListener('pointercancel', (e) => this.presses.delete(e.pointerId), { signal });
    // Non-passive: the one place a touch may cancel the page's scrolling.
    canvas.addEventListener('touchstart', (e) => this.onTouchStart(e), { passive: false, signal });
    canvas.addEventListener('touchmove', (e) => {
      if (this.twoFinger && e.cancelable) e.preventDefault();
    }, { passive: false, signal });
    const end = (e: TouchEvent) => {
      if (e.touches.length === 0) this.twoFinger = false;
    };
    canvas.addEventListener('touchend', end, { signal });
    canvas.addEventListener('touchcancel', end, { signal });
  }

  private watch(): void {
    this.active = false;
    const { root, signal } = this;
    root.addEventListener('focusin', (e) => {
      // Focus that follows a press on the canvas is not a reason to activate (a tap decides).
      if (e.target !== this.done) this.set(true);
    }, { signal });
    root.addEventListener('focusout', (e) => {
      const next = (e as FocusEvent).relatedTarget as Node | null;
      if (!next || !root.contains(next)) this.set(false);
    }, { signal });
    document.addEventListener('pointerdown', (e) => {
      if (!root.contains(e.target as Node)) this.set(false);
    }, { capture: true, signal });
    window.addEventListener('blur', () => this.set(false), { signal });
    this.stage.addEventListener('wheel', () => {
      if (!this.active && this.view) this.showHint('Click the scene first to zoom with the wheel');
    }, { passive: true, signal });
  }

  private onDown(e: PointerEvent): void {
    if (this.active || REPLAYED.has(e)) return;
    const canvas = this.view?.canvas;
    if (e.pointerType !== 'touch') {
      this.set(true); // a mouse or pen press: take the gestures at once
      return;
    }
    if (e.target !== canvas) return; // the toolbar, the panel: their own touches
    this.presses.set(e.pointerId, {
      id: e.pointerId, x: e.clientX, y: e.clientY, t: performance.now(),
      init: { pointerId: e.pointerId, pointerType: 'touch', isPrimary: e.isPrimary, clientX: e.clientX, clientY: e.clientY, screenX: e.screenX, screenY: e.screenY, button: 0, buttons: 1, bubbles: true, cancelable: true, composed: true, width: e.width, height: e.height, pressure: e.pressure },
    });
    // A touch on a handle drags it (its touchstart cancels the scroll); any other touch is the page's.
    if (!this.host.handleAt(e.clientX, e.clientY)) e.stopPropagation();
  }

  private onUp(e: PointerEvent): void {
    const p = this.presses.get(e.pointerId);
    this.presses.delete(e.pointerId);
    if (!p || this.active) return;
    if (Math.hypot(e.clientX - p.x, e.clientY - p.y) <= TAP_PX && performance.now() - p.t <= TAP_MS) this.set(true);
  }

  private onTouchStart(e: TouchEvent): void {
    if (this.active) return;
    const t = e.changedTouches[0];
    if (e.touches.length === 1 && t && this.host.handleAt(t.clientX, t.clientY)) {
      if (e.cancelable) e.preventDefault(); // drag the handle, not the page
      return;
    }
    if (e.touches.length >= 2) {
      // Two fingers move the camera even while inactive: hand the presses to OrbitControls.
      if (e.cancelable) e.preventDefault();
      if (this.twoFinger || !this.view) return;
      this.twoFinger = true;
      for (const p of this.presses.values()) {
        const replay = new PointerEvent('pointerdown', p.init);
        REPLAYED.add(replay);
        this.view.canvas.dispatchEvent(replay);
      }
      this.presses.clear(); // not taps any more
      return;
    }
    if (e.touches.length === 1 && this.touchHints < TOUCH_HINTS) {
      this.touchHints++;
      this.showHint('Tap the figure to turn it · swipe to scroll the page');
    }
  }

  private showHint(text: string): void {
    this.hint.textContent = text;
    this.hint.hidden = false;
    window.clearTimeout(this.hintTimer);
    this.hintTimer = window.setTimeout(() => (this.hint.hidden = true), HINT_MS);
  }

  /** Activates or releases the lab. */
  set(on: boolean): void {
    const changed = on !== this.active;
    this.active = on;
    this.root.classList.toggle('vgl-active', on);
    this.done.hidden = !(on && this.enabled);
    if (on) this.hint.hidden = true;
    const v = this.view;
    if (v) {
      v.controls.enableZoom = on;
      // While inactive a swipe pans the page (touch-action is read when a touch starts).
      v.canvas.style.touchAction = on ? 'none' : 'pan-x pan-y';
    }
    if (changed) this.host.changed?.(on);
  }

  dispose(): void {
    window.clearTimeout(this.hintTimer);
    this.view = null;
  }
}
