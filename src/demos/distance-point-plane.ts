// SPEC topic 14: the (signed) distance from a point to a plane.
import {
  add, closestPointOnPlane, distancePointPlane, dot, lengthSquared, planeFromPointNormal, projectOnto,
  signedDistancePointPlane, vectorBetween,
} from '../core';
import type { Built, Plane, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, ptText, sqrtText, term, vec, vecText } from './format';
import { arrowFrom, okView, planeEquationTeX, planeEquationText, sqrtTeX, v3, warnView } from './lib/apps-util';

interface DistancePlaneResult {
  readonly plane: Built<Plane, 'zero-vector'>;
  /** p − a. */
  readonly w: Vec3;
  /** proj_N (p − a). */
  readonly proj: Vec3 | null;
  readonly signed: number | null;
  readonly dist: number | null;
  readonly foot: Vec3 | null;
}

function sideText(signed: number): string {
  if (signed > 0) return `p is on the side N points to (signed distance ${numText(signed)} > 0)`;
  if (signed < 0) return `p is on the side opposite to N (signed distance ${numText(signed)} < 0)`;
  return 'p lies in the plane (signed distance 0)';
}

export default defineDemo<DistancePlaneResult>({
  id: 'distance-point-plane',
  title: 'Distance from a point to a plane',
  part: 3,
  topics: [14],
  explanation:
    'A plane is fixed by one of its points a and a normal N, so its equation is N • P = D with D = N • a. Project the arrow p − a onto N: the length of that projection is how far p is from the plane, (N • p − D) / |N|. Keeping the sign tells which side p is on — positive on the side N points to.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'a', description: 'a point of the plane', default: [1, 0, 1], color: 'input' },
    // Not along the default view (an N pointing at the camera hides the distance, measured along N).
    { kind: 'vector', name: 'N', description: 'the plane normal (need not be a unit vector)', default: [1, 2, 0], from: 'a', color: 'input' },
    { kind: 'point', name: 'p', description: 'the point whose distance we want', default: [2, 3, 2], color: 'input2' },
  ],
  preset: {
    label: 'Instructive: N = <1, 2, 2>, D = 1, p = (2, 3, 4): N • p − D = 15, but |N| = 3, so dist = 5',
    state: { a: [1, 0, 0], N: [1, 2, 2], p: [2, 3, 4] },
    view: [-0.42, 0.34, 0.84], // N = <1, 2, 2> at 50° to the view: the plane and the distance along N both show
  },
  tasks: [
    {
      id: 'distance-two',
      prompt: 'Put p at distance 2 from the plane.',
      goals: [{ readout: 'dist', equals: 2, tol: 0.05, feedback: { low: 'p is too close to the plane', high: 'p is too far from the plane' } }],
      lock: ['a', 'N'],
      hints: ['dist = |N • p − D| / |N|: the length of the projection of p − a onto N.', 'Move p along N: sliding it parallel to the plane does not change the distance.'],
      solution: { p: [1.4944, 1.9889, 2] },
    },
    {
      id: 'other-side',
      prompt: 'Move p to the other side of the plane, the side N points away from.',
      goals: [{ readout: 'signed dist', max: -0.5, feedback: { high: 'p is still on the side N points to, or too close to the plane' } }],
      lock: ['a', 'N'],
      hints: ['The signed distance (N • p − D) / |N| is positive on the side N points to.'],
      solution: { p: [0, -1, 2] },
    },
    {
      id: 'in-plane',
      prompt: 'Drag p into the plane.',
      goals: [{ readout: 'dist', equals: 0, tol: 0.05, feedback: { off: 'p is not in the plane yet' } }],
      lock: ['a', 'N'],
      hints: ['p is in the plane when N • p = D.', 'The foot of the perpendicular from p is in the plane.'],
      solution: { p: [0.6, 0.2, 2] },
    },
  ],

  compute(state) {
    const a = v3(state, 'a');
    const N = v3(state, 'N');
    const p = v3(state, 'p');
    const plane = planeFromPointNormal(a, N);
    const w = vectorBetween(a, p);
    if (plane.kind !== 'ok') return { plane, w, proj: null, signed: null, dist: null, foot: null };
    const proj = projectOnto(w, N);
    const signed = signedDistancePointPlane(p, plane.value);
    const dist = distancePointPlane(p, plane.value);
    const foot = closestPointOnPlane(p, plane.value);
    return {
      plane,
      w,
      proj: proj.kind === 'ok' ? proj.value : null,
      signed: signed.kind === 'ok' ? signed.value : null,
      dist: dist.kind === 'ok' ? dist.value : null,
      foot: foot.kind === 'ok' ? foot.value : null,
    };
  },

  draw(state, r) {
    const a = v3(state, 'a');
    const N = v3(state, 'N');
    const p = v3(state, 'p');
    const out: Drawable[] = [
      { kind: 'point', key: 'a', at: a, color: 'input', label: 'a' },
      { kind: 'point', key: 'p', at: p, color: 'input2', label: 'p' },
      ...arrowFrom(a, r.w, { key: 'w', color: 'input2', dashed: true, label: 'p − a' }),
    ];
    if (r.plane.kind !== 'ok' || r.proj === null || r.foot === null || r.signed === null) return out;
    const tip = add(a, r.proj);
    out.push(
      { kind: 'plane', key: 'plane', normal: N, d: r.plane.value.d, center: a, size: 6, color: 'surface', opacity: 0.3, label: 'N • P = D' },
      ...arrowFrom(a, N, { key: 'N', color: 'input', label: 'N' }),
      ...arrowFrom(a, r.proj, { key: 'proj', color: 'result', label: 'proj_N (p − a)' }),
    );
    if (r.signed !== 0) {
      out.push(
        { kind: 'segment', key: 'drop', from: p, to: r.foot, color: 'result', dashed: true, label: `dist = ${numText(Math.abs(r.signed))}` },
        { kind: 'point', key: 'foot', at: r.foot, color: 'hit', label: 'nearest point of the plane' },
        { kind: 'segment', key: 'across', from: tip, to: p, color: 'helper', dashed: true },
      );
      const across = vectorBetween(tip, p);
      if (lengthSquared(across) > 0) out.push({ kind: 'right-angle', key: 'perp', at: tip, u: vectorBetween(tip, a), v: across, size: 0.25, color: 'helper' });
    }
    return out;
  },

  formula(state, r) {
    const a = v3(state, 'a');
    const N = v3(state, 'N');
    const p = v3(state, 'p');
    if (r.plane.kind !== 'ok' || r.signed === null || r.dist === null || r.proj === null) {
      const why = r.plane.kind !== 'ok' ? r.plane.message : 'there is no plane';
      return warnView(
        [{ symbolic: 'D = N \\bullet a', substituted: `${vec(N)} \\bullet ${vec(a)}`, result: '\\text{no plane}' }],
        `${why}: with N = 0 there is no plane, no side and no distance (|N| = 0 in the denominator).`,
      );
    }
    const D = r.plane.value.d;
    const lines: FormulaLine[] = [
      { symbolic: 'D = N \\bullet a', substituted: `${vec(N)} \\bullet ${vec(a)}`, result: `${num(D)}:\\; ${planeEquationTeX(N, D)}` },
      {
        symbolic: '\\text{signed dist} = \\dfrac{A p_1 + B p_2 + C p_3 - D}{\\sqrt{A^2 + B^2 + C^2}}',
        substituted: `\\dfrac{${term(N[0])} \\cdot ${term(p[0])} + ${term(N[1])} \\cdot ${term(p[1])} + ${term(N[2])} \\cdot ${term(p[2])} - ${term(D)}}{${sqrtTeX(lengthSquared(N))}} = \\dfrac{${num(dot(N, p) - D)}}{${sqrtTeX(lengthSquared(N))}}`,
        result: num(r.signed),
      },
      { symbolic: '\\text{dist} = |\\text{signed dist}|', result: num(r.dist) },
      {
        symbolic: '\\text{proj}_N (p - a) = \\dfrac{(p - a) \\bullet N}{|N|^2}\\, N',
        substituted: `\\dfrac{${num(dot(r.w, N))}}{${num(lengthSquared(N))}}\\, ${vec(N)}`,
        result: vec(r.proj),
      },
    ];
    return okView(lines, `${sideText(r.signed)}.`);
  },

  readouts(state, r) {
    const ok = r.plane.kind === 'ok';
    return {
      D: ok ? r.plane.value.d : null,
      'N • p': ok ? dot(v3(state, 'N'), v3(state, 'p')) : null,
      'p − a': r.w,
      'proj_N (p − a)': r.proj,
      'signed dist': r.signed,
      dist: r.dist,
      foot: r.foot,
    };
  },

  describe(state, r) {
    const a = v3(state, 'a');
    const N = v3(state, 'N');
    const p = `The point p ${ptText(v3(state, 'p'))}`;
    if (r.plane.kind !== 'ok' || r.signed === null || r.dist === null) {
      return `${p} has no distance to a plane here: N is the zero vector, so there is no plane, no side and no distance (|N| = 0 in the denominator).`;
    }
    const D = r.plane.value.d;
    const plane = `the plane ${planeEquationText(N, D)} (through a ${ptText(a)}, normal N = ${vecText(N)})`;
    if (r.signed === 0) return `${p} lies in ${plane}: N • p − D = 0, so its distance is 0.`;
    const side = r.signed > 0 ? 'on the side N points to' : 'on the side opposite to N';
    const foot = r.foot ? ` Its nearest point of the plane is ${ptText(r.foot)}.` : '';
    return `${p} is ${numText(r.dist)} from ${plane}, ${side}: (N • p − D) / |N| = ${numText(dot(N, v3(state, 'p')) - D)} / ${sqrtText(lengthSquared(N), false)} = ${numText(r.signed)}.${foot}`;
  },
});
