// SPEC topic 10: the plane through three points, its normal N and its equation Ax + By + Cz = D.
import { cross, length, planeFromPoints, vectorBetween } from '../core';
import type { Built, Plane, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { numText, ptText, term, vec, vecText } from './format';
import { arrowFrom, centroid, linearTeX, okView, planeEquationTeX, planeEquationText, tidyPlane, unitArrowFrom, v3, warnView } from './lib/apps-util';

interface PlaneResult {
  /** P2 − P1 and P3 − P1, the edges the core crosses. */
  readonly e1: Vec3;
  readonly e2: Vec3;
  /** The notes' edges P1 − P2 and P3 − P1 and their cross product. */
  readonly notesE1: Vec3;
  readonly notesN: Vec3;
  readonly plane: Built<Plane, 'coincident' | 'collinear'>;
  /** The equation rescaled to read simply, [A, B, C, D]. */
  readonly tidy: readonly [number, number, number, number] | null;
}

/** The notes' worked example (SPEC topic 10): the preset's three points. */
const NOTES_POINTS: readonly Vec3[] = [[1, 1, 1], [1, 0, 1], [2, 1, 2]];

/** Longest display length of the normal arrow; a longer N is drawn at this length (direction only). */
const MAX_ARROW = 3;

export default defineDemo<PlaneResult>({
  id: 'plane',
  title: 'Planes',
  part: 3,
  topics: [10],
  explanation:
    'Three points that are not on one line fix a plane. Crossing two edge vectors gives a normal N = <A, B, C>, perpendicular to the plane, and every point P of the plane satisfies N • P = N • P1, i.e. Ax + By + Cz = D. Any non-zero multiple of N (even −N) describes the same plane.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P1', description: 'first point of the plane', default: [2, 0, 0], color: 'input' },
    { kind: 'point', name: 'P2', description: 'second point of the plane', default: [0, 2, 0], color: 'input2' },
    { kind: 'point', name: 'P3', description: 'third point of the plane', default: [0, 0, 2], color: 'input3' },
  ],
  // The default oblique view sees x + y + z = 2 face-on (N end-on) and the notes' x − z = 0 edge-on.
  view: [-0.25, 0.45, 0.85],
  preset: {
    label: "Notes' example: (1,1,1), (1,0,1), (2,1,2) → <0,1,0> × <1,0,1> = <1,0,−1>, plane x − z = 0",
    state: { P1: [1, 1, 1], P2: [1, 0, 1], P3: [2, 1, 2] },
  },
  tasks: [
    {
      id: 'horizontal',
      prompt: 'Move P3 so that the plane through the three points is horizontal: its normal N points along z.',
      goals: [
        { readout: 'N', of: 'x', equals: 0, tol: 0.05, feedback: { off: 'the plane still tilts: N has an x part', missing: 'the points are collinear: they define no plane' } },
        { readout: 'N', of: 'y', equals: 0, tol: 0.05, feedback: { off: 'the plane still tilts: N has a y part', missing: 'the points are collinear: they define no plane' } },
      ],
      lock: ['P1', 'P2'],
      hints: ['N = (P2 − P1) × (P3 − P1).', 'P1 and P2 lie at height z = 0: put P3 there too (but not on their line).'],
      solution: { P3: [0, 0, 0] },
    },
    {
      id: 'through-origin',
      prompt: 'Move P1 so that the plane passes through the origin: D = 0 in N • P = D.',
      goals: [{ readout: 'D', equals: 0, tol: 0.05, feedback: { off: 'the origin is not on the plane yet', missing: 'the points are collinear: they define no plane' } }],
      lock: ['P2', 'P3'],
      hints: ['D = N • P1: the origin satisfies N • P = D only when D = 0.', 'P2 and P3 both have x = 0.'],
      solution: { P1: [0, -1, 1] },
    },
  ],

  compute(state) {
    const P1 = v3(state, 'P1');
    const P2 = v3(state, 'P2');
    const P3 = v3(state, 'P3');
    const notesE1 = vectorBetween(P2, P1);
    const e2 = vectorBetween(P1, P3);
    const plane = planeFromPoints(P1, P2, P3);
    return {
      e1: vectorBetween(P1, P2),
      e2,
      notesE1,
      notesN: cross(notesE1, e2),
      plane,
      tidy: plane.kind === 'ok' ? tidyPlane(plane.value.normal, plane.value.d) : null,
    };
  },

  draw(state, r) {
    const P1 = v3(state, 'P1');
    const P2 = v3(state, 'P2');
    const P3 = v3(state, 'P3');
    const out: Drawable[] = [
      { kind: 'point', key: 'P1', at: P1, color: 'input', label: 'P1' },
      { kind: 'point', key: 'P2', at: P2, color: 'input2', label: 'P2' },
      { kind: 'point', key: 'P3', at: P3, color: 'input3', label: 'P3' },
    ];
    if (r.plane.kind !== 'ok' || r.tidy === null) {
      // No plane: show that the points sit on one line (or on top of each other).
      out.push(
        { kind: 'segment', key: 'deg12', from: P1, to: P2, color: 'helper', dashed: true },
        { kind: 'segment', key: 'deg13', from: P1, to: P3, color: 'helper', dashed: true },
      );
      return out;
    }
    const { normal, d } = r.plane.value;
    const c = centroid([P1, P2, P3]);
    const span = Math.max(length(r.e1), length(r.e2), length(vectorBetween(P2, P3)));
    const nLen = length(normal);
    out.push(
      { kind: 'plane', key: 'plane', normal, d, center: c, size: Math.max(2, 2 * span), color: 'surface', opacity: 0.25, label: planeEquationText([r.tidy[0], r.tidy[1], r.tidy[2]], r.tidy[3]) },
      { kind: 'polygon', key: 'triangle', vertices: [P1, P2, P3], color: 'surface', opacity: 0.5 },
      ...arrowFrom(P1, r.e1, { key: 'e1', color: 'helper', label: 'P2 − P1' }),
      ...arrowFrom(P1, r.e2, { key: 'e2', color: 'helper', label: 'P3 − P1' }),
      ...(nLen <= MAX_ARROW
        ? arrowFrom(P1, normal, { key: 'N', color: 'result', label: `N = ${vecText(normal)}` })
        : unitArrowFrom(P1, normal, MAX_ARROW, { key: 'N', color: 'result', label: 'N (direction)' })),
      { kind: 'right-angle', key: 'perp', at: P1, u: r.e1, v: normal, size: 0.25, color: 'helper' },
    );
    return out;
  },

  formula(state, r) {
    const P1 = v3(state, 'P1');
    const lines: FormulaLine[] = [
      {
        symbolic: 'N = (P_2 - P_1) \\times (P_3 - P_1)',
        substituted: `${vec(r.e1)} \\times ${vec(r.e2)}`,
        result: r.plane.kind === 'ok' ? vec(r.plane.value.normal) : vec(cross(r.e1, r.e2)),
      },
    ];
    if (r.plane.kind !== 'ok' || r.tidy === null) {
      const msg = r.plane.kind === 'ok' ? 'no plane' : r.plane.message;
      return warnView(lines, `${msg}; N = (P2 − P1) × (P3 − P1) vanishes, so there is no normal and no equation.`);
    }
    const { normal, d } = r.plane.value;
    lines.push(
      {
        symbolic: '\\text{notes: } (P_1 - P_2) \\times (P_3 - P_1)',
        substituted: `${vec(r.notesE1)} \\times ${vec(r.e2)}`,
        result: `${vec(r.notesN)} = -N \\text{ (same plane)}`,
      },
      {
        symbolic: 'N \\bullet P = N \\bullet P_1',
        substituted: `${linearTeX([[normal[0], 'x'], [normal[1], 'y'], [normal[2], 'z']])} = ${vec(normal)} \\bullet ${vec(P1)}`,
        result: planeEquationTeX(normal, d),
      },
    );
    const k = factor(normal, r.tidy);
    if (k !== 1) {
      lines.push({
        symbolic: 'Ax + By + Cz = D',
        substituted: `\\text{divide by } ${term(k)}`,
        result: planeEquationTeX([r.tidy[0], r.tidy[1], r.tidy[2]], r.tidy[3]),
      });
    }
    return okView(lines);
  },

  readouts(state, r) {
    const ok = r.plane.kind === 'ok';
    return {
      'P2 − P1': r.e1,
      'P3 − P1': r.e2,
      N: ok ? r.plane.value.normal : null,
      D: ok ? r.plane.value.d : null,
      'N (notes)': ok ? r.notesN : null,
      'A, B, C, D': r.tidy,
    };
  },

  describe(state, r) {
    const pts = `P1 ${ptText(v3(state, 'P1'))}, P2 ${ptText(v3(state, 'P2'))} and P3 ${ptText(v3(state, 'P3'))}`;
    if (r.plane.kind !== 'ok' || r.tidy === null) {
      return `The points ${pts} lie on one line (or coincide), so (P2 − P1) × (P3 − P1) = 0: they fix no plane, and there is no normal and no equation.`;
    }
    const isNotes = ['P1', 'P2', 'P3'].every((k, i) => v3(state, k).every((x, j) => x === NOTES_POINTS[i][j]));
    const notes = isNotes ? ` (the notes cross (P1 − P2) × (P3 − P1) = ${vecText(r.notesN)}, which is −N: the same plane)` : '';
    return `The plane through ${pts} has the normal N = (P2 − P1) × (P3 − P1) = ${vecText(r.plane.value.normal)}${notes} and the equation ${planeEquationText([r.tidy[0], r.tidy[1], r.tidy[2]], r.tidy[3])}.`;
  },
});

/** The factor k with N = k <A, B, C> (the tidy equation is N • P = D divided by k). */
function factor(normal: Vec3, t: readonly [number, number, number, number]): number {
  const i = t.findIndex((x, j) => j < 3 && x !== 0);
  return i < 0 ? 1 : normal[i] / t[i];
}
