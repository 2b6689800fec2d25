// SPEC topic 4: addition and scalar multiplication. A + kB drawn tip to tail as
// A + B + B + … (k copies of B, the last one partial when k is not whole), and the parallel test.
import { add, angleBetween, isParallel, length, scale } from '../core';
import type { Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { num, numText, vec, vecText } from './format';
import { isZero, numOf, text, vec3Of } from './lib/ops-util';

interface Step {
  readonly from: Vec3;
  readonly to: Vec3;
  /** How much of B this step is (1, −1 or a fraction). */
  readonly amount: number;
}

interface Result {
  readonly A: Vec3;
  readonly B: Vec3;
  readonly k: number;
  readonly kB: Vec3;
  readonly sum: Vec3;
  readonly AB: Vec3;
  readonly chain: readonly Step[];
  readonly parallel: boolean;
  /** A = cB, when such a c exists. */
  readonly c: number | null;
}

/** "B", "−B", "0.5B", "−2.5B". */
function multiple(x: number): string {
  if (x === 1) return 'B';
  if (x === -1) return '−B';
  return `${numText(x).replace('-', '−')}B`;
}

/** "A + B", "A + 2.5B", "A − 3B". */
function sumLabel(k: number): string {
  return k < 0 ? `A − ${multiple(-k)}` : `A + ${multiple(k)}`;
}

/** TeX `A + B + B + 0.5B` for the chain. */
function chainTex(chain: readonly Step[]): string {
  return chain.reduce((s, st) => {
    const m = Math.abs(st.amount) === 1 ? 'B' : `${num(Math.abs(st.amount))}B`;
    return `${s} ${st.amount < 0 ? '-' : '+'} ${m}`;
  }, 'A');
}

export default defineDemo<Result>({
  id: 'add-scale',
  title: 'Addition and scalar multiplication',
  part: 2,
  topics: [4],
  explanation:
    'Adding vectors means walking one after the other: A + B starts where A ends. Multiplying by a number k ' +
    'stretches B k times (and flips it when k < 0), so A + 3B is A followed by three copies of B, drawn here tip to ' +
    'tail. Two vectors are parallel exactly when one is a number times the other. The preset is the notes\' sum ' +
    '⟨2, 4, −1⟩ + ⟨5, 1, 6⟩; for their other example set B = ⟨2, 5, 1⟩ and k = 3 and read kB = ⟨6, 15, 3⟩.',
  dim: 3,
  inputs: [
    { name: 'A', description: 'the first vector, walked first', kind: 'vector', default: [2, 1, 0] },
    { name: 'B', description: 'the vector added k times', kind: 'vector', default: [1, 1.5, 1], color: 'input2' },
    { name: 'k', description: 'how many copies of B (any real number)', kind: 'scalar', default: 2, min: -4, max: 4, step: 0.5 },
  ],
  preset: { label: "Notes' example: ⟨2, 4, −1⟩ + ⟨5, 1, 6⟩ = ⟨7, 5, 5⟩ (k = 1)", state: { A: [2, 4, -1], B: [5, 1, 6], k: 1 } },
  tasks: [
    {
      id: 'reach',
      prompt: 'Choose k so that the chain A + kB ends at (5, 5.5, 3).',
      goals: [{ readout: 'A + kB', equals: [5, 5.5, 3], tol: 0.05, feedback: { off: 'A + kB does not end at (5, 5.5, 3) yet' } }],
      lock: ['A', 'B'],
      hints: ['A + kB walks A, then k copies of B, tip to tail.', 'The x coordinate alone gives k: 2 + k · 1 = 5.'],
      solution: { k: 3 },
    },
    {
      id: 'parallel',
      prompt: 'Drag A until it is parallel to B and twice as long, pointing the same way: A = 2B.',
      goals: [{ readout: 'c', equals: 2, tol: 0.02, feedback: { missing: 'A is not parallel to B: no number c gives A = cB', low: 'A = cB with c below 2', high: 'A = cB with c above 2' } }],
      lock: ['B', 'k'],
      hints: ['Two vectors are parallel when one is a scalar multiple of the other.', 'Multiply every coordinate of B by 2.'],
      solution: { A: [2, 3, 2] },
    },
  ],

  compute(state): Result {
    const A = vec3Of(state, 'A');
    const B = vec3Of(state, 'B');
    const k = numOf(state, 'k');
    const kB = scale(B, k);
    const sum = add(A, kB);
    const sign = k < 0 ? -1 : 1;
    const whole = Math.floor(Math.abs(k));
    const rest = Math.abs(k) - whole;
    const chain: Step[] = [];
    let at = A;
    const step = (amount: number) => {
      const to = add(at, scale(B, amount));
      chain.push({ from: at, to, amount });
      at = to;
    };
    for (let i = 0; i < whole; i++) step(sign);
    if (rest > 0) step(sign * rest);
    const parallel = isParallel(A, B);
    let c: number | null = null;
    if (parallel && !isZero(B)) {
      const theta = angleBetween(A, B);
      const value = theta.kind === 'ok' ? (theta.value < Math.PI / 2 ? 1 : -1) * (length(A) / length(B)) : 0;
      c = Number.isFinite(value) ? value : null;
    }
    return { A, B, k, kB, sum, AB: add(A, B), chain, parallel, c };
  },

  draw(_state, r): readonly Drawable[] {
    const O: Vec3 = [0, 0, 0];
    const out: Drawable[] = [];
    if (!isZero(r.A)) out.push({ kind: 'arrow', key: 'A', from: O, to: r.A, color: 'input', label: 'A' });
    if (!isZero(r.B)) {
      out.push({ kind: 'arrow', key: 'B', from: O, to: r.B, color: 'input2', label: 'B' });
      r.chain.forEach((s, i) => {
        out.push({ kind: 'arrow', key: `chain-${i}`, from: s.from, to: s.to, color: 'input2', opacity: 0.6, dashed: true, label: multiple(s.amount) });
      });
    }
    if (!isZero(r.sum)) out.push({ kind: 'arrow', key: 'sum', from: O, to: r.sum, color: 'result', label: sumLabel(r.k) });
    else out.push({ kind: 'point', key: 'sum-zero', at: O, color: 'result', label: 'A + kB = 0' });
    return out;
  },

  formula(_state, r) {
    const parallelResult = r.parallel
      ? r.c !== null
        ? `${text('yes:')}\\; A = ${num(r.c)}\\,B`
        : isZero(r.B) && isZero(r.A)
          ? text('yes: both are the zero vector')
          : `${text('yes:')}\\; B = 0 = 0\\,A`
      : text('no: no number c gives A = cB');
    const lines = [
      { symbolic: 'kB = \\langle k b_1, k b_2, k b_3 \\rangle', substituted: `${num(r.k)}\\,${vec(r.B)}`, result: vec(r.kB) },
      { symbolic: 'A + kB = \\langle a_1 + k b_1,\\, a_2 + k b_2,\\, a_3 + k b_3 \\rangle', substituted: `${vec(r.A)} + ${vec(r.kB)}`, result: vec(r.sum) },
      { symbolic: 'A \\parallel B \\iff A = cB \\text{ or } B = cA', result: parallelResult },
    ];
    // A + 3B = A + B + B + B: the tip-to-tail reading, when there is more than one step.
    if (r.chain.length > 1) {
      const kB = `${r.k < 0 ? '-' : '+'} ${num(Math.abs(r.k))}B`;
      lines.splice(2, 0, { symbolic: `A ${kB} = ${chainTex(r.chain)}`, substituted: text('tip to tail'), result: vec(r.sum) });
    }
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    return { kB: r.kB, 'A + kB': r.sum, 'A + B': r.AB, c: r.c };
  },

  describe(_state, r) {
    const k = Math.abs(r.k);
    const times = k === 1 ? 'once' : `${numText(k)} times`;
    const parallel = !r.parallel
      ? 'A and B are not parallel: no number c gives A = cB.'
      : r.c !== null
        ? `A and B are parallel: A = ${numText(r.c)}B.`
        : 'A and B are parallel, since one of them is the zero vector.';
    if (r.k === 0 || isZero(r.B)) {
      return `A = ${vecText(r.A)} plus k = ${numText(r.k)} times B = ${vecText(r.B)} adds nothing: kB = 0, so A + kB = A. ${parallel}`;
    }
    const walk = `Walking A = ${vecText(r.A)} and then B = ${vecText(r.B)} ${r.k < 0 ? 'backwards ' : ''}${times}, tip to tail,`;
    const end = isZero(r.sum) ? 'ends back at the origin: A + kB = 0' : `ends at ${sumLabel(r.k)} = ${vecText(r.sum)}`;
    const kB = k === 1 ? '' : `, with ${multiple(r.k)} = ${vecText(r.kB)}`;
    return `${walk} ${end}${kB}. ${parallel}`;
  },
});
