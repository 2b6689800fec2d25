// SPEC topic 6: projections. B is split into p + r: onto the vector A (p = proj_A B, r = B − p ⟂ A),
// or onto the plane through the origin with normal N (p = B − proj_N B lies in the plane, r = proj_N B ∥ N).
import { add, dot, length, lengthSquared, projectOnto, projectOntoPlane, sub } from '../core';
import type { Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { num, numText, vec, vecText } from './format';
import { isZero, snap, snapVec, text, vec3Of } from './lib/ops-util';

type Mode = 'A' | 'N';

interface Split {
  readonly kind: 'ok';
  readonly p: Vec3;
  readonly r: Vec3;
  readonly sum: Vec3;
  readonly pr: number;
}

interface Result {
  readonly mode: Mode;
  readonly A: Vec3;
  readonly B: Vec3;
  readonly N: Vec3;
  /** A • B (mode A) or B • N (mode N). */
  readonly dot: number;
  /** |A|² (mode A) or |N|² (mode N). */
  readonly len2: number;
  readonly split: Split | { readonly kind: 'degenerate'; readonly message: string };
}

const O: Vec3 = [0, 0, 0];

/** "0.5 A = " — or nothing when the coefficient is not a number (|A|² underflowed to 0). */
function times(k: number, name: string): string {
  return Number.isFinite(k) ? `${numText(k)} ${name} = ` : '';
}

export default defineDemo<Result>({
  id: 'projection',
  title: 'Projections',
  part: 2,
  topics: [6],
  explanation:
    'Projecting B onto A keeps the part of B that runs along A: p = ((A • B) / |A|²) A, and what is left, ' +
    'r = B − p, is at right angles to A. Projecting onto a plane works the other way round: take away the part ' +
    'along the normal N, r = proj_N B, and p = B − r is what lies in the plane. In both cases p + r = B and p ⟂ r. ' +
    'Switch between the two with "onto"; projecting onto a zero vector, or a plane with a zero normal, is undefined.',
  dim: 3,
  inputs: [
    {
      name: 'onto', description: 'project onto the vector A or onto the plane with normal N', kind: 'choice', default: 'A',
      options: [{ value: 'A', label: 'the vector A' }, { value: 'N', label: 'the plane with normal N' }],
    },
    { name: 'A', description: 'the vector projected onto', kind: 'vector', default: [4, 0, 2] },
    { name: 'B', description: 'the vector being projected', kind: 'vector', default: [1, 3, 3], color: 'input2' },
    { name: 'N', description: 'normal of the plane through the origin', kind: 'vector', default: [0, 2, 1], color: 'input3' },
  ],
  // The default oblique view looks along the plane of A and B (edge-on): p, r and B fall on one line.
  view: [-0.45, 0.25, 0.85],
  // The defaults are already a worked example (p = ½ A); the preset shows what they do not: a
  // negative projection onto a vector that is not a unit vector.
  preset: {
    label: 'Instructive: B = ⟨−3, 1, −2⟩ leans away from A = ⟨2, 1, 0⟩ (|A|² = 5, not a unit vector): A • B = −5, so p = (−5 / 5) A = −A points against A; r = ⟨−1, 2, −2⟩',
    state: { onto: 'A', A: [2, 1, 0], B: [-3, 1, -2] },
    view: [-0.2, 0.45, 0.9], // near the normal A × B = ⟨−2, 4, 5⟩ of the plane of A and B
  },
  tasks: [
    {
      id: 'no-shadow',
      prompt: 'Drag B until its projection p onto A vanishes.',
      goals: [{ readout: 'p', of: 'length', equals: 0, tol: 0.05, feedback: { off: 'B still has a component along A' } }],
      lock: ['onto', 'A'],
      hints: ['p = ((A • B) / |A|²) A is zero exactly when A • B = 0.'],
      solution: { B: [1, 3, -2] },
    },
    {
      id: 'along',
      prompt: 'Drag B until it lies along A: its projection p is B itself and r = B − p vanishes.',
      goals: [{ readout: 'r', of: 'length', equals: 0, tol: 0.05, feedback: { off: 'B still has a part r perpendicular to A' } }],
      lock: ['onto', 'A'],
      hints: ['p + r = B, and r is perpendicular to A.', 'Any multiple of A = <4, 0, 2> will do.'],
      solution: { B: [2, 0, 1] },
    },
    {
      id: 'in-plane',
      prompt: 'Project onto the plane with normal N, and drag B into that plane: its projection is then B itself.',
      goals: [{ readout: 'B•N', equals: 0, tol: 0.05, feedback: { off: 'B still sticks out of the plane', missing: 'switch to the projection onto the plane (onto N)' } }],
      lock: ['A', 'N'],
      hints: ['B − ((B • N) / |N|²) N is B itself exactly when B • N = 0.'],
      solution: { onto: 'N', B: [1, 1, -2] },
    },
  ],

  compute(state): Result {
    const mode: Mode = state.onto === 'N' ? 'N' : 'A';
    const A = vec3Of(state, 'A');
    const B = vec3Of(state, 'B');
    const N = vec3Of(state, 'N');
    const done = (p: Vec3, r: Vec3): Split => ({ kind: 'ok', p, r, sum: add(p, r), pr: dot(p, r) });
    if (mode === 'A') {
      const p = projectOnto(B, A);
      const split = p.kind === 'ok' ? done(p.value, sub(B, p.value)) : { kind: 'degenerate' as const, message: p.message };
      return { mode, A, B, N, dot: dot(A, B), len2: lengthSquared(A), split };
    }
    const r = projectOnto(B, N);
    const p = projectOntoPlane(B, N);
    const split =
      p.kind !== 'ok' ? { kind: 'degenerate' as const, message: p.message }
        : r.kind !== 'ok' ? { kind: 'degenerate' as const, message: r.message }
          : done(p.value, r.value);
    return { mode, A, B, N, dot: dot(B, N), len2: lengthSquared(N), split };
  },

  draw(_state, r): readonly Drawable[] {
    const out: Drawable[] = [];
    const used = r.mode === 'A' ? 'A' : 'N';
    const faint = { opacity: 0.25, dashed: true } as const;
    if (!isZero(r.A)) out.push({ kind: 'arrow', key: 'A', from: O, to: r.A, color: 'input', label: used === 'A' ? 'A' : 'A (not used)', ...(used === 'A' ? {} : faint) });
    if (!isZero(r.N)) out.push({ kind: 'arrow', key: 'N', from: O, to: r.N, color: 'input3', label: used === 'N' ? 'N' : 'N (not used)', ...(used === 'N' ? {} : faint) });
    if (!isZero(r.B)) out.push({ kind: 'arrow', key: 'B', from: O, to: r.B, color: 'input2', label: 'B' });
    if (r.split.kind !== 'ok') return out;
    const { p, r: rest } = r.split;
    if (r.mode === 'A') {
      out.push({ kind: 'line', key: 'A-line', origin: O, direction: r.A, color: 'helper', dashed: true, opacity: 0.5 });
      if (!isZero(p)) out.push({ kind: 'arrow', key: 'p', from: O, to: p, color: 'result', label: 'p = proj_A B' });
      if (!isZero(rest)) out.push({ kind: 'arrow', key: 'r', from: p, to: r.B, color: 'helper', label: 'r = B − p' });
    } else {
      out.push({ kind: 'plane', key: 'plane', normal: r.N, d: 0, color: 'surface', opacity: 0.3, label: 'N • x = 0' });
      if (!isZero(p)) out.push({ kind: 'arrow', key: 'p', from: O, to: p, color: 'result', label: 'p = B − proj_N B' });
      if (!isZero(rest)) {
        out.push({ kind: 'arrow', key: 'r', from: O, to: rest, color: 'helper', label: 'r = proj_N B' });
        out.push({ kind: 'segment', key: 'r-copy', from: p, to: r.B, color: 'helper', dashed: true });
      }
    }
    // p + r = B with p ⟂ r: the right angle sits at the tip of p, between the way back along p and r.
    if (!isZero(p) && !isZero(rest)) out.push({ kind: 'right-angle', key: 'right', at: p, u: sub(O, p), v: rest, color: 'result' });
    // B ⟂ A: the projection is the zero vector, the right angle is between A and B themselves.
    else if (r.mode === 'A' && !isZero(rest)) out.push({ kind: 'right-angle', key: 'right', at: O, u: r.A, v: r.B, color: 'result' });
    return out;
  },

  formula(_state, r) {
    const onA = r.mode === 'A';
    const coef = onA ? '\\dfrac{A \\bullet B}{|A|^2}' : '\\dfrac{B \\bullet N}{|N|^2}';
    const coefNum = `\\dfrac{${num(r.dot)}}{${num(r.len2)}}`;
    const on = onA ? r.A : r.N;
    if (r.split.kind !== 'ok') {
      const lines = [
        onA
          ? { symbolic: `p = ${coef}\\, A`, substituted: `${coefNum}\\, ${vec(on)}`, result: text('undefined') }
          : { symbolic: `p = B - ${coef}\\, N`, substituted: `${vec(r.B)} - ${coefNum}\\, ${vec(on)}`, result: text('undefined') },
        onA
          ? { symbolic: 'r = B - p', result: text('undefined') }
          : { symbolic: `r = \\operatorname{proj}_N B`, result: text('undefined') },
      ];
      return { lines, tone: 'warn' as const, message: r.split.message };
    }
    const { p, r: rest, sum, pr } = r.split;
    const pShown = snapVec(p);
    const rShown = snapVec(rest);
    const check = {
      symbolic: 'p \\bullet r = 0,\\quad p + r = B',
      substituted: `${vec(pShown)} \\bullet ${vec(rShown)},\\; ${vec(pShown)} + ${vec(rShown)}`,
      result: `${num(snap(pr, length(p) * length(rest)))},\\; ${vec(snapVec(sum))}`,
    };
    const lines = onA
      ? [
          { symbolic: `p = \\operatorname{proj}_A B = ${coef}\\, A`, substituted: `${coefNum}\\, ${vec(r.A)}`, result: vec(pShown) },
          { symbolic: 'r = B - p', substituted: `${vec(r.B)} - ${vec(pShown)}`, result: vec(rShown) },
          check,
        ]
      : [
          { symbolic: `r = \\operatorname{proj}_N B = ${coef}\\, N`, substituted: `${coefNum}\\, ${vec(r.N)}`, result: vec(rShown) },
          { symbolic: `p = B - ${coef}\\, N`, substituted: `${vec(r.B)} - ${vec(rShown)}`, result: vec(pShown) },
          check,
        ];
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    const s = r.split.kind === 'ok' ? r.split : null;
    return {
      p: s ? s.p : null,
      r: s ? s.r : null,
      'p + r': s ? s.sum : null,
      'A•B': r.mode === 'A' ? r.dot : null,
      '|A|²': r.mode === 'A' ? r.len2 : null,
      'B•N': r.mode === 'N' ? r.dot : null,
      '|N|²': r.mode === 'N' ? r.len2 : null,
    };
  },

  describe(_state, r) {
    const B = `B = ${vecText(r.B)}`;
    if (r.split.kind !== 'ok') {
      const why = r.mode === 'A' ? 'A is the zero vector, so it has no direction to project onto' : 'N is the zero vector, so it fixes no plane to project onto';
      return `${B} has no projection: ${why}. There is no p and no r.`;
    }
    const { p, r: rest } = r.split;
    const k = r.dot / r.len2;
    if (r.mode === 'A') {
      const lean = r.dot < 0 ? `; A • B = ${numText(r.dot)} < 0, so p points against A` : r.dot === 0 ? '; A • B = 0, so B is perpendicular to A and p = 0' : '';
      return `${B} projected onto A = ${vecText(r.A)} is p = ${times(k, 'A')}${vecText(p)}${lean}. The rest, r = B − p = ${vecText(rest)}, is at right angles to A, and p + r = B.`;
    }
    return `${B} projected onto the plane through the origin with normal N = ${vecText(r.N)} is p = ${vecText(p)}, in the plane. The part along N, r = ${times(k, 'N')}${vecText(rest)}, is what was taken away, and p + r = B.`;
  },
});
