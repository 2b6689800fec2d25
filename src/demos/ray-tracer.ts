// The ray-tracing studio: every operation of the notes working together. The camera's
// viewer axes (topic 12) send a ray through each pixel; the ray–sphere, –ellipsoid, –plane,
// –polygon and –polyhedron intersections (topics 18–24) find what it hits; the outward normal
// (topic 11) shades it, shadow rays test each light, and reflection rays (topic 17) bounce.
//
// The first picture (the scene, the lights, the camera, its frame, the image plane, the picked
// pixel) needs none of the intersection code: the ray tree of the picked pixel comes from
// lib/tracer-trace.ts, which `load` brings in just after the first frame. Only the
// modules imported here are on a deep link's first-frame path.
import type { Vec3 } from '../core/types';
import { add, scale } from '../core/vectors';
import { compileScene, primaryDirection, type CameraFrame, type CompiledScene } from '../trace/compile';
import type { PixelTrace, RayNode, TraceOptions, TraceScene } from '../trace/types';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type FormulaView, type InputSpec } from './types';
import { numText, ptText } from './format';
import { IMAGE_HEIGHT, IMAGE_WIDTH, OBJECT, PICK, SCENE_DEFAULTS, imagePlane, optionsOf, pickedPixel, sceneOf } from './lib/tracer-scene';

/**
 * The tracing code (lib/tracer-trace.ts) once `load` has brought it in: a cache of loaded code,
 * the same for every state (not state itself); null until then, and compute then leaves the ray
 * tree out.
 */
let tracing: typeof import('./lib/tracer-trace') | null = null;

/** Loads the tracing code (once; a failed load is tried again on the next call). */
function loadTracing(): Promise<void> {
  return tracing ? Promise.resolve() : import('./lib/tracer-trace').then((m) => void (tracing = m));
}

export interface RayTracerResult {
  readonly scene: TraceScene;
  readonly options: TraceOptions;
  /** The picked pixel (integer image coordinates, row 0 at the top). */
  readonly pixel: readonly [number, number];
  /** Null when the camera has no frame (lookat = eye, or up along the view): `cameraMessage` says why. */
  readonly compiled: CompiledScene | null;
  readonly cameraMessage: string | null;
  /** The primary ray's direction v through the picked pixel (from the eye), or null without a frame. */
  readonly primary: Vec3 | null;
  /** True while the tracing code is still loading (before `load` resolves): `trace` is null and `nodes` empty. */
  readonly tracing: boolean;
  readonly trace: PixelTrace | null;
  /** The picked pixel's rays: primary, then each reflection (empty while `tracing`). */
  readonly nodes: readonly RayNode[];
  /** The bounce shown (the state's step, at most the last ray of the tree). */
  readonly step: number;
}

const inputs: readonly InputSpec[] = [
  { kind: 'point', name: 'eye', description: 'the camera: where the eye is', default: SCENE_DEFAULTS.eye, color: 'input' },
  { kind: 'point', name: 'lookat', description: 'the point the camera looks at', default: SCENE_DEFAULTS.lookat, color: 'input' },
  { kind: 'vector', name: 'up', description: 'the camera’s rough up direction (drawn at the eye)', default: SCENE_DEFAULTS.up, from: 'eye', color: 'input3' },
  { kind: 'point', name: 'L1', description: 'point light 1', default: SCENE_DEFAULTS.L1, color: 'input2' },
  { kind: 'point', name: 'L2', description: 'point light 2', default: SCENE_DEFAULTS.L2, color: 'input2' },
  { kind: 'point', name: 'C1', description: 'centre of the red sphere', default: SCENE_DEFAULTS.C1, color: 'input3' },
  { kind: 'scalar', name: 'r1', description: 'radius of the red sphere', default: SCENE_DEFAULTS.r1, min: 0.1, max: 3, step: 0.05 },
  { kind: 'point', name: 'C2', description: 'centre of the mirror sphere', default: SCENE_DEFAULTS.C2, color: 'input3' },
  { kind: 'scalar', name: 'r2', description: 'radius of the mirror sphere', default: SCENE_DEFAULTS.r2, min: 0.1, max: 3, step: 0.05 },
  { kind: 'point', name: 'E', description: 'centre of the green ellipsoid', default: SCENE_DEFAULTS.E, color: 'input3' },
  { kind: 'point', name: 'Q', description: 'centre of the yellow pentagon (moves it)', default: SCENE_DEFAULTS.Q, color: 'input3' },
  { kind: 'point', name: 'B', description: 'centre of the blue cube (moves it)', default: SCENE_DEFAULTS.B, color: 'input3' },
  { kind: 'scalar', name: 'depth', description: 'reflection bounces traced after the primary ray (0–4)', default: 2, min: 0, max: 4, step: 1 },
  { kind: 'toggle', name: 'acne', description: 'start secondary rays exactly on the surface (no offset): shows the shadow acne', default: false },
  { kind: 'scalar', name: PICK.x, description: 'picked pixel: column (0 = left)', default: 380, min: 0, max: IMAGE_WIDTH - 1, step: 1 },
  { kind: 'scalar', name: PICK.y, description: 'picked pixel: row (0 = top)', default: 245, min: 0, max: IMAGE_HEIGHT - 1, step: 1 },
  { kind: 'scalar', name: PICK.step, description: 'bounce shown in the picture and the formula (0 = the primary ray)', default: 0, min: 0, max: 4, step: 1 },
];

