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
import { HIT } from '../kernels/scalar';
import { CHECK_ROOTS, QUADRIC_OUT_LENGTH, checkRoots, quadricRoots, rayEllipsoid } from '../kernels/sphere';
import { MISS_ZERO_DIRECTION } from '../kernels/scalar';
import { rayPlane } from '../kernels/plane';
import { POLYGON_OK, POLYGON_OUT_LENGTH, preparePolygon, preparedPolygonLength, rayPolygon } from '../kernels/polygon';
import { POLYHEDRON_OUT_LENGTH, preparePolyhedron, preparedPolyhedronLength, rayPolyhedron } from '../kernels/polyhedron';
import { assertBatch, type RayBatch } from './rays';

/** Ray–sphere for every ray (SPEC topic 18, the stable form of intersectRaySphere). */
export function intersectRaysSphere(rays: RayBatch, sphere: Sphere, tOut: Float64Array): number {
  assertBatch('intersectRaysSphere', rays, tOut);
  assertSphere('intersectRaysSphere', sphere);
  const { count, origins: o, directions: d } = rays;
  const cx = sphere.center[0], cy = sphere.center[1], cz = sphere.center[2], r = sphere.radius;
  const out = new Float64Array(QUADRIC_OUT_LENGTH);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
    let code = vx === 0 && vy === 0 && vz === 0 ? MISS_ZERO_DIRECTION : quadricRoots(cx - ox, cy - oy, cz - oz, vx, vy, vz, r, Math.abs(ox) + Math.abs(oy) + Math.abs(oz), out);
    if (code === CHECK_ROOTS) code = checkRoots(ox, oy, oz, vx, vy, vz, out);
    hits += store(tOut, i, code, out);
  }
  return hits;
}

/** Ray–ellipsoid for every ray (SPEC topic 20, as intersectRayEllipsoid); a flat one is missed by all. */
export function intersectRaysEllipsoid(rays: RayBatch, ellipsoid: Ellipsoid, tOut: Float64Array): number {
  assertBatch('intersectRaysEllipsoid', rays, tOut);
  assertEllipsoid('intersectRaysEllipsoid', ellipsoid);
  const r = ellipsoid.radii;
  if (r[0] === 0 || r[1] === 0 || r[2] === 0) return missAll(tOut, rays.count);
  const { count, origins: o, directions: d } = rays;
  const [cx, cy, cz] = ellipsoid.center;
  const out = new Float64Array(QUADRIC_OUT_LENGTH);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) hits += store(tOut, i, rayEllipsoid(o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], cx, cy, cz, r[0], r[1], r[2], out), out);
  return hits;
}

/** Ray–plane for every ray (SPEC topic 21, as intersectRayPlane): parallel and in-plane rays miss. */
export function intersectRaysPlane(rays: RayBatch, plane: Plane, tOut: Float64Array): number {
  assertBatch('intersectRaysPlane', rays, tOut);
  assertPlane('intersectRaysPlane', plane);
  const { count, origins: o, directions: d } = rays;
  const nx = plane.normal[0], ny = plane.normal[1], nz = plane.normal[2], pd = plane.d;
  const out = new Float64Array(1);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) hits += store(tOut, i, rayPlane(nx, ny, nz, pd, o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], out), out);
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
  const out = new Float64Array(POLYGON_OUT_LENGTH);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) hits += store(tOut, i, rayPolygon(prep, o[j], o[j + 1], o[j + 2], d[j], d[j + 1], d[j + 2], true, out), out);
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
  const out = new Float64Array(POLYHEDRON_OUT_LENGTH);
  let hits = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const hit = store(tOut, i, rayPolyhedron(prep, o, d, j, out, null), out);
    hits += hit;
    if (faceOut) faceOut[i] = hit === 1 ? out[3] : -1;
  }
  return hits;
}

/** Writes a kernel's answer as tOut[i]: its t (out[0]) on a hit, else Infinity; 1 for a hit. */
function store(tOut: Float64Array, i: number, code: number, out: Float64Array): number {
  if (code === HIT) {
    tOut[i] = out[0];
    return 1;
  }
  tOut[i] = Infinity;
  return 0;
}

function missAll(tOut: Float64Array, count: number): number {
  tOut.fill(Infinity, 0, count);
  return 0;
}
