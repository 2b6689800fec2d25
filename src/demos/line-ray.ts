// SPEC topic 9: the line (or ray) through two points, p = P + t v with v = Q − P.
import { lineThrough, pointAt, scale, vectorBetween } from '../core';
import type { Built, Line, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { DemoState, FormulaLine } from './types';
import { num, numText, ptText, term, vec, vecText } from './format';
import { arrowFrom, linearTeX, okView, scalar, v3, warnView } from './lib/apps-util';

interface LineRayResult {
  readonly v: Vec3;
  readonly line: Built<Line<Vec3>, 'coincident'>;
  /** The point at t, when there is a line. */
  readonly p: Vec3 | null;
  readonly tv: Vec3;
}

const NOTES_P: Vec3 = [2, 1, 3];
const NOTES_Q: Vec3 = [4, 0, 5];

/** The notes' worked example: the line through <2,1,3> and <4,0,5> at t = 2. */
function isNotesExample(state: DemoState): boolean {
  const P = v3(state, 'P');
  const Q = v3(state, 'Q');
  return P.every((x, i) => x === NOTES_P[i]) && Q.every((x, i) => x === NOTES_Q[i]) && Math.abs(scalar(state, 't') - 2) < 1e-9;
}

const axisNames = ['x', 'y', 'z'] as const;

export default defineDemo<LineRayResult>({
  id: 'line-ray',
  title: 'Lines and rays',
  part: 3,
  topics: [9],
  explanation:
    'Two points P and Q fix a line: start at P and walk along v = Q − P. Every value of t gives one point p = P + t v — t = 0 is P, t = 1 is Q, and negative t walks backwards. A ray keeps only t ≥ 0, so it starts at P and never goes behind it. Nothing requires v to have length 1.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P', description: 'first point (the start, t = 0)', default: [-2, -1, 1], color: 'input' },
    { kind: 'point', name: 'Q', description: 'second point (reached at t = 1)', default: [1, 1, -1], color: 'input2' },
    { kind: 'scalar', name: 't', description: 'parameter: how many steps of v from P', default: 1.5, min: -3, max: 3, step: 0.05 },
    { kind: 'toggle', name: 'ray', description: 'treat it as a ray (only t ≥ 0 counts)', default: false },
  ],
  preset: {
    label: "Notes' example: through <2,1,3> and <4,0,5>, t = 2 gives <6,−1,7> (the notes misprint <4,−1,7>)",
    state: { P: NOTES_P, Q: NOTES_Q, t: 2, ray: false },
    view: [-0.3, 0.5, 0.55], // across the notes' line (the default view looks half along it)
  },
  tasks: [
    {
      id: 'midpoint',
      prompt: 'Choose t so that p = P + t v lies halfway between P and Q.',
      goals: [{ readout: 'p', equals: [-0.5, 0, 0], tol: 0.05, feedback: { off: 'p is not halfway between P and Q' } }],
      lock: ['P', 'Q', 'ray'],
      hints: ['v = Q − P, so t = 0 gives P and t = 1 gives Q.'],
      solution: { t: 0.5 },
    },
    {
      id: 'notes-example',
      prompt: "Set up the notes' example: the line through (2, 1, 3) and (4, 0, 5), walked to t = 2.",
      goals: [
        { readout: 'v', equals: [2, -1, 2], tol: 0.01, feedback: { off: 'v = Q − P is not <2, −1, 2>: check P and Q' } },
        { readout: 'p', equals: [6, -1, 7], tol: 0.01, feedback: { off: 'p is not the point at t = 2 yet' } },
      ],
      hints: ['P = (2, 1, 3), Q = (4, 0, 5): v = Q − P.', 'The notes print <4, −1, 7> for the point at t = 2, but x = 2 + 2t gives 6.'],
      solution: { P: [2, 1, 3], Q: [4, 0, 5], t: 2 },
    },
  ],

  compute(state) {
    const P = v3(state, 'P');
    const Q = v3(state, 'Q');
    const t = scalar(state, 't');
    const v = vectorBetween(P, Q);
    const line = lineThrough(P, Q);
    const p = line.kind === 'ok' ? pointAt(line.value, t) : null;
    return { v, line, p, tv: scale(v, t) };
  },

  draw(state, r) {
    const P = v3(state, 'P');
    const Q = v3(state, 'Q');
    const t = scalar(state, 't');
    const asRay = state.ray === true;
    const out: Drawable[] = [
      { kind: 'point', key: 'P', at: P, color: 'input', label: 'P' },
      { kind: 'point', key: 'Q', at: Q, color: 'input2', label: 'Q' },
    ];
    if (r.line.kind !== 'ok' || r.p === null) return out;
    out.push(
      { kind: 'line', key: 'line', origin: P, direction: r.v, ray: asRay, color: 'result', label: asRay ? 'ray p = P + t v, t ≥ 0' : 'line p = P + t v' },
      ...arrowFrom(P, r.v, { key: 'v', color: 'input3', label: 'v = Q − P' }),
    );
    const off = asRay && t < 0;
    if (off) {
      // The part of the full line behind P, where this point lies: not on the ray.
      out.push({ kind: 'segment', key: 'behind', from: P, to: r.p, color: 'bad', dashed: true, label: 't < 0: behind P' });
    } else {
      // Short labels: their values are in the formula panel, and long ones run off the canvas.
      out.push(...arrowFrom(P, r.tv, { key: 'tv', color: 'helper', dashed: true, label: 't v' }));
    }
    out.push({
      kind: 'point',
      key: 'p',
      at: r.p,
      color: off ? 'bad' : 'hit',
      label: off ? `p (t = ${numText(t)}): not on the ray` : `p = P + ${numText(t)} v`,
    });
    return out;
  },

  formula(state, r) {
    const P = v3(state, 'P');
    const Q = v3(state, 'Q');
    const t = scalar(state, 't');
    const lines: FormulaLine[] = [
      { symbolic: 'v = Q - P', substituted: `${vec(Q)} - ${vec(P)}`, result: vec(r.v) },
    ];
    if (r.line.kind !== 'ok' || r.p === null) {
      const why = r.line.kind === 'ok' ? 'there is no line' : r.line.message;
      return warnView(lines, `P = Q: ${why} (v = Q − P is the zero vector, so it has no direction to walk along)`);
    }
    lines.push(
      {
        symbolic: 'x = P_x + t\\,v_x,\\; y = P_y + t\\,v_y,\\; z = P_z + t\\,v_z',
        substituted: axisNames.map((a, i) => `${a} = ${linearTeX([[P[i], ''], [r.v[i], 't']])}`).join(',\\; '),
      },
      {
        symbolic: 'p = P + t\\,v',
        substituted: `${vec(P)} + ${term(t)}\\,${vec(r.v)} = ${vec(P)} + ${vec(r.tv)}`,
        result: vec(r.p),
      },
    );
    const notes = isNotesExample(state);
    if (notes) {
      lines.push({
        symbolic: '\\text{the notes print } \\langle 4, -1, 7 \\rangle',
        substituted: 'x = 2 + 2 \\cdot 2 = 6 \\ne 4',
        result: '\\text{a misprint: } p = \\langle 6, -1, 7 \\rangle',
      });
    }
    const asRay = state.ray === true;
    if (asRay) {
      lines.push({
        symbolic: '\\text{ray: } t \\ge 0',
        substituted: `t = ${num(t)}`,
        result: t >= 0 ? '\\text{on the ray}' : '\\text{not on the ray}',
      });
      if (t < 0) {
        return warnView(
          lines,
          `t = ${numText(t)} < 0: the point P + t v = ${vecText(r.p)} is on the line but behind P, so it is not on the ray (a ray allows only t ≥ 0)`,
        );
      }
    }
    if (notes) {
      return okView(
        lines,
        "Notes' example: ⟨2, 1, 3⟩ + 2 ⟨2, −1, 2⟩ = ⟨2, 1, 3⟩ + ⟨4, −2, 4⟩ = ⟨6, −1, 7⟩. The notes misprint this sum as ⟨4, −1, 7⟩; their own equation x = 2 + 2t gives x = 6 at t = 2.",
      );
    }
    return okView(lines);
  },

  readouts(state, r) {
    return {
      v: r.v,
      t: scalar(state, 't'),
      'tv': r.p === null ? null : r.tv,
      p: r.p,
    };
  },

  describe(state, r) {
    const P = v3(state, 'P');
    const Q = v3(state, 'Q');
    const t = scalar(state, 't');
    if (r.line.kind !== 'ok' || r.p === null) {
      return `P and Q coincide at ${ptText(P)}, so v = Q − P is the zero vector: it has no direction, and there is no line through them.`;
    }
    const asRay = state.ray === true;
    const what = asRay ? `The ray from P ${ptText(P)} through Q ${ptText(Q)}` : `The line through P ${ptText(P)} and Q ${ptText(Q)}`;
    const head = `${what} runs along v = Q − P = ${vecText(r.v)}${asRay ? ', for t ≥ 0 only' : ''}.`;
    if (asRay && t < 0) return `${head} At t = ${numText(t)} the point P + t v = ${ptText(r.p)} is on the line but behind P, so it is not on the ray.`;
    const notes = isNotesExample(state) ? ' (the notes misprint it as ⟨4, −1, 7⟩)' : '';
    return `${head} At t = ${numText(t)} it reaches p = P + t v = ${ptText(r.p)}${notes}.`;
  },
});
