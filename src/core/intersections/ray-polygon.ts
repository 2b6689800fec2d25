/**
 * Ray–convex polygon intersection (SPEC topic 22): intersect the polygon's plane (topic 21),
 * then test the point with the half-plane test of topic 15. When the ray lies in the polygon's
 * plane, intersect it with each edge (topic 23): the smallest `t ≥ 0` whose point is on the
 * polygon wins (t = 0 when P0 is already inside). The arithmetic is the kernel's
 * (kernels/polygon.ts, shared with intersectRaysPolygon): relative to the polygon's first vertex,
 * with tolerances relative to the polygon's own size.
 */
import type { Miss, Polygon, Ray, Vec3 } from '../types';
import { assertPolygon, lift } from '../polygons';
import { assertLine, isFiniteRay, isFiniteVec3 } from '../validate';
import {
  POLYGON_COLD, POLYGON_OUT_LENGTH, POLYGON_TOO_FEW, POLYGON_OK, polygonRay, polygonRayCold, preparePolygon, preparedPolygonLength,
} from '../kernels/polygon';
import {
  HIT, MISS_BEHIND, MISS_IN_PLANE, MISS_IN_PLANE_OUTSIDE, MISS_OUTSIDE, MISS_PARALLEL, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION,
} from '../kernels/scalar';
import { miss, OVERFLOW_MESSAGE, POINT_OVERFLOW_MESSAGE, type Hit } from './results';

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
 * no area, or v = 0). Decisions are translation-invariant: a point counts as on an edge within
 * `RELATIVE_TOLERANCE` times the polygon's extent, wherever the polygon sits.
 */
export function intersectRayPolygon(ray: Ray, polygon: Polygon<Vec3>, options?: RayPolygonOptions): RayPolygonResult {
  if (!isFiniteRay(ray)) assertLine('intersectRayPolygon', 'ray', ray);
  const pts = polygonPoints('intersectRayPolygon', polygon);
  const prep = scratchFor(pts.length);
  const status = preparePolygon(pts, prep);
  if (status !== POLYGON_OK) return status === POLYGON_TOO_FEW ? MISSES.tooFew : MISSES.collinear;
  const o = ray.origin, v = ray.direction;
  const ox = o[0], oy = o[1], oz = o[2], vx = v[0], vy = v[1], vz = v[2];
  let code = polygonRay(prep, ox, oy, oz, vx, vy, vz, OUT);
  if (code === POLYGON_COLD) code = polygonRayCold(prep, ox, oy, oz, vx, vy, vz, options?.reportInPlane !== true, OUT);
  if (code !== HIT) return polygonMiss(code);
  const t = OUT[0];
  return { kind: 'hit', t, point: [o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]], inPlane: OUT[1] === 1 };
}

/** The per-call function's miss for a kernel's miss code. */
function polygonMiss(code: number): Exclude<RayPolygonResult, RayPolygonHit> {
  switch (code) {
    case MISS_OUTSIDE: return MISSES.outside;
    case MISS_IN_PLANE_OUTSIDE: return MISSES.inPlaneOutside;
    case MISS_BEHIND: return MISSES.behind;
    case MISS_PARALLEL: return MISSES.parallel;
    case MISS_IN_PLANE: return MISSES.inPlane;
    case MISS_ZERO_DIRECTION: return MISSES.zeroDirection;
    case MISS_T_OVERFLOW: return MISSES.tOverflow;
    default: return MISSES.pointOverflow;
  }
}

// The misses carry no numbers: built once (frozen).
const MISSES = {
  outside: Object.freeze(miss('outside', "the ray meets the polygon's plane outside the polygon")),
  inPlaneOutside: Object.freeze(miss('outside', "the ray runs in the polygon's plane but never crosses the polygon")),
  behind: Object.freeze(miss('behind-origin', "the polygon's plane is behind the ray origin (t < 0)")),
  parallel: Object.freeze(miss('parallel', 'the ray is parallel to the plane: N • v = 0, and P0 is not on it')),
  inPlane: Object.freeze(miss('in-plane', 'the ray lies in the plane: N • v = 0 and N • P0 = D')),
  zeroDirection: Object.freeze(miss('degenerate', 'the ray direction v is the zero vector')),
  tOverflow: Object.freeze(miss('degenerate', OVERFLOW_MESSAGE)),
  pointOverflow: Object.freeze(miss('degenerate', POINT_OVERFLOW_MESSAGE)),
  tooFew: Object.freeze(miss('degenerate', 'a polygon needs at least 3 vertices')),
  collinear: Object.freeze(miss('degenerate', 'the polygon has no area: its vertices lie on one line (or its parts cancel out)')),
};

const OUT = new Float64Array(POLYGON_OUT_LENGTH);

/** One prepared-polygon buffer for every call (grown for polygons with more vertices). */
let scratch = new Float64Array(preparedPolygonLength(8));
function scratchFor(n: number): Float64Array {
  if (scratch.length < preparedPolygonLength(n)) scratch = new Float64Array(preparedPolygonLength(n));
  return scratch;
}

/**
 * @internal The vertices of a validated polygon as 3D points: `polygon` itself when it is an
 * array of finite 3-tuples (the fast check), a 2D polygon lifted to z = 0; misuse throws,
 * naming `fn` and the vertex.
 */
export function polygonPoints(fn: string, polygon: Polygon<Vec3>): readonly Vec3[] {
  if (isFinitePolygon3(polygon)) return polygon;
  assertPolygon(fn, 'polygon', polygon);
  return (polygon as readonly Vec3[]).map(lift);
}

/** True when `polygon` is a non-empty array of finite 3-tuples (the fast validation). */
function isFinitePolygon3(polygon: unknown): polygon is readonly Vec3[] {
  if (!Array.isArray(polygon) || polygon.length === 0) return false;
  for (let i = 0; i < polygon.length; i++) if (!isFiniteVec3(polygon[i])) return false;
  return true;
}
