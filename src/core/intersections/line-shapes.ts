/**
 * Whole lines (every t, SPEC topic 9) against a plane, a sphere and a convex polygon: the ray
 * intersections of Part IV run forward from P0 and, where the answer lies behind P0, backward
 * along −v (t is then negated). The first point along the direction v is reported: the
 * smallest t, negative when it lies behind P0.
 */
import type { Line, Miss, Plane, Polygon, Sphere, Vec3 } from '../types';
import { intersectRayPlane } from './ray-plane';
import { intersectRaySphere, type RaySphereMiss } from './ray-sphere';
import { intersectRayPolygon } from './ray-polygon';
import { isFinitePoint, miss, POINT_OVERFLOW_MESSAGE, rayPoint, type Hit, type RayPoint } from './results';
import { assertLine } from '../validate';

/** Where a line meets a sphere: the smaller root t (any sign) and the larger one, `other`. */
export interface LineSphereHit extends Hit {
  readonly other: RayPoint;
}

function reversed(line: Line<Vec3>): Line<Vec3> {
  const v = line.direction;
  return { origin: line.origin, direction: [-v[0], -v[1], -v[2]] };
}

/**
 * The point where the line `P0 + t v` meets the plane, any t (SPEC topic 21 without `t ≥ 0`).
 * Misses: `'parallel'`, `'in-plane'` (the line lies in the plane), `'degenerate'` (zero normal
 * or direction, overflow).
 */
export function intersectLinePlane(line: Line<Vec3>, plane: Plane): Hit | Miss<'parallel' | 'in-plane' | 'degenerate'> {
  assertLine('intersectLinePlane', 'ray', line);
  const r = intersectRayPlane(line, plane);
  if (r.kind === 'hit' || r.reason !== 'behind-origin') return r;
  const point = rayPoint(line, r.t);
  return isFinitePoint(point) ? { kind: 'hit', t: r.t, point } : miss('degenerate', POINT_OVERFLOW_MESSAGE);
}

/**
 * The points where the line `P0 + t v` meets the sphere, any t (SPEC topic 18 without
 * `t ≥ 0`): `t` the smaller root, `other` the larger. Misses: `'no-real-roots'` (the line passes
 * outside), `'degenerate'` (v = 0, overflow).
 */
export function intersectLineSphere(line: Line<Vec3>, sphere: Sphere): LineSphereHit | Exclude<RaySphereMiss, Miss<'behind-origin'>> {
  assertLine('intersectLineSphere', 'ray', line);
  const r = intersectRaySphere(line, sphere);
  if (r.kind === 'hit') {
    // From inside, the ray's hit is the far root and `other` the negative one.
    return r.inside ? { kind: 'hit', t: r.other.t, point: r.other.point, other: { t: r.t, point: r.point } } : { kind: 'hit', t: r.t, point: r.point, other: r.other };
  }
  if (r.reason !== 'behind-origin') return r as Exclude<RaySphereMiss, Miss<'behind-origin'>>;
  // Both roots behind P0: backward, the far root is the smaller forward t.
  const back = intersectRaySphere(reversed(line), sphere);
  if (back.kind !== 'hit') return back.reason === 'behind-origin' ? miss('no-real-roots', "the line passes outside the sphere (negative discriminant)") : back;
  return { kind: 'hit', t: -back.other.t + 0, point: back.other.point, other: { t: -back.t + 0, point: back.point } };
}

/**
 * The point where the line `P0 + t v` crosses a convex polygon, any t (SPEC topic 22 without
 * `t ≥ 0`). A line in the polygon's plane meets it in a segment, not a point: `'in-plane'`.
 * Misses: `'outside'`, `'parallel'`, `'in-plane'`, `'degenerate'` (as intersectRayPolygon).
 */
export function intersectLinePolygon(line: Line<Vec3>, polygon: Polygon<Vec3>): Hit | Miss<'parallel' | 'in-plane' | 'outside' | 'degenerate'> {
  assertLine('intersectLinePolygon', 'ray', line);
  const r = intersectRayPolygon(line, polygon, { reportInPlane: true });
  if (r.kind === 'hit') return { kind: 'hit', t: r.t, point: r.point };
  if (r.reason !== 'behind-origin') return r as Miss<'parallel' | 'in-plane' | 'outside' | 'degenerate'>;
  const back = intersectRayPolygon(reversed(line), polygon, { reportInPlane: true });
  if (back.kind === 'hit') return { kind: 'hit', t: -back.t + 0, point: back.point };
  return back.reason === 'behind-origin' ? miss('outside', "the line meets the polygon's plane outside the polygon") : back as Miss<'parallel' | 'in-plane' | 'outside' | 'degenerate'>;
}
