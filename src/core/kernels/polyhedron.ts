/**
 * The ray–convex polyhedron kernel (SPEC topic 24), shared by intersectRayPolyhedron and
 * intersectRaysPolyhedron: a clip of the ray's parameter interval against each face's
 * half-space (Haines, "Fast Ray–Convex Polyhedron Intersection", Graphics Gems II). A front face
 * (`N • v < 0`, N outward) can only raise the entry t, a back face only lower the exit t.
 *
 * Layout of a prepared polyhedron (a Float64Array of {@link preparedPolyhedronLength}(faces)):
 * `[faces, then per face: N̂x, N̂y, N̂z, px, py, pz, |p|]` — the unit outward normal, one
 * vertex p of the face and its length (for the parallel-face tolerance).
 * @internal
 */
import type { Degenerate, Polyhedron } from '../types';
import { RELATIVE_TOLERANCE } from '../tolerance';
import { degenerate, lengthUnchecked } from '../vectors';
import { facePlanes } from '../polyhedra';
import { HIT, MISS_BEHIND, MISS_OUTSIDE, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, norm3 } from './scalar';

const FACE = 7;

/** The length of the Float64Array that {@link preparePolyhedron} fills for a polyhedron of `faces` faces. */
export function preparedPolyhedronLength(faces: number): number {
  return 1 + FACE * faces;
}

/**
 * Prepares a validated polyhedron into `out`: null, or why it is degenerate (fewer than 4
 * faces, or a face with no area). Allocates (the face normals); done once per batch.
 */
export function preparePolyhedron(poly: Polyhedron, out: Float64Array): Degenerate<'too-few-vertices' | 'collinear'> | null {
  if (poly.faces.length < 4) return degenerate('too-few-vertices', 'a closed polyhedron needs at least 4 faces');
  const planes = facePlanes(poly);
  if (planes.kind !== 'ok') return planes;
  out[0] = planes.value.length;
  planes.value.forEach(({ normal, vertex }, face) => {
    const k = 1 + FACE * face;
    const ln = lengthUnchecked(normal);
    out[k] = normal[0] / ln; out[k + 1] = normal[1] / ln; out[k + 2] = normal[2] / ln;
    out[k + 3] = vertex[0]; out[k + 4] = vertex[1]; out[k + 5] = vertex[2];
    out[k + 6] = lengthUnchecked(vertex);
  });
  return null;
}

/** The length of the polyhedron kernel's `out`: `[t, entry t, exit t, face hit, 1 when P0 is inside else 0]`. */
export const POLYHEDRON_OUT_LENGTH = 5;

/**
 * Where each face's plane is crossed, for the per-call result's `faces`: `t[face]` (NaN when the
 * ray is parallel to it) and `front[face]` (1 when `N • v < 0`). With it the kernel visits every
 * face; without it (the batch) it stops as soon as the interval is empty.
 */
export interface FaceCrossings {
  t: Float64Array;
  front: Uint8Array;
}

/** The ray `P0 + t v` against a prepared polyhedron: HIT (out as above) or a miss code (scalar.ts). */
export function rayPolyhedron(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, crossings: FaceCrossings | null, out: Float64Array,
): number {
  const vv = vx * vx + vy * vy + vz * vz;
  const lv = vv > 1e-290 && vv < 1e290 ? Math.sqrt(vv) : norm3(vx, vy, vz);
  if (!(lv > 0)) return MISS_ZERO_DIRECTION;
  const ux = vx / lv, uy = vy / lv, uz = vz / lv;
  const faces = prep[0];
  let enter = -Infinity, exit = Infinity, enterFace = -1, exitFace = -1;
  let outsideParallel = false;
  for (let face = 0, k = 1; face < faces; face++, k += FACE) {
    const nx = prep[k], ny = prep[k + 1], nz = prep[k + 2];
    const denom = nx * ux + ny * uy + nz * uz;
    // Signed distance of P0 from the face's plane, positive outside.
    const dist = nx * (ox - prep[k + 3]) + ny * (oy - prep[k + 4]) + nz * (oz - prep[k + 5]);
    if (!(Math.abs(denom) > RELATIVE_TOLERANCE)) {
      if (crossings) { crossings.t[face] = NaN; crossings.front[face] = 0; }
      if (dist > 0 && !(dist <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) + prep[k + 6]))) {
        outsideParallel = true;
        if (!crossings) return MISS_OUTSIDE;
      }
      continue;
    }
    const t = -dist / denom / lv;
    if (crossings) { crossings.t[face] = t; crossings.front[face] = denom < 0 ? 1 : 0; }
    if (denom < 0) {
      if (t > enter) { enter = t; enterFace = face; }
    } else if (t < exit) { exit = t; exitFace = face; }
    // The interval only shrinks: once empty (or behind P0) the batch knows it is a miss.
    if (!crossings && (enter > exit || exit < 0)) return enter > exit ? MISS_OUTSIDE : MISS_BEHIND;
  }
  if (outsideParallel || enter > exit || enterFace === -1 || exitFace === -1) return MISS_OUTSIDE;
  if (exit < 0) return MISS_BEHIND;
  if (!(Math.abs(enter) < Infinity && Math.abs(exit) < Infinity)) return MISS_T_OVERFLOW;
  const inside = enter < 0;
  // `+ 0`: P0 on a face gives a crossing at t = −0 (−0 / denom); a hit reports t = 0.
  out[0] = (inside ? exit : enter) + 0;
  out[1] = enter;
  out[2] = exit;
  out[3] = inside ? exitFace : enterFace;
  out[4] = inside ? 1 : 0;
  return HIT;
}
