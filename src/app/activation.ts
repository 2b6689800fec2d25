/**
 * Embed activation: a demo inside a course page must not take the page's scrolling. Until the
 * user clicks or focuses inside it, the wheel and one-finger touch scroll the page as if the lab
 * were not there (OrbitControls only calls preventDefault when zoom is on); a click outside, or
 * leaving the window, gives them back.
 */
import type { SceneView } from '../scene/view';
import { el } from '../ui/dom';

export class Activation {
  /** False while the lab waits for a click or focus before taking wheel / touch gestures. */
  active = true;
  private view: SceneView | null = null;
  private readonly wheelHint: HTMLElement;
  private hintTimer = 0;

  constructor(private readonly root: HTMLElement, private readonly stage: HTMLElement, readonly enabled: boolean, signal: AbortSignal) {
    this.wheelHint = el('div', { class: 'vgl-wheel-hint', hidden: true, 'aria-hidden': 'true', text: 'Click the scene first to zoom with the wheel' });
    stage.append(this.wheelHint);
    if (enabled) this.watch(signal);
  }

  /** The scene view appeared: apply the current state to it. */
  attach(view: SceneView): void {
    this.view = view;
    this.set(this.active);
  }

  private watch(signal: AbortSignal): void {
    this.active = false;
    const root = this.root;
    root.addEventListener('pointerdown', () => this.set(true), { capture: true, signal });
    root.addEventListener('focusin', () => this.set(true), { signal });
    root.addEventListener('focusout', (e) => {
      const next = (e as FocusEvent).relatedTarget as Node | null;
      if (!next || !root.contains(next)) this.set(false);
    }, { signal });
    document.addEventListener('pointerdown', (e) => {
      if (!root.contains(e.target as Node)) this.set(false);
    }, { capture: true, signal });
    window.addEventListener('blur', () => this.set(false), { signal });
    this.stage.addEventListener('wheel', () => {
      if (this.active || !this.view) return;
      this.wheelHint.hidden = false;
      window.clearTimeout(this.hintTimer);
      this.hintTimer = window.setTimeout(() => (this.wheelHint.hidden = true), 1400);
    }, { passive: true, signal });
  }

  /** Activates or releases the lab. */
  set(on: boolean): void {
    this.active = on;
    this.root.classList.toggle('vgl-active', on);
    if (on) this.wheelHint.hidden = true;
    const v = this.view;
    if (!v) return;
    v.controls.enableZoom = on;
    // While inactive a touch pans the page; the first tap activates (touch-action is read at touchstart).
    v.canvas.style.touchAction = on ? 'none' : 'pan-x pan-y';
  }

  dispose(): void {
    window.clearTimeout(this.hintTimer);
    this.view = null;
  }
}
