// Ray–plane intersection (SPEC topic 21): plane N • P = D through Q, t = (D − N • P0) / (N • v).
import {
  add, dot, intersectRayPlane, planeFromPointNormal, scale, sub,
  type Built, type Plane, type Ray, type RayPlaneResult,
} from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type FormulaLine, type FormulaView } from './types';
import { num, numText, pt, ptText, term, vec, vecText } from './format';
import { planeEquationText } from './lib/apps-util';
import { arrowIf, at, behindPoint, hitPoint, rayDrawables, v3, warn } from './lib/rays-common';
import { LENS_INPUT, LENS_PANELS } from './lib/lens-input';

export interface RayPlaneDemoResult {
  readonly ray: Ray;
  readonly plane: Built<Plane, 'zero-vector'>;
  /** Null when the plane does not exist (N = 0). */
  readonly result: RayPlaneResult | null;
  /** N • P0 and N • v, from the core (for the panel). */
  readonly NP0: number;
  readonly Nv: number;
}

function lines(r: RayPlaneDemoResult, state: { Q: readonly number[]; N: readonly number[] }): FormulaLine[] {
  const { ray, plane, result } = r;
  if (plane.kind !== 'ok') {
    return [{ symbolic: 'D = N \\bullet Q', substituted: `${vec(state.N)} \\bullet ${pt(state.Q)}`, result: '\\text{no plane: } N = 0' }];
  }
  const D = plane.value.d;
  const out: FormulaLine[] = [
    { symbolic: 'D = N \\bullet Q', substituted: `${vec(state.N)} \\bullet ${pt(state.Q)}`, result: `D = ${num(D)}` },
  ];
  if (!result || (result.kind === 'miss' && result.reason === 'degenerate')) return out;
  const frac = `\\dfrac{${num(D)} - ${term(r.NP0)}}{${num(r.Nv)}}`;
  if (result.kind === 'miss' && (result.reason === 'parallel' || result.reason === 'in-plane')) {
    out.push({
      symbolic: 't = \\dfrac{D - N \\bullet P_0}{N \\bullet v}',
      substituted: `N \\bullet v = ${num(r.Nv)},\\ N \\bullet P_0 = ${num(r.NP0)}`,
      result: result.reason === 'in-plane'
        ? 'N \\bullet v = 0,\\ N \\bullet P_0 = D:\\ \\text{the ray lies in the plane}'
        : 'N \\bullet v = 0,\\ N \\bullet P_0 \\ne D:\\ \\text{parallel, no hit}',
    });
    return out;
  }
  const t = result.kind === 'hit' ? result.t : result.reason === 'behind-origin' ? result.t : null;
  if (t === null) return out;
  out.push({
    symbolic: 't = \\dfrac{D - N \\bullet P_0}{N \\bullet v}',
    substituted: frac,
    result: result.kind === 'hit' ? `t = ${num(t)}` : `t = ${num(t)} < 0:\\ \\text{behind } P_0`,
  });
  if (result.kind === 'hit') {
    out.push({
      symbolic: 'P = P_0 + t v',
      substituted: `${pt(ray.origin)} + ${term(t)}\\, ${vec(ray.direction)}`,
      result: `P = ${pt(result.point)}`,
    });
  }
  return out;
}

