// SPEC topic 12: the viewer's coordinate axes from eye, lookat and up.
import { det3, length, viewerAxes } from '../core';
import type { Built, Vec3, ViewerAxes } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, ptText, vec, vecText } from './format';
import { arrowFrom, okView, v3, warnView } from './lib/apps-util';
import { placeSolid } from './lib/apps-solids';

interface ViewerResult {
  readonly axes: Built<ViewerAxes, 'coincident' | 'zero-vector' | 'parallel'>;
  /** det[Vx; Vy; Vz], when the axes exist. */
  readonly det: number | null;
}

/** The fixed scene the viewer looks at. */
const cube = placeSolid('cube', [0, 0, -4], 0.7);
const CUBE_LABEL_AT: Vec3 = [0, 1.05, -4];
const pyramid = placeSolid('tetrahedron', [2, 0, -5.5], 0.6);
const ball = { center: [-2, 0.3, -5] as Vec3, radius: 0.7 };

function sceneObjects(): Drawable[] {
  return [
    // Named above its top (its centre is the default lookat, named there).
    { kind: 'polyhedron', key: 'scene-cube', vertices: cube.vertices, faces: cube.faces, color: 'surface' },
    { kind: 'label', key: 'scene-cube-label', at: CUBE_LABEL_AT, text: 'cube' },
    { kind: 'polyhedron', key: 'scene-tetra', vertices: pyramid.vertices, faces: pyramid.faces, color: 'input3', opacity: 0.8, label: 'tetrahedron' },
    { kind: 'sphere', key: 'scene-ball', center: ball.center, radius: ball.radius, color: 'input2', opacity: 0.8, label: 'sphere' },
  ];
}

