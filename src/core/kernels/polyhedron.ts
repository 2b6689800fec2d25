/**
 * The ray–convex polyhedron kernel (SPEC topic 24), shared by intersectRayPolyhedron and
 * intersectRaysPolyhedron: a clip of the ray's parameter interval against each face's
 * half-space (Haines, "Fast Ray–Convex Polyhedron Intersection", Graphics Gems II). A front face
 * (`N • v < 0`, N outward) can only raise the entry t, a back face only lower the exit t.
 *
 * Layout of a prepared polyhedron (a Float64Array of {@link preparedPolyhedronLength}(faces)):
 * `[faces, O², M, then per face: N̂x, N̂y, N̂z, px, py, pz, |p|]` — the unit outward normal, one
 * vertex p of the face and its length (for the parallel-face tolerance); M the largest vertex
 * coordinate (max-norm) and O² the bound on |P0|² of the ordinary path: 1e300 for a polyhedron
 * 1e-200 or more across with M below 1e150, else 0 (every ray then takes the scaled path).
 * @internal
 */
import type { Degenerate, Polyhedron } from '../types';
import { RELATIVE_TOLERANCE } from '../tolerance';
import { degenerate, lengthUnchecked } from '../vectors';
import { facePlanes } from '../polyhedra';
import { exponentOf, rangeScale, scaleByPowerOfTwo } from '../scale';
import { HIT, MISS_BEHIND, MISS_OUTSIDE, MISS_T_OVERFLOW, MISS_ZERO_DIRECTION, norm3 } from './scalar';

const HEADER = 3;
const FACE = 7;

/** The length of the Float64Array that {@link preparePolyhedron} fills for a polyhedron of `faces` faces. */
export function preparedPolyhedronLength(faces: number): number {
  return HEADER + FACE * faces;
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
  const v0 = poly.vertices[poly.faces[0][0]];
  let m = 0, ext = 0;
  for (const f of poly.faces) {
    for (const i of f) {
      const p = poly.vertices[i];
      m = Math.max(m, Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]));
      ext = Math.max(ext, Math.abs(p[0] - v0[0]), Math.abs(p[1] - v0[1]), Math.abs(p[2] - v0[2]));
    }
  }
  out[1] = ext >= 1e-200 && m < 1e150 ? 1e300 : 0;
  out[2] = m;
  planes.value.forEach(({ normal, vertex }, face) => {
    const k = HEADER + FACE * face;
    // Scaled by an exact power of two before its length (not by its largest component, as
    // lengthUnchecked does far out): the unit normal is then the same double at any scale.
    const s = rangeScale(Math.max(Math.abs(normal[0]), Math.abs(normal[1]), Math.abs(normal[2])));
    const nx = normal[0] * s, ny = normal[1] * s, nz = normal[2] * s;
    const ln = Math.sqrt(nx * nx + ny * ny + nz * nz);
    out[k] = nx / ln; out[k + 1] = ny / ln; out[k + 2] = nz / ln;
    out[k + 3] = vertex[0]; out[k + 4] = vertex[1]; out[k + 5] = vertex[2];
    out[k + 6] = lengthUnchecked(vertex);
  });
  return null;
}

/** The length of the polyhedron kernel's `out`: `[t, entry t, exit t, face hit, 1 when P0 is inside else 0]`. */
export const POLYHEDRON_OUT_LENGTH = 5;

const TOL2 = RELATIVE_TOLERANCE * RELATIVE_TOLERANCE;

/**
 * The ray `P0 + t v` against a prepared polyhedron: HIT (out as above) or a miss code
 * (scalar.ts). Face i's plane is crossed at `t = −dist / (N̂ • v)`, dist the signed distance of
 * P0 outside it; the face is parallel when the cosine N̂ • v̂ is negligible. A front face
 * (N • v < 0) can only raise the entry t, a back face only lower the exit t; the interval only
 * shrinks, so without `crossings` the loop stops as soon as it is empty. With `crossings` (the
 * per-call result's `faces`) every face is visited and `crossings[2i]` = its t (NaN when
 * parallel), `crossings[2i + 1]` = 1 for a front face.
 *
 * The ray is read from arrays (origin at `o[j …]`, direction at `d[j …]`) and the face
 * arithmetic is written out in the loop: the kernel is too large for V8 to inline, and no
 * double crosses a call that way (V8 boxes each one passed to a function it does not inline).
 * Ordinary range: |v| within 1e±50 and |P0| below 1e150, for a polyhedron of ordinary size
 * (prep[1]); then every t is below 1e212 and none that matters underflows. Elsewhere
 * {@link rayPolyhedronScaled}.
 */
