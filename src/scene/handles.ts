/**
 * Draggable handles: one small translucent sphere per point / vector input, kept a constant
 * size on screen. Picking is done in screen space (the nearest handle within a few pixels of
 * the pointer), so handles stay easy to grab at any zoom.
 *
 * Pointer events (mouse, pen, touch) are caught in the capture phase on the view's container,
 * before OrbitControls sees them; the canvas captures the pointer for the rest of the drag and
 * the controls are disabled until it ends. The drag constraint is described in drag.ts:
 * the camera-facing plane by default, Shift = horizontal plane, X / Y / Z held (or the
 * toolbar's mode) = along that axis. Escape cancels a drag.
 */
import { Mesh, MeshStandardMaterial, Ray, Vector3 } from 'three';
import { numberText, scaleOf } from '../core/display';
import type { Vec } from '../core/types';
import { constrainedPoint, snapPoint, type DragFrame, type DragMode } from './drag';
import { SceneLabel } from './labels/label-manager';
import { lift } from './vec';
import type { ClientPoint, SceneView } from './view';

export interface HandleSpec {
  readonly name: string;
  /** Math coordinates (2 or 3 entries). */
  readonly position: Vec;
  readonly color: number;
  /** Shown next to the handle on hover / focus, e.g. "P0 — ray origin". */
  readonly title?: string;
  /**
   * The vector's value when this handle is the tip of a vector input (drawn from a point or from
   * the origin): the drag label then shows "v = ⟨…⟩" instead of the tip's position.
   */
  readonly vector?: Vec;
  /** The handle stays in the plane z = 0 of a 3D scene: a drag goes to the point of that plane under the pointer. */
  readonly planar?: boolean;
}

export interface HandleCallbacks {
  /** A drag of `name` began. */
  start(name: string): void;
  /** `name` was dragged to `position` (math coordinates, 3 entries; z = 0 in 2D). */
  move(name: string, position: Vector3): void;
  /** The drag ended; `cancelled` when Escape restored the start. */
  end(name: string, cancelled: boolean): void;
}

export interface HandleOptions {
  /** The toolbar's constraint when no key is held. */
  mode(): DragMode;
  /** Grid snapping step (0 = off). */
  snap(): number;
}

const RADIUS_PX = 8;
const PICK_PX = 18;

interface Handle {
  name: string;
  mesh: Mesh;
  material: MeshStandardMaterial;
  position: Vector3;
  valid: boolean;
  title: string;
  vector: Vec | undefined;
  planar: boolean;
  /** The colour the material was given (hex), NaN before the first. */
  color: number;
}

interface Drag {
  handle: Handle;
  pointerId: number;
  mode: DragMode;
  anchor: Vector3;
  offset: Vector3;
}

export class HandleLayer {
  private readonly handles: Handle[] = [];
  private hovered: Handle | null = null;
  private focused: Handle | null = null;
  private drag: Drag | null = null;
  private readonly keys = new Set<string>();
  private shift = false;
  private readonly ray = new Ray();
  private readonly groundRay = new Ray();
  private readonly hit = new Vector3();
  private readonly scratch: ClientPoint = { x: 0, y: 0, visible: false };
  private readonly abort = new AbortController();
  private readonly tip: SceneLabel;
  /** The handle meshes, which labels keep clear of. */
  private readonly meshes: Mesh[] = [];