export default defineDemo<RayPlaneDemoResult>({
  id: 'ray-plane',
  title: 'Ray–plane intersection',
  part: 4,
  topics: [21],
  explanation:
    'The plane through Q with normal N is N • P = D, D = N • Q. Putting the ray P0 + t v into it gives one linear equation, t = (D − N • P0) / (N • v). ' +
    'When N • v = 0 the ray runs parallel to the plane: it either lies in it or never meets it. A negative t means the plane is behind the ray origin.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P0', description: 'ray origin', default: [-2, -1, 4] },
    { kind: 'vector', name: 'v', description: 'ray direction (any length)', default: [1, 0.5, -1], from: 'P0' },
    { kind: 'point', name: 'Q', description: 'a point of the plane', default: [0, 0, 1], color: 'input2' },
    { kind: 'vector', name: 'N', description: 'plane normal (any length)', default: [1, 0, 2], from: 'Q', color: 'input2' },
    LENS_INPUT,
  ],
  panels: LENS_PANELS,
  preset: {
    label: 'Instructive: the plane is behind the ray origin (t < 0)',
    state: { P0: [-2, -1, 4], v: [-1, -0.5, 1], Q: [0, 0, 1], N: [1, 0, 2] },
  },
  tasks: [
    {
      id: 'parallel',
      prompt: 'Tilt v until the ray is parallel to the plane.',
      goals: [{ readout: 'N•v', equals: 0, tol: 0.02, feedback: { off: 'the ray still crosses the plane somewhere' } }],
      lock: ['P0', 'Q', 'N'],
      hints: ['t = (D − N • P0) / (N • v) has no value when N • v = 0.'],
      solution: { v: [2, 0.5, -1] },
    },
    {
      id: 'hit-q',
      prompt: 'Aim the ray so that it hits the plane exactly at Q.',
      goals: [{ readout: 'P', equals: [0, 0, 1], tol: 0.05, feedback: { off: 'the ray hits the plane elsewhere', missing: 'the ray does not hit the plane' } }],
      lock: ['P0', 'Q', 'N'],
      hints: ['The ray P0 + t v passes through Q when v points from P0 to Q.'],
      solution: { v: [2, 1, -3] },
    },
    {
      id: 'behind',
      prompt: 'Turn the ray away, so that the plane is behind P0 (t < 0).',
      goals: [{ readout: 't', max: -0.5, feedback: { high: 'the ray still reaches the plane ahead of P0', missing: 'the ray is parallel to the plane: there is no t at all' } }],
      lock: ['P0', 'Q', 'N'],
      hints: ['t < 0 means that the plane is met only by the line behind the ray origin.'],
      solution: { v: [-1, -0.5, 1] },
    },
  ],
  compute(state) {
    const ray: Ray = { origin: v3(state, 'P0'), direction: v3(state, 'v') };
    const N = v3(state, 'N');
    const plane = planeFromPointNormal(v3(state, 'Q'), N);
    const result = plane.kind === 'ok' ? intersectRayPlane(ray, plane.value) : null;
    return { ray, plane, result, NP0: dot(N, ray.origin), Nv: dot(N, ray.direction) };
  },
  draw(state, r) {
    const Q = v3(state, 'Q');
    const N = v3(state, 'N');
    const res = r.result;
    const out: Drawable[] = [];
    const hitAt = res?.kind === 'hit' ? res.point : res?.kind === 'miss' && res.reason === 'behind-origin' ? at(r.ray, res.t) : null;
    if (r.plane.kind === 'ok') {
      // Centre the patch between Q and the (would-be) hit, so both are on it.
      const center = hitAt ? add(Q, scale(sub(hitAt, Q), 0.5)) : Q;
      out.push({ kind: 'plane', key: 'plane', normal: r.plane.value.normal, d: r.plane.value.d, center, size: 8, color: 'surface', opacity: 0.35 });
    }
    out.push({ kind: 'point', key: 'Q', at: Q, color: 'input2', label: 'Q' });
    out.push(...arrowIf('N', Q, N, 'input2', 'N'));
    const behind = res?.kind === 'miss' && res.reason === 'behind-origin';
    out.push(...rayDrawables(r.ray.origin, r.ray.direction, { showBehind: behind }));
    if (res?.kind === 'hit') out.push(hitPoint('hit', res.point, `hit P (t = ${numText(res.t)})`));
    if (res?.kind === 'miss' && res.reason === 'behind-origin') {
      out.push(behindPoint('behind', at(r.ray, res.t), res.t));
    }
    return out;
  },
  formula(state, r): FormulaView {
    const l = lines(r, { Q: v3(state, 'Q'), N: v3(state, 'N') });
    if (r.plane.kind !== 'ok') return warn(l, r.plane.message);
    if (r.result && r.result.kind === 'miss') return warn(l, r.result.message);
    return { lines: l, tone: 'ok' };
  },
  readouts(_state, r) {
    const res = r.result;
    return {
      D: r.plane.kind === 'ok' ? r.plane.value.d : null,
      'N•P0': r.NP0,
      'N•v': r.Nv,
      t: res?.kind === 'hit' ? res.t : res?.kind === 'miss' && res.reason === 'behind-origin' ? res.t : null,
      P: res?.kind === 'hit' ? res.point : null,
    };
  },
  describe(state, r) {
    const ray = `the ray from P0 ${ptText(r.ray.origin)} along v = ${vecText(r.ray.direction)}`;
    const Ray = `T${ray.slice(1)}`;
    if (r.plane.kind !== 'ok' || !r.result) return `${Ray} has no plane to meet: N is the zero vector, so N • P = D is no plane.`;
    const { normal, d } = r.plane.value;
    const plane = `the plane ${planeEquationText(normal, d)} (through Q ${ptText(v3(state, 'Q'))}, normal N = ${vecText(normal)})`;
    const res = r.result;
    if (res.kind === 'hit') return `${Ray} meets ${plane} at t = (D − N • P0) / (N • v) = ${numText(res.t)}, P = ${ptText(res.point)}.`;
    if (res.reason === 'in-plane') return `${Ray} lies in ${plane}: N • v = 0 and N • P0 = D, so every point of it is on the plane.`;
    if (res.reason === 'parallel') return `${Ray} runs parallel to ${plane} and never meets it: N • v = 0 and N • P0 ≠ D.`;
    if (res.reason === 'behind-origin') {
      return `${plane[0].toUpperCase()}${plane.slice(1)} lies behind ${ray}: t = (D − N • P0) / (N • v) = ${numText(res.t)} < 0, so there is no hit; the ray's line crosses it at ${ptText(at(r.ray, res.t))}.`;
    }
    return `${Ray} meets nothing: ${res.message}.`;
  },
});
