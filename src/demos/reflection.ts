// SPEC topic 17: the reflection ray R = 2 p − L, p = proj_N L.
import { add, angleBetween, dot, isNegligible, isPerpendicular, length, lengthSquared, projectOnto, reflect, scale, sub, vectorBetween } from '../core';
import type { Built, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { deg, num, numText, sqrtExact, sqrtText, vec, vecText } from './format';
import { arrowFrom, okView, v3, warnView } from './lib/apps-util';

const O: Vec3 = [0, 0, 0];

/** L lies in the surface (N • L = 0 up to the core tolerance, L and N not zero): the light only grazes it. */
function grazes(L: Vec3, N: Vec3): boolean {
  return length(L) > 0 && length(N) > 0 && isPerpendicular(L, N);
}

interface ReflectionResult {
  readonly p: Built<Vec3, 'zero-vector'>;
  readonly q: Vec3 | null;
  readonly R: Built<Vec3, 'zero-vector'>;
  readonly NL: number;
  /** Angles (radians) between L and N and between R and N; null when undefined. */
  readonly inAngle: number | null;
  readonly outAngle: number | null;
}

export default defineDemo<ReflectionResult>({
  id: 'reflection',
  title: 'Reflection rays',
  part: 3,
  topics: [17],
  explanation:
    'At a point of a shiny surface, L points toward the light and N is the surface normal. Project L onto N to get p; the step q = p − L runs from the tip of L to the tip of p, and taking it once more lands on the reflected ray R = p + q = 2p − L. R has the same length as L and makes the same angle with N, on the other side. N need not be a unit vector: the projection divides by |N|².',
  dim: 3,
  inputs: [
    { kind: 'vector', name: 'L', description: 'direction from the surface point toward the light', default: [-2, 2, 1], color: 'input' },
    { kind: 'vector', name: 'N', description: 'surface normal at the point (need not be a unit vector)', default: [0, 1.5, 0], color: 'input2' },
  ],
  preset: {
    // N is not a unit vector and longer than p, so N and p = proj_N L do not hide each other.
    label: 'Instructive: tilted surface N = <2, 2, 0>, light straight above L = <0, 2, 0> → p = <1, 1, 0>, R = <2, 0, 0>, |R| = |L| = 2',
    state: { L: [0, 2, 0], N: [2, 2, 0] },
  },
  tasks: [
    {
      id: 'back-to-light',
      prompt: 'Tilt N so that the reflected ray R goes straight back toward the light: R = L.',
      goals: [{ readout: 'R', equals: [-2, 2, 1], tol: 0.05, feedback: { off: 'R is not L yet' } }],
      lock: ['L'],
      hints: ['R = 2 ((N • L) / |N|²) N − L: R = L when the projection of L onto N is L itself.', 'Point N along L.'],
      solution: { N: [-2, 2, 1] },
    },
    {
      id: 'along-x',
      prompt: 'Tilt N so that the reflected ray R leaves along the x axis: R = <3, 0, 0>.',
      goals: [{ readout: 'R', equals: [3, 0, 0], tol: 0.05, feedback: { off: 'R does not point along x yet' } }],
      lock: ['L'],
      hints: ['|R| = |L| = 3 always; the angles of L and R to N are equal.', 'N halves the angle between L and R: try N along L + R.'],
      solution: { N: [1, 2, 1] },
    },
  ],

  compute(state) {
    const L = v3(state, 'L');
    const N = v3(state, 'N');
    const p = projectOnto(L, N);
    const R = reflect(L, N);
    const a = angleBetween(L, N);
    const b = R.kind === 'ok' ? angleBetween(R.value, N) : null;
    return {
      p,
      q: p.kind === 'ok' ? sub(p.value, L) : null,
      R,
      NL: dot(N, L),
      inAngle: a.kind === 'ok' ? a.value : null,
      outAngle: b && b.kind === 'ok' ? b.value : null,
    };
  },

  draw(state, r) {
    const L = v3(state, 'L');
    const N = v3(state, 'N');
    const grazing = grazes(L, N);
    const out: Drawable[] = [
      { kind: 'point', key: 'O', at: O, color: 'helper', label: 'surface point' },
      ...arrowFrom(O, L, { key: 'L', color: 'input', label: grazing ? 'L (in the surface)' : 'L' }),
    ];
    if (r.p.kind !== 'ok' || r.R.kind !== 'ok' || r.q === null) return out;
    const p = r.p.value;
    const R = r.R.value;
    out.push(
      { kind: 'plane', key: 'surface', normal: N, d: 0, center: O, size: 4, color: 'surface', opacity: 0.35, label: 'surface' },
      ...arrowFrom(O, N, { key: 'N', color: 'input2', label: 'N' }),
      ...arrowFrom(O, p, { key: 'p', color: 'helper', label: 'p = proj_N L' }),
      // q is labelled at its middle: its tips are where p and R are labelled.
      ...arrowFrom(L, r.q, { key: 'q1', color: 'helper', dashed: true }),
      ...arrowFrom(p, r.q, { key: 'q2', color: 'helper', dashed: true }),
      ...arrowFrom(O, R, { key: 'R', color: 'result', label: grazing ? 'R = −L (in the surface)' : 'R = 2p − L' }),
    );
    if (length(r.q) > 0) {
      out.push(
        { kind: 'label', key: 'q1-label', at: add(L, scale(r.q, 0.5)), text: 'q = p − L' },
        { kind: 'label', key: 'q2-label', at: add(p, scale(r.q, 0.5)), text: 'q' },
      );
    }
    if (length(p) > 0 && length(r.q) > 0) {
      out.push({ kind: 'right-angle', key: 'perp', at: p, u: vectorBetween(p, O), v: r.q, size: 0.2, color: 'helper' });
    }
    // Equal angles: only meaningful when L is neither along N nor against it.
    if (r.inAngle !== null && r.outAngle !== null && !isNegligible(length(r.q), length(L))) {
      out.push(
        { kind: 'angle', key: 'in', at: O, u: L, v: N, radius: 0.7, color: 'input', label: `θ = ${numText((r.inAngle * 180) / Math.PI)}°` },
        { kind: 'angle', key: 'out', at: O, u: N, v: R, radius: 0.7, color: 'result', label: `θ = ${numText((r.outAngle * 180) / Math.PI)}°` },
      );
    }
    return out;
  },

  formula(state, r) {
    const L = v3(state, 'L');
    const N = v3(state, 'N');
    if (r.p.kind !== 'ok' || r.R.kind !== 'ok' || r.q === null) {
      const why = r.R.kind !== 'ok' ? r.R.message : r.p.kind !== 'ok' ? r.p.message : 'no normal';
      return warnView(
        [{ symbolic: 'p = \\dfrac{N \\bullet L}{|N|^2}\\, N', substituted: `|N|^2 = ${num(lengthSquared(N))}`, result: '\\text{undefined}' }],
        `${why}: N = 0 has no direction, so there is no surface to reflect off.`,
      );
    }
    const lines: FormulaLine[] = [
      {
        symbolic: 'p = \\dfrac{N \\bullet L}{|N|^2}\\, N',
        substituted: `\\dfrac{${num(r.NL)}}{${num(lengthSquared(N))}}\\, ${vec(N)}`,
        result: vec(r.p.value),
      },
      { symbolic: 'q = p - L', substituted: `${vec(r.p.value)} - ${vec(L)}`, result: vec(r.q) },
      {
        symbolic: 'R = 2p - L = 2\\dfrac{N \\bullet L}{|N|^2} N - L',
        substituted: `2\\,${vec(r.p.value)} - ${vec(L)}`,
        result: vec(r.R.value),
      },
      {
        symbolic: '|R| = |L|',
        substituted: `${sqrtExact(lengthSquared(r.R.value))} = ${sqrtExact(lengthSquared(L))}`,
      },
    ];
    if (r.inAngle !== null && r.outAngle !== null) {
      lines.push({ symbolic: '\\angle(L, N) = \\angle(R, N)', substituted: `${deg(r.inAngle)} = ${deg(r.outAngle)}` });
    }
    if (length(L) === 0) return warnView(lines, 'L is the zero vector: there is no light direction, so R = 0 and there are no angles.');
    if (grazes(L, N)) {
      return warnView(lines, 'N • L = 0: L lies in the surface, so the light only grazes it. Its projection on N is p = 0, and R = 2p − L = −L runs along the surface the other way: both make 90° with N.');
    }
    if (r.NL < 0) {
      return warnView(lines, `N • L = ${numText(r.NL)} < 0: L points below the surface, so the light is behind it and nothing reflects off this side (R = 2p − L is still defined, and points below too).`);
    }
    return okView(lines);
  },

  readouts(state, r) {
    const ok = r.p.kind === 'ok' && r.R.kind === 'ok';
    return {
      'N•L': r.NL,
      p: r.p.kind === 'ok' ? r.p.value : null,
      q: r.q,
      R: r.R.kind === 'ok' ? r.R.value : null,
      '|R|': ok && r.R.kind === 'ok' ? length(r.R.value) : null,
      '|L|': length(v3(state, 'L')),
      'θL°': r.inAngle === null ? null : (r.inAngle * 180) / Math.PI,
      'θR°': r.outAngle === null ? null : (r.outAngle * 180) / Math.PI,
    };
  },

  describe(state, r) {
    const L = v3(state, 'L');
    const N = v3(state, 'N');
    const LN = `The light direction L = ${vecText(L)} at a surface with normal N = ${vecText(N)}`;
    if (r.p.kind !== 'ok' || r.R.kind !== 'ok' || r.q === null) return `${LN} has no reflection: N = 0 has no direction, so there is no surface to reflect off.`;
    if (length(L) === 0) return `${LN} has no reflection: L is the zero vector, so R = 0 and there are no angles.`;
    const R = r.R.value;
    if (grazes(L, N)) return `${LN} lies in the surface (N • L = 0): the light only grazes it, p = 0, and R = −L = ${vecText(R)} runs along the surface the other way.`;
    const angle = r.inAngle === null ? '' : `, at ${numText((r.inAngle * 180) / Math.PI)}° to N on either side`;
    const behind = r.NL < 0 ? ' L points below the surface (N • L < 0), so the light is behind it and nothing reflects off this side.' : '';
    return `${LN} reflects to R = 2p − L = ${vecText(R)}, with p = proj_N L = ${vecText(r.p.value)}. R has the length of L, ${sqrtText(lengthSquared(L))}${angle}.${behind}`;
  },
});
