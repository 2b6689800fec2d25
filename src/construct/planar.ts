/**
 * Whether points make a polygon (SPEC topics 11, 15): three or more vertices spanning an area,
 * all in one plane. Shared by the free polygon's check (parse) and the polygon op.
 */
import { isNegligible, length, planeFromPointNormal, polygonNormal, signedDistancePointPlane } from '../core';
import type { Built, Vec3 } from '../core';

/**
 * The points as a polygon, or why they are none: `collinear` / `too-few-vertices` (the core's
 * polygonNormal), `not-planar` when a vertex lies off the plane through the first vertex by
 * more than 1e-9 of the polygon's size (rounding in the vertices stays far below; a visible
 * bend far above).
 */
export function planarPolygon(points: readonly Vec3[]): Built<readonly Vec3[], 'collinear' | 'too-few-vertices' | 'not-planar' | 'zero-vector'> {
  const n = polygonNormal(points);
  if (n.kind !== 'ok') return n;
  const plane = planeFromPointNormal(points[0], n.value);
  if (plane.kind !== 'ok') return plane;
  let size = 0;
  for (const p of points) size = Math.max(size, length([p[0] - points[0][0], p[1] - points[0][1], p[2] - points[0][2]]));
  for (const p of points) {
    const s = signedDistancePointPlane(p, plane.value);
    if (s.kind === 'ok' && !isNegligible(s.value, size * 1e3)) return { kind: 'degenerate', reason: 'not-planar', message: 'the vertices do not lie in one plane' };
  }
  return { kind: 'ok', value: points };
}
