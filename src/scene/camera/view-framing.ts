/**
 * How one scene view frames its picture: the camera placed so that everything a fit frames
 * (drawableSpheres: what the picture is about, and what must only stay in view) projects inside
 * the free part of the canvas — beside what covers it along its edges (the toolbar, a help box:
 * the occluders) — with room for labels, no closer than a fit of the content's bounding sphere
 * would come (framing.ts); and whether a picture is still in view.
 */
import { Vector3 } from 'three';
import { drawableSpheres } from './bounds';
import type { Drawable } from '../drawables';
import {
  axisLabelPlaces, boundingRadius, defaultViewDirection, fitDistance, fitPoints, freeRect, LABEL_ROOM_PX, sphereInView, SPHERE_DISTANCE_SHARE, type ScreenRect,
} from './framing';
import type { Group, PerspectiveCamera } from 'three';
import { visibleInScene, type LabelManager } from '../labels/label-manager';
import type { ViewControls } from './first-frame-controls';
import type { SceneContext } from '../objects/types';
import type { WorldOptions } from '../world';

/** What framing reads and moves of its view. */
export interface FramingHost {
  readonly camera: PerspectiveCamera;
  readonly controls: ViewControls;
  readonly root: Group;
  readonly ctx: SceneContext;
  readonly labels: LabelManager;
  readonly canvas: HTMLCanvasElement;
  readonly width: number;
  readonly height: number;
  readonly mode: { readonly dim: 2 | 3; readonly world: WorldOptions };
  readonly cameraListeners: readonly (() => void)[];
  requestRender(): void;
  /** Where the world axes are labelled now (math units from the origin, per axis). */
  setAxisLabelPlaces(at: readonly number[]): void;
}

/** What a fit frames: flat (x, y, z, radius) spheres, three.js coordinates; the first `subject` numbers are what the picture is about. */
interface FramedContent {
  readonly spheres: number[];
  readonly subject: number;
}

/** A rectangle in viewport CSS px (a DOMRect fits). */
type Rect = { readonly x: number; readonly y: number; readonly width: number; readonly height: number };

export class ViewFraming {
  /** What covers the canvas (set by the shell), and their rectangles in canvas CSS px (flat x, y, w, h). */
  private occluders: readonly (Element | Rect)[] = [];
  rects: number[] = [];
  /** What the last fit framed and where it put the camera (see refit); null once the camera moved. */
  private lastFit: { content: FramedContent; dir: Vector3; free: ScreenRect; position: Vector3; target: Vector3 } | null = null;

  constructor(private readonly v: FramingHost) {}

  /** The elements among the occluders (the view watches their size). */
  get elements(): Element[] {
    return this.occluders.filter((o): o is Element => o instanceof Element);
  }

  /** Sets what covers the canvas, measures it, and frames the last picture again beside it while its camera is untouched. */
  setOccluders(items: readonly (Element | Rect)[]): void {
    this.occluders = [...items];
    this.measure();
    this.refit();
  }

  /**
   * Frames `drawables` (plus `extra` math points, and the anchors of the demo's labels) keeping
   * the current viewing direction, or with `resetDirection` the default one — or `direction`
   * (math coordinates, toward the camera) when given (3D). The camera comes as close as it can
   * while everything framed (see drawableSpheres) projects inside the canvas at any aspect, with
   * room for labels around it, beside the occluders along the canvas edges (see
   * {@link setOccluders}) — but not much closer than a fit of the content's bounding sphere would
   * (framing.ts); a left-handed world is seen from the mirrored default direction.
   */
  fit(drawables: readonly Drawable[], extra: readonly Vector3[] = [], resetDirection = false, direction?: readonly number[]): void {
    this.measure();
    const content = this.contentSpheres(drawables, extra);
    const fallback = defaultViewDirection(this.v.mode.world, this.v.mode.dim);
    const dir = this.v.mode.dim === 2 ? fallback.clone()
      : resetDirection
        ? direction ? new Vector3(direction[0], direction[1], direction[2] ?? 0).transformDirection(this.v.root.matrix) : fallback.clone()
        : new Vector3().subVectors(this.v.camera.position, this.v.controls.target).normalize();
    if (!Number.isFinite(dir.x + dir.y + dir.z) || dir.lengthSq() < 0.5) dir.copy(fallback);
    this.placeCamera(content, dir);
  }

