// SPEC topic 3: determinants as signed area (2D) and signed volume (3D). The demo's state is
// 3D (dim is fixed per demo); in '2D' mode only the x and y components of u and v are used
// and everything is drawn in the plane z = 0.
import { add, det, isNegligible, length, lengthSquared, parallelepipedVolume, parallelogramArea, signedParallelepipedVolume, signedParallelogramArea } from '../core';
import type { Vec, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import { matrix, num, numText, term, vecText } from './format';
import { isZero, text, vec3Of } from './lib/ops-util';

type Result =
  | {
      readonly mode: '2D';
      readonly u: Vec; readonly v: Vec;
      readonly det: number; readonly area: number; readonly signed: number;
      /** u and v are parallel (or one is zero): the parallelogram is flat. */
      readonly flat: boolean;
    }
  | {
      readonly mode: '3D';
      readonly u: Vec3; readonly v: Vec3; readonly w: Vec3;
      readonly det: number; readonly volume: number; readonly signed: number;
      /** u, v, w lie in one plane: the parallelepiped is flat. */
      readonly flat: boolean;
    };

const lift = (p: Vec): Vec3 => [p[0], p[1], 0];
/** A parallelogram whose area is below this fraction of its longer side squared is thin (a sliver). */
const THIN = 0.25;

export default defineDemo<Result>({
  id: 'determinant',
  title: 'Determinants: area and volume',
  part: 1,
  topics: [3],
  explanation:
    'Put vectors into the rows of a matrix and its determinant measures what they span: in 2D the parallelogram of ' +
    'u and v has area |det [u; v]|, in 3D the slanted box of u, v and w has volume |det [u; v; w]|. The sign tells ' +
    'the orientation: positive when v turns counter-clockwise from u (2D) or when u, v, w are right-handed (3D). ' +
    'In 2D mode only the x and y parts of u and v count and the picture lies in the plane z = 0.',
  dim: 3,
  inputs: [
    {
      name: 'mode', description: 'two vectors in the plane or three in space', kind: 'choice', default: '2D',
      options: [{ value: '2D', label: '2D: area det [u; v]' }, { value: '3D', label: '3D: volume det [u; v; w]' }],
    },
    { name: 'u', description: 'first row of the matrix', kind: 'vector', default: [3, 1, 0], planar: (s) => s.mode !== '3D' },
    { name: 'v', description: 'second row of the matrix', kind: 'vector', default: [1, 2, 0], color: 'input2', planar: (s) => s.mode !== '3D' },
    {
      name: 'w', description: 'third row of the matrix (3D mode only)', kind: 'vector', default: [0.5, 0.5, 2], color: 'input3',
      inactive: (state) => state.mode !== '3D',
    },
  ],
  // Facing the plane z = 0 (the 2D mode's picture), a little from above and the right.
  view: [0.35, 0.45, 1],
  preset: { label: 'Worked example (SPEC, 2D): det [[4, 2], [5, 3]] = 12 − 10 = 2', state: { mode: '2D', u: [4, 2, 0], v: [5, 3, 0] } },
  tasks: [
    {
      id: 'flip',
      prompt: 'Keep the area of the parallelogram but reverse its orientation: make det[u; v] = −5.',
      goals: [{ readout: 'det[u;v]', equals: -5, tol: 0.1, feedback: { high: 'v is still counter-clockwise from u, or the area is less than 5', low: 'the area is more than 5' } }],
      lock: ['mode', 'w'],
      hints: ['The sign of det[u; v] is the orientation: positive when v is counter-clockwise from u.', 'Swapping the two rows of a matrix changes the sign of its determinant.'],
      solution: { u: [1, 2, 0], v: [3, 1, 0] },
    },
    {
      id: 'flat',
      prompt: 'Drag v until the parallelogram of u and v collapses: det[u; v] = 0.',
      goals: [{ readout: 'det[u;v]', equals: 0, tol: 0.05, feedback: { off: 'the parallelogram still has an area' } }],
      lock: ['mode', 'u', 'w'],
      hints: ['|det[u; v]| is the area of the parallelogram: it is 0 when u and v are parallel.'],
      solution: { v: [1.5, 0.5, 0] },
    },
    {
      id: 'flat-box',
      prompt: 'In 3D, drag w until the parallelepiped of u, v and w is flat: det[u; v; w] = 0.',
      goals: [{ readout: 'det[u;v;w]', equals: 0, tol: 0.05, feedback: { off: 'the parallelepiped still has a volume', missing: 'switch the mode to 3D: in 2D there is no w' } }],
      lock: ['u', 'v'],
      hints: ['|det[u; v; w]| is the volume: it is 0 when w lies in the plane of u and v.', 'u and v lie in the plane z = 0.'],
      solution: { mode: '3D', w: [1, 1, 0] },
    },
  ],

  compute(state): Result {
    const u3 = vec3Of(state, 'u');
    const v3 = vec3Of(state, 'v');
    if (state.mode !== '3D') {
      const u = [u3[0], u3[1]];
      const v = [v3[0], v3[1]];
      const d = det([u, v]);
      const signed = signedParallelogramArea(u, v);
      const flat = isNegligible(signed, length(u) * length(v));
      return { mode: '2D', u, v, det: d, signed, area: parallelogramArea(u, v), flat };
    }
    const w = vec3Of(state, 'w');
    const d = det([u3, v3, w]);
    const signed = signedParallelepipedVolume(u3, v3, w);
    const flat = isNegligible(signed, length(u3) * length(v3) * length(w));
    return { mode: '3D', u: u3, v: v3, w, det: d, signed, volume: parallelepipedVolume(u3, v3, w), flat };
  },

  draw(_state, r): readonly Drawable[] {
    const O: Vec3 = [0, 0, 0];
    const out: Drawable[] = [];
    const arrow = (name: string, to: Vec, color: 'input' | 'input2' | 'input3') => {
      if (!isZero(to)) out.push({ kind: 'arrow', key: name, from: O, to, color, label: name });
    };
    if (r.mode === '2D') {
      const u = lift(r.u);
      const v = lift(r.v);
      arrow('u', u, 'input');
      arrow('v', v, 'input2');
      if (!r.flat) {
        // A thin parallelogram's centre lies between the tips of u and v, where their labels are:
        // its area is then written at its far corner u + v instead.
        const thin = r.area < THIN * Math.max(lengthSquared(r.u), lengthSquared(r.v));
        const area = `area ${numText(r.area)}`;
        out.push({ kind: 'polygon', key: 'parallelogram', vertices: [O, u, add(u, v), v], color: 'surface', ...(thin ? {} : { label: area }) });
        if (thin) out.push({ kind: 'label', key: 'area', at: add(u, v), text: area });
        out.push({ kind: 'angle', key: 'turn', at: O, u, v, color: r.signed > 0 ? 'ok' : 'bad', label: r.signed > 0 ? 'counter-clockwise' : 'clockwise' });
      }
      return out;
    }
    arrow('u', r.u, 'input');
    arrow('v', r.v, 'input2');
    arrow('w', r.w, 'input3');
    if (!r.flat) {
      out.push({ kind: 'parallelepiped', key: 'box', origin: O, u: r.u, v: r.v, w: r.w, color: 'surface', label: `volume ${numText(r.volume)}` });
    }
    return out;
  },

  formula(_state, r) {
    if (r.mode === '2D') {
      const [u1, u2] = r.u;
      const [v1, v2] = r.v;
      const orient = r.flat ? text('flat') : r.signed > 0 ? text('v counter-clockwise from u') : text('v clockwise from u');
      const lines = [
        {
          symbolic: '\\det[u; v] = \\det\\begin{bmatrix} u_1 & u_2 \\\\ v_1 & v_2 \\end{bmatrix} = u_1 v_2 - u_2 v_1',
          substituted: `\\det ${matrix([r.u, r.v])} = ${term(u1)} \\cdot ${term(v2)} - ${term(u2)} \\cdot ${term(v1)}`,
          result: num(r.det),
        },
        { symbolic: '\\text{area} = |\\det[u; v]|', substituted: `|${num(r.signed)}|`, result: `${num(r.area)},\\; ${orient}` },
      ];
      if (r.flat) {
        return {
          lines, tone: 'warn' as const,
          message: 'u and v are parallel (or one is zero), so det [u; v] = 0: they span no parallelogram, its area is 0',
        };
      }
      return { lines, tone: 'ok' as const };
    }
    const [u1, u2, u3] = r.u;
    const [v1, v2, v3] = r.v;
    const [w1, w2, w3] = r.w;
    const orient = r.flat ? text('flat') : r.signed > 0 ? text('u, v, w right-handed') : text('u, v, w left-handed');
    const lines = [
      { symbolic: '\\det[u; v; w]', substituted: `\\det ${matrix([r.u, r.v, r.w])}`, result: num(r.det) },
      {
        symbolic: 'u_1 (v_2 w_3 - v_3 w_2) - u_2 (v_1 w_3 - v_3 w_1) + u_3 (v_1 w_2 - v_2 w_1)',
        substituted:
          `${term(u1)} (${term(v2)} \\cdot ${term(w3)} - ${term(v3)} \\cdot ${term(w2)}) - ` +
          `${term(u2)} (${term(v1)} \\cdot ${term(w3)} - ${term(v3)} \\cdot ${term(w1)}) + ` +
          `${term(u3)} (${term(v1)} \\cdot ${term(w2)} - ${term(v2)} \\cdot ${term(w1)})`,
        result: num(r.det),
      },
      { symbolic: '\\text{volume} = |\\det[u; v; w]|', substituted: `|${num(r.signed)}|`, result: `${num(r.volume)},\\; ${orient}` },
    ];
    if (r.flat) {
      return {
        lines, tone: 'warn' as const,
        message: 'u, v and w lie in one plane (or one is zero), so det [u; v; w] = 0: they span no solid, its volume is 0',
      };
    }
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    return {
      'det[u;v]': r.mode === '2D' ? r.det : null,
      area: r.mode === '2D' ? r.area : null,
      'det[u;v;w]': r.mode === '3D' ? r.det : null,
      volume: r.mode === '3D' ? r.volume : null,
    };
  },

  describe(_state, r) {
    if (r.mode === '2D') {
      const uv = `u = ${vecText(r.u)} and v = ${vecText(r.v)}`;
      if (r.flat) return `In the plane, ${uv} are parallel (or one is zero), so det [u; v] = 0: they span no parallelogram, its area is 0.`;
      const turn = r.signed > 0 ? 'positive: v turns counter-clockwise from u' : 'negative: v turns clockwise from u';
      return `In the plane, ${uv} span a parallelogram of area ${numText(r.area)}. det [u; v] = ${numText(r.det)} is ${turn}.`;
    }
    const uvw = `u = ${vecText(r.u)}, v = ${vecText(r.v)} and w = ${vecText(r.w)}`;
    if (r.flat) return `In space, ${uvw} lie in one plane (or one is zero), so det [u; v; w] = 0: they span no solid, its volume is 0.`;
    const hand = r.signed > 0 ? 'positive: u, v, w are right-handed' : 'negative: u, v, w are left-handed';
    return `In space, ${uvw} span a parallelepiped of volume ${numText(r.volume)}. det [u; v; w] = ${numText(r.det)} is ${hand}.`;
  },
});
