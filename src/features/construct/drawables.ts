/**
 * A construction as the scene's picture: one Drawable per shown, defined object, keyed by its
 * id (the scene reconciles by key, so an object keeps its three.js object while it is dragged).
 * Hidden objects and undefined ones are left out (the object list says why an object has no
 * value). A scalar has no shape: it is a label ("d = 2.5") at the place of what it measures, or
 * nothing when it measures nothing that has a place (a slider's number). 2D constructions are
 * drawn in z = 0 (their values have z = 0 already).
 */
import { isDerived, type ConstructObject, type Evaluation, type ObjectType } from '../../construct';
import { numberText } from '../../core/display';
import { add, closestPointOnPlane, length, scale, sub } from '../../core';
import type { Line, Plane, Sphere, Vec3 } from '../../core/types';
import type { Drawable } from '../../scene/drawables';
import { objectColor, objectLabel } from './style';

/** A drawable of a construction: the object it shows, and the object's own #rrggbb (the scene's colours are palette names). */
export type ConstructDrawable = Drawable & {
  readonly objectId: string;
  /** The object's own colour, "#rrggbb", when it has one; `color` is then its role's palette colour. */
  readonly hex?: string;
};

const KEY_PREFIX = 'construct:';

/** The scene key of an object's drawable: stable for its id. */
export function drawableKey(id: string): string {
  return `${KEY_PREFIX}${id}`;
}

/** The object id of a construction drawable's key, or null for another key. */
export function objectIdOfKey(key: string): string | null {
  return key.startsWith(KEY_PREFIX) ? key.slice(KEY_PREFIX.length) : null;
}

const ORIGIN: Vec3 = [0, 0, 0];
/** The ops whose vector is drawn from the tail its vector arguments share (when they share one). */
const SHARED_TAIL_OPS: ReadonlySet<string> = new Set(['cross', 'sum', 'difference', 'scale', 'normalize', 'project', 'reflect']);
const sameTuple = (a: Vec3, b: Vec3) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
const mid = (a: Vec3, b: Vec3): Vec3 => scale(add(a, b), 0.5);
const mean = (ps: readonly Vec3[]): Vec3 => scale(ps.reduce<Vec3>((s, p) => add(s, p), ORIGIN), 1 / ps.length);
const isZero = (v: Vec3) => v[0] === 0 && v[1] === 0 && v[2] === 0;

/** A plane's point nearest `p` (the plane's normal is never zero in a valid construction). */
function footOn(plane: Plane, p: Vec3): Vec3 {
  const f = closestPointOnPlane(p, plane);
  return f.kind === 'ok' ? f.value : p;
}

/** Reads values and places of one evaluation (cached per object). */
class Places {
  private readonly anchors = new Map<string, Vec3 | null>();
  private readonly byId: ReadonlyMap<string, ConstructObject>;

  constructor(readonly e: Evaluation) {
    this.byId = new Map(e.construction.objects.map((o) => [o.id, o]));
  }

  object(id: string): ConstructObject | undefined {
    return this.byId.get(id);
  }

  value<T>(id: string): T | null {
    const r = this.e.get(id);
    return r?.kind === 'ok' ? (r.value as T) : null;
  }

  type(id: string): ObjectType | null {
    return this.e.get(id)?.type ?? null;
  }

  /**
   * Where a vector is drawn from: its tail point (a free vector's own), the first point of a
   * vector between two points (q − p from p, a − b from b), the common tail of the vectors a
   * vector is made of (u × v, u + v, k u… of two vectors drawn from one point start there too),
   * else the origin.
   */
  tail(id: string): Vec3 {
    const o = this.byId.get(id);
    if (!o) return ORIGIN;
    if (!isDerived(o)) return ('tail' in o && o.tail !== undefined ? this.value<Vec3>(o.tail) : null) ?? ORIGIN;
    if (o.op === 'vector-between') return this.value<Vec3>(o.args[0]) ?? ORIGIN;
    if (o.op === 'difference' && this.type(o.args[0]) === 'point' && this.type(o.args[1]) === 'point') return this.value<Vec3>(o.args[1]) ?? ORIGIN;
    if (!SHARED_TAIL_OPS.has(o.op)) return ORIGIN;
    const tails = o.args.filter((a) => this.type(a) === 'vector').map((a) => this.tail(a));
    return tails.length > 0 && tails.every((t) => sameTuple(t, tails[0])) ? tails[0] : ORIGIN;
  }

  /** The place a label of this object (or of a number measuring it) goes, or null when it has none. */
  anchor(id: string): Vec3 | null {
    if (this.anchors.has(id)) return this.anchors.get(id)!;
    this.anchors.set(id, null); // a valid construction has no cycles; this only guards the recursion
    const a = this.computeAnchor(id);
    this.anchors.set(id, a);
    return a;
  }

