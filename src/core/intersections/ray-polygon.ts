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
import { isFiniteVec3 } from '../validate';
import { assertRay, miss, rayPoint, type Hit } from './results';
import { intersectRayPlane, planeOf, rayPlaneUnchecked } from './ray-plane';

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
  if (!isFinitePolygon3(polygon)) assertPolygon('intersectRayPolygon', 'polygon', polygon);
  else {
    const fast = fastPath(ray, polygon);
    if (fast !== undefined) return fast;
  }
  const pts = polygon.map(lift);
  const n = polygonNormal(pts);
  if (n.kind !== 'ok') return miss('degenerate', n.message);
  // Fix: the plane is built from the unit normal. N • p0 with the raw normal (up to ~1e280 long)
  // overflowed for far-out polygons, and intersectRayPlane then threw on plane.d = ±Infinity/NaN.
  const ln = lengthUnchecked(n.value);
  const unit: Vec3 = [n.value[0] / ln, n.value[1] / ln, n.value[2] / ln];
  const onPlane = intersectRayPlane(ray, planeOf(unit, pts[0]));
  if (onPlane.kind === 'hit') {
    const inside = pointInConvexPolygon(onPlane.point, pts);
    if (inside.kind === 'inside') return { kind: 'hit', t: onPlane.t, point: onPlane.point, inPlane: false };
    return miss('outside', "the ray meets the polygon's plane outside the polygon");
  }
  if (onPlane.reason !== 'in-plane') return onPlane.reason === 'behind-origin' ? miss('behind-origin', "the polygon's plane is behind the ray origin (t < 0)") : onPlane;
  if (options.reportInPlane) return onPlane;
  return intersectInPlane(ray, pts, n.value);
}

/** True when `polygon` is a non-empty array of finite 3-tuples (the fast validation). */
function isFinitePolygon3(polygon: unknown): polygon is readonly Vec3[] {
  if (!Array.isArray(polygon) || polygon.length === 0) return false;
  for (let i = 0; i < polygon.length; i++) if (!isFiniteVec3(polygon[i])) return false;
  return true;
}

/** Relative width of the band around an edge inside which the fast path defers to the containment test. */
const BAND = 1e-9;

/**
 * Performance: the common case without allocating — a 3D polygon of ordinary size that the ray
 * crosses (not in its plane). It computes what the general path does (the fan-sum normal, the
 * plane through p0 with the unit normal, the half-plane tests `n(i) • (P − p(i)) ≤ 0` with
 * `n(i) = e(i) × N`), and whenever a decision is close — the polygon nearly degenerate, the
 * point within 1e-9 (relative) of an edge's line, anything non-finite, or the ray in the plane —
 * it returns undefined and the general path (polygonNormal, pointInConvexPolygon) decides. Far
 * from those boundaries the two agree, since the general path's tolerance is 1e-12.
 */
function fastPath(ray: Ray, pts: readonly Vec3[]): RayPolygonResult | undefined {
  const n = pts.length;
  if (n < 3) return undefined;
  const p0 = pts[0];
  // Fan-sum normal Σ (pᵢ − p₀) × (pᵢ₊₁ − p₀) and its non-degenerate scale Σ |pᵢ − p₀| |pᵢ₊₁ − p₀|.
  let nx = 0, ny = 0, nz = 0, scale = 0;
  let ax = pts[1][0] - p0[0], ay = pts[1][1] - p0[1], az = pts[1][2] - p0[2];
  let la = Math.sqrt(ax * ax + ay * ay + az * az);
  for (let i = 2; i < n; i++) {
    const bx = pts[i][0] - p0[0], by = pts[i][1] - p0[1], bz = pts[i][2] - p0[2];
    nx += ay * bz - az * by;
    ny += az * bx - ax * bz;
    nz += ax * by - ay * bx;
    const lb = Math.sqrt(bx * bx + by * by + bz * bz);
    scale += la * lb;
    ax = bx; ay = by; az = bz; la = lb;
  }
  const ln = Math.sqrt(nx * nx + ny * ny + nz * nz);
  // Only ordinary sizes (no overflow or underflow anywhere below), clearly not degenerate.
  if (!(scale > 1e-100 && scale < 1e100 && ln > 1e-6 * scale)) return undefined;
  const unit: Vec3 = [nx / ln, ny / ln, nz / ln];
  const onPlane = rayPlaneUnchecked(ray, unit, unit[0] * p0[0] + unit[1] * p0[1] + unit[2] * p0[2]);
  if (onPlane.kind !== 'hit') {
    if (onPlane.reason === 'behind-origin') return miss('behind-origin', "the polygon's plane is behind the ray origin (t < 0)");
    if (onPlane.reason === 'parallel') return onPlane;
    return undefined; // in the plane (or degenerate): the general path handles it
  }
  const q = onPlane.point;
  let certain = true;
  for (let i = 0; i < n; i++) {
    const a = pts[i];
    const b = pts[i + 1 === n ? 0 : i + 1];
    const ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
    // n(i) = e(i) × N̂ (the unit normal: same direction as e(i) × N).
    const mx = ey * unit[2] - ez * unit[1], my = ez * unit[0] - ex * unit[2], mz = ex * unit[1] - ey * unit[0];
    const lm = Math.sqrt(mx * mx + my * my + mz * mz);
    const side = (mx * (q[0] - a[0]) + my * (q[1] - a[1]) + mz * (q[2] - a[2])) / lm;
    const band = BAND * (Math.abs(q[0]) + Math.abs(q[1]) + Math.abs(q[2]) + Math.abs(a[0]) + Math.abs(a[1]) + Math.abs(a[2]));
    if (side > band) return miss('outside', "the ray meets the polygon's plane outside the polygon");
    if (!(side < -band)) certain = false; // within the band, or NaN: let the general path decide
  }
  if (!certain) return undefined;
  return { kind: 'hit', t: onPlane.t, point: q, inPlane: false };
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
