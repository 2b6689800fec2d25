/**
 * What a click in the 3D view picks for a tool: the object under the pointer, or a place on the
 * ground or on a surface. Picking is done in screen space over the construction's drawables —
 * a point within a few pixels, a vector, segment or line within a few pixels of its picture,
 * a plane, sphere or polygon where the pointer's ray meets it — so thin objects are as easy to
 * hit as the handles, at any zoom. Pure: the view is reached through a {@link Projector}.
 */
import { add, intersectRayPlane, intersectRayPolygon, intersectRaySphere, length, scale, sub } from '../../core';
import type { Hit } from '../../core';
import type { Vec, Vec3 } from '../../core/types';
import type { Drawable } from '../../scene/drawables';
import { objectIdOfKey } from './drawables';

/** What picking needs of the view: math points on screen, and the pointer's ray in math coordinates. */
export interface Projector {
  /** CSS pixels (viewport); `visible` false when behind the camera or outside the canvas. */
  toClient(p: Vec3): { readonly x: number; readonly y: number; readonly visible: boolean };
}

/** A ray in math coordinates (a unit direction). */
export interface PointerRay {
  readonly origin: Vec3;
  readonly direction: Vec3;
}

/** An object under the pointer: its id, how it was hit, and the place on it under the pointer (surfaces and the ground's points). */
export interface PickHit {
  readonly id: string;
  /** 0: a point, 1: a curve (vector, segment, line, ray), 2: a surface (plane, sphere, polygon). */
  readonly tier: 0 | 1 | 2;
  /** Screen distance (px) for points and curves; the ray's distance for surfaces. */
  readonly distance: number;
  /** Where the ray meets a surface (math coordinates). */
  readonly place?: Vec3;
}

/** How close (CSS px) the pointer must be to a point, and to a curve. */
export const POINT_PX = 14;
export const CURVE_PX = 9;
/** How far a line is followed each way when it is measured on screen (math units). */
const LINE_REACH = 60;
const SAMPLES = 48;

const v3 = (v: Vec): Vec3 => [v[0], v[1], v[2] ?? 0];

/** Distance from (x, y) to the segment a–b on screen. */
function toSegment(x: number, y: number, a: { x: number; y: number }, b: { x: number; y: number }): number {
  const dx = b.x - a.x, dy = b.y - a.y;
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - a.x) * dx + (y - a.y) * dy) / len2));
  return Math.hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

/** Screen distance from (x, y) to the 3D polyline through `points` (parts off screen skipped). */
function toPolyline(view: Projector, x: number, y: number, points: readonly Vec3[]): number {
  let best = Infinity;
  let prev: { x: number; y: number; visible: boolean } | null = null;
  for (const p of points) {
    const c = view.toClient(p);
    if (prev && prev.visible && c.visible) best = Math.min(best, toSegment(x, y, prev, c));
    prev = c;
  }
  return best;
}

function along(from: Vec3, d: Vec3, t0: number, t1: number): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i <= SAMPLES; i++) out.push(add(from, scale(d, t0 + ((t1 - t0) * i) / SAMPLES)));
  return out;
}

/** A core hit as the place on a surface: its t and point, or null on any miss. */
function placeOf(r: Hit | { readonly kind: 'miss' }): { t: number; at: Vec3 } | null {
  return r.kind === 'hit' ? { t: r.t, at: r.point } : null;
}

