/**
 * The 3D view of one lab: WebGLRenderer (antialiased; the labels are drawn into the canvas, so a
 * PNG of it has them — {@link SceneView.toDataURL} draws a frame first, since the drawing buffer
 * is kept only on request), a PerspectiveCamera with OrbitControls, a grid, world axes,
 * lights, and a root group whose matrix is the display mapping (math → three.js coordinates,
 * see world.ts). Everything a demo draws goes under the root, in math coordinates.
 *
 * Rendering is on demand only: {@link SceneView.requestRender} schedules one frame; the
 * controls, a resize, a state change or a hover ask for it. There is no continuous loop.
 */
import {
  Color, DirectionalLight, GridHelper, Group, HemisphereLight, Matrix4, PerspectiveCamera,
  Quaternion, Ray, Raycaster, Scene, Vector2, Vector3, WebGLRenderer, MOUSE, TOUCH,
} from 'three';
import type { Drawable } from './drawables';
import { FirstFrameControls, loadOrbitControls, type ViewControls } from './camera/first-frame-controls';
import { BACKGROUND, InsetView } from './inset-view';
import { SegmentObstacles } from './labels/label-obstacles';
import { LabelManager } from './labels/label-manager';
import type { SceneContext } from './objects/types';
import { Reconciler, type SyncReport } from './reconcile';
import { SharedResources } from './resources';
import { ViewFraming } from './camera/view-framing';
import { DEFAULT_WORLD, displayMatrix, upAxisIndex, type WorldOptions } from './world';
import { WorldAxes } from './world-axes';

/** A rectangle in CSS pixels relative to the browser viewport (what getBoundingClientRect gives). */
export interface ClientRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** A label as last drawn (CSS pixels, viewport coordinates): see {@link SceneView.labelRects}. */
export interface LabelOnScreen extends ClientRect {
  readonly text: string;
  readonly anchor: { readonly x: number; readonly y: number };
  /** A leader line joins the label to its anchor. */
  readonly leader: boolean;
  /** Not drawn: its anchor is off screen or behind the camera. */
  readonly hidden: boolean;
  /** Characters of the text that drew nothing (0 when every glyph shows). */
  readonly missingGlyphs: number;
}

/** A screen position in CSS pixels relative to the browser viewport (what page.mouse uses). */
export interface ClientPoint {
  x: number;
  y: number;
  /** In front of the camera and inside the canvas. */
  visible: boolean;
}

export class SceneView {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(42, 1, 0.05, 2000);
  /** OrbitControls — a stand-in with the same settings until they have loaded after the first frame (first-frame-controls.ts). */
  controls: ViewControls;
  /** Math coordinates live under this group; its matrix is the display mapping. */
  readonly root = new Group();
  readonly resources = new SharedResources();
  readonly labels = new LabelManager();
  readonly ctx: SceneContext = { resources: this.resources, labels: this.labels, unit: 1, lineExtent: 25 };
  readonly reconciler: Reconciler;
  /** Called before each frame (e.g. to size handles to the zoom). */
  readonly beforeRender: ((view: SceneView) => void)[] = [];
  /** Called when the camera moved (orbit, pan, zoom, fit). */
  readonly cameraListeners: (() => void)[] = [];
  /** Frames rendered so far. */
  renderCount = 0;
  width = 0;
  height = 0;
  /** True while the WebGL context is lost (nothing can be drawn until it is restored). */
  contextLost = false;

  private dim: 2 | 3 = 3;
  private world: WorldOptions = DEFAULT_WORLD;
  private readonly inverse = new Matrix4();
  private readonly raycaster = new Raycaster();
  private readonly inset: InsetView;
  private readonly axes: WorldAxes;
  private grid: GridHelper | null = null;
  private gridStep = 0;
  /** Where each world axis is labelled (math units from the origin). */
  private axisLabelAt: readonly number[] = [10, 10, 10];
  private frame = 0;
  private idleWaiters: (() => void)[] = [];
  private readonly resizeObserver: ResizeObserver;
  /** The canvas' client rect while a drag holds it (see {@link holdCanvasRect}), read once. */
  private heldRect: DOMRect | null = null;
  private rectHolds = 0;
  /** The camera's pose when its world matrix was last brought up to date (see syncCamera). */
  private readonly synced = { position: new Vector3(NaN, NaN, NaN), quaternion: new Quaternion(NaN, NaN, NaN, NaN), scale: new Vector3(NaN, NaN, NaN) };
  private readonly forgetRect = () => { this.heldRect = null; };
  /** The occluders plus the inset view, for the label layout. */
  private readonly labelOccluded: number[] = [];
  private disposed = false;
  /** The real orbit controls being loaded (null until the first frame). */
  private controlsLoad: Promise<void> | null = null;
  private readonly framing = new ViewFraming(this);
  /** The drawables of the last sync, and their segments on screen (projected before each frame, for the labels to keep off). */
  private drawn: readonly Drawable[] = [];
  private readonly segments = new SegmentObstacles();