/** Every input but `keep`: what a task locks. */
const allBut = (...keep: string[]) => inputs.map((i) => i.name).filter((n) => !keep.includes(n));

/**
 * The scene's objects as the three.js view draws them (the traced image shows their materials).
 * Unlabelled: seventeen names over a scene a few units across were unreadable. What labels the
 * 3D view shows, by rule: the picked pixel's ray tree (each hit names its object, the normal, the
 * reflection, the shadow rays), the camera (eye, lookat, the pixel) and the lights the shadow
 * rays go to. An object's name shows where its handle is hovered or focused (its title), and in
 * the formula.
 *
 * Framing: the view zooms to the scene's objects; the lights (here) and the camera (below) are
 * only kept in view, and the ground plane is a backdrop, not framed — framed as a whole, the far
 * lights, the camera in front and the ground's patch left the objects a third of the view.
 */
function sceneDrawables(scene: TraceScene): Drawable[] {
  const out: Drawable[] = [];
  for (const o of scene.objects) {
    const key = `object-${o.id}`;
    const color = o.material.reflectivity >= 0.5 ? 'helper' : 'surface';
    switch (o.kind) {
      case 'plane': out.push({ kind: 'plane', key, normal: o.normal, d: o.d, center: scene.camera.lookat, size: 12, color, opacity: 0.2, frame: false }); break;
      case 'sphere': if (o.radius > 0) out.push({ kind: 'sphere', key, center: o.center, radius: o.radius, color, opacity: 0.45 }); break;
      case 'ellipsoid': out.push({ kind: 'ellipsoid', key, center: o.center, radii: o.radii, color, opacity: 0.45 }); break;
      case 'polygon': out.push({ kind: 'polygon', key, vertices: o.vertices, color, opacity: 0.45 }); break;
      case 'polyhedron': out.push({ kind: 'polyhedron', key, vertices: o.vertices, faces: o.faces, color, opacity: 0.35 }); break;
    }
  }
  scene.lights.forEach((l, i) => out.push({ kind: 'point', key: `light-${i}`, at: l.position, color: 'input2', size: 1.3, label: `L${i + 1}`, frame: 'in-view' }));
  return out;
}

/**
 * The camera: eye, lookat, up, its frame (shortened) and the image plane with the picked pixel on
 * it; all but lookat (in the scene) only kept in view. The up vector and the frame's axes Vx, Vy,
 * Vz are drawn unlabelled (by the rule above; up's handle names it on hover, the formula names
 * the axes).
 */
