// SPEC topic 13: the distance from a point to a line, |v × w| / |v|.
import { add, closestPointOnLine, cross, distancePointLine, length, lengthSquared, vectorBetween } from '../core';
import type { Built, ClosestPoint, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, ptText, sqrtText, term, vec, vecText } from './format';
import { arrowFrom, okView, sqrtTeX, v3, warnView } from './lib/apps-util';

interface DistanceLineResult {
  readonly w: Vec3;
  readonly vxw: Vec3;
  readonly lenV: number;
  readonly dist: Built<number, 'zero-vector'>;
  readonly foot: Built<ClosestPoint<Vec3>, 'zero-vector'>;
}

export default defineDemo<DistanceLineResult>({
  id: 'distance-point-line',
  title: 'Distance from a point to a line',
  part: 3,
  topics: [13],
  explanation:
    'Put w = p − P1, the arrow from a point of the line to p. The parallelogram spanned by v and w has area |v × w|; its base along the line is |v|, so its height — the distance from p to the line — is |v × w| / |v|. Dividing by |v| matters: v need not be a unit vector. The height lands at the foot of the perpendicular, the line’s point nearest p.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P1', description: 'a point of the line', default: [-2, -1, 0], color: 'input' },
    { kind: 'vector', name: 'v', description: 'the line direction', default: [2, 1, 1], from: 'P1', color: 'input' },
    { kind: 'point', name: 'p', description: 'the point whose distance we want', default: [1, 2, 1], color: 'input2' },
  ],
  // Across the default line (the default oblique view looks almost along v = <2, 1, 1>).
  view: [-0.67, 0.33, 0.67],
  preset: {
    label: 'Instructive: v = <2, 0, 0> is not a unit vector — |v × w| = 6 must be divided by |v| = 2, dist = 3',
    state: { P1: [0, 0, 0], v: [2, 0, 0], p: [1, 3, 0] },
    view: [0.3, 0.35, 1], // facing the plane z = 0 the example lies in
  },
  tasks: [
    {
      id: 'on-line',
      prompt: 'Drag p onto the line.',
      goals: [{ readout: 'dist', equals: 0, tol: 0.05, feedback: { off: 'p is not on the line yet' } }],
      lock: ['P1', 'v'],
      hints: ['dist = |v × w| / |v| with w = p − P1: it is 0 when w is parallel to v.', 'P1 + 2v is on the line.'],
      solution: { p: [2, 1, 2] },
    },
    {
      id: 'distance-two',
      prompt: 'Put p at distance 2 from the line.',
      goals: [{ readout: 'dist', equals: 2, tol: 0.05, feedback: { low: 'p is too close to the line', high: 'p is too far from the line' } }],
      lock: ['P1', 'v'],
      hints: ['dist = |v × w| / |v|: only the part of w = p − P1 perpendicular to v counts.', 'Move p away from its foot on the line, at a right angle to v.'],
      solution: { p: [0, 1.414214, -0.414214] },
    },
    {
      id: 'foot-at-p1',
      prompt: 'Move p so that the foot of the perpendicular from p is P1 itself (t = 0).',
      goals: [{ readout: 't', equals: 0, tol: 0.02, feedback: { low: 'the foot is behind P1 (t < 0)', high: 'the foot is ahead of P1 (t > 0)' } }],
      lock: ['P1', 'v'],
      hints: ['The foot is P1 + t v with t = (w • v) / |v|²: t = 0 when w = p − P1 is perpendicular to v.'],
      solution: { p: [-2, 0, -1] },
    },
  ],

  compute(state) {
    const P1 = v3(state, 'P1');
    const v = v3(state, 'v');
    const p = v3(state, 'p');
    const line = { origin: P1, direction: v };
    const w = vectorBetween(P1, p);
    return {
      w,
      vxw: cross(v, w),
      lenV: length(v),
      dist: distancePointLine(p, line),
      foot: closestPointOnLine(p, line),
    };
  },

  draw(state, r) {
    const P1 = v3(state, 'P1');
    const v = v3(state, 'v');
    const p = v3(state, 'p');
    const out: Drawable[] = [
      { kind: 'point', key: 'P1', at: P1, color: 'input', label: 'P1' },
      { kind: 'point', key: 'p', at: p, color: 'input2', label: 'p' },
      ...arrowFrom(P1, r.w, { key: 'w', color: 'input2', dashed: true, label: 'w = p − P1' }),
    ];
    if (r.dist.kind !== 'ok' || r.foot.kind !== 'ok') return out;
    const foot = r.foot.value.point;
    const d = r.dist.value;
    out.push(
      { kind: 'line', key: 'line', origin: P1, direction: v, color: 'helper', label: 'x = P1 + t v' },
      ...arrowFrom(P1, v, { key: 'v', color: 'input', label: 'v' }),
      { kind: 'point', key: 'foot', at: foot, color: 'hit', label: 'foot of the perpendicular' },
    );
    if (d > 0 && length(vectorBetween(foot, p)) > 0) {
      out.push(
        { kind: 'polygon', key: 'parallelogram', vertices: [P1, add(P1, v), add(add(P1, v), r.w), add(P1, r.w)], color: 'surface', opacity: 0.35, label: `area |v × w| = ${numText(length(r.vxw))}` },
        { kind: 'segment', key: 'dist', from: foot, to: p, color: 'result', label: `dist = ${numText(d)}` },
        { kind: 'right-angle', key: 'perp', at: foot, u: v, v: vectorBetween(foot, p), size: 0.25, color: 'result' },
      );
    }
    return out;
  },

  formula(state, r) {
    const P1 = v3(state, 'P1');
    const v = v3(state, 'v');
    const p = v3(state, 'p');
    const lines: FormulaLine[] = [
      { symbolic: 'w = p - P_1', substituted: `${vec(p)} - ${vec(P1)}`, result: vec(r.w) },
    ];
    if (r.dist.kind !== 'ok' || r.foot.kind !== 'ok') {
      const why = r.dist.kind !== 'ok' ? r.dist.message : 'there is no line';
      return warnView(lines, `${why}: v = 0 gives no line, and |v × w| / |v| would divide 0 by 0.`);
    }
    const d = r.dist.value;
    lines.push(
      { symbolic: 'v \\times w', substituted: `${vec(v)} \\times ${vec(r.w)}`, result: vec(r.vxw) },
      {
        symbolic: '\\text{dist} = \\dfrac{|v \\times w|}{|v|}',
        substituted: `\\dfrac{${sqrtTeX(lengthSquared(r.vxw))}}{${sqrtTeX(lengthSquared(v))}}`,
        result: num(d),
      },
      {
        symbolic: 't = \\dfrac{w \\bullet v}{|v|^2},\\; \\text{foot} = P_1 + t\\,v',
        substituted: `t = ${term(r.foot.value.t)}`,
        result: vec(r.foot.value.point),
      },
    );
    return d === 0 ? okView(lines, 'p lies on the line: v × w = 0, so the distance is 0.') : okView(lines);
  },

  readouts(_state, r) {
    const ok = r.dist.kind === 'ok' && r.foot.kind === 'ok';
    return {
      w: r.w,
      'v × w': r.vxw,
      '|v × w|': length(r.vxw),
      '|v|': r.lenV,
      dist: r.dist.kind === 'ok' ? r.dist.value : null,
      t: ok && r.foot.kind === 'ok' ? r.foot.value.t : null,
      foot: ok && r.foot.kind === 'ok' ? r.foot.value.point : null,
    };
  },

  describe(state, r) {
    const P1 = v3(state, 'P1');
    const v = v3(state, 'v');
    const p = `The point p ${ptText(v3(state, 'p'))}`;
    if (r.dist.kind !== 'ok' || r.foot.kind !== 'ok') {
      return `${p} has no distance to a line here: v is the zero vector, so P1 ${ptText(P1)} + t v is no line, and |v × w| / |v| would divide 0 by 0.`;
    }
    const line = `the line through P1 ${ptText(P1)} along v = ${vecText(v)}`;
    const foot = `(${ptText(r.foot.value.point)}, t = ${numText(r.foot.value.t)})`;
    if (r.dist.value === 0) return `${p} lies on ${line}: v × w = 0, so its distance is 0 ${foot}.`;
    return `${p} is ${numText(r.dist.value)} from ${line}: the parallelogram of v and w = p − P1 = ${vecText(r.w)} has area |v × w| = ${sqrtText(lengthSquared(r.vxw))}, and dividing by its base |v| = ${sqrtText(lengthSquared(v))} gives that height. The foot of the perpendicular is ${ptText(r.foot.value.point)}, at t = ${numText(r.foot.value.t)}.`;
  },
});