export default defineDemo<ViewerResult>({
  id: 'viewer-axes',
  title: 'Viewer coordinate axes',
  part: 3,
  topics: [12],
  explanation:
    'A camera is placed by three things: where the eye is, the point it looks at, and a rough "up" direction. The view direction Vz = lookat − eye, the sideways axis Vx = Vz × up (to the viewer’s right), and the true up axis Vy = Vx × Vz follow from two cross products. The result is a left-handed frame at the eye; the inset shows what that camera sees.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'eye', description: 'where the viewer stands', default: [3, 2, 2], color: 'input' },
    { kind: 'point', name: 'lookat', description: 'the point the viewer looks at', default: [0, 0, -4], color: 'input2' },
    { kind: 'vector', name: 'up', description: 'the rough up direction (drawn at the eye)', default: [0, 1, 0], from: 'eye', color: 'input3' },
  ],
  preset: {
    label: "Notes' check: eye (0,0,0), lookat (0,0,−1), up (0,1,0) → Vx <1,0,0>, Vy <0,1,0>, Vz <0,0,−1>",
    state: { eye: [0, 0, 0], lookat: [0, 0, -1], up: [0, 1, 0] },
  },
  tasks: [
    {
      id: 'look-down-z',
      prompt: 'Move lookat so that the viewer looks straight down the −z direction.',
      goals: [{ readout: 'unit Vz', equals: [0, 0, -1], tol: 0.02, feedback: { off: 'Vz = lookat − eye does not point along −z yet', missing: 'lookat equals eye, or up is along the view: no frame' } }],
      lock: ['eye', 'up'],
      hints: ['Vz = lookat − eye.', 'Put lookat straight below the eye in z: same x and y.'],
      solution: { lookat: [3, 2, -4] },
    },
    {
      id: 'level',
      prompt: 'Move the eye so that the viewer looks horizontally and its Vy is exactly the world’s up, y.',
      goals: [{ readout: 'unit Vy', equals: [0, 1, 0], tol: 0.02, feedback: { off: 'Vy still leans: the viewer looks up or down', missing: 'no frame: lookat equals eye, or up is along the view' } }],
      lock: ['lookat', 'up'],
      hints: ['Vy = Vx × Vz leans with the viewer: it is the world’s up only when Vz is horizontal.', 'Give the eye the height of lookat (y = 0).'],
      solution: { eye: [3, 0, 2] },
    },
    {
      id: 'degenerate',
      prompt: 'Tilt up until it is parallel to the view direction: the frame breaks down.',
      goals: [{ readout: 'Vx', exists: false, feedback: { off: 'Vx = Vz × up still exists: up is not along the view' } }],
      lock: ['eye', 'lookat'],
      hints: ['Vx = Vz × up is the zero vector when up is parallel to Vz = lookat − eye.'],
      solution: { up: [-3, -2, -6] },
    },
  ],

  compute(state) {
    const axes = viewerAxes(v3(state, 'eye'), v3(state, 'lookat'), v3(state, 'up'));
    return { axes, det: axes.kind === 'ok' ? det3(axes.value.x, axes.value.y, axes.value.z) : null };
  },

  draw(state, r) {
    const eye = v3(state, 'eye');
    const lookat = v3(state, 'lookat');
    const up = v3(state, 'up');
    const out: Drawable[] = [
      ...sceneObjects(),
      { kind: 'point', key: 'eye', at: eye, color: 'input', label: 'eye' },
      { kind: 'point', key: 'lookat', at: lookat, color: 'input2', label: 'lookat' },
      ...arrowFrom(eye, up, { key: 'up', color: 'input3', label: 'up' }),
    ];
    if (r.axes.kind !== 'ok') return out;
    const { unit } = r.axes.value;
    out.push(
      // No label: the frame's Vz says what it is, and a label here would sit in the middle of the inset.
      { kind: 'segment', key: 'sight', from: eye, to: lookat, color: 'helper', dashed: true },
      { kind: 'axes', key: 'viewer', origin: eye, x: unit.x, y: unit.y, z: unit.z, labels: ['Vx', 'Vy', 'Vz'] },
      // The near plane just beyond the unit frame and the up arrow drawn at the eye, which would
      // otherwise fill the inset (the arrowhead of Vz, seen from behind, covers its centre).
      { kind: 'inset-view', key: 'inset', eye, lookat, up, near: Math.max(1.2, 1.1 * length(up)) },
    );
    return out;
  },

  formula(state, r) {
    const eye = v3(state, 'eye');
    const lookat = v3(state, 'lookat');
    const up = v3(state, 'up');
    if (r.axes.kind !== 'ok') {
      return warnView(
        [{ symbolic: 'V_z = \\text{lookat} - \\text{eye},\\; V_x = V_z \\times \\text{up},\\; V_y = V_x \\times V_z', substituted: `V_z = ${vec(lookat)} - ${vec(eye)}` }],
        `${r.axes.message}. The viewer frame is undefined, so no axes and no view are drawn.`,
      );
    }
    const { x, y, z, unit } = r.axes.value;
    const lines: FormulaLine[] = [
      { symbolic: 'V_z = \\text{lookat} - \\text{eye}', substituted: `${vec(lookat)} - ${vec(eye)}`, result: vec(z) },
      { symbolic: 'V_x = V_z \\times \\text{up}', substituted: `${vec(z)} \\times ${vec(up)}`, result: vec(x) },
      { symbolic: 'V_y = V_x \\times V_z', substituted: `${vec(x)} \\times ${vec(z)}`, result: vec(y) },
      {
        symbolic: '\\det[V_x;\\, V_y;\\, V_z]',
        substituted: num(r.det ?? 0),
        result: (r.det ?? 0) < 0 ? '< 0: \\text{ left-handed}' : '\\ge 0',
      },
      {
        symbolic: '\\hat V_x,\\; \\hat V_y,\\; \\hat V_z',
        result: `${vec(unit.x)},\\; ${vec(unit.y)},\\; ${vec(unit.z)}`,
      },
    ];
    return okView(lines);
  },

  readouts(_state, r) {
    const a = r.axes.kind === 'ok' ? r.axes.value : null;
    return {
      Vz: a ? a.z : null,
      Vx: a ? a.x : null,
      Vy: a ? a.y : null,
      'det[Vx; Vy; Vz]': r.det,
      'unit Vx': a ? a.unit.x : null,
      'unit Vy': a ? a.unit.y : null,
      'unit Vz': a ? a.unit.z : null,
    };
  },

  describe(state, r) {
    const eye = ptText(v3(state, 'eye'));
    const lookat = ptText(v3(state, 'lookat'));
    if (r.axes.kind !== 'ok') return `The viewer at the eye ${eye} looking at ${lookat} has no frame: ${r.axes.message}. No axes and no view are drawn.`;
    const { x, y, z } = r.axes.value;
    const det = r.det ?? 0;
    const hand = det < 0 ? `left-handed (det[Vx; Vy; Vz]${numText(det) === '0' ? '' : ` = ${numText(det)}`} < 0)` : `not left-handed (det[Vx; Vy; Vz] = ${numText(det)})`;
    return `The viewer at the eye ${eye} looks at ${lookat}: Vz = lookat − eye = ${vecText(z)}, Vx = Vz × up = ${vecText(x)} to the viewer's right, and Vy = Vx × Vz = ${vecText(y)} the viewer's up. The frame is ${hand}; the inset shows what this camera sees of the cube, the tetrahedron and the sphere.`;
  },
});
