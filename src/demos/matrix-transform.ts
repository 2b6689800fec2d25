// SPEC topic 8: matrix multiplication and transformations. Points are row vectors: x T. Two
// preset transforms T1, T2 (homogeneous 4 × 4) applied to a letter F in both orders, x T1 T2
// versus x T2 T1, with the composed matrices.
import { applyTransform, compose, det, isNegligible, length, rotationX, rotationY, rotationZ, scaling, shear, sub, translation } from '../core';
import type { Matrix, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { ChoiceInput, DemoState } from './types';
import { deg, matrix, num, numText, pt, ptText } from './format';
import { flatten, numOf, snapMatrix, snapVec, text, vec3Of } from './lib/ops-util';

type Kind = 'rotateX' | 'rotateY' | 'rotateZ' | 'scale' | 'scaleX' | 'shear' | 'translate';

const OPTIONS: ChoiceInput['options'] = [
  { value: 'rotateX', label: 'rotate about x (amount in quarter turns)' },
  { value: 'rotateY', label: 'rotate about y (amount in quarter turns)' },
  { value: 'rotateZ', label: 'rotate about z (amount in quarter turns)' },
  { value: 'scale', label: 'scale by the amount' },
  { value: 'scaleX', label: 'stretch x by the amount' },
  { value: 'shear', label: 'shear: x += amount · y' },
  { value: 'translate', label: 'translate x by the amount' },
];

/** A transform preset: its matrix, its name in TeX and in words. */
function transform(kind: string, a: number): { M: Matrix; tex: string; words: string } {
  const angle = (a * Math.PI) / 2;
  const turn = `${numText(a * 90)}°`;
  switch (kind as Kind) {
    case 'rotateX': return { M: rotationX(angle), tex: `R_x(${deg(angle)})`, words: `a turn of ${turn} about x` };
    case 'rotateY': return { M: rotationY(angle), tex: `R_y(${deg(angle)})`, words: `a turn of ${turn} about y` };
    case 'rotateZ': return { M: rotationZ(angle), tex: `R_z(${deg(angle)})`, words: `a turn of ${turn} about z` };
    case 'scale': return { M: scaling(a, a, a), tex: `S(${num(a)})`, words: `a scaling by ${numText(a)}` };
    case 'scaleX': return { M: scaling(a, 1, 1), tex: `S_x(${num(a)})`, words: `a stretch of x by ${numText(a)}` };
    case 'shear': return { M: shear({ xy: a }), tex: `H_{xy}(${num(a)})`, words: `a shear x += ${numText(a)} y` };
    case 'translate':
    default: return { M: translation(a, 0, 0), tex: `\\operatorname{Tr}_x(${num(a)})`, words: `a translation by ${numText(a)} along x` };
  }
}

/** An extruded letter F: three boxes (corner i = bit0 → x1, bit1 → y1, bit2 → z1). */
const BOXES: readonly (readonly [number, number, number, number])[] = [
  [0, 0.5, 0, 2.5], // stem
  [0.5, 1.6, 2, 2.5], // top bar
  [0.5, 1.2, 1.1, 1.6], // middle bar
];
const DEPTH = 0.4;
const BOX_FACES = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]] as const;
const F_VERTICES: readonly Vec3[] = BOXES.flatMap(([x0, x1, y0, y1]) =>
  Array.from({ length: 8 }, (_, i): Vec3 => [i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? DEPTH : 0]),
);
// The bars' faces against the stem (−x) are inside the F: left out.
const F_FACES: readonly (readonly number[])[] = BOXES.flatMap((_, b) =>
  BOX_FACES.filter((_, f) => b === 0 || f !== 4).map((face) => face.map((i) => 8 * b + i)),
);

interface Result {
  readonly T1: Matrix;
  readonly T2: Matrix;
  readonly tex1: string;
  readonly tex2: string;
  readonly words1: string;
  readonly words2: string;
  readonly T12: Matrix;
  readonly T21: Matrix;
  readonly det12: number;
  readonly singular: boolean;
  readonly commute: boolean;
  readonly x: Vec3;
  readonly x12: Vec3;
  readonly x21: Vec3;
  readonly F12: readonly Vec3[];
  readonly F21: readonly Vec3[];
}