  /** Places the camera for `content` (see contentSpheres) seen along −`dir`, and remembers it (see refitForOccluders). */
  private placeCamera(content: FramedContent, dir: Vector3): void {
    const { spheres, subject } = content;
    const vfov = (this.v.camera.fov * Math.PI) / 180;
    const free = this.free();
    const W = Math.max(1, this.v.width);
    const H = Math.max(1, this.v.height);
    // The distance that fits the bounding sphere of what the picture is about (at least 1.5 units:
    // a tiny picture is not blown up), of which a tight fit may come to SPHERE_DISTANCE_SHARE.
    const r = Math.max(boundingRadius(spheres, subject), 1.5 * this.v.ctx.unit);
    const fit = fitPoints(spheres, dir, vfov, W, H, free, SPHERE_DISTANCE_SHARE * fitDistance(r, vfov, W, H, free));
    const dist = fit.distance;
    this.v.controls.target.copy(fit.target);
    this.v.camera.position.copy(fit.position);
    this.v.camera.up.set(0, 1, 0);
    this.v.camera.lookAt(fit.target);
    this.v.camera.near = Math.max(dist / 500, 0.005);
    this.v.camera.far = dist * 20 + this.v.ctx.lineExtent * 4;
    this.v.camera.updateProjectionMatrix();
    this.v.camera.updateMatrixWorld();
    this.v.controls.minDistance = this.v.camera.near * 4;
    this.v.controls.maxDistance = dist * 12;
    this.v.controls.update();
    // Half the label room in from the edge: the origin, framed, is well inside that.
    const labelAt = axisLabelPlaces(spheres, this.v.root.matrix, this.v.ctx.unit, (p) => this.insideFree(p, free, LABEL_ROOM_PX / 2));
    this.v.setAxisLabelPlaces(labelAt);
    this.lastFit = { content, dir: dir.clone(), free, position: this.v.camera.position.clone(), target: this.v.controls.target.clone() };
    // A new picture: labels start again from their preferred places.
    this.v.labels.forget();
    this.v.requestRender();
    for (const f of this.v.cameraListeners) f();
  }

  /**
   * New occluders (the toolbar, which arrives after the first frame) changed the free part of the
   * canvas: while the camera is still where the last fit put it, that content is framed again
   * beside them. A camera someone moved stays put; so does it on a mere resize.
   */
  refit(): void {
    const f = this.lastFit;
    if (!f || this.v.width === 0 || this.v.height === 0) return;
    const tol = 1e-6 * Math.max(1, f.position.distanceTo(f.target));
    if (this.v.camera.position.distanceTo(f.position) > tol || this.v.controls.target.distanceTo(f.target) > tol) {
      this.lastFit = null;
      return;
    }
    const free = this.free();
    if (free.x !== f.free.x || free.y !== f.free.y || free.w !== f.free.w || free.h !== f.free.h) this.placeCamera(f.content, f.dir);
  }

  /**
   * True when everything {@link fit} would frame for these drawables and points is in front of
   * the camera and inside the free part of the canvas — false when a state set from outside
   * (setState, a link, an embed message) put content out of view, so the shell can fit again.
   */
  contentInView(drawables: readonly Drawable[], extra: readonly Vector3[] = []): boolean {
    if (this.v.width === 0 || this.v.height === 0) return true;
    const { spheres } = this.contentSpheres(drawables, extra);
    const free = this.free();
    this.v.camera.updateMatrixWorld();
    const v = new Vector3();
    for (let i = 0; i < spheres.length; i += 4) {
      if (!this.insideFree(v.set(spheres[i], spheres[i + 1], spheres[i + 2]), free, -2, spheres[i + 3])) return false;
    }
    return true;
  }

  /** Whether the sphere at `p` (three.js coordinates) of radius `r` is in view inside `free` shrunk by `inset` px (see sphereInView). */
  private insideFree(p: Vector3, free: ScreenRect, inset: number, r = 0): boolean {
    return sphereInView(p, r, this.v.camera, this.v.width, this.v.height, free, inset);
  }

  /**
   * What fit() frames, as flat (x, y, z, radius) spheres in three.js coordinates: first what the
   * picture is about — the framed drawables' spheres (drawableSpheres) and the origin — then what
   * must only stay in view: the drawables marked frame: 'in-view', the extra points (the handles)
   * and the demo's label anchors.
   */
  private contentSpheres(drawables: readonly Drawable[], extra: readonly Vector3[]): FramedContent {
    const out: number[] = [];
    const M = this.v.root.matrix;
    const v = new Vector3();
    const add = (x: number, y: number, z: number, r: number) => {
      v.set(x, y, z).applyMatrix4(M);
      if (Number.isFinite(v.x + v.y + v.z + r)) out.push(v.x, v.y, v.z, r);
    };
    drawableSpheres(drawables, add);
    if (out.length === 0 && extra.length === 0) add(0, 0, 0, 2); // nothing to frame: a few units around the origin
    add(0, 0, 0, 0); // keep the origin (and the axes) in view
    const subject = out.length;
    drawableSpheres(drawables, add, true);
    for (const p of extra) add(p.x, p.y, p.z, 0);
    this.v.root.updateMatrixWorld();
    for (const s of this.v.labels.showing) {
      if (s.priority !== 1 || !s.mesh || !visibleInScene(s.mesh)) continue;
      v.setFromMatrixPosition(s.mesh.matrixWorld);
      if (Number.isFinite(v.x + v.y + v.z)) out.push(v.x, v.y, v.z, 0);
    }
    return { spheres: out, subject };
  }

  /** The part of the canvas not covered along its edges (CSS px, canvas coordinates). */
  private free(): ScreenRect {
    return freeRect(this.v.width, this.v.height, this.rects);
  }

  /** Measures the occluders into canvas coordinates (when they or the canvas resized, and at each fit). */
  measure(): void {
    const out: number[] = [];
    if (this.occluders.length) {
      const c = this.v.canvas.getBoundingClientRect();
      for (const o of this.occluders) {
        const r = o instanceof Element ? o.getBoundingClientRect() : o;
        if (!(r.width > 0 && r.height > 0)) continue; // hidden
        out.push(r.x - c.left, r.y - c.top, r.width, r.height);
      }
    }
    this.rects = out;
  }
}
