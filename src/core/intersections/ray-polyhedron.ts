/**
 * Ray–convex polyhedron intersection (SPEC topic 24). The notes intersect the ray with every
 * face plane and keep the points inside the polyhedron (topic 16). This does the same in one
 * pass, as a clip of the ray's parameter interval against each face's half-space (Haines,
 * "Fast Ray–Convex Polyhedron Intersection", Graphics Gems II): a front face (`N • v < 0`, N
 * outward) can only raise the entry t, a back face only lower the exit t. The interval that
 * survives is exactly the set of points inside; the tests compare it with the notes' brute force.
 */
import type { Miss, Polyhedron, Ray, Vec3 } from '../types';
import { isNegligible } from '../tolerance';
import { dotUnchecked, lengthUnchecked } from '../vectors';
import { assertPolyhedron, facePlanes } from '../polyhedra';
import { assertRay, miss, rayPoint, OVERFLOW_MESSAGE, type Hit } from './results';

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
  assertRay('intersectRayPolyhedron', ray);
  assertPolyhedron('intersectRayPolyhedron', 'polyhedron', polyhedron);
  const v = ray.direction;
  const p0 = ray.origin;
  const lv = lengthUnchecked(v);
  if (lv === 0) return miss('degenerate', 'the ray direction v is the zero vector');
  if (polyhedron.faces.length < 4) return miss('degenerate', 'a closed polyhedron needs at least 4 faces');
  const planes = facePlanes(polyhedron);
  if (planes.kind !== 'ok') return miss('degenerate', planes.message);
  const u: Vec3 = [v[0] / lv, v[1] / lv, v[2] / lv];
  let enter = -Infinity, exit = Infinity, enterFace = -1, exitFace = -1;
  let outsideParallel = false;
  const faces: FaceCrossing[] = [];
  planes.value.forEach(({ normal, vertex }, face) => {
    const ln = lengthUnchecked(normal);
    const nx = normal[0] / ln, ny = normal[1] / ln, nz = normal[2] / ln;
    const denom = nx * u[0] + ny * u[1] + nz * u[2];
    // Signed distance of P0 from the face's plane, positive outside.
    const dist = nx * (p0[0] - vertex[0]) + ny * (p0[1] - vertex[1]) + nz * (p0[2] - vertex[2]);
    if (isNegligible(denom, 1)) {
      faces.push({ face, front: false });
      const scale = lengthUnchecked(p0) + lengthUnchecked(vertex);
      if (dist > 0 && !isNegligible(dist, scale)) outsideParallel = true;
      return;
    }
    const t = -dist / denom / lv;
    faces.push({ face, front: denom < 0, t });
    if (denom < 0) {
      if (t > enter) { enter = t; enterFace = face; }
    } else if (t < exit) { exit = t; exitFace = face; }
  });
  if (outsideParallel || enter > exit || enterFace === -1 || exitFace === -1) {
    // (Object literals, not `{ ...miss(…), faces }`: V8 builds such a spread ~100× slower.)
    return { kind: 'miss', reason: 'outside', message: 'the ray passes the polyhedron by: no face point is inside it', faces };
  }
  if (exit < 0) return { kind: 'miss', reason: 'behind-origin', message: 'the polyhedron is behind the ray origin (t < 0)', faces };
  if (!Number.isFinite(enter) || !Number.isFinite(exit)) return miss('degenerate', OVERFLOW_MESSAGE);
  const inside = enter < 0;
  // `+ 0`: P0 on a face gives a crossing at t = −0 (−0 / denom); a hit reports t = 0.
  const t = (inside ? exit : enter) + 0;
  return {
    kind: 'hit',
    t,
    point: rayPoint(ray, t),
    face: inside ? exitFace : enterFace,
    inside,
    interval: [enter, exit],
    faces,
  };
}
