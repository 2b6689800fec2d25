/**
 * The fast renderer (issue 8): a region of the image traced as batches of rays with the core's
 * batch kernels — the primary rays of every pixel, then every shadow ray toward each light, then
 * every reflected ray, level by level (a wavefront) — with the shading arithmetic of shade.ts,
 * so each pixel is exactly what tracePixel reports for it. Fills RGBA bytes and, optionally,
 * the object-id buffer (which object each pixel's primary ray hits; −1 for the sky).
 */
import {
  createRayBatch, intersectRaysEllipsoid, intersectRaysPlane, intersectRaysPolygon, intersectRaysPolyhedron, intersectRaysSphere,
  type RayBatch,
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

/** The nearest hit of every ray of the level (t, object, face), over all objects in order. */
function nearest(objects: readonly CompiledObject[], L: Level, count: number): void {
  L.t.fill(Infinity, 0, count);
  L.obj.fill(-1, 0, count);
  const rays = view(L.rays, count);
  for (let k = 0; k < objects.length; k++) {
    intersectBatch(objects[k], rays, L.tmpT, L.tmpFace);
    const polyhedron = objects[k].kind === 'polyhedron';
    for (let i = 0; i < count; i++) {
      if (L.tmpT[i] < L.t[i]) {
        L.t[i] = L.tmpT[i];
        L.obj[i] = k;
        L.face[i] = polyhedron ? L.tmpFace[i] : -1;
      }
    }
  }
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
  nearest(objects, L, count);
  for (let i = 0; i < count; i++) {
    const k = L.obj[i];
    if (ids) ids[i] = k < 0 ? -1 : objects[k].index;
    if (k < 0) continue;
    hitGeometry(objects[k], o, d, L.t, i, L.face[i], g, 9 * i);
    L.lighting[i] = scene.ambient;
  }
  // Shadow rays, light by light (the lighting is summed in light order, as in tracePixel).
  scene.lights.forEach((light) => {
    let n = 0;
    for (let i = 0; i < count; i++) {
      if (L.obj[i] < 0) continue;
      const a = 9 * i;
      const term = lambert(light, g, a);
      if (term === 0) continue;
      if (!options.shadows) { L.lighting[i] += term; continue; }
      const j = 3 * n;
      secondaryOrigin(g, a, options.offsetOrigins, L.next.origins, j);
      const so = L.next.origins, sd = L.next.directions;
      sd[j] = light.position[0] - so[j]; sd[j + 1] = light.position[1] - so[j + 1]; sd[j + 2] = light.position[2] - so[j + 2];
      L.from[n] = i;
      L.term[n] = term;
      n++;
    }
    if (n === 0) return;
    traced += n;
    // Blocked when any object is hit before the light (0 ≤ t < 1): L.t marks it.
    const shadowRays = view(L.next, n);
    const blocked = L.tmpT.fill(Infinity, 0, n), tt = L.shadowT;
    for (const obj of objects) {
      intersectBatch(obj, shadowRays, tt, L.tmpFace);
      for (let s = 0; s < n; s++) if (tt[s] < blocked[s]) blocked[s] = tt[s];
    }
    for (let s = 0; s < n; s++) if (!(blocked[s] < 1)) L.lighting[L.from[s]] += L.term[s];
  });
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