export function rayPolyhedron(
  prep: Float64Array, o: Float64Array, d: Float64Array, j: number, out: Float64Array, crossings: Float64Array | null,
): number {
  const ox = o[j], oy = o[j + 1], oz = o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
  const vv = vx * vx + vy * vy + vz * vz;
  if (!(vv > 1e-100 && vv < 1e100 && ox * ox + oy * oy + oz * oz < prep[1])) return rayPolyhedronScaled(prep, ox, oy, oz, vx, vy, vz, out, crossings);
  let enter = -Infinity, exit = Infinity, enterFace = -1, exitFace = -1, outsideParallel = false;
  for (let face = 0, k = HEADER, faces = prep[0]; face < faces; face++, k += FACE) {
    const nx = prep[k], ny = prep[k + 1], nz = prep[k + 2];
    const denom = nx * vx + ny * vy + nz * vz;
    const dist = nx * (ox - prep[k + 3]) + ny * (oy - prep[k + 4]) + nz * (oz - prep[k + 5]);
    const parallel = !(denom * denom > TOL2 * vv);
    // (t is unused for a parallel face. Not `parallel ? NaN : …`: that constant in the choice
    // makes V8 box every t, a heap allocation per face.)
    const t = -dist / denom;
    if (crossings !== null) {
      crossings[2 * face] = parallel ? Number.NaN : t;
      crossings[2 * face + 1] = !parallel && denom < 0 ? 1 : 0;
    }
    if (parallel) {
      // Outside this face's plane (beyond the tolerance relative to |P0| + |p|) is outside.
      if (dist > 0 && parallelOutside(prep, k, ox, oy, oz)) outsideParallel = true;
    } else if (denom < 0) {
      if (t > enter) { enter = t; enterFace = face; }
    } else if (t < exit) { exit = t; exitFace = face; }
    if (crossings === null && (outsideParallel || !(enter <= exit))) return MISS_OUTSIDE;
  }
  if (outsideParallel || !(enter <= exit) || enterFace === -1 || exitFace === -1) return MISS_OUTSIDE;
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

/** A parallel face's distance (recomputed, > 0) is beyond the tolerance relative to |P0| + |p| (cold: doubles passed here are boxed). */
function parallelOutside(prep: Float64Array, k: number, ox: number, oy: number, oz: number): boolean {
  const dist = prep[k] * (ox - prep[k + 3]) + prep[k + 1] * (oy - prep[k + 4]) + prep[k + 2] * (oz - prep[k + 5]);
  return !(dist <= RELATIVE_TOLERANCE * (norm3(ox, oy, oz) + prep[k + 6]));
}

/**
 * {@link rayPolyhedron} outside the ordinary range, and for the zero direction: the positions
 * (P0 and the face vertices) scaled by c, v by kv, exact powers of two that bring the largest of
 * each to about 1, through the ordinary path on a scaled copy of the prepared polyhedron (cold:
 * it allocates); every t is then scaled back by kv / c.
 */
function rayPolyhedronScaled(
  prep: Float64Array, ox: number, oy: number, oz: number, vx: number, vy: number, vz: number, out: Float64Array, crossings: Float64Array | null,
): number {
  if (vx === 0 && vy === 0 && vz === 0) return MISS_ZERO_DIRECTION;
  if (!(vx - vx + (vy - vy) + (vz - vz) + (ox - ox) + (oy - oy) + (oz - oz) === 0)) return MISS_OUTSIDE; // non-finite (batch only)
  const ec = -exponentOf(Math.max(Math.abs(ox), Math.abs(oy), Math.abs(oz), prep[2]));
  const ev = -exponentOf(Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz)));
  const c = 2 ** ec, kv = 2 ** ev;
  const scaled = prep.slice();
  scaled[1] = 1e300;
  for (let k = HEADER; k < scaled.length; k += FACE) {
    scaled[k + 3] *= c; scaled[k + 4] *= c; scaled[k + 5] *= c; scaled[k + 6] *= c;
  }
  const code = rayPolyhedron(scaled, Float64Array.of(ox * c, oy * c, oz * c), Float64Array.of(vx * kv, vy * kv, vz * kv), 0, out, crossings);
  // t' = t c / kv for the scaled ray: t = t' · 2^(ev − ec).
  if (crossings !== null) for (let f = 0; f < crossings.length; f += 2) crossings[f] = scaleByPowerOfTwo(crossings[f], ev - ec);
  if (code !== HIT) return code;
  out[0] = scaleByPowerOfTwo(out[0], ev - ec) + 0;
  out[1] = scaleByPowerOfTwo(out[1], ev - ec);
  out[2] = scaleByPowerOfTwo(out[2], ev - ec);
  return Math.abs(out[1]) < Infinity && Math.abs(out[2]) < Infinity ? HIT : MISS_T_OVERFLOW;
}
