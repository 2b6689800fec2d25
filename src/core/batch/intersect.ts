/**
 * Batch ray intersections (issue 8; SPEC topics 18, 20, 21, 22, 24): every ray of a
 * {@link RayBatch} against one shape, each ray's hit t written into `tOut[i]` — `Infinity` for a
 * miss, whatever the reason. The shape and the batch's shapes are validated once per call (with
 * the per-call functions' argument-naming errors), the shape is prepared once (a polygon's plane
 * and edges, a polyhedron's face planes), and the loop allocates nothing.
 *
 * Each function runs the same scalar kernel as its per-call function (src/core/kernels), so
 * `tOut[i]` is exactly (the same double) the t that `intersectRay…(ray i, shape)` reports, and a
 * miss exactly where it reports one. Returns how many rays hit.
 */
import type { Ellipsoid, Plane, Polygon, Polyhedron, Sphere, Vec3 } from '../types';
import { assertPolyhedron } from '../polyhedra';
import { assertSphere } from '../intersections/ray-sphere';
import { assertEllipsoid } from '../intersections/ray-ellipsoid';
import { assertPlane } from '../intersections/ray-plane';
import { polygonPoints } from '../intersections/ray-polygon';
import { rayEllipsoidKernel, raySphereKernel } from '../kernels/sphere';
import { rayPlaneKernel } from '../kernels/plane';
import { POLYGON_OK, preparePolygon, preparedPolygonLength, rayPolygonKernel } from '../kernels/polygon';
import { polyhedronKernelOut, preparePolyhedron, preparedPolyhedronLength, rayPolyhedronKernel } from '../kernels/polyhedron';
import { assertBatch, type RayBatch } from './rays';

/** Ray–sphere for every ray (SPEC topic 18, the stable form of intersectRaySphere). */
export function intersectRaysSphere(rays: RayBatch, sphere: Sphere, tOut: Float64Array): number {
  assertBatch('intersectRaysSphere', rays, tOut);
  assertSphere('intersectRaysSphere', sphere);
  const { count, origins: o, directions: d } = rays;
  const cx = sphere.center[0], cy = sphere.center[1], cz = sphere.center[2], r = sphere.radius;
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const t = raySphereKernel(o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], cx, cy, cz, r);
    if (t >= 0) { tOut[i] = t; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/** Ray–ellipsoid for every ray (SPEC topic 20, as intersectRayEllipsoid); a flat one is missed by all. */
export function intersectRaysEllipsoid(rays: RayBatch, ellipsoid: Ellipsoid, tOut: Float64Array): number {
  assertBatch('intersectRaysEllipsoid', rays, tOut);
  assertEllipsoid('intersectRaysEllipsoid', ellipsoid);
  const { count, origins: o, directions: d } = rays;
  const [cx, cy, cz] = ellipsoid.center;
  const [a, b, c] = ellipsoid.radii;
  if (a === 0 || b === 0 || c === 0) return missAll(tOut, count);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const t = rayEllipsoidKernel(o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], cx, cy, cz, a, b, c);
    if (t >= 0) { tOut[i] = t; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/** Ray–plane for every ray (SPEC topic 21, as intersectRayPlane): parallel and in-plane rays miss. */
export function intersectRaysPlane(rays: RayBatch, plane: Plane, tOut: Float64Array): number {
  assertBatch('intersectRaysPlane', rays, tOut);
  assertPlane('intersectRaysPlane', plane);
  const { count, origins: o, directions: d } = rays;
  const nx = plane.normal[0], ny = plane.normal[1], nz = plane.normal[2], pd = plane.d;
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const t = rayPlaneKernel(nx, ny, nz, pd, o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2]);
    if (t >= 0) { tOut[i] = t; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/**
 * Ray–convex polygon for every ray (SPEC topic 22, as intersectRayPolygon with its default
 * options: a ray lying in the plane is intersected with the edges). A degenerate polygon is
 * missed by all.
 */
export function intersectRaysPolygon(rays: RayBatch, polygon: Polygon<Vec3>, tOut: Float64Array): number {
  assertBatch('intersectRaysPolygon', rays, tOut);
  const pts = polygonPoints('intersectRaysPolygon', polygon);
  const prep = new Float64Array(preparedPolygonLength(pts.length));
  const { count, origins: o, directions: d } = rays;
  if (preparePolygon(pts, prep) !== POLYGON_OK) return missAll(tOut, count);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const t = rayPolygonKernel(prep, o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], true);
    if (t >= 0) { tOut[i] = t; hits++; } else tOut[i] = Infinity;
  }
  return hits;
}

/**
 * Ray–convex polyhedron for every ray (SPEC topic 24, as intersectRayPolyhedron). `faceOut`
 * (optional, an Int32Array of at least `count`) receives the face each ray hits, −1 on a miss.
 * A degenerate polyhedron is missed by all.
 */
export function intersectRaysPolyhedron(rays: RayBatch, polyhedron: Polyhedron, tOut: Float64Array, faceOut?: Int32Array): number {
  const fn = 'intersectRaysPolyhedron';
  assertBatch(fn, rays, tOut);
  assertPolyhedron(fn, 'polyhedron', polyhedron);
  const { count, origins: o, directions: d } = rays;
  if (faceOut !== undefined && !(faceOut instanceof Int32Array && faceOut.length >= count)) {
    throw new TypeError(`${fn}: faceOut must be an Int32Array of at least count = ${count} numbers`);
  }
  const prep = new Float64Array(preparedPolyhedronLength(polyhedron.faces.length));
  if (preparePolyhedron(polyhedron, prep) !== null) {
    faceOut?.fill(-1, 0, count);
    return missAll(tOut, count);
  }
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const t = rayPolyhedronKernel(prep, o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], null);
    if (t >= 0) {
      tOut[i] = t;
      hits++;
      if (faceOut) faceOut[i] = polyhedronKernelOut[2];
    } else {
      tOut[i] = Infinity;
      if (faceOut) faceOut[i] = -1;
    }
  }
  return hits;
}

function missAll(tOut: Float64Array, count: number): number {
  tOut.fill(Infinity, 0, count);
  return 0;
}
