// SPEC topic 2: points and vectors. A point has a position; a vector only a direction and a
// length, so <2, 3> can be drawn from anywhere. Two draggable points give the vector between them.
import { add, length, lengthSquared, normalize, vectorBetween } from '../core';
import type { Built, Vec } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { num, ptText, sqrtExact, sqrtText, term, vec, vecText } from './format';
import { isZero, squareSum, sqrtTex, vecOf } from './lib/ops-util';

/** Other start points the same vector v is drawn from. */
const STARTS: readonly Vec[] = [[-5, 1], [-4, -4], [3, -4]];

interface Result {
  readonly v: Vec;
  readonly P: Vec;
  readonly Q: Vec;
  /** The vector from P to Q. */
  readonly w: Vec;
  readonly lenV: number;
  readonly lenW: number;
  readonly lenW2: number;
  readonly lenV2: number;
  readonly unit: Built<Vec, 'zero-vector'>;
}

export default defineDemo<Result>({
  id: 'points-vectors',
  title: 'Points and vectors',
  part: 1,
  topics: [2],
  explanation:
    'The point (2, 3) is a place; the vector ⟨2, 3⟩ is a step "2 right, 3 up" and means the same step wherever it ' +
    'starts, so its faint copies are all equal to v. Drag P and Q: the vector from P to Q is Q − P, its length ' +
    'comes from Pythagoras, and dividing by that length gives the unit vector u, which points the same way with ' +
    'length 1. When P = Q the vector is zero and has no direction, so there is no unit vector.',
  dim: 2,
  inputs: [
    { name: 'v', description: 'a vector, also drawn from other start points', kind: 'vector', default: [2, 3] },
    { name: 'P', description: 'start point', kind: 'point', default: [1, -1], color: 'input2' },
    { name: 'Q', description: 'end point', kind: 'point', default: [4, 3], color: 'input3' },
  ],
  // Q − P = ⟨2, 3⟩ from P = (1, −1): the same vector as v, drawn from another start (at the origin
  // it would hide v and its point (2, 3) under Q − P).
  preset: { label: "Notes' example: |⟨2, 3⟩| = √13 (v, and Q − P from P = (1, −1) to Q = (3, 2))", state: { v: [2, 3], P: [1, -1], Q: [3, 2] } },
  tasks: [
    {
      id: 'same-vector',
      prompt: 'Move Q so that the vector from P to Q is the vector v = <2, 3>.',
      goals: [{ readout: 'Q − P', equals: [2, 3], tol: 0.05, feedback: { off: 'Q − P is not <2, 3> yet' } }],
      lock: ['v', 'P'],
      hints: ['The vector from (x1, y1) to (x2, y2) is <x2 − x1, y2 − y1>.', 'Walk from P two to the right and three up.'],
      solution: { Q: [3, 2] },
    },
    {
      id: 'unit-x',
      prompt: 'Move Q so that the unit vector u of Q − P is i = <1, 0>.',
      goals: [{ readout: 'u', equals: [1, 0], tol: 0.02, feedback: { off: 'u does not point along the x axis yet' } }],
      lock: ['v', 'P'],
      hints: ['u = (Q − P) / |Q − P| keeps only the direction: any Q straight to the right of P will do.'],
      solution: { Q: [4, -1] },
    },
    {
      id: 'length-five',
      prompt: 'Drag v until its length is |v| = 5.',
      goals: [{ readout: '|v|', equals: 5, tol: 0.05, feedback: { low: 'v is too short', high: 'v is too long' } }],
      lock: ['P', 'Q'],
      hints: ['|v| = sqrt(v1² + v2²).', 'A 3–4–5 right triangle: <3, 4> has length 5.'],
      solution: { v: [3, 4] },
    },
  ],

  compute(state): Result {
    const v = vecOf(state, 'v');
    const P = vecOf(state, 'P');
    const Q = vecOf(state, 'Q');
    const w = vectorBetween(P, Q);
    return {
      v, P, Q, w,
      lenV: length(v), lenV2: lengthSquared(v),
      lenW: length(w), lenW2: lengthSquared(w),
      unit: normalize(w),
    };
  },

  draw(_state, r): readonly Drawable[] {
    const out: Drawable[] = [{ kind: 'point', key: 'tip-point', at: r.v, color: 'helper', label: `point ${ptText(r.v)}` }];
    if (!isZero(r.v)) {
      out.push({ kind: 'arrow', key: 'v', from: [0, 0], to: r.v, color: 'input', label: 'v' });
      STARTS.forEach((s, i) => {
        out.push({ kind: 'point', key: `start-${i}`, at: s, color: 'helper', size: 0.6 });
        out.push({ kind: 'arrow', key: `v-copy-${i}`, from: s, to: add(s, r.v), color: 'input', opacity: 0.45, label: 'v' });
      });
    }
    out.push({ kind: 'point', key: 'P', at: r.P, color: 'input2', label: 'P' });
    out.push({ kind: 'point', key: 'Q', at: r.Q, color: 'input3', label: 'Q' });
    if (r.unit.kind === 'ok') {
      out.push({ kind: 'arrow', key: 'PQ', from: r.P, to: r.Q, color: 'result', label: 'Q − P' });
      out.push({ kind: 'arrow', key: 'u', from: r.P, to: add(r.P, r.unit.value), color: 'result', opacity: 0.8, label: 'u = (Q − P) / |Q − P|' });
    }
    return out;
  },

  formula(_state, r) {
    const [x1, y1] = r.P;
    const [x2, y2] = r.Q;
    const lines = [
      {
        symbolic: 'Q - P = \\langle x_2 - x_1,\\, y_2 - y_1 \\rangle',
        substituted: `\\langle ${num(x2)} - ${term(x1)},\\, ${num(y2)} - ${term(y1)} \\rangle`,
        result: vec(r.w),
      },
      { symbolic: '|Q - P| = \\sqrt{a^2 + b^2}', substituted: `\\sqrt{${squareSum(r.w)}}`, result: sqrtExact(r.lenW2) },
      r.unit.kind === 'ok'
        ? { symbolic: 'u = \\dfrac{Q - P}{|Q - P|}', substituted: `\\dfrac{${vec(r.w)}}{${sqrtTex(r.lenW2)}}`, result: vec(r.unit.value) }
        : { symbolic: 'u = \\dfrac{Q - P}{|Q - P|}', substituted: `\\dfrac{${vec(r.w)}}{0}`, result: '\\text{undefined}' },
      { symbolic: '|v| = \\sqrt{v_1^2 + v_2^2}', substituted: `\\sqrt{${squareSum(r.v)}}`, result: sqrtExact(r.lenV2) },
    ];
    if (r.unit.kind !== 'ok') {
      return { lines, tone: 'warn' as const, message: `P and Q coincide at ${ptText(r.P)}, so Q − P is the zero vector: ${r.unit.message}` };
    }
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    return {
      v: r.v,
      '|v|': r.lenV,
      'Q − P': r.w,
      '|Q − P|': r.lenW,
      u: r.unit.kind === 'ok' ? r.unit.value : null,
    };
  },

  describe(_state, r) {
    const v = isZero(r.v)
      ? 'The vector v is the zero vector: it has no direction, so it is drawn nowhere.'
      : `The point ${ptText(r.v)} is shown with the vector v = ${vecText(r.v)} of length ${sqrtText(r.lenV2)}, drawn from the origin and from three other start points.`;
    if (r.unit.kind !== 'ok') {
      return `${v} P and Q coincide at ${ptText(r.P)}, so Q − P is the zero vector: it has length 0 and no unit vector.`;
    }
    const same = r.w.every((x, i) => x === r.v[i]) ? ', the same vector as v,' : '';
    return `${v} The vector from P ${ptText(r.P)} to Q ${ptText(r.Q)} is Q − P = ${vecText(r.w)}${same} of length ${sqrtText(r.lenW2)}; its unit vector is u = ${vecText(r.unit.value)}.`;
  },
});
