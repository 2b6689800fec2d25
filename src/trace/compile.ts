/**
 * A scene checked and prepared for tracing: the camera frame from the viewer axes (SPEC topic
 * 12), each object's shape in the core's types, the unit normals of planes, polygons and
 * polyhedron faces (SPEC topic 11), computed once.
 *
 * Misuse (a non-finite number, a tuple of the wrong length, a negative radius, an unknown kind)
 * throws, naming the field. Degenerate geometry that a drag can produce is not misuse: a camera
 * with lookat = eye or up ∥ the view is reported (`kind: 'degenerate'`, nothing can be traced);
 * a polygon without area or a flat ellipsoid is simply never hit, with a note saying why.
 */
// From the core's own modules, not its index: this file is on the ray-tracer demo's first-frame
// path (the first-frame budget, see src/shell/lab/module-source.ts), which must not pull in the intersections.
import { faceOutwardNormal } from '../core/polyhedra';
import { polygonNormal } from '../core/polygons';
import type { Ellipsoid, Plane, Polyhedron, Sphere, Vec3 } from '../core/types';
import { normalize } from '../core/vectors';
import { viewerAxes } from '../core/viewer';
import type { Colour, Material, SceneObject, TraceScene } from './types';

/** The camera frame: the eye and the viewer's unit axes (x right, y up, z into the view). */
export interface CameraFrame {
  readonly eye: Vec3;
  readonly x: Vec3;
  readonly y: Vec3;
  readonly z: Vec3;
  /** tan of half the vertical field of view. */
  readonly tanHalf: number;
}

interface CompiledBase {
  readonly index: number;
  readonly id: string;
  readonly name: string;
  readonly material: Material;
  /**
   * A sphere that contains the object (ellipsoids, polygons, polyhedra): the renderer tests a
   * ray against the object only when its line passes within it (a conservative cull, so the
   * result is the same as without it).
   */
  readonly bounds?: { readonly center: Vec3; readonly radius: number };
}

/** One object, ready for the core's intersections; `normal`: the unit normal of a flat one. */
export type CompiledObject =
  | (CompiledBase & { readonly kind: 'sphere'; readonly shape: Sphere })
  | (CompiledBase & { readonly kind: 'ellipsoid'; readonly shape: Ellipsoid })
  | (CompiledBase & { readonly kind: 'plane'; readonly shape: Plane; readonly normal: Vec3 })
  | (CompiledBase & { readonly kind: 'polygon'; readonly shape: readonly Vec3[]; readonly normal: Vec3 })
  | (CompiledBase & { readonly kind: 'polyhedron'; readonly shape: Polyhedron; readonly faceNormals: readonly Vec3[] });

export interface CompiledScene {
  readonly scene: TraceScene;
  readonly frame: CameraFrame;
  /** The objects that can be hit, in scene order (`index` is the position in scene.objects). */
  readonly objects: readonly CompiledObject[];
  /** Why some objects are never hit (degenerate shapes). */
  readonly notes: readonly string[];
}

export type CompileResult =
  | { readonly kind: 'ok'; readonly value: CompiledScene }
  | { readonly kind: 'degenerate'; readonly reason: 'camera'; readonly message: string };

const FN = 'compileScene';

function fail(field: string, what: string): never {
  throw new TypeError(`${FN}: ${field} ${what}`);
}

/**
 * The checked 3-tuple, copied into an array of doubles: every vector the kernels read then has
 * one representation (V8 stores [0, 1, 0] as small integers and [0.5, 1, 0] as doubles; code
 * that sees both is deoptimized and slower).
 */
function vec3(field: string, v: unknown): Vec3 {
  if (!Array.isArray(v) || v.length !== 3) fail(field, `must be a 3-tuple of numbers, got ${JSON.stringify(v)}`);
  for (let i = 0; i < 3; i++) if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) fail(`${field}[${i}]`, `must be a finite number, got ${String(v[i])}`);
  return doubles(v[0], v[1], v[2]);
}

/** [x, y, z] as an array of doubles (its elements kind set by the first literal, kept by the stores). */
export function doubles(x: number, y: number, z: number): Vec3 {
  const a = [0.5, 0.5, 0.5];
  a[0] = x; a[1] = y; a[2] = z;
  return a as unknown as Vec3;
}

