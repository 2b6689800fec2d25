// Ray–convex polyhedron intersection (SPEC topic 24): cross every face plane, keep the points
// inside the polyhedron (topic 16), the smallest t ≥ 0 wins; only front faces can be hit first.
import {
  intersectRayPolyhedron, length, pointAt, pointInConvexPolyhedron, sub,
  type FaceCrossing, type Polyhedron, type Ray, type RayPolyhedronResult, type Vec3,
} from '../core';
import type { ColorName, Drawable } from '../scene/drawables';
import { defineDemo, type FormulaLine, type FormulaView } from './types';
import { num, numText, pt, ptText, vecText } from './format';
import { hitPoint, rayDrawables, scalar, v3, warn } from './lib/rays-common';
import { solidOf, solids } from './lib/rays-polyhedra';

/** One face plane's crossing as a candidate hit. */
interface Candidate {
  readonly face: number;
  readonly front: boolean;
  readonly t: number;
  readonly point: Vec3;
  /** On the polyhedron (inside or on its boundary, core topic 16 test). */
  readonly inside: boolean;
}

export interface RayPolyhedronDemoResult {
  readonly ray: Ray;
  readonly shape: string;
  readonly center: Vec3;
  readonly size: number;
  readonly polyhedron: Polyhedron;
  readonly result: RayPolyhedronResult;
  readonly faces: readonly FaceCrossing[];
  readonly candidates: readonly Candidate[];
}

function candidatesOf(ray: Ray, poly: Polyhedron, faces: readonly FaceCrossing[]): Candidate[] {
  const out: Candidate[] = [];
  for (const f of faces) {
    // A non-finite t (a subnormal v can overflow it, see the report on the core) has no point.
    if (f.t === undefined || !Number.isFinite(f.t)) continue;
    const point = pointAt(ray, f.t);
    if (!point.every(Number.isFinite)) continue;
    const test = pointInConvexPolyhedron(point, poly);
    out.push({ face: f.face, front: f.front, t: f.t, point, inside: test.kind === 'inside' });
  }
  return out;
}

function lines(r: RayPolyhedronDemoResult): FormulaLine[] {
  const res = r.result;
  if (res.kind === 'miss' && res.reason === 'degenerate') {
    return [{ symbolic: 't_i = \\dfrac{n_i \\bullet p_i - n_i \\bullet P_0}{n_i \\bullet v}', result: '\\text{not computed}' }];
  }
  const crossing = r.faces.map((f) => (f.t === undefined ? `t_{${f.face}}: \\parallel` : `t_{${f.face}} = {${num(f.t)}}${f.front ? '^{\\text{front}}' : ''}`));
  const front = r.faces.filter((f) => f.front).map((f) => f.face);
  const out: FormulaLine[] = [
    {
      symbolic: 't_i = \\dfrac{n_i \\bullet p_i - n_i \\bullet P_0}{n_i \\bullet v},\\quad \\text{front: } n_i \\bullet v < 0',
      substituted: crossing.join(',\\ '),
      result: `\\text{front faces: } ${front.length ? front.join(', ') : '\\text{none}'}`,
    },
  ];
  const kept = r.candidates.filter((c) => c.inside);
  out.push({
    symbolic: '\\text{keep } P_i = P_0 + t_i v \\text{ with } n_j \\bullet P_i \\le n_j \\bullet p_j \\ \\forall j',
    // A ✓ marks a point on the solid the ray reaches; one behind P0 (t < 0) is on the solid but no hit.
    substituted: kept.length
      ? kept.map((c) => `t_{${c.face}} = ${num(c.t)}\\ ${c.t < 0 ? '(\\text{behind } P_0)' : '\\checkmark'}`).join(',\\ ')
      : '\\text{no face point is inside}',
    result: res.kind === 'hit'
      ? `t \\in [${num(res.interval[0])}, ${num(res.interval[1])}]\\ \\text{inside}`
      : '\\text{no candidate}',
  });
  if (res.kind === 'hit') {
    out.push({
      symbolic: 't = \\min \\{ t_i \\ge 0 : P_i \\text{ inside} \\}',
      substituted: res.inside ? 'P_0 \\text{ is inside: the exit point}' : `\\text{entry through front face } ${res.face}`,
      result: `t = ${num(res.t)},\\ P = ${pt(res.point)}\\ (\\text{face } ${res.face})`,
    });
  } else if (res.reason === 'behind-origin') {
    out.push({ symbolic: 't = \\min \\{ t_i \\ge 0 : P_i \\text{ inside} \\}', result: '\\text{every inside } t_i < 0:\\ \\text{behind } P_0' });
  }
  return out;
}

