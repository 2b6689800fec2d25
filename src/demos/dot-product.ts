// SPEC topic 5: the dot product, the angle it gives and what its sign says.
import { angleBetween, dot, isParallel, isPerpendicular, length, lengthSquared, projectOnto } from '../core';
import type { Built, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { deg, num, numText, vecText } from './format';
import { isZero, productSum, snap, sqrtTex, text, vec3Of } from './lib/ops-util';

type Kind = 'acute' | 'right' | 'obtuse';

interface Result {
  readonly u: Vec3;
  readonly v: Vec3;
  readonly dot: number;
  readonly lenU: number;
  readonly lenV: number;
  readonly lenU2: number;
  readonly lenV2: number;
  readonly theta: Built<number, 'zero-vector'>;
  /** Only when both vectors are non-zero. */
  readonly kind: Kind | null;
  /** The foot of v on the line of u (the shadow that gives the sign), when u ≠ 0. */
  readonly foot: Vec3 | null;
}

/** The verdict in TeX: the word as text, the inequality as math (a • inside \\text is not LaTeX). */
const ADJ: Record<Kind, string> = {
  acute: '\\text{acute } (u \\bullet v > 0)',
  right: '\\text{right angle } (u \\bullet v = 0)',
  obtuse: '\\text{obtuse } (u \\bullet v < 0)',
};

export default defineDemo<Result>({
  id: 'dot-product',
  title: 'The dot product',
  part: 2,
  topics: [5],
  explanation:
    'Multiply matching coordinates and add: that is u • v. The same number equals |u| |v| cos θ, so dividing by ' +
    'the two lengths gives the cosine of the angle between the vectors. Its sign is all you need to tell the ' +
    'angle: positive means acute, zero means perpendicular, negative means obtuse. The dashed line drops v onto ' +
    'the line of u, showing which way v leans. A zero vector makes no angle.',
  dim: 3,
  inputs: [
    { name: 'u', description: 'first vector', kind: 'vector', default: [3, 1, 0] },
    { name: 'v', description: 'second vector', kind: 'vector', default: [1, 2, 2], color: 'input2' },
  ],
  // From the side: the default view looks almost along both of the notes' vectors.
  preset: { label: "Notes' example: ⟨1, 2, 3⟩ • ⟨4, 5, 6⟩ = 32", state: { u: [1, 2, 3], v: [4, 5, 6] }, view: [-1, 0.6, 0.2] },
  tasks: [
    {
      id: 'perpendicular',
      prompt: 'Drag v until u and v are perpendicular.',
      goals: [{ readout: 'u•v', equals: 0, tol: 0.1, feedback: { high: 'the angle is still acute', low: 'the angle is now obtuse' } }],
      lock: ['u'],
      hints: ['u and v are perpendicular exactly when u • v = 0.', 'u • v = u1 v1 + u2 v2 + u3 v3; with u = <3, 1, 0>, v3 does not matter.'],
      solution: { v: [-1, 3, 2] },
    },
    {
      id: 'obtuse',
      prompt: 'Drag v so that the angle between u and v is obtuse.',
      goals: [{ readout: 'u•v', max: -0.5, feedback: { high: 'the angle is still at most 90°' } }],
      lock: ['u'],
      hints: ['u • v = |u| |v| cos θ: its sign is the sign of cos θ, negative beyond 90°.'],
      solution: { v: [-1, -2, 2] },
    },
    {
      id: 'sixty',
      prompt: 'Drag v until the angle between u and v is θ = 60°.',
      goals: [{ readout: 'θ°', equals: 60, tol: 1, feedback: { low: 'the angle is below 60°', high: 'the angle is above 60°' } }],
      lock: ['u'],
      hints: ['cos 60° = 1/2: you need u • v = |u| |v| / 2.', 'Try v = <3, 1, z> and raise z: the angle grows from 0.'],
      solution: { v: [3, 1, 5.4772] },
    },
  ],

  compute(state): Result {
    const u = vec3Of(state, 'u');
    const v = vec3Of(state, 'v');
    const theta = angleBetween(u, v);
    let kind: Kind | null = null;
    if (theta.kind === 'ok') kind = isPerpendicular(u, v) ? 'right' : theta.value < Math.PI / 2 ? 'acute' : 'obtuse';
    const p = projectOnto(v, u);
    return {
      u, v, dot: dot(u, v), theta, kind,
      lenU: length(u), lenV: length(v), lenU2: lengthSquared(u), lenV2: lengthSquared(v),
      foot: p.kind === 'ok' ? p.value : null,
    };
  },

  draw(_state, r): readonly Drawable[] {
    const O: Vec3 = [0, 0, 0];
    const out: Drawable[] = [];
    if (!isZero(r.u)) out.push({ kind: 'arrow', key: 'u', from: O, to: r.u, color: 'input', label: 'u' });
    if (!isZero(r.v)) out.push({ kind: 'arrow', key: 'v', from: O, to: r.v, color: 'input2', label: 'v' });
    if (r.theta.kind === 'ok' && r.kind !== null) {
      if (r.kind === 'right') out.push({ kind: 'right-angle', key: 'right', at: O, u: r.u, v: r.v, color: 'result' });
      else out.push({ kind: 'angle', key: 'theta', at: O, u: r.u, v: r.v, color: r.kind === 'acute' ? 'ok' : 'bad', label: `θ = ${numText((r.theta.value * 180) / Math.PI)}° (${r.kind})` });
      out.push({ kind: 'line', key: 'u-line', origin: O, direction: r.u, color: 'helper', dashed: true, opacity: 0.5 });
      if (r.foot) out.push({ kind: 'segment', key: 'drop', from: r.v, to: r.foot, color: 'helper', dashed: true });
    }
    return out;
  },

  formula(_state, r) {
    const cosTheta = r.theta.kind === 'ok' ? snap(Math.cos(r.theta.value), 1) : null;
    const lines = [
      { symbolic: 'u \\bullet v = u_1 v_1 + u_2 v_2 + u_3 v_3', substituted: productSum(r.u, r.v), result: num(r.dot) },
      cosTheta !== null
        ? {
            symbolic: '\\cos\\theta = \\dfrac{u \\bullet v}{|u|\\,|v|}',
            substituted: `\\dfrac{${num(r.dot)}}{${sqrtTex(r.lenU2)} \\cdot ${sqrtTex(r.lenV2)}}`,
            result: num(cosTheta),
          }
        : { symbolic: '\\cos\\theta = \\dfrac{u \\bullet v}{|u|\\,|v|}', substituted: `\\dfrac{${num(r.dot)}}{0}`, result: text('undefined') },
    ];
    if (r.theta.kind !== 'ok' || r.kind === null) {
      const which = isZero(r.u) && isZero(r.v) ? 'u and v are both the zero vector' : `${isZero(r.u) ? 'u' : 'v'} is the zero vector`;
      const why = r.theta.kind === 'ok' ? 'a zero vector makes no angle' : r.theta.message;
      return { lines, tone: 'warn' as const, message: `${which}, so u • v = 0 but there is no angle θ: ${why}` };
    }
    lines.push({ symbolic: '\\theta = \\arccos(\\cos\\theta)', substituted: `\\arccos(${num(cosTheta!)})`, result: `${deg(r.theta.value)},\\; ${ADJ[r.kind]}` });
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    const theta = r.theta.kind === 'ok' ? r.theta.value : null;
    return {
      'u•v': r.dot,
      '|u|': r.lenU,
      '|v|': r.lenV,
      cosθ: theta === null ? null : Math.cos(theta),
      'θ°': theta === null ? null : (theta * 180) / Math.PI,
    };
  },

  describe(_state, r) {
    const uv = `u = ${vecText(r.u)} and v = ${vecText(r.v)}`;
    if (r.theta.kind !== 'ok' || r.kind === null) {
      const which = isZero(r.u) && isZero(r.v) ? 'both are the zero vector' : `${isZero(r.u) ? 'u' : 'v'} is the zero vector`;
      return `${uv} have u • v = 0, but ${which}, so there is no angle between them.`;
    }
    const theta = `θ = ${numText((r.theta.value * 180) / Math.PI)}° (cos θ = ${numText(Math.cos(r.theta.value))})`;
    if (isParallel(r.u, r.v)) {
      const way = r.dot > 0 ? 'the same way: u • v = |u| |v|' : 'opposite ways: u • v = −|u| |v|';
      return `${uv} are parallel and point ${way} = ${numText(r.dot)}, ${theta}.`;
    }
    const sign = r.kind === 'acute' ? `u • v = ${numText(r.dot)} > 0: the angle between them is acute`
      : r.kind === 'obtuse' ? `u • v = ${numText(r.dot)} < 0: the angle between them is obtuse`
        : 'u • v = 0: they are perpendicular';
    return `${uv} have ${sign}, ${theta}.`;
  },
});