  constructor(private readonly view: SceneView, private readonly callbacks: HandleCallbacks, private readonly options: HandleOptions) {
    const signal = this.abort.signal;
    const host = view.canvas.parentElement!;
    host.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true, signal });
    view.canvas.addEventListener('pointermove', (e) => this.onMove(e), { signal });
    view.canvas.addEventListener('pointerup', (e) => this.onUp(e, false), { signal });
    view.canvas.addEventListener('pointercancel', (e) => this.onUp(e, false), { signal });
    view.canvas.addEventListener('lostpointercapture', (e) => this.onUp(e, false), { signal });
    view.canvas.addEventListener('pointerleave', () => this.setHover(null), { signal });
    window.addEventListener('keydown', (e) => this.onKey(e, true), { signal });
    window.addEventListener('keyup', (e) => this.onKey(e, false), { signal });
    window.addEventListener('blur', () => {
      this.keys.clear();
      this.shift = false;
    }, { signal });
    view.beforeRender.push(() => this.resize());
    this.tip = new SceneLabel(view.labels, view.root, false, 0);
    view.labels.setDiscs(this.meshes);
  }

  /** Shows these handles (reusing meshes by position in the list). */
  set(specs: readonly HandleSpec[]): void {
    while (this.handles.length > specs.length) {
      const h = this.handles.pop()!;
      h.mesh.removeFromParent();
      h.material.dispose();
      if (this.hovered === h) this.hovered = null;
      if (this.focused === h) this.focused = null;
    }
    for (let i = 0; i < specs.length; i++) {
      let h = this.handles[i];
      if (!h) {
        const material = new MeshStandardMaterial({ transparent: true, opacity: 0.45, roughness: 0.35, depthWrite: false });
        const mesh = new Mesh(this.view.resources.smallSphere, material);
        mesh.renderOrder = 5;
        mesh.frustumCulled = false;
        this.view.root.add(mesh);
        h = { name: '', mesh, material, position: new Vector3(), valid: false, title: '', vector: undefined, planar: false, color: NaN };
        this.handles.push(h);
      }
      h.name = specs[i].name;
      h.title = specs[i].title ?? specs[i].name;
      h.vector = specs[i].vector;
      h.planar = specs[i].planar === true;
      h.valid = lift(specs[i].position, h.position);
      h.mesh.visible = h.valid;
      h.mesh.position.copy(h.position);
      if (h.color !== specs[i].color) {
        // Colour conversions are not free: only when the colour changes (a drag keeps it).
        h.color = specs[i].color;
        h.material.color.setHex(h.color);
        h.material.emissive.setHex(h.color);
      }
    }
    this.meshes.length = 0;
    for (const h of this.handles) this.meshes.push(h.mesh);
    this.restyle();
    this.view.requestRender();
  }

  /** Highlights a handle (keyboard focus) or none. */
  focus(name: string | null): void {
    this.focused = this.handles.find((h) => h.name === name) ?? null;
    this.restyle();
    this.view.requestRender();
  }

  /** The name of the handle being dragged, or null. */
  get dragging(): string | null {
    return this.drag?.handle.name ?? null;
  }

  /** The handle a press at this client position would grab (the one a drag would move), or null. Read-only. */
  handleAt(clientX: number, clientY: number): string | null {
    return this.pick(clientX, clientY)?.name ?? null;
  }

  /** Every handle's position on screen, in CSS pixels relative to the browser viewport. */
  screenPositions(): { name: string; x: number; y: number; visible: boolean }[] {
    return this.handles.map((h) => {
      const p = this.view.toClient(h.position, { x: 0, y: 0, visible: false });
      return { name: h.name, x: p.x, y: p.y, visible: h.valid && p.visible };
    });
  }

  dispose(): void {
    if (this.drag) this.view.holdCanvasRect(false);
    this.drag = null;
    this.abort.abort();
    this.set([]);
    this.tip.dispose();
    this.view.labels.setDiscs([]);
  }

  private frame(): DragFrame {
    const m = this.view.mode;
    return { dim: m.dim, upAxis: m.upAxis, viewDir: this.view.viewDirection() };
  }

  /** The mode in force now: a held X / Y / Z key, else Shift (horizontal), else the toolbar's. */
  private currentMode(): DragMode {
    for (const k of ['x', 'y', 'z'] as const) if (this.keys.has(k)) return k;
    if (this.shift) return 'ground';
    return this.options.mode();
  }

  private pick(clientX: number, clientY: number): Handle | null {
    let best: Handle | null = null;
    let bestD = PICK_PX * PICK_PX;
    for (const h of this.handles) {
      if (!h.valid) continue;
      const p = this.view.toClient(h.position, this.scratch);
      if (!p.visible) continue;
      const d = (p.x - clientX) ** 2 + (p.y - clientY) ** 2;
      if (d <= bestD) {
        bestD = d;
        best = h;
      }
    }
    return best;
  }

  private onDown(e: PointerEvent): void {
    if (this.drag || (e.pointerType === 'mouse' && e.button !== 0) || e.target !== this.view.canvas) return;
    const h = this.pick(e.clientX, e.clientY);
    if (!h) return;
    e.preventDefault();
    e.stopPropagation(); // OrbitControls never sees this gesture
    this.shift = e.shiftKey;
    const mode = this.currentMode();
    const drag: Drag = { handle: h, pointerId: e.pointerId, mode, anchor: h.position.clone(), offset: new Vector3() };
    this.view.holdCanvasRect(true);
    this.rebase(drag, e.clientX, e.clientY);
    this.drag = drag;
    this.view.controls.enabled = false;
    try {
      this.view.canvas.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic events have no capturable pointer */
    }
    this.view.canvas.style.cursor = 'grabbing';
    this.setHover(h);
    this.callbacks.start(h.name);
  }

  /** Restarts the constraint at the handle's current position (the mode changed mid-drag). */
  private rebase(drag: Drag, clientX: number, clientY: number): void {
    drag.anchor.copy(drag.handle.position);
    const hit = constrainedPoint(this.view.rayFromClient(clientX, clientY, this.ray), drag.mode, drag.anchor, this.frame(), this.hit);
    drag.offset.set(0, 0, 0);
    if (hit) drag.offset.subVectors(drag.anchor, hit);
  }

  private onMove(e: PointerEvent): void {
    const drag = this.drag;
    if (!drag) {
      if (e.buttons === 0 || e.pointerType !== 'mouse') this.setHover(this.pick(e.clientX, e.clientY));
      return;
    }
    if (e.pointerId !== drag.pointerId) return;
    this.shift = e.shiftKey;
    this.step(e.clientX, e.clientY);
  }

  private lastX = 0;
  private lastY = 0;

  private step(clientX: number, clientY: number): void {
    const drag = this.drag!;
    this.lastX = clientX;
    this.lastY = clientY;
    const mode = this.currentMode();
    if (mode !== drag.mode) {
      drag.mode = mode;
      this.rebase(drag, clientX, clientY);
    }
    const frame = this.frame();
    const p = constrainedPoint(this.view.rayFromClient(clientX, clientY, this.ray), mode, drag.anchor, frame, this.hit);
    if (!p) return; // the pointer ray misses the constraint (grazing angle): keep the handle where it is
    p.add(drag.offset);
    snapPoint(p, mode, this.options.snap(), frame);
    if (frame.dim === 2) p.z = 0;
    else if (drag.handle.planar) this.ontoGround(p);
    const h = drag.handle;
    if (p.equals(h.position)) return;
    // The handle follows the pointer at once; the lab's update then puts it where the state says.
    h.position.copy(p);
    h.mesh.position.copy(p);
    this.view.requestRender();
    this.callbacks.move(h.name, p);
  }

  /**
   * Moves `p` to the point of the plane z = 0 seen where it is (through the eye), so a planar
   * handle stays under the pointer; keeps its x and y where that plane is seen edge-on.
   */
  private ontoGround(p: Vector3): void {
    if (p.z === 0) return;
    const screen = this.view.toClient(p, this.scratch);
    const ray = this.view.rayFromClient(screen.x, screen.y, this.groundRay);
    const dz = ray.direction.z;
    const t = Math.abs(dz) > 1e-3 ? -ray.origin.z / dz : NaN;
    if (t > 0 && Number.isFinite(t)) ray.at(t, p);
    p.z = 0;
  }

  private onUp(e: PointerEvent, cancelled: boolean): void {
    const drag = this.drag;
    if (!drag || e.pointerId !== drag.pointerId) return;
    this.finish(cancelled);
  }

  private finish(cancelled: boolean): void {
    const drag = this.drag!;
    this.drag = null;
    this.view.holdCanvasRect(false);
    try {
      if (this.view.canvas.hasPointerCapture(drag.pointerId)) this.view.canvas.releasePointerCapture(drag.pointerId);
    } catch {
      /* already released */
    }
    this.view.controls.enabled = true;
    this.view.canvas.style.cursor = this.hovered ? 'grab' : '';
    this.callbacks.end(drag.handle.name, cancelled);
    this.restyle();
  }

  private onKey(e: KeyboardEvent, down: boolean): void {
    const t = e.target as HTMLElement | null;
    const typing = t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable);
    this.shift = e.shiftKey;
    if (this.drag && down && e.key === 'Escape') {
      e.preventDefault();
      this.finish(true);
      return;
    }
    const k = e.key.toLowerCase();
    if ((k === 'x' || k === 'y' || k === 'z') && !e.ctrlKey && !e.metaKey && !e.altKey) {
      if (down && !typing) this.keys.add(k);
      else this.keys.delete(k);
    }
    // A key pressed or released mid-drag changes the constraint at once.
    if (this.drag && (k === 'x' || k === 'y' || k === 'z' || e.key === 'Shift')) this.step(this.lastX, this.lastY);
  }

  private setHover(h: Handle | null): void {
    if (this.hovered === h) return;
    this.hovered = h;
    if (!this.drag) this.view.canvas.style.cursor = h ? 'grab' : '';
    this.restyle();
    this.view.requestRender();
  }

  private restyle(): void {
    // The hot handle says what it is (and, while dragged, where it is).
    const hot = this.drag?.handle ?? this.focused ?? this.hovered;
    if (hot && hot.valid) {
      this.tip.set(this.drag ? dragText(hot, this.view.mode.dim) : hot.title, '#0f172a', hot.position, 16);
    } else this.tip.hide();
    for (const h of this.handles) {
      const hot = h === this.hovered || h === this.focused || h === this.drag?.handle;
      h.material.opacity = hot ? 0.75 : 0.4;
      h.material.emissiveIntensity = hot ? 0.45 : 0.12;
      h.mesh.userData.hot = hot;
    }
  }

  /** Keeps every handle RADIUS_PX pixels wide whatever the zoom (called before each frame). */
  private resize(): void {
    for (const h of this.handles) {
      const r = this.view.pixelSize(h.position) * RADIUS_PX * (h.mesh.userData.hot ? 1.3 : 1);
      h.mesh.scale.setScalar(r);
    }
  }
}

/** What a dragged handle's label says, by the lab's display rule: "v = ⟨1, −2, 0.5⟩" for a vector's tip, "P0 (1, 2, 3)" for a point. */
export function dragText(h: { name: string; position: Vector3; vector?: Vec }, dim: 2 | 3): string {
  const p = h.position;
  const v = h.vector ? h.vector.slice(0, dim) : [p.x, p.y, p.z].slice(0, dim);
  const s = scaleOf(v);
  const text = v.map((x) => numberText(x, s)).join(', ');
  return h.vector ? `${h.name} = ⟨${text}⟩` : `${h.name} (${text})`;
}