function sameMatrix(a: Matrix, b: Matrix): boolean {
  const scale = Math.max(1, ...a.flatMap((row) => row.map(Math.abs)), ...b.flatMap((row) => row.map(Math.abs)));
  return a.every((row, i) => isNegligible(length(sub(row, b[i])), scale));
}

export default defineDemo<Result>({
  id: 'matrix-transform',
  title: 'Matrix multiplication and transformations',
  part: 2,
  topics: [8],
  explanation:
    'A point is a row vector x, and a transformation is a matrix T applied as x T; the 4 × 4 (homogeneous) form ' +
    'lets translation be a matrix too. Doing T1 first and then T2 is x T1 T2, so the two matrices can be multiplied ' +
    'once into T1 T2 and used for every corner of the shape. Matrix products do not commute: the green F (x T1 T2) ' +
    'and the purple F (x T2 T1) usually end up in different places. The rotation amount counts quarter turns (1 = 90°).',
  dim: 3,
  inputs: [
    { name: 'T1', description: 'the transform applied first', kind: 'choice', default: 'rotateZ', options: OPTIONS },
    { name: 'a1', description: 'amount of T1 (quarter turns, factor or distance)', kind: 'scalar', default: 1, min: -4, max: 4, step: 0.05 },
    { name: 'T2', description: 'the transform applied second', kind: 'choice', default: 'translate', options: OPTIONS },
    { name: 'a2', description: 'amount of T2 (quarter turns, factor or distance)', kind: 'scalar', default: 2, min: -4, max: 4, step: 0.05 },
    { name: 'x', description: 'a point to follow through both orders', kind: 'point', default: [1.6, 2.5, 0] },
  ],
  preset: {
    label: 'Instructive: two quarter turns, about x and then about y, do not commute',
    state: { T1: 'rotateX', a1: 1, T2: 'rotateY', a2: 1 },
  },
  tasks: [
    {
      id: 'to-origin',
      prompt: 'Where must x start so that x T1 T2 (first the quarter turn, then the translation) ends at the origin?',
      goals: [{ readout: 'x T1 T2', equals: [0, 0, 0], tol: 0.05, feedback: { off: 'x T1 T2 is not the origin yet' } }],
      lock: ['T1', 'a1', 'T2', 'a2'],
      hints: ['Undo the steps in reverse order: first undo the translation, then the turn.', 'x T1 must be (−2, 0, 0); a quarter turn about z takes (x, y) to (−y, x).'],
      solution: { x: [0, 2, 0] },
    },
    {
      id: 'double-volume',
      prompt: 'Choose T1 so that the composed matrix T1 T2 doubles every volume: det(T1 T2) = 2.',
      goals: [{ readout: 'det(T1T2)', equals: 2, tol: 0.01, feedback: { low: 'det(T1 T2) is below 2', high: 'det(T1 T2) is above 2' } }],
      lock: ['T2', 'a2', 'x'],
      hints: ['det(T1 T2) = det(T1) det(T2); a rotation or a translation has determinant 1.', 'Stretching x by a factor multiplies volumes by that factor.'],
      solution: { T1: 'scaleX', a1: 2 },
    },
  ],

  compute(state: DemoState): Result {
    const t1 = transform(state.T1 as string, numOf(state, 'a1'));
    const t2 = transform(state.T2 as string, numOf(state, 'a2'));
    const T12 = compose(t1.M, t2.M);
    const T21 = compose(t2.M, t1.M);
    const det12 = det(T12);
    const bound = T12.slice(0, 3).reduce((s, row) => s * length(row.slice(0, 3)), 1);
    const x = vec3Of(state, 'x');
    return {
      T1: t1.M, T2: t2.M, tex1: t1.tex, tex2: t2.tex, words1: t1.words, words2: t2.words, T12, T21, det12,
      singular: isNegligible(det12, bound),
      commute: sameMatrix(T12, T21),
      x, x12: applyTransform(x, T12), x21: applyTransform(x, T21),
      F12: F_VERTICES.map((v) => applyTransform(v, T12)),
      F21: F_VERTICES.map((v) => applyTransform(v, T21)),
    };
  },

  draw(_state, r): readonly Drawable[] {
    return [
      { kind: 'polyhedron', key: 'F', vertices: F_VERTICES, faces: F_FACES, color: 'helper', opacity: 0.15, dashed: true, label: 'F' },
      { kind: 'polyhedron', key: 'F12', vertices: r.F12, faces: F_FACES, color: 'result', opacity: 0.35, label: 'F T1 T2' },
      { kind: 'polyhedron', key: 'F21', vertices: r.F21, faces: F_FACES, color: 'input3', opacity: 0.35, label: 'F T2 T1' },
      { kind: 'point', key: 'x', at: r.x, color: 'input', label: 'x' },
      { kind: 'point', key: 'x12', at: r.x12, color: 'result', label: `x T1 T2 = ${ptText(snapVec(r.x12))}` },
      { kind: 'point', key: 'x21', at: r.x21, color: 'input3', label: `x T2 T1 = ${ptText(snapVec(r.x21))}` },
      { kind: 'segment', key: 'to12', from: r.x, to: r.x12, color: 'helper', dashed: true, opacity: 0.5 },
      { kind: 'segment', key: 'to21', from: r.x, to: r.x21, color: 'helper', dashed: true, opacity: 0.5 },
    ];
  },

  formula(_state, r) {
    const lines = [
      { symbolic: 'T_1', substituted: r.tex1, result: matrix(snapMatrix(r.T1)) },
      { symbolic: 'T_2', substituted: r.tex2, result: matrix(snapMatrix(r.T2)) },
      { symbolic: 'T_1 T_2', substituted: `${r.tex1}\\, ${r.tex2}`, result: matrix(snapMatrix(r.T12)) },
      { symbolic: 'T_2 T_1', substituted: `${r.tex2}\\, ${r.tex1}`, result: matrix(snapMatrix(r.T21)) },
      {
        symbolic: 'x\\,T_1 T_2 \\;\\text{vs}\\; x\\,T_2 T_1',
        substituted: `${pt(snapVec(r.x12))} \\;\\text{vs}\\; ${pt(snapVec(r.x21))}`,
        result: r.commute ? text('T1 T2 = T2 T1: these two commute') : `T_1 T_2 \\ne T_2 T_1:\\ ${text('the order matters')}`,
      },
    ];
    if (r.singular) {
      return {
        lines, tone: 'warn' as const,
        message: `T1 T2 is singular (det = ${numText(r.det12)}): a factor of 0 squashes the F flat, and no matrix can undo that`,
      };
    }
    return { lines, tone: 'ok' as const };
  },

  matrixReadouts: ['T1', 'T2', 'T1T2', 'T2T1'],
  readouts(_state, r) {
    return {
      T1: flatten(r.T1),
      T2: flatten(r.T2),
      T1T2: flatten(r.T12),
      T2T1: flatten(r.T21),
      'det(T1T2)': r.det12,
      'x T1 T2': r.x12,
      'x T2 T1': r.x21,
    };
  },

  describe(_state, r) {
    const order = `First T1, ${r.words1}, then T2, ${r.words2}: the point x ${ptText(r.x)} goes to x T1 T2 = ${ptText(snapVec(r.x12))}`;
    const other = r.commute
      ? `, and the other order gives the same point: these two commute (T1 T2 = T2 T1).`
      : `, while the other order gives x T2 T1 = ${ptText(snapVec(r.x21))}: T1 T2 ≠ T2 T1, the order matters.`;
    const flat = r.singular ? ` T1 T2 is singular (det = ${numText(r.det12)}): the F is squashed flat.` : '';
    return `${order}${other}${flat}`;
  },
});
