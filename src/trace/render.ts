/**
 * The fast renderer: a region of the image traced as batches of rays with the core's
 * batch kernels — the primary rays of every pixel, then every shadow ray toward each light, then
 * every reflected ray, level by level (a wavefront) — with the shading arithmetic of shade.ts,
 * so each pixel is exactly what tracePixel reports for it. Fills RGBA bytes and, optionally,
 * the object-id buffer (which object each pixel's primary ray hits; −1 for the sky).
 */
import {
  createRayBatch, intersectRaysEllipsoid, intersectRaysPlane, intersectRaysPolygon, intersectRaysPolyhedron, intersectRaysSphere,
  type RayBatch, type Vec3,
} from '../core';
import { doubles, primaryDirection, type CompiledObject, type CompiledScene } from './compile';
import { clampDepth } from './pixel';
import { hitGeometry, lambert, mixColour, reflectDirection, secondaryOrigin } from './shade';
import type { TraceOptions } from './types';

/**
 * The core's batch function of each object kind. Called through this table, the call site has
 * five targets, so V8 does not inline them into the tracer: each runs as its own optimized code
 * with its kernel inlined (inlined here, the kernels would exceed the caller's inlining budget,
 * and a kernel that is not inlined gets its doubles boxed).
 */
const BATCH: Record<CompiledObject['kind'], (rays: RayBatch, shape: never, t: Float64Array, face: Int32Array) => number> = {
  sphere: intersectRaysSphere,
  ellipsoid: intersectRaysEllipsoid,
  plane: intersectRaysPlane,
  polygon: intersectRaysPolygon,
  polyhedron: intersectRaysPolyhedron,
};

/** One object against a batch with the core's batch kernels: t per ray (Infinity: a miss), faces. */
function intersectBatch(obj: CompiledObject, rays: RayBatch, t: Float64Array, face: Int32Array): void {
  BATCH[obj.kind](rays, obj.shape as never, t, face);
}

// The call site above sees all five targets at once (an empty batch each), so it is megamorphic
// even for a scene of spheres only: V8 then never inlines a batch function into the tracer.
{
  const none = createRayBatch(0), t = new Float64Array(0), f = new Int32Array(0);
  const p = (x: number, y: number, z: number) => doubles(x, y, z); // (arrays of doubles, as compileScene makes them)
  const shapes: Record<CompiledObject['kind'], unknown> = {
    sphere: { center: p(0, 0, 0), radius: 1 }, ellipsoid: { center: p(0, 0, 0), radii: p(1, 1, 1) }, plane: { normal: p(0, 0, 1), d: 0 },
    polygon: [p(0, 0, 0), p(1, 0, 0), p(0, 1, 0)],
    polyhedron: { vertices: [p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(0, 0, 1)], faces: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] },
  };
  for (const kind of Object.keys(BATCH) as CompiledObject['kind'][]) intersectBatch({ kind, shape: shapes[kind] } as CompiledObject, none, t, f);
}

/** The working arrays of one wavefront level, sized for `n` rays. */
class Level {
  readonly rays: RayBatch;
  readonly t: Float64Array;
  readonly obj: Int32Array;
  readonly face: Int32Array;
  readonly tmpT: Float64Array;
  readonly tmpFace: Int32Array;
  /** Per ray: P (0–2) and N (3–5), then scratch (6–8). */
  readonly geom: Float64Array;
  readonly lighting: Float64Array;
  readonly colour: Float64Array;
  /** Secondary rays (shadow or reflection) and which ray of this level each comes from. */
  readonly next: RayBatch;
  readonly from: Int32Array;
  readonly term: Float64Array;
  readonly shadowT: Float64Array;
  readonly shadowObj: Int32Array;
  readonly shadowFace: Int32Array;
  /** The rays that pass near a bounded object, and which ray each is. */
  readonly culled: RayBatch;
  readonly index: Int32Array;

  constructor(n: number) {
    this.rays = createRayBatch(n);
    this.t = new Float64Array(n);
    this.obj = new Int32Array(n);
    this.face = new Int32Array(n);
    this.tmpT = new Float64Array(n);
    this.tmpFace = new Int32Array(n);
    this.geom = new Float64Array(9 * n);
    this.lighting = new Float64Array(n);
    this.colour = new Float64Array(3 * n);
    this.next = createRayBatch(n);
    this.from = new Int32Array(n);
    this.term = new Float64Array(n);
    this.shadowT = new Float64Array(n);
    this.shadowObj = new Int32Array(n);
    this.shadowFace = new Int32Array(n);
    this.culled = createRayBatch(n);
    this.index = new Int32Array(n);
  }
}