function cameraDrawables(scene: TraceScene, frame: CameraFrame | null, pixelAt: Vec3 | null, pixel: readonly [number, number]): Drawable[] {
  const { eye, lookat, up } = scene.camera;
  const rig = { frame: 'in-view' } as const;
  const out: Drawable[] = [
    { kind: 'point', key: 'eye', at: eye, color: 'input', label: 'eye', ...rig },
    { kind: 'point', key: 'lookat', at: lookat, color: 'input', label: 'lookat' },
  ];
  if (up.some((x) => x !== 0)) out.push({ kind: 'arrow', key: 'up', from: eye, to: add(eye, up), color: 'input3', ...rig });
  if (!frame) return out;
  const s = 0.5;
  out.push(
    { kind: 'axes', key: 'frame', origin: eye, x: scale(frame.x, s), y: scale(frame.y, s), z: scale(frame.z, s), labels: ['', '', ''], ...rig },
    { kind: 'polygon', key: 'image-plane', vertices: imagePlane(frame), color: 'helper', opacity: 0.15, ...rig },
  );
  if (pixelAt) out.push({ kind: 'point', key: 'pixel', at: pixelAt, color: 'input', size: 0.8, label: `pixel (${pixel[0]}, ${pixel[1]})`, ...rig });
  return out;
}

