/**
 * Clicks in the 3D view while a tool is in use: a press on an object picks it (and neither
 * drags its handle nor turns the camera — the press is caught before the view's own listeners,
 * on the lab's root, in the capture phase); a press on empty ground is left to the camera, and
 * if the pointer comes up where it went down (a click or a tap, not an orbit) it places a point
 * there (or on the plane, sphere or polygon under it), rounded to the snap step or to 0.1.
 */
import type { ObjectType } from '../../../construct';
import type { Vec3 } from '../../../core/types';
import type { LabCore } from '../../../shell/lab/lab-types';
import { groundPlace, objectsAt, roundPlace, type PickHit, type PointerRay } from '../scene-pick';
import type { ToolController } from './tool-controller';
import { slotTakes } from './tool-controller';
import type { ConstructSession } from './session';

/** A click moves less than this (CSS px) between press and release. */
const CLICK_PX = 6;
/** A place picked on the ground is rounded to this without snapping: readable numbers. */
const PLACE_STEP = 0.1;

interface Press {
  readonly id: number;
  readonly x: number;
  readonly y: number;
  readonly hit: PickHit | null;
}

export class ScenePointer {
  private press: Press | null = null;
  private readonly abort = new AbortController();

  constructor(private readonly lab: LabCore, private readonly session: ConstructSession, private readonly tools: ToolController) {
    const signal = this.abort.signal;
    const root = lab.root;
    root.addEventListener('pointerdown', (e) => this.down(e), { capture: true, signal });
    root.addEventListener('pointerup', (e) => this.up(e), { capture: true, signal });
    root.addEventListener('pointercancel', () => (this.press = null), { capture: true, signal });
    root.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.tools.active && !e.defaultPrevented) {
        e.preventDefault();
        this.tools.cancel();
      }
    }, { signal });
  }

  /** The objects under a client position, best first (none without a view). */
  hitsAt(x: number, y: number): PickHit[] {
    const view = this.lab.stage.view;
    const s = this.lab.snapshot;
    const ray = this.rayAt(x, y);
    if (!view || !s || !ray) return [];
    // A scratch vector of the view's own kind (no three.js import here: this chunk stays apart from the lab's).
    const p = view.camera.position.clone();
    const projector = { toClient: (q: Vec3) => view.toClient(p.set(q[0], q[1], q[2])) };
    return objectsAt(s.drawables, projector, ray, x, y);
  }

  /** The place on the ground under a client position (rounded), or null. */
  groundAt(x: number, y: number): Vec3 | null {
    const view = this.lab.stage.view;
    const ray = this.rayAt(x, y);
    if (!view || !ray) return null;
    const at = groundPlace(ray, view.mode.upAxis);
    return at && this.round(at);
  }

  dispose(): void {
    this.abort.abort();
  }

  /** The pointer's ray through a client position, in math coordinates (null without a view). */
  private rayAt(x: number, y: number): PointerRay | null {
    const view = this.lab.stage.view;
    if (!view) return null;
    const r = view.rayFromClient(x, y);
    return { origin: [r.origin.x, r.origin.y, r.origin.z], direction: [r.direction.x, r.direction.y, r.direction.z] };
  }

  private round(p: Vec3): Vec3 {
    const snap = this.lab.stage.drag.snap;
    const out = roundPlace(p, snap > 0 ? snap : PLACE_STEP);
    return this.session.construction.dimension === 2 ? [out[0], out[1], 0] : out;
  }

  private onCanvas(e: PointerEvent): boolean {
    const canvas = this.lab.stage.view?.canvas;
    return !!canvas && e.target === canvas;
  }

  private down(e: PointerEvent): void {
    this.press = null;
    if (!this.tools.active || !this.session.shown || e.button !== 0 || !this.onCanvas(e) || this.lab.options.readonly) return;
    const hit = this.bestHit(this.hitsAt(e.clientX, e.clientY));
    this.press = { id: e.pointerId, x: e.clientX, y: e.clientY, hit };
    if (hit && hit.tier < 2) {
      // An object is picked, not dragged: the handles and the camera do not see this press.
      e.stopPropagation();
      e.preventDefault();
    }
  }

  private up(e: PointerEvent): void {
    const press = this.press;
    this.press = null;
    if (!press || press.id !== e.pointerId || !this.tools.active) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) > CLICK_PX) return; // the camera was turned
    const s = this.tools.active;
    const hit = press.hit;
    if (hit && slotTakes(s, this.typeOf(hit.id)) === true) this.tools.pick(hit.id);
    else if (this.tools.takesPlace) {
      // A surface under the pointer holds the place (a point on a plane); else the ground does.
      const place = hit?.place ? this.round(hit.place) : this.groundAt(e.clientX, e.clientY);
      if (place) this.tools.pick(place);
      else this.tools.miss('there is no ground there (the view looks along it)');
    } else if (hit) this.tools.pick(hit.id); // refused, with the reason
    else this.tools.miss('there is no object there');
  }

  /** The hit a press takes: the first whose type the tool's next slot takes, else the first. */
  private bestHit(hits: readonly PickHit[]): PickHit | null {
    const s = this.tools.active;
    if (!s || hits.length === 0) return null;
    return hits.find((h) => slotTakes(s, this.typeOf(h.id)) === true) ?? hits[0];
  }

  private typeOf(id: string): ObjectType {
    return this.session.evaluation.get(id)?.type ?? 'scalar';
  }
}
