/**
 * Ray–convex polyhedron intersection (SPEC topic 24). The notes intersect the ray with every
 * face plane and keep the points inside the polyhedron (topic 16). This does the same in one
 * pass, as a clip of the ray's parameter interval against each face's half-space (Haines,
 * "Fast Ray–Convex Polyhedron Intersection", Graphics Gems II): a front face (`N • v < 0`, N
 * outward) can only raise the entry t, a back face only lower the exit t. The interval that
 * survives is exactly the set of points inside; the tests compare it with the notes' brute force.
 */
import type { Miss, Polyhedron, Ray } from '../types';
import { assertPolyhedron } from '../polyhedra';
import { HIT, MISS_BEHIND, MISS_OUTSIDE, MISS_ZERO_DIRECTION, RAY_DIRECTION, RAY_ORIGIN, stageRay } from '../kernels/scalar';
import { POLYHEDRON_OUT_LENGTH, preparePolyhedron, preparedPolyhedronLength, rayPolyhedron } from '../kernels/polyhedron';
import { miss, rayPoint, OVERFLOW_MESSAGE, type Hit } from './results';
import { assertLine } from '../validate';

/** What one face contributes: where the ray crosses its plane and whether it faces the ray. */
export interface FaceCrossing {
  readonly face: number;
  /** `N • v < 0`: the face looks toward the ray (only these can be hit first from outside). */
  readonly front: boolean;
  /** Where the ray's line crosses the face's plane; absent when parallel to it. */
  readonly t?: number;
}

/** A ray–polyhedron hit: the face hit and whether the ray started inside (then it is the exit). */
export interface RayPolyhedronHit extends Hit {
  readonly face: number;
  readonly inside: boolean;
  /** The interval of t inside the polyhedron: [entry, exit]. */
  readonly interval: readonly [number, number];
  readonly faces: readonly FaceCrossing[];
}

export type RayPolyhedronResult =
  | RayPolyhedronHit
  | (Miss<'outside' | 'behind-origin'> & { readonly faces: readonly FaceCrossing[] })
  | Miss<'degenerate'>;

/**
 * Ray–convex polyhedron intersection (SPEC topic 24): the smallest `t ≥ 0` at which the ray is
 * on the polyhedron (the entry point, or the exit point when P0 is inside; t = 0 when P0 is on
 * the boundary going in). Faces counter-clockwise seen from outside. Misses: `'outside'` (the
 * ray passes the polyhedron by), `'behind-origin'` (the polyhedron is behind P0), `'degenerate'`
 * (v = 0, fewer than 4 faces, or a face with no area).
 */
export function intersectRayPolyhedron(ray: Ray, polyhedron: Polyhedron): RayPolyhedronResult {
  assertLine('intersectRayPolyhedron', 'ray', ray);
  assertPolyhedron('intersectRayPolyhedron', 'polyhedron', polyhedron);
  const v = ray.direction;
  const o = ray.origin;
  if (v[0] === 0 && v[1] === 0 && v[2] === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  const n = polyhedron.faces.length;
  const prep = new Float64Array(preparedPolyhedronLength(n));
  const bad = preparePolyhedron(polyhedron, prep);
  if (bad) return miss('degenerate', bad.message);
  const out = new Float64Array(POLYHEDRON_OUT_LENGTH);
  const crossings = new Float64Array(2 * n);
  stageRay(o, v);
  const code = rayPolyhedron(prep, RAY_ORIGIN, RAY_DIRECTION, 0, out, crossings);
  if (code === MISS_ZERO_DIRECTION) return miss('degenerate', 'the ray direction v is the zero vector');
  const faces: FaceCrossing[] = [];
  for (let face = 0; face < n; face++) {
    const ft = crossings[2 * face];
    faces.push(Number.isNaN(ft) ? { face, front: false } : { face, front: crossings[2 * face + 1] === 1, t: ft });
  }
  // (Object literals, not `{ ...miss(…), faces }`: V8 builds such a spread ~100× slower.)
  if (code === MISS_OUTSIDE) return { kind: 'miss', reason: 'outside', message: 'the ray passes the polyhedron by: no face point is inside it', faces };
  if (code === MISS_BEHIND) return { kind: 'miss', reason: 'behind-origin', message: 'the polyhedron is behind the ray origin (t < 0)', faces };
  if (code !== HIT) return miss('degenerate', OVERFLOW_MESSAGE);
  return {
    kind: 'hit',
    t: out[0],
    point: rayPoint(ray, out[0]),
    face: out[3],
    inside: out[4] === 1,
    interval: [out[1], out[2]],
    faces,
  };
}
