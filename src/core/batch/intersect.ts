/**
 * Batch ray intersections (SPEC topics 18, 20, 21, 22, 24): every ray of a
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
import { polygonPoints } from '../intersections/ray-polygon';
import { HIT } from '../kernels/scalar';
import { QUADRIC_LENGTH, QUADRIC_RAYS_OUT_LENGTH, prepareEllipsoid, prepareSphere } from '../kernels/sphere';
import { quadricRays } from '../kernels/quadric-rays';
import { PLANE_LENGTH, PLANE_OUT_LENGTH, planeRays, preparePlane } from '../kernels/plane';
import { POLYGON_OK, POLYGON_OUT_LENGTH, polygonRays, preparePolygon, preparedPolygonLength } from '../kernels/polygon';
import { POLYHEDRON_OUT_LENGTH, preparePolyhedron, preparedPolyhedronLength, rayPolyhedron } from '../kernels/polyhedron';
import { assertBatch, type RayBatch } from './rays';
import { assertPlane } from '../validate';

/** Ray–sphere for every ray (SPEC topic 18, the stable form of intersectRaySphere). */
export function intersectRaysSphere(rays: RayBatch, sphere: Sphere, tOut: Float64Array): number {
  assertBatch('intersectRaysSphere', rays, tOut);
  assertSphere('intersectRaysSphere', sphere);
  return quadricLoop(rays, prepareSphere(sphere, QUADRIC), tOut);
}

/** Ray–ellipsoid for every ray (SPEC topic 20, as intersectRayEllipsoid); a flat one is missed by all. */
export function intersectRaysEllipsoid(rays: RayBatch, ellipsoid: Ellipsoid, tOut: Float64Array): number {
  assertBatch('intersectRaysEllipsoid', rays, tOut);
  assertEllipsoid('intersectRaysEllipsoid', ellipsoid);
  const r = ellipsoid.radii;
  if (r[0] === 0 || r[1] === 0 || r[2] === 0) return missAll(tOut, rays.count);
  return quadricLoop(rays, prepareEllipsoid(ellipsoid, QUADRIC), tOut);
}

// The prepared shape and the kernel's out of the quadric calls: reused (no call is re-entered;
// two typed arrays a call were some 100 ns, 1 % of a batch of 4096 rays).
const QUADRIC = new Float64Array(QUADRIC_LENGTH);
const QUADRIC_OUT = new Float64Array(QUADRIC_RAYS_OUT_LENGTH);

function quadricLoop(rays: RayBatch, q: Float64Array, tOut: Float64Array): number {
  return quadricRays(q, rays.origins, rays.directions, 0, rays.count, tOut, QUADRIC_OUT);
}

/** Ray–plane for every ray (SPEC topic 21, as intersectRayPlane): parallel and in-plane rays miss. */
export function intersectRaysPlane(rays: RayBatch, plane: Plane, tOut: Float64Array): number {
  assertBatch('intersectRaysPlane', rays, tOut);
  assertPlane('intersectRaysPlane', 'plane', plane);
  const p = preparePlane(plane, new Float64Array(PLANE_LENGTH));
  return planeRays(p, rays.origins, rays.directions, 0, rays.count, tOut, new Float64Array(PLANE_OUT_LENGTH));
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
  return polygonRays(prep, o, d, 0, count, true, tOut, new Float64Array(POLYGON_OUT_LENGTH));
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