/** A drawable's hit, or null when the pointer is not on it. */
function hitOf(d: Drawable, id: string, view: Projector, ray: PointerRay, x: number, y: number): PickHit | null {
  switch (d.kind) {
    case 'point': {
      const c = view.toClient(v3(d.at));
      const dist = Math.hypot(c.x - x, c.y - y);
      return c.visible && dist <= POINT_PX ? { id, tier: 0, distance: dist } : null;
    }
    case 'arrow':
    case 'segment': {
      const a = v3(d.from), b = v3(d.to);
      const tip = view.toClient(b);
      // A vector's tip is where its handle is: as easy to pick as a point.
      if (d.kind === 'arrow' && tip.visible && Math.hypot(tip.x - x, tip.y - y) <= POINT_PX) return { id, tier: 1, distance: 0 };
      const dist = toPolyline(view, x, y, along(a, sub(b, a), 0, 1));
      return dist <= CURVE_PX ? { id, tier: 1, distance: dist } : null;
    }
    case 'line': {
      const o = v3(d.origin), dir = v3(d.direction);
      const len = length(dir);
      if (len === 0) return null;
      const reach = LINE_REACH / len;
      const dist = toPolyline(view, x, y, along(o, dir, d.ray ? 0 : -reach, reach));
      return dist <= CURVE_PX ? { id, tier: 1, distance: dist } : null;
    }
    case 'plane': {
      const h = placeOf(intersectRayPlane(ray, { normal: d.normal, d: d.d }));
      if (!h) return null;
      const half = (d.size ?? 6) / 2;
      const c = d.center ?? h.at;
      // Within the drawn square patch (its half-size, along the plane, from its centre): a generous test.
      return length(sub(h.at, c)) <= half * Math.SQRT2 ? { id, tier: 2, distance: h.t, place: h.at } : null;
    }
    case 'sphere': {
      const h = placeOf(intersectRaySphere(ray, { center: d.center, radius: d.radius }));
      return h ? { id, tier: 2, distance: h.t, place: h.at } : null;
    }
    case 'polygon': {
      // The core finds the polygon's plane from all its vertices (not the first three, which may
      // be collinear) and tests the hit against its edges with the core's tolerance.
      if (d.vertices.length < 3) return null;
      const h = placeOf(intersectRayPolygon(ray, d.vertices.map(v3)));
      return h ? { id, tier: 2, distance: h.t, place: h.at } : null;
    }
    default: return null;
  }
}

/**
 * The construction's objects under the pointer at (x, y), best first: points before curves
 * before surfaces, each tier by closeness. Only the construction's drawables count (keys made by
 * drawableKey), not what companions add.
 */
export function objectsAt(drawables: readonly Drawable[], view: Projector, ray: PointerRay, x: number, y: number): PickHit[] {
  const hits: PickHit[] = [];
  for (const d of drawables) {
    const id = d.key === undefined ? null : objectIdOfKey(d.key);
    if (id === null) continue;
    const h = hitOf(d, id, view, ray, x, y);
    if (h) hits.push(h);
  }
  return hits.sort((a, b) => a.tier - b.tier || a.distance - b.distance);
}

/** The largest coordinate a place on the ground may have (a grazing ray would throw it far off). */
export const GROUND_LIMIT = 1000;

/**
 * Where the pointer's ray meets the ground: the plane of the two horizontal axes (math
 * coordinate `upAxis` = 0; z = 0 in 2D), or null when it runs along it, away from it, or too far.
 */
export function groundPlace(ray: PointerRay, upAxis: 0 | 1 | 2): Vec3 | null {
  const n: Vec3 = [upAxis === 0 ? 1 : 0, upAxis === 1 ? 1 : 0, upAxis === 2 ? 1 : 0];
  const h = placeOf(intersectRayPlane(ray, { normal: n, d: 0 }));
  if (!h || h.at.some((c) => Math.abs(c) > GROUND_LIMIT)) return null;
  const at = [...h.at] as [number, number, number];
  at[upAxis] = 0;
  return at;
}

/** A place rounded to multiples of `step` (the snap step, or a readable default), −0 as 0. */
export function roundPlace(p: Vec3, step: number): Vec3 {
  const r = (x: number) => {
    const v = Math.round(x / step) * step;
    const tidy = Math.round(v * 1e6) / 1e6;
    return tidy === 0 ? 0 : tidy;
  };
  return [r(p[0]), r(p[1]), r(p[2])];
}