  constructor(private readonly container: HTMLElement, options: { readonly preserveDrawingBuffer?: boolean } = {}) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'vgl-canvas';
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', '3D view of the demo');
    container.appendChild(this.canvas);
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: options.preserveDrawingBuffer === true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(BACKGROUND, 1);
    this.scene.background = new Color(BACKGROUND);

    this.root.matrixAutoUpdate = false;
    this.scene.add(this.root);
    this.scene.add(new HemisphereLight(0xffffff, 0xd9e2ec, 1.9));
    const sun = new DirectionalLight(0xffffff, 1.7);
    sun.position.set(2, 4, 3);
    sun.target.position.set(0, 0, -1);
    this.camera.add(sun, sun.target);
    this.scene.add(this.camera);

    this.axes = new WorldAxes(this.ctx);
    this.root.add(this.axes.group);
    this.reconciler = new Reconciler(this.root, this.ctx);

    this.controls = new FirstFrameControls(this.camera, () => this.cameraMoved());

    this.inset = new InsetView(this, container);

    // A lost context (GPU reset, too many contexts) comes back by itself: three.js re-creates
    // its GPU state on restore, we only need to draw again.
    this.canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      this.contextLost = true;
    });
    this.canvas.addEventListener('webglcontextrestored', () => {
      this.contextLost = false;
      this.requestRender();
    });

    window.addEventListener('scroll', this.forgetRect, { capture: true, passive: true });
    this.resizeObserver = new ResizeObserver(() => {
      this.heldRect = null;
      this.resize();
      if (this.framing.elements.length) {
        this.framing.measure();
        this.requestRender();
      }
    });
    this.resizeObserver.observe(container);
    this.resize();
    this.setMode(3, DEFAULT_WORLD);
  }

  /** The demo's dimension and the world display options. */
  setMode(dim: 2 | 3, world: WorldOptions): void {
    this.dim = dim;
    this.world = world;
    displayMatrix(world, dim, this.root.matrix);
    this.root.matrixWorldNeedsUpdate = true;
    this.root.updateMatrixWorld(true);
    this.inverse.copy(this.root.matrix).invert();
    const c = this.controls;
    c.enableRotate = dim === 3;
    c.mouseButtons = dim === 3
      ? { LEFT: MOUSE.ROTATE, MIDDLE: MOUSE.DOLLY, RIGHT: MOUSE.PAN }
      : { LEFT: MOUSE.PAN, MIDDLE: MOUSE.DOLLY, RIGHT: MOUSE.PAN };
    c.touches = dim === 3 ? { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_PAN } : { ONE: TOUCH.PAN, TWO: TOUCH.DOLLY_PAN };
    this.updateGrid();
    this.requestRender();
  }

  get mode(): { dim: 2 | 3; world: WorldOptions; upAxis: 0 | 1 | 2 } {
    return { dim: this.dim, world: this.world, upAxis: upAxisIndex(this.world, this.dim) };
  }

  /** Sets the length unit (arrowheads, markers, grid step) for the current demo. */
  setUnit(unit: number): void {
    this.ctx.unit = unit;
    this.updateGrid();
  }

  /** Syncs the scene with the demo's drawables and schedules a frame. */
  sync(drawables: readonly Drawable[]): SyncReport {
    const report = this.reconciler.sync(drawables);
    this.drawn = drawables;
    this.requestRender();
    return report;
  }

  /** Disposes everything the current demo drew (demo switch). */
  clear(): void {
    this.reconciler.clear();
    this.drawn = [];
    this.labels.purge();
    this.requestRender();
  }

  /**
   * Parts of the canvas covered by the page (the toolbar, a help box), as elements or as
   * rectangles in viewport CSS px: labels keep out of them, and {@link fit} frames the content
   * beside those that lie along an edge. Elements are measured again when they or the canvas
   * resize, and at each fit.
   */
  setOccluders(items: readonly (Element | ClientRect)[]): void {
    for (const e of this.framing.elements) this.resizeObserver.unobserve(e);
    this.framing.setOccluders(items);
    for (const e of this.framing.elements) this.resizeObserver.observe(e);
    this.requestRender();
  }

  /**
   * Frames `drawables` (plus `extra` math points, and the anchors of the demo's labels) keeping
   * the current viewing direction, or with `resetDirection` the default one — or `direction`
   * (math coordinates, toward the camera) when given (3D); see view-framing.ts.
   */
  fit(drawables: readonly Drawable[], extra: readonly Vector3[] = [], resetDirection = false, direction?: readonly number[]): void {
    this.framing.fit(drawables, extra, resetDirection, direction);
  }

  /** Whether everything {@link fit} would frame is in view (false: a state from outside put content out of it). */
  contentInView(drawables: readonly Drawable[], extra: readonly Vector3[] = []): boolean {
    return this.framing.contentInView(drawables, extra);
  }

  /** @internal Where the world axes are labelled (the last fit says, by what it framed). */
  setAxisLabelPlaces(at: readonly number[]): void {
    if (at.every((t, i) => t === this.axisLabelAt[i])) return;
    this.axisLabelAt = at;
    this.updateGrid();
  }


  /** Every label of the last frame (main view): text, box and anchor in viewport CSS px. */
  labelRects(): LabelOnScreen[] {
    const r = this.canvas.getBoundingClientRect();
    return this.labels.boxes.map((b) => ({
      text: b.text, x: b.x + r.left, y: b.y + r.top, width: b.width, height: b.height,
      anchor: { x: b.ax + r.left, y: b.ay + r.top }, leader: b.leader, hidden: b.hidden, missingGlyphs: b.missingGlyphs,
    }));
  }

  /** Schedules one frame (several requests before it collapse into one). */
  requestRender(): void {
    if (this.frame || this.disposed) return;
    this.frame = requestAnimationFrame(() => this.render());
  }

  /** Resolves after the pending frame has been drawn (at once when none is pending). */
  idle(): Promise<void> {
    const frame = this.frame ? new Promise<void>((resolve) => this.idleWaiters.push(resolve)) : Promise.resolve();
    return frame.then(() => this.controlsLoad ?? undefined); // and the orbit controls, once asked for
  }

  /** Math point → CSS pixels relative to the browser viewport. */
  toClient(math: Vector3, target: ClientPoint = { x: 0, y: 0, visible: false }): ClientPoint {
    const rect = this.canvasRect();
    this.syncCamera();
    const v = math.clone().applyMatrix4(this.root.matrix).project(this.camera);
    target.x = rect.left + ((v.x + 1) / 2) * rect.width;
    target.y = rect.top + ((1 - v.y) / 2) * rect.height;
    target.visible = v.z > -1 && v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1;
    return target;
  }

  /**
   * While a drag is on (`hold` true at its start, false at its end), the canvas' client rect is
   * read once and kept (until a scroll or a resize): reading it on every pointer move would
   * force a layout of the page the last move's panels changed.
   */
  holdCanvasRect(hold: boolean): void {
    this.rectHolds = Math.max(0, this.rectHolds + (hold ? 1 : -1));
    this.heldRect = null;
  }

  /** The canvas' client rect (the held one during a drag). */
  private canvasRect(): DOMRect {
    if (!this.rectHolds) return this.canvas.getBoundingClientRect();
    return (this.heldRect ??= this.canvas.getBoundingClientRect());
  }

  /** The pointer ray through a client position, in math coordinates. */
  rayFromClient(clientX: number, clientY: number, target = new Ray()): Ray {
    const rect = this.canvasRect();
    const ndc = new Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    this.syncCamera();
    this.raycaster.setFromCamera(ndc, this.camera);
    target.copy(this.raycaster.ray).applyMatrix4(this.inverse);
    target.direction.normalize();
    return target;
  }

  /**
   * Brings the camera's world matrix up to date when it moved since the last call (a camera's
   * updateMatrixWorld decomposes its matrix: not free on every pointer move of a drag).
   */
  private syncCamera(): void {
    const c = this.camera;
    if (!c.matrixWorldNeedsUpdate && c.position.equals(this.synced.position) && c.quaternion.equals(this.synced.quaternion) && c.scale.equals(this.synced.scale)) return;
    c.updateMatrixWorld();
    this.synced.position.copy(c.position);
    this.synced.quaternion.copy(c.quaternion);
    this.synced.scale.copy(c.scale);
  }

  /** The camera's viewing direction in math coordinates. */
  viewDirection(target = new Vector3()): Vector3 {
    this.syncCamera();
    // The camera looks down its −z axis (the third column of its world matrix).
    const e = this.camera.matrixWorld.elements;
    return target.set(-e[8], -e[9], -e[10]).normalize().transformDirection(this.inverse);
  }

  /** The size of one CSS pixel, in math units, at the math point `p`. */
  pixelSize(p: Vector3): number {
    const d = p.clone().applyMatrix4(this.root.matrix).distanceTo(this.camera.position);
    return (2 * Math.tan((this.camera.fov * Math.PI) / 360) * d) / Math.max(1, this.height);
  }

  /** renderer.info.memory (geometries and textures on the GPU). */
  memory(): { geometries: number; textures: number } {
    const m = this.renderer.info.memory;
    return { geometries: m.geometries, textures: m.textures };
  }

  /** The current picture as a PNG data URL (labels included). */
  toDataURL(): string {
    this.renderNow();
    return this.canvas.toDataURL('image/png');
  }

  /** Draws a frame now (cancelling the scheduled one). */
  renderNow(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.render();
  }

  dispose(): void {
    window.removeEventListener('scroll', this.forgetRect, { capture: true });
    this.disposed = true;
    if (this.frame) cancelAnimationFrame(this.frame);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.reconciler.clear();
    this.axes.dispose();
    this.grid?.geometry.dispose();
    (this.grid?.material as { dispose(): void } | undefined)?.dispose();
    this.labels.dispose();
    this.resources.dispose();
    this.renderer.dispose();
    this.canvas.remove();
    this.inset.dispose();
    for (const w of this.idleWaiters) w();
  }

  private resize(): void {
    const w = this.container.clientWidth;
    const h = this.container.clientHeight;
    if (w === this.width && h === this.height) return;
    this.width = w;
    this.height = h;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    // setSize cleared the canvas: draw at once (ResizeObserver runs before paint, so no blank frame).
    this.renderNow();
    for (const f of this.cameraListeners) f();
  }

  private updateGrid(): void {
    const u = this.ctx.unit;
    const step = u < 0.75 ? 0.5 : u < 2 ? 1 : Math.pow(10, Math.round(Math.log10(u)));
    const half = 10 * step;
    this.ctx.lineExtent = Math.max(25 * u, half * 2.5);
    if (step !== this.gridStep || !this.grid) {
      if (this.grid) {
        this.grid.removeFromParent();
        this.grid.geometry.dispose();
        (this.grid.material as { dispose(): void }).dispose();
      }
      this.grid = new GridHelper(half * 2, 20, 0xcbd5e1, 0xe2e8f0);
      this.grid.renderOrder = -2;
      this.scene.add(this.grid);
      this.gridStep = step;
    }
    // The grid is the horizontal plane of the display (three.js xz), or z = 0 in 2D.
    this.grid.rotation.set(this.dim === 2 ? Math.PI / 2 : 0, 0, 0);
    this.axes.set(this.dim, half, u, this.axisLabelAt);
    this.requestRender();
  }

  private render(): void {
    this.frame = 0;
    const { width: w, height: h, renderer: r } = this;
    if (w > 0 && h > 0 && !this.disposed) {
      for (const f of this.beforeRender) f(this);
      this.labels.setViewportHeight(h);
      this.scene.updateMatrixWorld();
      this.camera.updateMatrixWorld();
      const occluded = this.labelOccluded;
      occluded.length = 0;
      occluded.push(...this.framing.rects);
      const inset = this.inset.rect(w, h);
      if (inset) occluded.push(inset.x, inset.y, inset.w, inset.h);
      this.labels.setOccluded(occluded);
      this.segments.update(this.drawn, this.ctx, this.root.matrixWorld, this.camera, w, h);
      this.labels.setSegments(this.segments.flat, this.segments.count);
      this.labels.layout(this.camera, w, h, 0);
      this.resources.lineResolution.set(w, h);
      r.setScissorTest(false);
      r.setViewport(0, 0, w, h);
      r.render(this.scene, this.camera);
      this.inset.render(w, h);
      this.renderCount++;
      this.upgradeControls();
    }
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const f of waiters) f();
  }

  /** The controls moved the camera: draw, and tell the listeners. */
  private cameraMoved(): void {
    this.requestRender();
    for (const f of this.cameraListeners) f();
  }

  /**
   * After the first frame: the real OrbitControls (a lazy chunk) take over from the stand-in, with
   * its settings — requested in a task after the next animation frame, which draws the content
   * (the view's very first render, in its constructor, has nothing to draw yet).
   */
  private upgradeControls(): void {
    const first = this.controls;
    if (this.controlsLoad || !(first instanceof FirstFrameControls)) return;
    this.controlsLoad = new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0))).then(loadOrbitControls).then((Controls) => {
      if (this.disposed) return;
      const c = first.upgrade(Controls, this.canvas);
      c.addEventListener('change', () => this.cameraMoved());
      this.controls = c;
    }, (e: unknown) => console.error('Vector Geometry Lab: the orbit controls could not be loaded', e));
  }
}