export default defineDemo<RayTracerResult>({
  id: 'ray-tracer',
  title: 'Ray tracer: every operation together',
  part: 4,
  topics: [11, 12, 17, 18, 19, 20, 21, 22, 23, 24],
  explanation:
    'The notes put to work: a ray P0 + t v from the eye through each pixel (the viewer axes), the nearest of its hits over every object (the intersections), ' +
    'Lambert shading from the outward normal N, a shadow ray toward each light, and on a shiny surface the reflected ray R = L − 2 (L • N) N. ' +
    'The image is traced by the same core, live: click a pixel to see its rays, one bounce at a time.',
  dim: 3,
  view: [1, 0.55, 1.07], // from the front right, above: the camera and its image plane in front, the scene behind
  inputs,
  panels: ['tracer'], // the traced image (src/features/tracer/traced-image-panel.ts)
  preset: {
    label: 'Instructive: shadow acne — without the offset, this pixel’s shadow rays hit the red sphere itself',
    state: { acne: true, px: 238, py: 189 },
  },
  tasks: [
    {
      id: 'out-of-shadow',
      prompt: 'The picked pixel on the mirror sphere is in the shadow of light L2: the blue cube is in the way. Move L2 so that its shadow ray reaches it.',
      goals: [
        { readout: 'L2 blocker', exists: false, feedback: { off: 'the shadow ray toward L2 is still blocked' } },
        { readout: 'L2 lambert', min: 0.01, feedback: { low: 'L2 is behind the surface there (N • L̂ ≤ 0)', missing: 'the pixel sees the sky' } },
      ],
      lock: allBut('L2'),
      hints: ['A point is in shadow when the segment P + s (L2 − P), 0 ≤ s < 1, hits an object.', 'Lift L2 high above the cube, or move it to the camera’s side.'],
      solution: { L2: [2, 7, 5] },
    },
    {
      id: 'mirror-ellipsoid',
      prompt: 'Move the green ellipsoid so that the mirror sphere shows it at the picked pixel: the reflected ray must hit the ellipsoid first.',
      goals: [{ readout: 'bounce object', equals: OBJECT.ellipsoid, tol: 0, feedback: { off: 'the reflected ray hits another object first', missing: 'the reflected ray hits nothing' } }],
      lock: allBut('E'),
      hints: ['The reflected ray R = L − 2 (L • N) N leaves the mirror sphere toward the blue cube.', 'Move the ellipsoid into the path of that ray, over the face of the cube it hits (the ellipsoid may cut into the cube), but clear of the mirror sphere’s own hit point.'],
      solution: { E: [1.57, 0.37, -0.41] },
    },
  ],
  load: loadTracing,
  compute(state) {
    const scene = sceneOf(state);
    const options = optionsOf(state);
    const pixel = pickedPixel(state);
    const c = compileScene(scene);
    const none = { scene, options, pixel, trace: null, nodes: [], step: 0 };
    if (c.kind !== 'ok') return { ...none, compiled: null, cameraMessage: c.message, primary: null, tracing: false };
    const d = new Float64Array(3);
    primaryDirection(c.value.frame, pixel[0], pixel[1], IMAGE_WIDTH, IMAGE_HEIGHT, d, 0);
    const primary: Vec3 = [d[0], d[1], d[2]];
    if (!tracing) return { ...none, compiled: c.value, cameraMessage: null, primary, tracing: true };
    const trace = tracing.tracePixel(c.value, pixel[0], pixel[1], IMAGE_WIDTH, IMAGE_HEIGHT, options);
    const nodes = tracing.rayChain(trace.ray);
    const asked = state[PICK.step];
    const s = typeof asked === 'number' && Number.isFinite(asked) ? Math.round(asked) : 0;
    return { scene, options, pixel, compiled: c.value, cameraMessage: null, primary, tracing: false, trace, nodes, step: Math.max(0, Math.min(nodes.length - 1, s)) };
  },
  draw(_state, r) {
    // The pixel on the image plane at distance 1 is the tip of v (v = Vz + s_x Vx + s_y Vy).
    const pixelAt = r.compiled && r.primary ? add(r.compiled.frame.eye, r.primary) : null;
    return [
      ...sceneDrawables(r.scene),
      ...cameraDrawables(r.scene, r.compiled?.frame ?? null, pixelAt, r.pixel),
      ...(tracing && r.nodes.length ? tracing.treeDrawables(r.scene, r.nodes, r.step) : []),
    ];
  },
  formula(_state, r): FormulaView {
    if (!r.compiled) {
      return {
        lines: [{ symbolic: 'V_z = \\text{lookat} - \\text{eye},\\; V_x = V_z \\times \\text{up},\\; V_y = V_x \\times V_z', result: '\\text{no frame}' }],
        message: `${r.cameraMessage}. No ray can be sent through a pixel: move the eye, lookat or up.`,
        tone: 'warn',
      };
    }
    if (!tracing || r.tracing) return { lines: [], tone: 'ok', message: `Tracing the picked pixel (${r.pixel[0]}, ${r.pixel[1]})…` };
    const lines = tracing.stepLines(r.scene, r.compiled, r.nodes, r.step, r.pixel, r.options);
    const last = r.nodes.length - 1;
    const which = r.step === 0 ? 'the primary ray' : `reflection ${r.step}`;
    const more = r.step < last ? ` Step on to bounce ${r.step + 1} to follow its reflection.` : '';
    return { lines, tone: 'ok', message: `Pixel (${r.pixel[0]}, ${r.pixel[1]}), bounce ${r.step} of ${last}: ${which}.${more}` };
  },
  readouts(_state, r) {
    const n0 = r.nodes[0] ?? null;
    const hit = n0?.hit ?? null;
    const n1 = r.nodes[1] ?? null;
    const light = (i: number) => {
      const s = hit ? n0.shadows[i] : undefined;
      return { lambert: s ? s.lambert : null, blocker: s?.blockedBy ? s.blockedBy.index : null };
    };
    return {
      pixel: [...r.pixel],
      rgba: r.trace ? [...r.trace.rgba] : null,
      v: r.primary,
      object: hit ? hit.index : null,
      t: hit ? hit.t : null,
      P: hit ? hit.point : null,
      N: hit ? hit.normal : null,
      'L1 lambert': light(0).lambert,
      'L1 blocker': light(0).blocker,
      'L2 lambert': light(1).lambert,
      'L2 blocker': light(1).blocker,
      lighting: hit ? n0.lighting : null,
      R: n1 ? n1.direction : null,
      'bounce object': n1?.hit ? n1.hit.index : null,
      'bounce t': n1?.hit ? n1.hit.t : null,
      bounces: r.nodes.length ? r.nodes.length - 1 : null,
    };
  },
  describe(_state, r) {
    const { eye, lookat } = r.scene.camera;
    const camera = `The camera at the eye ${ptText(eye)} looks at ${ptText(lookat)}`;
    if (!r.compiled) return `${camera}, but it has no frame: ${r.cameraMessage}. Nothing can be traced.`;
    if (!tracing || r.tracing) return `${camera}. Tracing the picked pixel (${r.pixel[0]}, ${r.pixel[1]})…`;
    const how = `depth ${r.options.depth}, ${r.options.offsetOrigins ? 'secondary rays offset off the surface' : 'no offset, so shadow acne shows'}`;
    const rgba = r.trace ? r.trace.rgba.slice(0, 3).map((x) => numText(x)).join(', ') : '';
    return `${camera}; the picked pixel (${r.pixel[0]}, ${r.pixel[1]}) is RGB (${rgba}). ${tracing.treeText(r.nodes)} The traced image (${IMAGE_WIDTH} × ${IMAGE_HEIGHT}, ${how}) shows the whole scene.`;
  },
});
