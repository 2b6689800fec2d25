/**
 * The ray-tracer demo's scene: the tracer's default scene (src/trace DEFAULT_SCENE —
 * a ground plane, two spheres, an ellipsoid, a convex pentagon, a cube, two point lights, a
 * camera) with the parts a person drags taken from the demo's state: the camera (eye, lookat,
 * up; SPEC topic 12), the lights, the spheres' centres and radii, the ellipsoid's centre, and
 * the pentagon and the cube moved as a whole by their centres. In the default state the scene
 * is DEFAULT_SCENE itself, number for number.
 */
import { add, scale, sub } from '../../core/vectors';
import type { Vec3 } from '../../core/types';
import type { CameraFrame } from '../../trace/compile';
import { DEFAULT_SCENE } from '../../trace/default-scene';
import {
  DEFAULT_OPTIONS,
  type EllipsoidObject, type PolygonObject, type PolyhedronObject, type SceneObject, type SphereObject, type TraceOptions, type TraceScene,
} from '../../trace/types';
import type { DemoState } from '../types';

/** The traced image's size: the picked pixel's coordinates are in this image (row 0 at the top). */
export const IMAGE_WIDTH = 640;
export const IMAGE_HEIGHT = 480;

/** The state keys of the picked pixel and of the bounce shown (the traced-image panel sets them). */
export const PICK = { x: 'px', y: 'py', step: 'step' } as const;

/** The indices of the scene's objects (also the object-id buffer's values). */
export const OBJECT = { ground: 0, sphere1: 1, sphere2: 2, ellipsoid: 3, pentagon: 4, cube: 5 } as const;

function objectOf<K extends SceneObject['kind']>(index: number, kind: K): Extract<SceneObject, { kind: K }> {
  const o = DEFAULT_SCENE.objects[index];
  if (o.kind !== kind) throw new Error(`tracer-scene: DEFAULT_SCENE.objects[${index}] is a ${o.kind}, not a ${kind}`);
  return o as Extract<SceneObject, { kind: K }>;
}

const sphere1 = objectOf(OBJECT.sphere1, 'sphere');
const sphere2 = objectOf(OBJECT.sphere2, 'sphere');
const ellipsoid = objectOf(OBJECT.ellipsoid, 'ellipsoid');
const pentagon = objectOf(OBJECT.pentagon, 'polygon');
const cube = objectOf(OBJECT.cube, 'polyhedron');

/** Where the pentagon's and the cube's centres are in DEFAULT_SCENE (the state moves them from there). */
export const PENTAGON_CENTRE: Vec3 = [-2.2, 1.15, -1.4];
export const CUBE_CENTRE: Vec3 = [1.9, 0.75, -0.6];

/** The state's defaults: DEFAULT_SCENE's camera, lights and object positions. */
export const SCENE_DEFAULTS = {
  eye: DEFAULT_SCENE.camera.eye,
  lookat: DEFAULT_SCENE.camera.lookat,
  up: DEFAULT_SCENE.camera.up,
  L1: DEFAULT_SCENE.lights[0].position,
  L2: DEFAULT_SCENE.lights[1].position,
  C1: sphere1.center,
  r1: sphere1.radius,
  C2: sphere2.center,
  r2: sphere2.radius,
  E: ellipsoid.center,
  Q: PENTAGON_CENTRE,
  B: CUBE_CENTRE,
} as const;

const v3 = (state: DemoState, key: keyof typeof SCENE_DEFAULTS): Vec3 => (state[key] ?? SCENE_DEFAULTS[key]) as unknown as Vec3;
const radius = (state: DemoState, key: 'r1' | 'r2'): number => {
  const r = state[key];
  return typeof r === 'number' && Number.isFinite(r) ? Math.max(0, r) : SCENE_DEFAULTS[key];
};

/** Every vertex moved by `shift` (the vertices themselves when it is zero, so the default scene is exact). */
function moved(vertices: readonly Vec3[], shift: Vec3): Vec3[] {
  return shift.every((x) => x === 0) ? [...vertices] : vertices.map((p) => add(p, shift));
}

/** The scene the state describes (see the module comment). */
export function sceneOf(state: DemoState): TraceScene {
  const objects: SceneObject[] = [...DEFAULT_SCENE.objects];
  objects[OBJECT.sphere1] = { ...sphere1, center: v3(state, 'C1'), radius: radius(state, 'r1') } satisfies SphereObject;
  objects[OBJECT.sphere2] = { ...sphere2, center: v3(state, 'C2'), radius: radius(state, 'r2') } satisfies SphereObject;
  objects[OBJECT.ellipsoid] = { ...ellipsoid, center: v3(state, 'E') } satisfies EllipsoidObject;
  objects[OBJECT.pentagon] = { ...pentagon, vertices: moved(pentagon.vertices, sub(v3(state, 'Q'), PENTAGON_CENTRE)) } satisfies PolygonObject;
  objects[OBJECT.cube] = { ...cube, vertices: moved(cube.vertices, sub(v3(state, 'B'), CUBE_CENTRE)) } satisfies PolyhedronObject;
  return {
    ...DEFAULT_SCENE,
    camera: { ...DEFAULT_SCENE.camera, eye: v3(state, 'eye'), lookat: v3(state, 'lookat'), up: v3(state, 'up') },
    lights: [
      { ...DEFAULT_SCENE.lights[0], position: v3(state, 'L1') },
      { ...DEFAULT_SCENE.lights[1], position: v3(state, 'L2') },
    ],
    objects,
  };
}

/** The tracing options the state asks for: its depth (0 … 4), shadows, and offset origins unless `acne` is on. */
export function optionsOf(state: DemoState): TraceOptions {
  const d = state.depth;
  const depth = typeof d === 'number' && Number.isFinite(d) ? Math.max(0, Math.min(4, Math.round(d))) : DEFAULT_OPTIONS.depth;
  return { depth, shadows: true, offsetOrigins: state.acne !== true };
}

/** The picked pixel of the state, as integer coordinates inside the image. */
export function pickedPixel(state: DemoState): readonly [number, number] {
  const at = (v: unknown, size: number) => (typeof v === 'number' && Number.isFinite(v) ? Math.max(0, Math.min(size - 1, Math.round(v))) : 0);
  return [at(state[PICK.x], IMAGE_WIDTH), at(state[PICK.y], IMAGE_HEIGHT)];
}

/** The four corners of the image plane at distance 1 in front of the eye (top left, top right, bottom right, bottom left). */
export function imagePlane(frame: CameraFrame): Vec3[] {
  const h = frame.tanHalf, w = h * (IMAGE_WIDTH / IMAGE_HEIGHT);
  const c = add(frame.eye, frame.z);
  return [[-w, h], [w, h], [w, -h], [-w, -h]].map(([a, b]) => add(c, add(scale(frame.x, a), scale(frame.y, b))));
}