/** The reusable arrays of a renderer: one Level per depth, grown to the largest region seen. */
export class RenderBuffers {
  private levels: Level[] = [];
  private size = 0;

  level(depth: number, n: number): Level {
    if (n > this.size) {
      this.levels = [];
      this.size = n;
    }
    return (this.levels[depth] ??= new Level(this.size));
  }
}

/** A batch view of the first `count` rays of `b`. */
const view = (b: RayBatch, count: number): RayBatch => ({ count, origins: b.origins, directions: b.directions });

/**
 * Rays `0 … count − 1` of `rays` whose line passes within the sphere (C, R): copied into `into`
 * (which ray each is in `index`); returns how many. Conservative: `|A × v|² ≤ R'² |v|²` with
 * A = C − P0 (Lagrange's identity for the line's distance from C) and R' = R (1 + 1e-7), plus
 * 1e-12 |A|² |v|² for the rounding of A far away; a ray it drops cannot hit the object.
 */
function cull(rays: RayBatch, count: number, center: Vec3, radius: number, into: RayBatch, index: Int32Array): number {
  const o = rays.origins, d = rays.directions, co = into.origins, cd = into.directions;
  const cx = center[0], cy = center[1], cz = center[2], r2 = radius * radius * (1 + 2e-7);
  let n = 0;
  for (let i = 0, j = 0; i < count; i++, j += 3) {
    const ax = cx - o[j], ay = cy - o[j + 1], az = cz - o[j + 2], vx = d[j], vy = d[j + 1], vz = d[j + 2];
    const px = ay * vz - az * vy, py = az * vx - ax * vz, pz = ax * vy - ay * vx;
    const vv = vx * vx + vy * vy + vz * vz;
    if (!(px * px + py * py + pz * pz <= (r2 + 1e-12 * (ax * ax + ay * ay + az * az)) * vv)) continue;
    const k = 3 * n;
    co[k] = o[j]; co[k + 1] = o[j + 1]; co[k + 2] = o[j + 2];
    cd[k] = vx; cd[k + 1] = vy; cd[k + 2] = vz;
    index[n++] = i;
  }
  return n;
}

/**
 * The nearest hit (t, object, face) of each of the `count` rays, over all objects in order
 * (on equal t the earlier object): into `t`, `obj`, `face`. An object with bounds is tested on
 * the rays that pass near it only.
 */
function nearestOf(objects: readonly CompiledObject[], rays: RayBatch, count: number, L: Level, t: Float64Array, obj: Int32Array, face: Int32Array): void {
  t.fill(Infinity, 0, count);
  obj.fill(-1, 0, count);
  const all = view(rays, count);
  for (let k = 0; k < objects.length; k++) {
    const o = objects[k];
    const polyhedron = o.kind === 'polyhedron';
    if (o.bounds === undefined) {
      intersectBatch(o, all, L.tmpT, L.tmpFace);
      for (let i = 0; i < count; i++) {
        if (L.tmpT[i] < t[i]) { t[i] = L.tmpT[i]; obj[i] = k; face[i] = polyhedron ? L.tmpFace[i] : -1; }
      }
      continue;
    }
    const n = cull(rays, count, o.bounds.center, o.bounds.radius, L.culled, L.index);
    if (n === 0) continue;
    intersectBatch(o, view(L.culled, n), L.tmpT, L.tmpFace);
    for (let c = 0; c < n; c++) {
      const i = L.index[c];
      if (L.tmpT[c] < t[i]) { t[i] = L.tmpT[c]; obj[i] = k; face[i] = polyhedron ? L.tmpFace[c] : -1; }
    }
  }
}

/**
 * The shadow rays of the level's hits toward light l (those that face it): the light's Lambert
 * term added to each hit's lighting where nothing blocks it (0 ≤ t < 1), or everywhere without
 * shadows. Returns how many shadow rays were traced.
 */
function shadowRays(compiled: CompiledScene, options: TraceOptions, L: Level, count: number, l: number): number {
  const light = compiled.scene.lights[l];
  const g = L.geom, so = L.next.origins, sd = L.next.directions;
  const lx = light.position[0], ly = light.position[1], lz = light.position[2];
  let n = 0;
  for (let i = 0; i < count; i++) {
    if (L.obj[i] < 0) continue;
    const a = 9 * i;
    const term = lambert(light, g, a);
    if (term === 0) continue;
    if (!options.shadows) { L.lighting[i] += term; continue; }
    const j = 3 * n;
    secondaryOrigin(g, a, options.offsetOrigins, so, j);
    sd[j] = lx - so[j]; sd[j + 1] = ly - so[j + 1]; sd[j + 2] = lz - so[j + 2];
    L.from[n] = i;
    L.term[n] = term;
    n++;
  }
  if (n === 0) return 0;
  const blocked = L.shadowT;
  nearestOf(compiled.objects, L.next, n, L, blocked, L.shadowObj, L.shadowFace);
  for (let s = 0; s < n; s++) if (!(blocked[s] < 1)) L.lighting[L.from[s]] += L.term[s];
  return n;
}

