/**
 * The reconciler: takes the demo's `readonly Drawable[]` on every update and keeps one
 * three.js object per drawable, matched by key (`key`, or kind + index among drawables of that
 * kind). Matching objects are updated in place; new ones are created; objects whose kind changed
 * are disposed with their geometries, materials and labels.
 *
 * An object whose key is gone is not disposed at once: it is hidden and kept as a spare, because
 * during a drag drawables come and go (a hit point appears, a test fails and its marker shows),
 * and re-creating them — materials, geometries, label meshes — every time they reappear was the
 * main cost of those updates. A spare comes back when its key does; spares unused for
 * {@link SPARE_SYNCS} syncs, or beyond {@link MAX_SPARES}, are disposed, and {@link Reconciler.clear}
 * (demo switch) disposes everything, so GPU memory stays flat.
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
import { sameData } from './same-data';

type Factory = (ctx: SceneContext) => DrawableObject<any>;

/** Syncs a hidden spare object is kept before it is disposed. */
export const SPARE_SYNCS = 600;
/** At most this many spares are kept (the oldest go first). */
export const MAX_SPARES = 64;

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
  /** The drawable of its last update, the context's unit and line extent then, and what it returned. */
  last?: Drawable;
  unit?: number;
  extent?: number;
  ok?: boolean;
}

/** What one sync found. */
export interface SyncReport {
  /** Drawables that could not be shown (non-finite numbers, zero normal, unknown kind…). */
  readonly hidden: number;
  /** Objects created and disposed in this sync (0 and 0 while dragging an unchanged scene). */
  readonly created: number;
  readonly disposed: number;
  /** Objects set aside as spares (their key is gone) and taken back from the spares. */
  readonly spared: number;
  readonly reused: number;
}

export class Reconciler {
  private readonly live = new Map<string, Live>();
  /** Hidden objects whose key is gone, by key, oldest first; `seen` is the sync that last showed them. */
  private readonly spares = new Map<string, Live>();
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
    let spared = 0;
    let reused = 0;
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
        const spare = this.spares.get(key);
        if (spare) {
          this.spares.delete(key);
          if (spare.kind === d.kind) {
            live = spare;
            this.live.set(key, live);
            reused++;
          } else {
            this.dispose(spare);
            disposed++;
          }
        }
      }
      if (!live) {
        live = { kind: d.kind, obj: factory(this.ctx), seen: frame };
        this.live.set(key, live);
        this.parent.add(live.obj.group);
        created++;
      }
      live.seen = frame;
      let ok = false;
      if (live.last !== undefined && live.unit === this.ctx.unit && live.extent === this.ctx.lineExtent && sameData(live.last, d)) {
        // Unchanged since its last update (most of a picture, while one handle is dragged): the
        // object already shows it.
        ok = live.ok!;
      } else {
        try {
          ok = live.obj.update(d, this.ctx);
        } catch {
          ok = false; // a malformed drawable (missing fields) is hidden, never thrown
        }
        live.last = d;
        live.unit = this.ctx.unit;
        live.extent = this.ctx.lineExtent;
        live.ok = ok;
      }
      live.obj.group.visible = ok;
      if (!ok) hidden++;
      else if (live.obj instanceof InsetObject) this.insets.push(live.obj);
    }
    for (const [key, live] of this.live) {
      if (live.seen !== frame) {
        // Gone from the picture: hidden, kept as a spare for when it comes back.
        this.live.delete(key);
        live.obj.group.visible = false;
        this.spares.set(key, live);
        spared++;
      }
    }
    for (const [key, spare] of this.spares) {
      if (this.spares.size <= MAX_SPARES && frame - spare.seen <= SPARE_SYNCS) break; // oldest first
      this.spares.delete(key);
      this.dispose(spare);
      disposed++;
    }
    return { hidden, created, disposed, spared, reused };
  }

  /** Disposes every object, spares included (demo switch). */
  clear(): void {
    for (const [key, live] of this.live) this.remove(key, live);
    for (const spare of this.spares.values()) this.dispose(spare);
    this.spares.clear();
    this.insets.length = 0;
  }

  /** Objects kept for the current drawables (spares not counted). */
  get size(): number {
    return this.live.size;
  }

  /** Hidden objects kept for drawables that may come back. */
  get spareCount(): number {
    return this.spares.size;
  }

  private remove(key: string, live: Live): void {
    this.dispose(live);
    this.live.delete(key);
  }

  private dispose(live: Live): void {
    live.obj.group.removeFromParent();
    live.obj.dispose();
  }
}
