// SPEC topic 7: the cross product: components, the matrix form [a]× b, the parallelogram whose
// area is |a × b|, the right-hand-rule direction, and the zero result for parallel vectors.
import { add, angleBetween, cross, crossMatrix, dot, isParallel, length, lengthSquared, matMul, parallelogramArea } from '../core';
import type { Built, Matrix, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { deg, matrix, numText, sqrtExact, sqrtText, term, vec, vecText } from './format';
import { isZero, num0, sqrtTex, text, vec3Of } from './lib/ops-util';

interface Result {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly c: Vec3;
  /** [a]×, the skew matrix of a. */
  readonly M: Matrix;
  /** [a]× b with b as a column (3 × 1). */
  readonly Mb: Matrix;
  readonly area: number;
  readonly c2: number;
  readonly theta: Built<number, 'zero-vector'>;
  readonly parallel: boolean;
  readonly ac: number;
  readonly bc: number;
}

const O: Vec3 = [0, 0, 0];

export default defineDemo<Result>({
  id: 'cross-product',
  title: 'The cross product',
  part: 2,
  topics: [7],
  explanation:
    'The cross product a × b is a new vector at right angles to both a and b. Its length |a| |b| sin θ is the area ' +
    'of the parallelogram they span, and its direction follows the right-hand rule: curl the fingers of your right ' +
    'hand from a to b and the thumb points along a × b. The same product is a matrix made from a times b as a ' +
    'column. Parallel vectors span no area, so their cross product is the zero vector.',
  dim: 3,
  inputs: [
    { name: 'a', description: 'first vector', kind: 'vector', default: [2, 0, 1] },
    { name: 'b', description: 'second vector', kind: 'vector', default: [1, 1, -1], color: 'input2' },
  ],
  // The notes' a, b span the plane x = z, which the default view sees edge-on.
  preset: { label: "Notes' example (topic 10): ⟨0, 1, 0⟩ × ⟨1, 0, 1⟩ = ⟨1, 0, −1⟩", state: { a: [0, 1, 0], b: [1, 0, 1] }, view: [-0.4, 0.5, 0.8] },
  tasks: [
    {
      id: 'parallel',
      prompt: 'Drag b until a × b is the zero vector.',
      goals: [{ readout: '|a × b|', equals: 0, tol: 0.05, feedback: { off: 'the parallelogram of a and b still has an area' } }],
      lock: ['a'],
      hints: ['|a × b| = |a| |b| sin θ is the area of the parallelogram of a and b.', 'It is 0 when a and b are parallel.'],
      solution: { b: [4, 0, 2] },
    },
    {
      id: 'i-cross-j',
      prompt: 'Set a and b so that a × b = <0, 0, 1>, as i × j = k.',
      goals: [{ readout: 'a × b', equals: [0, 0, 1], tol: 0.05, feedback: { off: 'a × b is not <0, 0, 1> yet' } }],
      hints: ['a × b is perpendicular to both a and b: put them in the plane z = 0.', 'Right-hand rule: from a to b counter-clockwise seen from +z, with a parallelogram of area 1.'],
      solution: { a: [1, 0, 0], b: [0, 1, 0] },
    },
  ],

  compute(state): Result {
    const a = vec3Of(state, 'a');
    const b = vec3Of(state, 'b');
    const c = cross(a, b);
    const M = crossMatrix(a);
    return {
      a, b, c, M, Mb: matMul(M, b.map((x) => [x])),
      area: parallelogramArea(a, b), c2: lengthSquared(c),
      theta: angleBetween(a, b), parallel: isParallel(a, b),
      ac: dot(a, c), bc: dot(b, c),
    };
  },

  draw(_state, r): readonly Drawable[] {
    const out: Drawable[] = [];
    if (!isZero(r.a)) out.push({ kind: 'arrow', key: 'a', from: O, to: r.a, color: 'input', label: 'a' });
    if (!isZero(r.b)) out.push({ kind: 'arrow', key: 'b', from: O, to: r.b, color: 'input2', label: 'b' });
    if (r.parallel) return out;
    out.push({ kind: 'polygon', key: 'parallelogram', vertices: [O, r.a, add(r.a, r.b), r.b], color: 'surface', label: `area = |a × b| = ${numText(r.area)}` });
    out.push({ kind: 'arrow', key: 'axb', from: O, to: r.c, color: 'result', label: 'a × b' });
    out.push({ kind: 'right-angle', key: 'right-a', at: O, u: r.a, v: r.c, color: 'result' });
    out.push({ kind: 'right-angle', key: 'right-b', at: O, u: r.b, v: r.c, color: 'result' });
    out.push({ kind: 'angle', key: 'turn', at: O, u: r.a, v: r.b, color: 'helper', label: 'a → b' });
    return out;
  },

  formula(_state, r) {
    const [a1, a2, a3] = r.a;
    const [b1, b2, b3] = r.b;
    const t = (x: number, y: number, z: number, w: number) => `${term(x)} \\cdot ${term(y)} - ${term(z)} \\cdot ${term(w)}`;
    const lines = [
      {
        symbolic: 'a \\times b = \\langle a_2 b_3 - a_3 b_2,\\; a_3 b_1 - a_1 b_3,\\; a_1 b_2 - a_2 b_1 \\rangle',
        substituted: `\\langle ${t(a2, b3, a3, b2)},\\; ${t(a3, b1, a1, b3)},\\; ${t(a1, b2, a2, b1)} \\rangle`,
        result: vec(r.c),
      },
      {
        symbolic: 'a \\times b = \\begin{bmatrix} 0 & -a_3 & a_2 \\\\ a_3 & 0 & -a_1 \\\\ -a_2 & a_1 & 0 \\end{bmatrix} b',
        substituted: `${matrix(r.M)} ${matrix(r.b.map((x) => [x]))}`,
        result: matrix(r.Mb),
      },
    ];
    if (r.parallel) {
      const why = isZero(r.a) || isZero(r.b)
        ? `${isZero(r.a) ? 'a' : 'b'} is the zero vector`
        : 'a and b are parallel (one is a multiple of the other)';
      return {
        lines, tone: 'warn' as const,
        message: `${why}, so a × b = 0: they span no parallelogram (area 0) and give no normal direction`,
      };
    }
    const theta = r.theta.kind === 'ok' ? r.theta.value : 0;
    lines.push(
      {
        symbolic: '|a \\times b| = |a|\\,|b| \\sin\\theta',
        substituted: `${sqrtTex(lengthSquared(r.a))} \\cdot ${sqrtTex(lengthSquared(r.b))} \\cdot \\sin ${deg(theta)}`,
        result: `${sqrtExact(r.c2)} = ${text('area')}`,
      },
      {
        symbolic: 'a \\bullet (a \\times b) = b \\bullet (a \\times b) = 0',
        substituted: text('orthogonal to both'),
        result: `${num0(r.ac, length(r.a) * r.area)},\\; ${num0(r.bc, length(r.b) * r.area)}`,
      },
    );
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    return {
      'a × b': r.c,
      '|a × b|': r.area,
      'θ°': r.theta.kind === 'ok' ? (r.theta.value * 180) / Math.PI : null,
      'a•(a×b)': r.ac,
      'b•(a×b)': r.bc,
    };
  },

  describe(_state, r) {
    const ab = `a = ${vecText(r.a)} and b = ${vecText(r.b)}`;
    if (r.parallel) {
      const why = isZero(r.a) || isZero(r.b) ? `${isZero(r.a) ? 'a' : 'b'} is the zero vector` : 'they are parallel (one is a multiple of the other)';
      return `For ${ab}, ${why}, so a × b = 0: they span no parallelogram (area 0) and give no normal direction.`;
    }
    return `For ${ab}, a × b = ${vecText(r.c)}: at right angles to both, pointing by the right-hand rule from a to b. Its length ${sqrtText(r.c2)} is the area of the parallelogram of a and b.`;
  },
});
