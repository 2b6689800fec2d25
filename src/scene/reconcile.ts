/**
 * The reconciler: takes the demo's `readonly Drawable[]` on every update and keeps one
 * three.js object per drawable, matched by key (`key`, or kind + index among drawables of that
 * kind). Matching objects are updated in place; new ones are created; objects whose key is gone
 * (or whose kind changed) are disposed with their geometries, materials and label textures.
 */
import type { Object3D } from 'three';
import type { Drawable } from './drawables';
import { ArrowObject } from './objects/arrow';
import { AxesObject } from './objects/axes';
import { InsetObject } from './objects/inset';
import { LabelObject } from './objects/label';
import { AngleObject, RightAngleObject } from './objects/marks';
import { PlaneObject } from './objects/plane';
import { PointObject } from './objects/point';
import { PolygonObject } from './objects/polygon';
import { ParallelepipedObject, PolyhedronObject } from './objects/polyhedron';
import { QuadricObject } from './objects/quadric';
import { LineObject, SegmentObject } from './objects/segment';
import type { DrawableObject, SceneContext } from './objects/types';

type Factory = (ctx: SceneContext) => DrawableObject<any>;

const FACTORIES: Readonly<Record<Drawable['kind'], Factory>> = {
  arrow: (c) => new ArrowObject(c),
  point: (c) => new PointObject(c),
  segment: (c) => new SegmentObject(c),
  line: (c) => new LineObject(c),
  polygon: (c) => new PolygonObject(c),
  plane: (c) => new PlaneObject(c),
  sphere: (c) => new QuadricObject(c),
  ellipsoid: (c) => new QuadricObject(c),
  polyhedron: (c) => new PolyhedronObject(c),
  parallelepiped: (c) => new ParallelepipedObject(c),
  label: (c) => new LabelObject(c),
  'right-angle': (c) => new RightAngleObject(c),
  angle: (c) => new AngleObject(c),
  axes: (c) => new AxesObject(c),
  'inset-view': () => new InsetObject(),
};

interface Live {
  kind: Drawable['kind'];
  obj: DrawableObject<any>;
  seen: number;
}

/** What one sync found. */
export interface SyncReport {
  /** Drawables that could not be shown (non-finite numbers, zero normal, unknown kind…). */
  readonly hidden: number;
  /** Objects created and disposed in this sync (0 and 0 while dragging an unchanged scene). */
  readonly created: number;
  readonly disposed: number;
}

export class Reconciler {
  private readonly live = new Map<string, Live>();
  private readonly counters = new Map<string, number>();
  private frame = 0;
  /** The inset views of the last sync, in order. */
  readonly insets: InsetObject[] = [];

  constructor(private readonly parent: Object3D, private readonly ctx: SceneContext) {}

  sync(drawables: readonly Drawable[]): SyncReport {
    const frame = ++this.frame;
    this.counters.clear();
    this.insets.length = 0;
    let hidden = 0;
    let created = 0;
    let disposed = 0;
    for (let i = 0; i < drawables.length; i++) {
      const d = drawables[i];
      const factory = d && FACTORIES[d.kind];
      if (!factory) {
        hidden++;
        continue;
      }
      const n = this.counters.get(d.kind) ?? 0;
      this.counters.set(d.kind, n + 1);
      let key = d.key !== undefined ? 'k:' + d.key : d.kind + '#' + n;
      let live = this.live.get(key);
      if (live && live.seen === frame) {
        // A duplicate key in one frame: keep both, the second one under a derived key.
        key = key + '#dup' + n;
        live = this.live.get(key);
      }
      if (live && live.kind !== d.kind) {
        this.remove(key, live);
        disposed++;
        live = undefined;
      }
      if (!live) {
        live = { kind: d.kind, obj: factory(this.ctx), seen: frame };
        this.live.set(key, live);
        this.parent.add(live.obj.group);
        created++;
      }
      live.seen = frame;
      let ok = false;
      try {
        ok = live.obj.update(d, this.ctx);
      } catch {
        ok = false; // a malformed drawable (missing fields) is hidden, never thrown
      }
      live.obj.group.visible = ok;
      if (!ok) hidden++;
      else if (live.obj instanceof InsetObject) this.insets.push(live.obj);
    }
    for (const [key, live] of this.live) {
      if (live.seen !== frame) {
        this.remove(key, live);
        disposed++;
      }
    }
    return { hidden, created, disposed };
  }

  /** Disposes every object (demo switch). */
  clear(): void {
    for (const [key, live] of this.live) this.remove(key, live);
    this.insets.length = 0;
  }

  get size(): number {
    return this.live.size;
  }

  private remove(key: string, live: Live): void {
    live.obj.group.removeFromParent();
    live.obj.dispose();
    this.live.delete(key);
  }
}
