/**
 * The ray tree of one pixel: the primary ray `P0 + t v` from the eye through the
 * pixel's centre (SPEC topic 12's frame), the nearest hit over all objects with the core's
 * per-call intersections (topics 18–24), its outward normal (topic 11), a shadow ray to each
 * light and what blocks it, the reflected ray `R = L − 2 (L • N) N` (topic 17) and what it hits,
 * … up to the depth. The numbers are the renderer's (the same kernels and shade.ts), so the
 * tree explains exactly the pixel the image shows.
 */
import type { Vec3 } from '../core';
import { compileScene, primaryDirection, type CompiledScene } from './compile';
import { hitGeometry, lambert, mixColour, nearestHit, reflectDirection, secondaryOrigin } from './shade';
import type { PixelTrace, RayHit, RayNode, ShadowRay, TraceOptions, TraceScene } from './types';

const vec = (a: Float64Array, at: number): Vec3 => [a[at], a[at + 1], a[at + 2]];

/** The tree below one ray (its hit, shadow rays, reflection), `depth` its level, `left` bounces remaining. */
export function traceRayTree(compiled: CompiledScene, origin: Vec3, direction: Vec3, depth: number, left: number, options: TraceOptions): RayNode {
  const { scene, objects } = compiled;
  const ray = { origin, direction };
  const nearest = nearestHit(objects, ray);
  if (nearest === null) return { depth, origin, direction, hit: null, shadows: [], lighting: 0, reflection: null, colour: scene.sky };
  const obj = objects[nearest.object];
  // The same arrays the renderer passes: ray (o, d), t, and g = [P, N, scratch].
  const o = Float64Array.from(origin), d = Float64Array.from(direction), g = new Float64Array(9);
  hitGeometry(obj, o, d, Float64Array.of(nearest.t), 0, nearest.face, g, 0);
  const hit: RayHit = {
    index: obj.index, id: obj.id, name: obj.name, kind: obj.kind, t: nearest.t,
    point: vec(g, 0), normal: vec(g, 3), ...(obj.kind === 'polyhedron' ? { face: nearest.face } : {}),
  };
  const lighting = Float64Array.of(scene.ambient);
  const shadows: ShadowRay[] = scene.lights.map((light, l) => {
    const term = lambert(light, g, 0);
    secondaryOrigin(g, 0, options.offsetOrigins, g, 6);
    const so = vec(g, 6);
    const sd: Vec3 = [light.position[0] - so[0], light.position[1] - so[1], light.position[2] - so[2]];
    if (term === 0) return { light: l, origin: so, direction: sd, facing: false, blockedBy: null, lambert: 0 };
    const block = options.shadows ? nearestHit(objects, { origin: so, direction: sd }, 1) : null;
    if (block === null) lighting[0] += term;
    const b = block && objects[block.object];
    return { light: l, origin: so, direction: sd, facing: true, blockedBy: b ? { index: b.index, id: b.id, name: b.name, t: block.t } : null, lambert: block ? 0 : term };
  });
  const k = obj.material.reflectivity;
  let reflection: RayNode | null = null;
  if (k > 0 && left > 0) {
    const r = new Float64Array(6);
    secondaryOrigin(g, 0, options.offsetOrigins, r, 0);
    reflectDirection(d, 0, g, 0, r, 3);
    reflection = traceRayTree(compiled, vec(r, 0), vec(r, 3), depth + 1, left - 1, options);
  }
  const c = new Float64Array(6);
  if (reflection) c.set(reflection.colour, 3);
  mixColour(obj.material, lighting, 0, c, reflection ? 3 : -1, c, 0);
  return { depth, origin, direction, hit, shadows, lighting: lighting[0], reflection, colour: [c[0], c[1], c[2]] };
}

/** The RGBA bytes of a colour, as the renderer writes them (Uint8ClampedArray's rounding). */
export function colourBytes(c: readonly number[]): [number, number, number, number] {
  const b = new Uint8ClampedArray([c[0] * 255, c[1] * 255, c[2] * 255, 255]);
  return [b[0], b[1], b[2], b[3]];
}

/**
 * The full ray tree of pixel (x, y) of a width × height image of the scene (row 0 at the top),
 * and its RGBA bytes (equal to the rendered image's). Throws for misuse (see compileScene);
 * a degenerate camera throws too here — check compileScene's result first in a UI.
 */
export function tracePixel(scene: TraceScene | CompiledScene, x: number, y: number, width: number, height: number, options: TraceOptions): PixelTrace {
  const compiled = 'frame' in scene ? scene : compiledOrThrow(scene);
  for (const [name, v, max] of [['x', x, width], ['y', y, height]] as const) {
    if (!Number.isInteger(v) || v < 0 || v >= max) throw new RangeError(`tracePixel: ${name} must be an integer pixel in [0, ${max - 1}], got ${v}`);
  }
  const d = new Float64Array(3);
  primaryDirection(compiled.frame, x, y, width, height, d, 0);
  const ray = traceRayTree(compiled, compiled.frame.eye, vec(d, 0), 0, clampDepth(options.depth), options);
  return { x, y, width, height, ray, rgba: colourBytes(ray.colour) };
}

/** The scene compiled, or an error saying why its camera has no frame. */
function compiledOrThrow(scene: TraceScene): CompiledScene {
  const c = compileScene(scene);
  if (c.kind !== 'ok') throw new RangeError(`trace: ${c.message}`);
  return c.value;
}

/** The number of bounces, as an integer 0 … 4. */
export function clampDepth(depth: number): number {
  return Math.max(0, Math.min(4, Math.floor(Number.isFinite(depth) ? depth : 0)));
}