function num(field: string, x: unknown, min = -Infinity, max = Infinity): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) fail(field, `must be a finite number, got ${String(x)}`);
  if (x < min || x > max) fail(field, `must be in [${min}, ${max}], got ${x}`);
  return x;
}

function colour(field: string, c: unknown): Colour {
  const v = vec3(field, c);
  v.forEach((x, i) => num(`${field}[${i}]`, x, 0));
  return v;
}

function material(field: string, m: unknown): Material {
  if (!m || typeof m !== 'object') fail(field, 'must be { colour, reflectivity }');
  const mm = m as Material;
  return { colour: colour(`${field}.colour`, mm.colour), reflectivity: num(`${field}.reflectivity`, mm.reflectivity, 0, 1) };
}

function unit(v: Vec3): Vec3 {
  const u = normalize(v);
  return u.kind === 'ok' ? doubles(u.value[0], u.value[1], u.value[2]) : doubles(0, 0, 0);
}

/** A sphere containing the points: their centroid and the largest distance from it. */
function boundingSphere(points: readonly Vec3[]): { center: Vec3; radius: number } {
  const c = [0, 1, 2].map((i) => points.reduce((s, p) => s + p[i], 0) / points.length);
  const center = doubles(c[0], c[1], c[2]);
  return { center, radius: Math.max(...points.map((p) => Math.hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]))) };
}

/** Checks and prepares one object; null when it can never be hit (with a note why). */
function compileObject(o: SceneObject, index: number, notes: string[]): CompiledObject | null {
  const f = `scene.objects[${index}]`;
  if (!o || typeof o !== 'object') fail(f, 'must be a scene object');
  if (typeof o.id !== 'string' || typeof o.name !== 'string') fail(f, 'must have a string id and name');
  // Every compiled object has the same properties in the same order (one hidden class for V8:
  // the renderer reads obj.kind, obj.shape, … per hit, and a mix of shapes would slow every read).
  const base = { index, id: o.id, name: o.name, material: material(`${f}.material`, o.material), kind: o.kind, shape: null as unknown, normal: undefined, faceNormals: undefined, bounds: undefined };
  switch (o.kind) {
    case 'sphere':
      return { ...base, kind: 'sphere', shape: { center: vec3(`${f}.center`, o.center), radius: num(`${f}.radius`, o.radius, 0) } };
    case 'ellipsoid': {
      const radii = vec3(`${f}.radii`, o.radii);
      radii.forEach((r, i) => num(`${f}.radii[${i}]`, r, 0));
      if (radii.some((r) => r === 0)) {
        notes.push(`${o.name}: a half-axis is zero, so the ellipsoid is flat and is never hit`);
        return null;
      }
      const center = vec3(`${f}.center`, o.center);
      return { ...base, kind: 'ellipsoid', shape: { center, radii }, bounds: { center, radius: Math.max(...radii) } };
    }
    case 'plane': {
      const normal = vec3(`${f}.normal`, o.normal);
      const n = normalize(normal);
      if (n.kind !== 'ok') {
        notes.push(`${o.name}: the normal is the zero vector, so there is no plane`);
        return null;
      }
      return { ...base, kind: 'plane', shape: { normal, d: num(`${f}.d`, o.d) }, normal: unit(normal) };
    }
    case 'polygon': {
      if (!Array.isArray(o.vertices)) fail(`${f}.vertices`, 'must be an array of 3D points');
      const vertices = o.vertices.map((p, i) => vec3(`${f}.vertices[${i}]`, p));
      const n = polygonNormal(vertices);
      if (n.kind !== 'ok') {
        notes.push(`${o.name}: ${n.message}; it is never hit`);
        return null;
      }
      return { ...base, kind: 'polygon', shape: vertices, normal: unit(n.value), bounds: boundingSphere(vertices) };
    }
    case 'polyhedron': {
      if (!Array.isArray(o.vertices) || !Array.isArray(o.faces)) fail(f, 'must have vertices and faces arrays');
      const vertices = o.vertices.map((p, i) => vec3(`${f}.vertices[${i}]`, p));
      const faces = o.faces.map((face, i) => {
        if (!Array.isArray(face)) fail(`${f}.faces[${i}]`, 'must be an array of vertex indices');
        face.forEach((k, j) => { if (!Number.isInteger(k) || k < 0 || k >= vertices.length) fail(`${f}.faces[${i}][${j}]`, `is not a vertex index, got ${String(k)}`); });
        return face;
      });
      const faceNormals: Vec3[] = [];
      for (let i = 0; i < faces.length; i++) {
        const n = faceOutwardNormal(faces[i].map((k) => vertices[k]));
        if (n.kind !== 'ok' || faces.length < 4) {
          notes.push(`${o.name}: ${n.kind !== 'ok' ? `face ${i}: ${n.message}` : 'a closed polyhedron needs at least 4 faces'}; it is never hit`);
          return null;
        }
        faceNormals.push(unit(n.value));
      }
      return { ...base, kind: 'polyhedron', shape: { vertices, faces }, faceNormals, bounds: boundingSphere(vertices) };
    }
    default:
      return fail(`${f}.kind`, `must be sphere, ellipsoid, plane, polygon or polyhedron, got ${String((o as { kind?: unknown }).kind)}`);
  }
}

