/**
 * The shading arithmetic both tracing paths share — the pixel function (pixel.ts, one ray tree)
 * and the fast renderer (render.ts, batches) — so that a pixel's ray tree and its rendered
 * colour are the same numbers: the hit point and its outward normal (SPEC topic 11), Lambert's
 * `max(0, N • L̂)` per light, the reflected direction `R = L − 2 (L • N) N` (SPEC topic 17,
 * here L is the incoming direction v), the secondary ray origins, and the colour's mix.
 */
import { intersectRayEllipsoid, intersectRayPlane, intersectRayPolygon, intersectRayPolyhedron, intersectRaySphere, type Ray } from '../core';
import type { CompiledObject } from './compile';
import { offsetOrigin } from './offset';
import type { Material, PointLight } from './types';

/**
 * The hit point `P = P0 + t v` of ray i (origin and direction at `o[3i …]`, `d[3i …]`, t = `t[i]`)
 * and the unit outward normal there, turned to face the ray (N • v ≤ 0: two-sided planes and
 * polygons, and a ray from inside a closed object, are lit on the side it sees). Writes
 * `[Px, Py, Pz, Nx, Ny, Nz]` into `out[at …]`. (Arrays, not numbers, cross these calls: V8 boxes
 * the numbers passed to a function it does not inline.)
 */
export function hitGeometry(obj: CompiledObject, o: Float64Array, d: Float64Array, t: Float64Array, i: number, face: number, out: Float64Array, at: number): void {
  const j = 3 * i, ti = t[i];
  const vx = d[j], vy = d[j + 1], vz = d[j + 2];
  const px = o[j] + ti * vx, py = o[j + 1] + ti * vy, pz = o[j + 2] + ti * vz;
  let nx: number, ny: number, nz: number;
  if (obj.kind === 'sphere') {
    const c = obj.shape.center;
    nx = px - c[0]; ny = py - c[1]; nz = pz - c[2];
  } else if (obj.kind === 'ellipsoid') {
    // The gradient of |(P − C) M|²: ((x − cx) / a², (y − cy) / b², (z − cz) / c²).
    const c = obj.shape.center, r = obj.shape.radii;
    nx = (px - c[0]) / (r[0] * r[0]); ny = (py - c[1]) / (r[1] * r[1]); nz = (pz - c[2]) / (r[2] * r[2]);
  } else {
    const n = obj.kind === 'polyhedron' ? obj.faceNormals[face] : obj.normal;
    nx = n[0]; ny = n[1]; nz = n[2];
  }
  const ln = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
  const s = nx * vx + ny * vy + nz * vz > 0 ? -1 / ln : 1 / ln;
  out[at] = px; out[at + 1] = py; out[at + 2] = pz;
  out[at + 3] = nx * s; out[at + 4] = ny * s; out[at + 5] = nz * s;
}

/**
 * One light's Lambert term at P with unit normal N (`g[a …]` = P, N as hitGeometry writes them):
 * `intensity · max(0, N • L̂)`, L = light − P. 0 when the light is behind the surface (then no
 * shadow ray is needed).
 */
export function lambert(light: PointLight, g: Float64Array, a: number): number {
  const lx = light.position[0] - g[a], ly = light.position[1] - g[a + 1], lz = light.position[2] - g[a + 2];
  const nl = g[a + 3] * lx + g[a + 4] * ly + g[a + 5] * lz;
  return nl > 0 ? (light.intensity * nl) / Math.sqrt(lx * lx + ly * ly + lz * lz) : 0;
}

/**
 * The origin of a ray leaving P on the side of N (`g[a …]` = P, N): offset off the surface
 * (Wächter & Binder) or, with `offset` false, P itself (the acne demonstration). Into `out[at …]`.
 */
export function secondaryOrigin(g: Float64Array, a: number, offset: boolean, out: Float64Array, at: number): void {
  if (offset) offsetOrigin(g, a, out, at);
  else { out[at] = g[a]; out[at + 1] = g[a + 1]; out[at + 2] = g[a + 2]; }
}

/** The reflected direction `R = v − 2 (v • N) N` (SPEC topic 17): v = `d[j …]`, unit N = `g[a + 3 …]`; into `out[at …]`. */
export function reflectDirection(d: Float64Array, j: number, g: Float64Array, a: number, out: Float64Array, at: number): void {
  const vx = d[j], vy = d[j + 1], vz = d[j + 2], nx = g[a + 3], ny = g[a + 4], nz = g[a + 5];
  const k = 2 * (vx * nx + vy * ny + vz * nz);
  out[at] = vx - k * nx; out[at + 1] = vy - k * ny; out[at + 2] = vz - k * nz;
}

/**
 * The colour a hit returns: the local colour `albedo · lighting` (lighting = `lighting[li]`),
 * mixed with the reflected colour `refl[ri …]` by the reflectivity k when a reflection was traced
 * (ri ≥ 0): `(1 − k) local + k reflected`. Into `out[at …]`.
 */
export function mixColour(material: Material, lighting: Float64Array, li: number, refl: Float64Array, ri: number, out: Float64Array, at: number): void {
  const albedo = material.colour, k = material.reflectivity, l = lighting[li];
  for (let c = 0; c < 3; c++) {
    const local = albedo[c] * l;
    out[at + c] = ri < 0 ? local : (1 - k) * local + k * refl[ri + c];
  }
}

/** The nearest hit of a ray among the objects: index into `objects`, t, face; null for a miss. */
export interface NearestHit {
  readonly object: number;
  readonly t: number;
  readonly face: number;
}

/** One object against one ray with the core's per-call functions: t and face, or null. */
export function intersectObject(obj: CompiledObject, ray: Ray): { t: number; face: number } | null {
  switch (obj.kind) {
    case 'sphere': { const r = intersectRaySphere(ray, obj.shape); return r.kind === 'hit' ? { t: r.t, face: -1 } : null; }
    case 'ellipsoid': { const r = intersectRayEllipsoid(ray, obj.shape); return r.kind === 'hit' ? { t: r.t, face: -1 } : null; }
    case 'plane': { const r = intersectRayPlane(ray, obj.shape); return r.kind === 'hit' ? { t: r.t, face: -1 } : null; }
    case 'polygon': { const r = intersectRayPolygon(ray, obj.shape); return r.kind === 'hit' ? { t: r.t, face: -1 } : null; }
    case 'polyhedron': { const r = intersectRayPolyhedron(ray, obj.shape); return r.kind === 'hit' ? { t: r.t, face: r.face } : null; }
  }
}

/**
 * The nearest hit over all objects (SPEC part IV: the smallest t ≥ 0 wins; on equal t the
 * earlier object), optionally only those with t < tMax (a shadow ray's light at t = 1).
 */
export function nearestHit(objects: readonly CompiledObject[], ray: Ray, tMax = Infinity): NearestHit | null {
  let best: NearestHit | null = null;
  for (let k = 0; k < objects.length; k++) {
    const h = intersectObject(objects[k], ray);
    if (h && h.t < tMax && (best === null || h.t < best.t)) best = { object: k, t: h.t, face: h.face };
  }
  return best;
}
