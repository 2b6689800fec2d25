/**
 * The view and its camera: the lab's one {@link SceneView} (made when the first demo opens; a
 * machine without WebGL gets a message instead and the panels keep working), the length unit
 * and framing of each demo's picture, the saved camera (get / set, as links carry it) and the
 * world display options (right- / left-handed, y / z up).
 */
import { Vector3 } from 'three';
import type { Drawable } from '../../scene/drawables';
import { drawableBounds } from '../../scene/camera/bounds';
import type { DragMode } from '../../scene/drag';
import { SceneView } from '../../scene/view';
import { DEFAULT_WORLD, type WorldOptions } from '../../scene/world';
import { el } from '../dom/dom';
import { parseCamera, type CameraView } from '../links/parse-link';
import { errorText } from '../state/run-demo';

export class Stage {
  /** The scene, or null before the first demo / without WebGL. */
  view: SceneView | null = null;
  /** Why there is no view (WebGL unavailable), or null. */
  error: string | null = null;
  /** The world display options. */
  world: WorldOptions = DEFAULT_WORLD;
  /** The direction the camera looks from when the view is framed afresh (the demo's or its preset's `view`). */
  viewHint: readonly number[] | undefined;
  /** How a drag moves a handle (the toolbar sets it): the constraint and the snapping step (0: none). */
  readonly drag: { mode: DragMode; snap: number } = { mode: 'view', snap: 0 };
  private readonly created: ((view: SceneView) => void)[] = [];
  /** What covers the canvas (the toolbar, the help, the notice, an embed's Done button): labels keep clear of it. */
  private readonly covers = new Set<Element>();

  /** `preserveDrawingBuffer`: the canvas keeps its drawing buffer (a page reads the canvas itself). */
  constructor(readonly host: HTMLElement, private readonly preserveDrawingBuffer = false) {}

  /** Runs `f` with the view once it exists (at once when it does). */
  whenCreated(f: (view: SceneView) => void): void {
    this.created.push(f);
    if (this.view) f(this.view);
  }

  /** Makes the view if it is not there yet; false without WebGL. */
  ensure(): boolean {
    if (this.view) return true;
    if (this.error) return false;
    try {
      this.view = new SceneView(this.host, { preserveDrawingBuffer: this.preserveDrawingBuffer });
    } catch (e) {
      this.error = `The 3D view could not start (WebGL unavailable: ${errorText(e)}). The formulas and values still work.`;
      this.host.append(el('p', { class: 'vgl-error vgl-no-webgl', text: this.error }));
      return false;
    }
    this.view.setOccluders([...this.covers]);
    for (const f of this.created) f(this.view);
    return true;
  }

  /** `elements` cover part of the canvas from now on: the labels keep clear of them. */
  cover(elements: readonly Element[]): void {
    for (const e of elements) this.covers.add(e);
    this.view?.setOccluders([...this.covers]);
  }

  /** A demo of dimension `dim` opens (`switching`: another demo than before, so the old picture goes). */
  open(dim: 2 | 3, switching: boolean, hint: readonly number[] | undefined): void {
    this.ensure();
    this.viewHint = hint;
    if (!this.view) return;
    if (switching) this.view.clear();
    this.view.setMode(dim, this.world);
  }

  /**
   * Shows `drawables`; with `fit` (a new picture: a demo opened, a preset, a state from outside)
   * also sets its length unit and frames it, with `points` (the handles), from the view hint's direction.
   */
  sync(drawables: readonly Drawable[], fit: false | readonly Vector3[]): void {
    const v = this.view;
    if (!v) return;
    if (fit) v.setUnit(unitFor(drawables, fit));
    v.sync(drawables);
    if (fit) v.fit(drawables, fit, true, this.viewHint);
  }

  /** Whether `drawables` and `points` are all inside the canvas (true without a view or before it has a size). */
  contentInView(drawables: readonly Drawable[], points: readonly Vector3[]): boolean {
    const v = this.view;
    return !v || v.width === 0 || v.height === 0 || v.contentInView(drawables, points);
  }

  /** Frames `drawables` and `points` keeping the viewing direction (the Fit view button). */
  fit(drawables: readonly Drawable[], points: readonly Vector3[]): void {
    this.view?.fit(drawables, points);
  }

  /** Changes the world display options; reframes the picture when a demo is shown. False when nothing changed. */
  setWorld(w: Partial<WorldOptions>, shown: { dim: 2 | 3; drawables: readonly Drawable[]; points: readonly Vector3[] } | null): boolean {
    const next: WorldOptions = {
      handedness: w.handedness === 'left' || w.handedness === 'right' ? w.handedness : this.world.handedness,
      up: w.up === 'y' || w.up === 'z' ? w.up : this.world.up,
    };
    if (next.handedness === this.world.handedness && next.up === this.world.up) return false;
    this.world = next;
    if (shown && this.view) {
      this.view.setMode(shown.dim, next);
      this.view.fit(shown.drawables, shown.points, true, this.viewHint);
    }
    return true;
  }

  /** The camera: position and orbit target (display coordinates), or null without a view. */
  getCamera(): CameraView | null {
    const v = this.view;
    if (!v) return null;
    const p = v.camera.position;
    const t = v.controls.target;
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z] };
  }

  /** Puts the camera at a saved view (validated; false when refused or without a view). */
  setCamera(camera: unknown): boolean {
    const v = this.view;
    const c = parseCamera(camera);
    if (!v || !c.ok) return false;
    const { position, target } = c.value;
    v.controls.target.set(target[0], target[1], target[2]);
    v.camera.position.set(position[0], position[1], position[2]);
    v.camera.up.set(0, 1, 0);
    const dist = v.camera.position.distanceTo(v.controls.target);
    // The same clipping planes and zoom limits as SceneView.fit for this distance.
    v.camera.near = Math.max(dist / 500, 0.005);
    v.camera.far = dist * 20 + v.ctx.lineExtent * 4;
    v.camera.updateProjectionMatrix();
    v.controls.minDistance = Math.min(v.controls.minDistance, v.camera.near * 4);
    v.controls.maxDistance = Math.max(v.controls.maxDistance, dist * 4);
    v.controls.update();
    v.requestRender();
    for (const f of v.cameraListeners) f();
    return true;
  }

  /** Frees the GPU objects and the WebGL context itself. */
  dispose(): void {
    const renderer = this.view?.renderer;
    this.view?.dispose();
    // dispose() frees three.js's GPU objects; the context itself is freed only when lost (else
    // the browser keeps it until garbage collection, and ~16 live contexts evict the oldest).
    renderer?.forceContextLoss();
    this.view = null;
  }
}

/** The length unit of a demo's picture: 1 for the usual few-units scenes, scaled otherwise. */
function unitFor(drawables: readonly Drawable[], points: readonly Vector3[]): number {
  const box = drawableBounds(drawables);
  for (const p of points) box.expandByPoint(p);
  if (box.isEmpty()) return 1;
  const r = Math.max(box.max.length(), box.min.length(), box.max.distanceTo(box.min) / 2);
  if (!Number.isFinite(r)) return 1;
  if (r < 2.5) return Math.max(0.3, r / 2.5);
  if (r <= 9) return 1;
  return r / 9;
}