  private computeAnchor(id: string): Vec3 | null {
    const type = this.type(id);
    const v = this.value<unknown>(id);
    if (type === null || v === null) return null;
    switch (type) {
      case 'point': return v as Vec3;
      case 'vector': return add(this.tail(id), scale(v as Vec3, 0.5));
      case 'line':
      case 'ray': return (v as Line<Vec3>).origin;
      case 'segment': return add((v as Line<Vec3>).origin, scale((v as Line<Vec3>).direction, 0.5));
      case 'plane': return footOn(v as Plane, ORIGIN);
      case 'sphere': return (v as Sphere).center;
      case 'polygon': return mean(v as readonly Vec3[]);
      case 'scalar': {
        const o = this.byId.get(id);
        const places = o && isDerived(o) ? o.args.map((a) => this.anchor(a)).filter((p): p is Vec3 => p !== null) : [];
        return places.length > 0 ? mean(places) : null;
      }
    }
  }

  /** The points that belong with a plane: its arguments, and what is built on it (feet, hits) with their arguments. */
  planePoints(id: string): Vec3[] {
    const o = this.byId.get(id);
    const ids = new Set<string>(o && isDerived(o) ? o.args : []);
    for (const user of this.e.construction.objects) {
      if (!isDerived(user) || !user.args.includes(id)) continue;
      ids.add(user.id);
      for (const a of user.args) ids.add(a);
    }
    ids.delete(id);
    return [...ids].filter((i) => this.type(i) === 'point').map((i) => this.value<Vec3>(i)).filter((p): p is Vec3 => p !== null);
  }
}

/** The patch of a plane: centred among its points, large enough to show them (6 units when it has none). */
function planePatch(places: Places, id: string, plane: Plane): { center: Vec3; size: number } {
  const pts = places.planePoints(id).map((p) => footOn(plane, p));
  if (pts.length === 0) return { center: footOn(plane, ORIGIN), size: 6 };
  const center = mean(pts);
  const spread = Math.max(0, ...pts.map((p) => length(sub(p, center))));
  return { center, size: Math.max(4, 2 * spread + 2) };
}

function shapeOf(places: Places, id: string, type: ObjectType, value: unknown): Drawable | null {
  switch (type) {
    case 'point': return { kind: 'point', at: value as Vec3 };
    case 'vector': {
      const v = value as Vec3;
      if (isZero(v)) return null;
      const from = places.tail(id);
      return { kind: 'arrow', from, to: add(from, v) };
    }
    case 'line':
    case 'ray': {
      const l = value as Line<Vec3>;
      return type === 'ray' ? { kind: 'line', origin: l.origin, direction: l.direction, ray: true } : { kind: 'line', origin: l.origin, direction: l.direction };
    }
    case 'segment': {
      const l = value as Line<Vec3>;
      return { kind: 'segment', from: l.origin, to: add(l.origin, l.direction) };
    }
    case 'plane': {
      const p = value as Plane;
      return { kind: 'plane', normal: p.normal, d: p.d, ...planePatch(places, id, p), opacity: 0.3 };
    }
    case 'sphere': {
      const s = value as Sphere;
      return { kind: 'sphere', center: s.center, radius: s.radius, opacity: 0.3 };
    }
    case 'polygon': return { kind: 'polygon', vertices: value as readonly Vec3[], opacity: 0.35 };
    case 'scalar': {
      const at = places.anchor(id);
      return at === null ? null : { kind: 'label', at, text: '' };
    }
  }
}

/**
 * The picture of an evaluated construction: in the construction's order, one drawable per
 * object that is shown and defined, keyed by {@link drawableKey}, labelled with its label or id
 * (a scalar with its value: "d = 2.5"), coloured by its own colour or its role (style.ts).
 */
export function constructionDrawables(e: Evaluation): readonly ConstructDrawable[] {
  const places = new Places(e);
  const out: ConstructDrawable[] = [];
  for (const o of e.construction.objects) {
    if (o.hidden) continue;
    const r = e.get(o.id);
    if (!r || r.kind !== 'ok') continue;
    const shape = shapeOf(places, o.id, r.type, r.value);
    if (!shape) continue;
    const color = objectColor(o, r.type);
    const label = r.type === 'scalar' ? `${objectLabel(o)} = ${numberText(r.value as number)}` : objectLabel(o);
    const drawn = { ...shape, key: drawableKey(o.id), color: color.name, objectId: o.id, ...(color.hex ? { hex: color.hex } : {}) };
    out.push((shape.kind === 'label' ? { ...drawn, text: label } : { ...drawn, label }) as ConstructDrawable);
  }
  return out;
}