/**
 * Traces the `count` rays of level `depth` (already in `buffers.level(depth).rays`) with `left`
 * bounces remaining: their colours into that level's `colour`, primary object ids into `ids`.
 * Returns how many rays were traced (this level's, its shadow rays', and the levels below).
 */
function traceLevel(compiled: CompiledScene, options: TraceOptions, buffers: RenderBuffers, depth: number, count: number, left: number, ids?: Int32Array): number {
  const { scene, objects } = compiled;
  const L = buffers.level(depth, count);
  const o = L.rays.origins, d = L.rays.directions, g = L.geom;
  let traced = count;
  nearestOf(objects, L.rays, count, L, L.t, L.obj, L.face);
  for (let i = 0; i < count; i++) {
    const k = L.obj[i];
    if (ids) ids[i] = k < 0 ? -1 : objects[k].index;
    if (k < 0) continue;
    hitGeometry(objects[k], o, d, L.t, i, L.face[i], g, 9 * i);
    L.lighting[i] = scene.ambient;
  }
  // Shadow rays, light by light (the lighting is summed in light order, as in tracePixel).
  for (let l = 0; l < scene.lights.length; l++) traced += shadowRays(compiled, options, L, count, l);
  // Reflections: one level down.
  let m = 0;
  const below = left > 0 ? buffers.level(depth + 1, count) : null;
  if (below) {
    for (let i = 0; i < count; i++) {
      const k = L.obj[i];
      if (k < 0 || !(objects[k].material.reflectivity > 0)) continue;
      const a = 9 * i, j = 3 * i, r = 3 * m;
      secondaryOrigin(g, a, options.offsetOrigins, below.rays.origins, r);
      reflectDirection(d, j, g, a, below.rays.directions, r);
      L.from[m] = i;
      m++;
    }
    if (m > 0) traced += traceLevel(compiled, options, buffers, depth + 1, m, left - 1);
  }
  // Colours: the sky for misses; the local colour mixed with the reflection for hits.
  const sky = scene.sky;
  let next = 0;
  for (let i = 0; i < count; i++) {
    const k = L.obj[i];
    const c = 3 * i;
    if (k < 0) { L.colour[c] = sky[0]; L.colour[c + 1] = sky[1]; L.colour[c + 2] = sky[2]; continue; }
    const traced1 = below !== null && next < m && L.from[next] === i;
    mixColour(objects[k].material, L.lighting, i, traced1 ? below.colour : L.colour, traced1 ? 3 * next++ : -1, L.colour, c);
  }
  return traced;
}

/**
 * Renders the region [x0, x0 + w) × [y0, y0 + h) of a width × height image of the compiled scene
 * into `rgba` (w · h · 4 bytes, row by row) and, when given, `ids` (w · h object indices, −1 for
 * the sky). Returns the number of rays traced (primary, shadow and reflection).
 */
export function renderRegion(
  compiled: CompiledScene, options: TraceOptions, width: number, height: number, x0: number, y0: number, w: number, h: number,
  rgba: Uint8ClampedArray, ids?: Int32Array, buffers: RenderBuffers = new RenderBuffers(),
): number {
  const count = w * h;
  const L = buffers.level(0, count);
  const { eye } = compiled.frame;
  for (let y = 0, i = 0; y < h; y++) {
    for (let x = 0; x < w; x++, i++) {
      const j = 3 * i;
      L.rays.origins[j] = eye[0]; L.rays.origins[j + 1] = eye[1]; L.rays.origins[j + 2] = eye[2];
      primaryDirection(compiled.frame, x0 + x, y0 + y, width, height, L.rays.directions, j);
    }
  }
  const traced = traceLevel(compiled, options, buffers, 0, count, clampDepth(options.depth), ids);
  const c = L.colour;
  for (let i = 0; i < count; i++) {
    rgba[4 * i] = c[3 * i] * 255;
    rgba[4 * i + 1] = c[3 * i + 1] * 255;
    rgba[4 * i + 2] = c[3 * i + 2] * 255;
    rgba[4 * i + 3] = 255;
  }
  return traced;
}
