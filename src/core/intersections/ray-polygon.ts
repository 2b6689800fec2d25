/**
 * Ray–convex polygon intersection (SPEC topic 22): intersect the polygon's plane (topic 21),
 * then test the point with the half-plane test of topic 15. When the ray lies in the polygon's
 * plane, intersect it with each edge (topic 23): the smallest `t ≥ 0` whose point is on the
 * polygon wins (t = 0 when P0 is already inside).
 */
import type { Miss, Polygon, Ray, Vec3 } from '../types';
import { isAtMost } from '../tolerance';
import { crossUnchecked, dotUnchecked, lengthUnchecked } from '../vectors';
import { assertPolygon, lift, pointInConvexPolygon, polygonNormal } from '../polygons';
import { assertRay, miss, rayPoint, type Hit } from './results';
import { intersectRayPlane, planeOf } from './ray-plane';

/** A ray–polygon hit; `inPlane` when the ray runs in the polygon's plane. */
export interface RayPolygonHit extends Hit {
  readonly inPlane: boolean;
}

export type RayPolygonResult =
  | RayPolygonHit
  | Miss<'parallel' | 'in-plane' | 'behind-origin' | 'outside' | 'degenerate'>;

/** Options of {@link intersectRayPolygon}. */
export interface RayPolygonOptions {
  /** Report a ray lying in the polygon's plane as `'in-plane'` instead of intersecting it with the edges. */
  readonly reportInPlane?: boolean;
}

/**
 * Ray–convex polygon intersection (SPEC topic 22). Vertices counter-clockwise (either side may
 * face the ray). Misses: `'parallel'` (ray parallel to the plane, off it), `'behind-origin'`
 * (the plane is behind P0), `'outside'` (the plane's point, or every in-plane crossing, is off
 * the polygon), `'in-plane'` (only with `reportInPlane`), `'degenerate'` (fewer than 3 vertices,
 * no area, or v = 0).
 */
export function intersectRayPolygon(ray: Ray, polygon: Polygon<Vec3>, options: RayPolygonOptions = {}): RayPolygonResult {
  assertRay('intersectRayPolygon', ray);
  assertPolygon('intersectRayPolygon', 'polygon', polygon);
  const pts = polygon.map(lift);
  const n = polygonNormal(pts);
  if (n.kind !== 'ok') return miss('degenerate', n.message);
  const onPlane = intersectRayPlane(ray, planeOf(n.value, pts[0]));
  if (onPlane.kind === 'hit') {
    const inside = pointInConvexPolygon(onPlane.point, pts);
    if (inside.kind === 'inside') return { ...onPlane, inPlane: false };
    return miss('outside', "the ray meets the polygon's plane outside the polygon");
  }
  if (onPlane.reason !== 'in-plane') return onPlane.reason === 'behind-origin' ? miss('behind-origin', "the polygon's plane is behind the ray origin (t < 0)") : onPlane;
  if (options.reportInPlane) return onPlane;
  return intersectInPlane(ray, pts, n.value);
}

/** The first point of the polygon along a ray lying in its plane. */
function intersectInPlane(ray: Ray, pts: readonly Vec3[], normal: Vec3): RayPolygonResult {
  if (pointInConvexPolygon(ray.origin, pts).kind === 'inside') {
    return { kind: 'hit', t: 0, point: ray.origin, inPlane: true };
  }
  const v = ray.direction;
  const p0 = ray.origin;
  let best = Infinity;
  for (let i = 0; i < pts.length; i++) {
    const a = pts[i];
    const b = pts[(i + 1) % pts.length];
    const e: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    // Topic 23 in the polygon's plane: n_e ⟂ e and n_v ⟂ v, both in the plane.
    const ne = crossUnchecked(e, normal);
    const nv = crossUnchecked(v, normal);
    const denT = dotUnchecked(ne, v);
    const denU = dotUnchecked(nv, e);
    if (denT === 0 || denU === 0) continue; // parallel to this edge: its end points are met via the neighbours
    const w: Vec3 = [a[0] - p0[0], a[1] - p0[1], a[2] - p0[2]];
    const t = dotUnchecked(ne, w) / denT;
    const u = -dotUnchecked(nv, w) / denU;
    const scale = 1 + lengthUnchecked(w) / (lengthUnchecked(e) || 1);
    if (t >= 0 && isAtMost(-u, 0, scale) && isAtMost(u, 1, scale) && t < best) best = t;
  }
  if (best === Infinity) return miss('outside', "the ray runs in the polygon's plane but never crosses the polygon");
  return { kind: 'hit', t: best, point: rayPoint(ray, best), inPlane: true };
}
