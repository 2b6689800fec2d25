/**
 * The picture-in-picture of a demo that asks for one (an `inset-view` drawable: what the viewer
 * of the viewer-axes demo sees): a second camera at the drawable's eye, drawn into a corner of
 * the same canvas, with its caption above it. Its labels are placed for its own viewport.
 */
import { PerspectiveCamera, type Matrix4, type Scene, type WebGLRenderer } from 'three';
import type { ScreenRect } from './camera/framing';
import type { LabelManager } from './labels/label-manager';
import type { SceneContext } from './objects/types';
import type { Reconciler } from './reconcile';
import type { SharedResources } from './resources';

/** The view's background, cleared around the inset. */
export const BACKGROUND = 0xf8fafc;
const INSET_BORDER = 0x334155;
/** Margin (CSS px) of the inset view from the canvas corner. */
const INSET_MARGIN = 12;
/** The inset caption's height until it has been measured (CSS px). */
const CAPTION_PX = 20;

/** What the inset draws with: the view's scene, renderer, labels and math-to-display mapping. */
export interface InsetHost {
  readonly renderer: WebGLRenderer;
  readonly scene: Scene;
  readonly root: { readonly matrix: Matrix4 };
  readonly ctx: SceneContext;
  readonly labels: LabelManager;
  readonly resources: SharedResources;
  readonly reconciler: Reconciler;
}

export class InsetView {
  private readonly camera = new PerspectiveCamera(50, 4 / 3, 0.05, 2000);
  private readonly caption: HTMLElement;
  private captionHeight = CAPTION_PX;
  private captionText = '';
  /** The caption's position and width as last written (right | bottom | width, px). */
  private captionBox = '';

  constructor(private readonly view: InsetHost, container: HTMLElement) {
    this.caption = document.createElement('div');
    this.caption.className = 'vgl-inset-caption';
    this.caption.hidden = true;
    container.appendChild(this.caption);
  }

  /** The inset's rectangle with its caption (CSS px, canvas coordinates) in a `w × h` canvas, or null without one. */
  rect(w: number, h: number): ScreenRect | null {
    if (!this.view.reconciler.insets[0]) return null;
    const iw = Math.round(Math.min(w * 0.36, 340));
    const ih = Math.round(iw * 0.72);
    const top = h - INSET_MARGIN - ih - 2 - this.captionHeight;
    return { x: w - iw - INSET_MARGIN - 2, y: top, w: iw + 4, h: h - top - INSET_MARGIN + 2 };
  }

  /** Draws the inset into its corner of the `w × h` canvas (after the main view), or hides its caption without one. */
  render(w: number, h: number): void {
    const inset = this.view.reconciler.insets[0];
    // The caption's DOM is written only when it changes: the scene is drawn on every move of a
    // drag, and each write (even of the same value) is work for the page's style and layout.
    if (!inset) {
      if (!this.caption.hidden) this.caption.hidden = true;
      return;
    }
    const iw = Math.round(Math.min(w * 0.36, 340));
    const ih = Math.round(iw * 0.72);
    const m = INSET_MARGIN;
    const x = w - iw - m;
    const y = m;
    if (this.caption.hidden) this.caption.hidden = false;
    const box = `${m}|${m + ih + 2}|${iw}`;
    if (box !== this.captionBox) {
      this.captionBox = box;
      this.caption.style.right = `${m}px`;
      this.caption.style.bottom = `${m + ih + 2}px`;
      this.caption.style.width = `${iw}px`;
    }
    const text = inset.valid
      ? inset.label ?? 'The view from the eye'
      : 'No view: the eye equals lookat, or up is parallel to the view direction';
    if (text !== this.captionText) {
      this.caption.textContent = text;
      this.captionText = text;
      this.captionHeight = this.caption.offsetHeight || CAPTION_PX;
    }
    const { renderer: r, labels, resources } = this.view;
    r.setScissorTest(true);
    r.setScissor(x - 2, y - 2, iw + 4, ih + 4);
    r.setClearColor(INSET_BORDER, 1);
    r.clear(true, true, false);
    r.setClearColor(BACKGROUND, 1);
    r.setScissor(x, y, iw, ih);
    if (!inset.valid) {
      r.setClearColor(0xe5e7eb, 1);
      r.clear(true, true, false);
      r.setClearColor(BACKGROUND, 1);
      r.setScissorTest(false);
      return;
    }
    const cam = this.camera;
    const M = this.view.root.matrix;
    cam.position.copy(inset.eye).applyMatrix4(M);
    cam.up.copy(inset.up).transformDirection(M);
    cam.lookAt(inset.lookat.clone().applyMatrix4(M));
    cam.aspect = iw / ih;
    const reach = Math.max(inset.eye.distanceTo(inset.lookat), this.view.ctx.unit);
    cam.near = Math.max(reach / 200, 0.01, inset.near);
    cam.far = reach * 50 + this.view.ctx.lineExtent * 4;
    cam.updateProjectionMatrix();
    cam.updateMatrixWorld();
    r.setViewport(x, y, iw, ih);
    labels.setViewportHeight(ih);
    labels.layout(cam, iw, ih, 1);
    resources.lineResolution.set(iw, ih);
    r.render(this.view.scene, cam);
    r.setScissorTest(false);
    r.setViewport(0, 0, w, h);
    labels.restore(0, w, h);
    resources.lineResolution.set(w, h);
  }

  dispose(): void {
    this.caption.remove();
  }
}