/**
 * Checks and prepares a scene (see the module comment). The camera frame: `Vz = lookat − eye`,
 * `Vx = Vz × up`, `Vy = Vx × Vz`, normalized (SPEC topic 12).
 */
export function compileScene(scene: TraceScene): CompileResult {
  if (!scene || typeof scene !== 'object') fail('scene', 'must be { camera, lights, objects, sky, ambient }');
  const cam = scene.camera;
  if (!cam || typeof cam !== 'object') fail('scene.camera', 'must be { eye, lookat, up, fov }');
  const eye = vec3('scene.camera.eye', cam.eye);
  const fov = num('scene.camera.fov', cam.fov, 1, 179);
  const axes = viewerAxes(eye, vec3('scene.camera.lookat', cam.lookat), vec3('scene.camera.up', cam.up));
  if (axes.kind !== 'ok') return { kind: 'degenerate', reason: 'camera', message: `the camera has no frame: ${axes.message}` };
  if (!Array.isArray(scene.lights)) fail('scene.lights', 'must be an array');
  scene.lights.forEach((l, i) => {
    vec3(`scene.lights[${i}].position`, l?.position);
    num(`scene.lights[${i}].intensity`, l?.intensity, 0);
  });
  colour('scene.sky', scene.sky);
  num('scene.ambient', scene.ambient, 0, 1);
  if (!Array.isArray(scene.objects)) fail('scene.objects', 'must be an array');
  const notes: string[] = [];
  const objects = scene.objects.map((o, i) => compileObject(o, i, notes)).filter((o): o is CompiledObject => o !== null);
  const u = axes.value.unit;
  const [x, y, z] = [u.x, u.y, u.z].map((a) => doubles(a[0], a[1], a[2]));
  return { kind: 'ok', value: { scene, frame: { eye, x, y, z, tanHalf: Math.tan((fov * Math.PI) / 360) }, objects, notes } };
}

/**
 * The direction of the primary ray through the centre of pixel (px, py) of a width × height
 * image (row 0 at the top): `v = Vz + sx Vx + sy Vy`, `sx, sy` the pixel centre on the image
 * plane at distance 1 (not a unit vector: |v| ≥ 1). Writes it into `out[at … at + 2]`.
 */
export function primaryDirection(frame: CameraFrame, px: number, py: number, width: number, height: number, out: Float64Array, at: number): void {
  const sy = (1 - (2 * (py + 0.5)) / height) * frame.tanHalf;
  const sx = ((2 * (px + 0.5)) / width - 1) * frame.tanHalf * (width / height);
  const { x, y, z } = frame;
  out[at] = z[0] + sx * x[0] + sy * y[0];
  out[at + 1] = z[1] + sx * x[1] + sy * y[1];
  out[at + 2] = z[2] + sx * x[2] + sy * y[2];
}