/**
 * A face plane's crossing: its t (as in the formula panel), whether the face is a front or a
 * back face, and ✓ when the point is on the solid, ✗ when not — in words and marks, not colour
 * alone. A crossing behind P0 is never ticked: it is on the ray's line, not on the ray.
 */
function candidateDrawable(c: Candidate): Drawable {
  const behind = c.t < 0;
  const color: ColorName = c.inside ? 'ok' : 'bad';
  const label = behind
    ? `t${c.face} = ${numText(c.t)} (behind P0)`
    : `t${c.face} = ${numText(c.t)} ${c.front ? 'front' : 'back'} ${c.inside ? '✓' : '✗'}`;
  return { kind: 'point', key: `candidate-${c.face}`, at: c.point, color, label, size: 0.8, opacity: behind || !c.inside ? 0.45 : 0.9, dashed: behind };
}

export default defineDemo<RayPolyhedronDemoResult>({
  id: 'ray-polyhedron',
  title: 'Ray–convex polyhedron intersection',
  part: 4,
  topics: [24],
  explanation:
    "The ray meets the plane of every face somewhere; only the crossing points that also lie inside the polyhedron are on its surface, and the smallest such t ≥ 0 is the hit. " +
    'A ray coming from outside can enter only through a front face, one whose outward normal points against the ray (n • v < 0). ' +
    'When P0 is inside, the first surface point along the ray is where it leaves.',
  dim: 3,
  inputs: [
    { kind: 'choice', name: 'shape', description: 'the convex polyhedron', default: 'cube', options: solids },
    { kind: 'point', name: 'C', description: 'centre of the polyhedron', default: [0, 0, 0], color: 'input2' },
    { kind: 'scalar', name: 'size', description: 'size of the polyhedron', default: 1.5, min: 0.2, max: 4, step: 0.1 },
    { kind: 'point', name: 'P0', description: 'ray origin', default: [-5, 1, 2] },
    { kind: 'vector', name: 'v', description: 'ray direction (any length)', default: [2, -0.2, -0.6], from: 'P0' },
  ],
  preset: {
    label: 'Instructive: the ray starts inside the cube — the hit is the exit point t = 2; the entry t = −4 lies behind P0',
    // v ends inside the cube, short of the exit point (so their labels do not sit on each other).
    state: { shape: 'cube', C: [0, 0, 0], size: 1.5, P0: [0.5, 0.5, 0], v: [0.5, 0.25, 0.125] },
    view: [-0.3, 0.5, 1], // across the ray (the default view looks 30° off along it: P0, v and the exit crowd)
  },
  tasks: [
    {
      id: 'miss',
      prompt: 'Aim the ray so that it misses the cube.',
      goals: [{ readout: 't', exists: false, feedback: { off: 'the ray still hits the cube' } }],
      lock: ['shape', 'C', 'size', 'P0'],
      hints: ['Only front faces (N • v < 0) can be hit first: turn v until no face plane crossing lies on the cube.'],
      solution: { v: [2, 2, 0] },
    },
    {
      id: 'face-centre',
      prompt: 'Aim the ray at the centre of the cube’s left face, (−1.5, 0, 0).',
      goals: [{ readout: 'P', equals: [-1.5, 0, 0], tol: 0.05, feedback: { off: 'the ray hits the cube elsewhere', missing: 'the ray misses the cube' } }],
      lock: ['shape', 'C', 'size', 'P0'],
      hints: ['The hit point is P0 + t v: point v from P0 toward the target.'],
      solution: { v: [3.5, -1, -2] },
    },
    {
      id: 'top',
      prompt: 'Aim the ray so that it enters the cube through its top face (the face with outward normal +z).',
      goals: [{ readout: 'face', equals: 5, feedback: { off: 'the ray enters through another face', missing: 'the ray misses the cube' } }],
      lock: ['shape', 'C', 'size', 'P0'],
      hints: ['P0 is above the top face (z = 2 > 1.5): the ray has to come down onto it, slowly.'],
      solution: { v: [2, 0, -0.2] },
    },
  ],
  compute(state) {
    const ray: Ray = { origin: v3(state, 'P0'), direction: v3(state, 'v') };
    const center = v3(state, 'C');
    const size = scalar(state, 'size');
    const shape = solids.some((s) => s.value === state.shape) ? String(state.shape) : 'cube';
    const polyhedron = solidOf(shape, center, size);
    const result = intersectRayPolyhedron(ray, polyhedron);
    const faces = 'faces' in result ? result.faces : [];
    return { ray, shape, center, size, polyhedron, result, faces, candidates: candidatesOf(ray, polyhedron, faces) };
  },
  draw(_state, r) {
    const res = r.result;
    const out: Drawable[] = [];
    if (r.size > 1e-9) {
      const faceColors = r.polyhedron.faces.map((_, i): ColorName | undefined => {
        if (res.kind === 'hit' && res.face === i) return 'result';
        return r.faces.find((f) => f.face === i)?.front ? 'input3' : undefined;
      });
      // No label: its name is in the panel, and a label at its centre sits under the hit labels.
      out.push({ kind: 'polyhedron', key: 'polyhedron', vertices: r.polyhedron.vertices, faces: r.polyhedron.faces, faceColors, color: 'surface', opacity: 0.35 });
    }
    out.push({ kind: 'point', key: 'C', at: r.center, color: 'input2', label: 'C' });
    const behind = res.kind === 'miss' && res.reason === 'behind-origin';
    out.push(...rayDrawables(r.ray.origin, r.ray.direction, { showBehind: behind || (res.kind === 'hit' && res.inside) }));
    // Candidates near the solid only (a plane nearly parallel to the ray crosses it far away, and
    // framing those would shrink the solid to a few pixels under a heap of labels: within twice
    // the solid's circumscribed radius), and behind P0 only those on the solid (the rest are
    // neither on the ray nor on the solid; they are in the panel).
    const reach = 2 * Math.sqrt(3) * Math.abs(r.size);
    for (const c of r.candidates) {
      if (res.kind === 'hit' && c.face === res.face && c.inside) continue;
      if (c.t < 0 && !c.inside) continue;
      if (length(sub(c.point, r.center)) > reach) continue;
      out.push(candidateDrawable(c));
    }
    if (res.kind === 'hit') {
      out.push(hitPoint('hit', res.point, res.inside ? `exit t${res.face} = ${numText(res.t)} (P0 inside)` : `hit t${res.face} = ${numText(res.t)}`));
    }
    return out;
  },
  formula(_state, r): FormulaView {
    const l = lines(r);
    if (r.result.kind === 'miss') return warn(l, r.result.message);
    return { lines: l, tone: 'ok' };
  },
  readouts(_state, r) {
    const res = r.result;
    const hit = res.kind === 'hit' ? res : null;
    return {
      t: hit ? hit.t : null,
      P: hit ? hit.point : null,
      face: hit ? hit.face : null,
      interval: hit ? hit.interval : null,
      'front faces': r.faces.length ? r.faces.filter((f) => f.front).map((f) => f.face) : null,
      'inside t_i': r.faces.length ? r.candidates.filter((c) => c.inside).map((c) => c.t) : null,
    };
  },
  describe(_state, r) {
    const ray = `the ray from P0 ${ptText(r.ray.origin)} along v = ${vecText(r.ray.direction)}`;
    const Ray = `T${ray.slice(1)}`;
    const solid = `the ${r.shape} (centre C ${ptText(r.center)}, size ${numText(r.size)})`;
    const res = r.result;
    if (res.kind === 'hit' && res.inside) {
      return `${Ray} starts inside ${solid} and leaves it through face ${res.face} at t = ${numText(res.t)}, P = ${ptText(res.point)}; the face plane where its line enters lies behind P0, at t = ${numText(res.interval[0])}.`;
    }
    if (res.kind === 'hit') {
      return `${Ray} enters ${solid} through the front face ${res.face} at t = ${numText(res.t)}, P = ${ptText(res.point)}, and leaves it at t = ${numText(res.interval[1])}.`;
    }
    if (res.reason === 'behind-origin') return `${solid[0].toUpperCase()}${solid.slice(1)} lies behind ${ray}: every face point on it has t < 0, so there is no hit.`;
    if (res.reason === 'outside') return `${Ray} passes ${solid} by: it crosses every face plane outside the solid, so there is no hit.`;
    return `${Ray} meets nothing: ${res.message}.`;
  },
});
