// SPEC topic 11: outward-pointing normals of a polyhedron's faces and of a polygon's edges.
import {
  add, edgeOutwardNormals, faceOutwardNormal, handedness, isNegligible, length, planeFromPointNormal,
  polygonNormal, scale, signedDistancePointPlane, signedParallelepipedVolume, vectorBetween,
} from '../core';
import type { Built, Handedness, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, vec, vecText } from './format';
import { arrowFrom, centroid, okView, texTable, unitArrowFrom, v3, warnView } from './lib/apps-util';

/** Faces of the tetrahedron V0…V3, counter-clockwise seen from outside when det[V1−V0; V2−V0; V3−V0] > 0. */
export const TETRA_FACES: readonly (readonly [number, number, number])[] = [
  [0, 2, 1], // opposite V3
  [0, 1, 3], // opposite V2
  [0, 3, 2], // opposite V1
  [1, 2, 3], // opposite V0
];

const POLY_NAMES = ['p0', 'p1', 'p2', 'p3'] as const;
const TETRA_NAMES = ['V0', 'V1', 'V2', 'V3'] as const;
const ARROW = 1; // display length of every normal (directions matter; values are in the readouts)
/** Where along edge e(i) its name is written (a fraction of the edge). */
const EDGE_LABEL_AT = 0.3;

interface OutwardResult {
  readonly V: readonly Vec3[];
  readonly faceNormals: readonly Built<Vec3, 'too-few-vertices' | 'collinear'>[];
  /** det[V1 − V0; V2 − V0; V3 − V0] (six times the signed volume). */
  readonly det: number;
  readonly orientation: Handedness;
  readonly p: readonly Vec3[];
  readonly N: Built<Vec3, 'too-few-vertices' | 'collinear'>;
  readonly n: Built<Vec3[], 'too-few-vertices' | 'collinear'>;
  /** The vertex farthest off the plane of p0 with normal N, when the polygon is not flat. */
  readonly offPlane: { readonly index: number; readonly distance: number } | null;
}

function showPolygon(show: unknown): boolean {
  return show !== 'polyhedron';
}
function showPolyhedron(show: unknown): boolean {
  return show !== 'polygon';
}

function tetraMessage(r: OutwardResult): string | null {
  if (r.orientation.kind === 'degenerate') {
    return `the four vertices lie in one plane (det[V1 − V0; V2 − V0; V3 − V0] = ${numText(r.det)}): the tetrahedron is flat, so its faces have no outside`;
  }
  if (r.orientation.kind === 'left-handed') {
    return `det[V1 − V0; V2 − V0; V3 − V0] = ${numText(r.det)} < 0: a vertex has been dragged through the opposite face, so the faces now run clockwise seen from outside and every normal (p1 − p0) × (p2 − p1) points inward`;
  }
  const bad = r.faceNormals.findIndex((f) => f.kind !== 'ok');
  if (bad >= 0) return `face ${bad} has no area, so it has no normal`;
  return null;
}

function polygonMessage(r: OutwardResult): string | null {
  if (r.N.kind !== 'ok') return `the polygon p0…p3 is degenerate: ${r.N.message}, so it has no normal N and no edge normals`;
  if (r.offPlane) {
    return `the polygon is not flat: ${POLY_NAMES[r.offPlane.index]} is ${numText(Math.abs(r.offPlane.distance))} off the plane through p0 with normal N, so the edge normals n(i) = e(i) × N only roughly lie in the polygon`;
  }
  return null;
}

export default defineDemo<OutwardResult>({
  id: 'outward-normals',
  title: 'Outward-pointing normals',
  part: 3,
  topics: [11],
  explanation:
    'A face whose vertices run counter-clockwise when seen from outside gets an outward normal from the cross product of two consecutive edges, (p1 − p0) × (p2 − p1). Inside a flat polygon with normal N, crossing each edge e(i) with N gives a normal n(i) that lies in the polygon’s plane and points away from it. Normals are drawn at unit length; drag a tetrahedron vertex through the opposite face and watch them all turn inward.',
  dim: 3,
  inputs: [
    { kind: 'choice', name: 'show', description: 'which shape to show', default: 'both', options: [
      { value: 'both', label: 'polygon and polyhedron' },
      { value: 'polygon', label: 'polygon only' },
      { value: 'polyhedron', label: 'polyhedron only' },
    ] },
    { kind: 'point', name: 'V0', description: 'tetrahedron vertex 0', default: [-3, -1, 0], color: 'input', inactive: (s) => !showPolyhedron(s.show) },
    { kind: 'point', name: 'V1', description: 'tetrahedron vertex 1', default: [-1, -1, 0], color: 'input', inactive: (s) => !showPolyhedron(s.show) },
    { kind: 'point', name: 'V2', description: 'tetrahedron vertex 2', default: [-2, 1, 0], color: 'input', inactive: (s) => !showPolyhedron(s.show) },
    { kind: 'point', name: 'V3', description: 'tetrahedron vertex 3 (the apex)', default: [-2, -0.3, 2], color: 'input', inactive: (s) => !showPolyhedron(s.show) },
    { kind: 'point', name: 'p0', description: 'polygon vertex 0 (counter-clockwise order)', default: [1, -1, 0], color: 'input2', inactive: (s) => !showPolygon(s.show) },
    { kind: 'point', name: 'p1', description: 'polygon vertex 1', default: [3, -1, 1], color: 'input2', inactive: (s) => !showPolygon(s.show) },
    { kind: 'point', name: 'p2', description: 'polygon vertex 2', default: [3, 1, 1], color: 'input2', inactive: (s) => !showPolygon(s.show) },
    { kind: 'point', name: 'p3', description: 'polygon vertex 3', default: [1, 2, 0], color: 'input2', inactive: (s) => !showPolygon(s.show) },
  ],
  preset: {
    label: 'Instructive: V3 dragged below the base — the tetrahedron turns inside out and every face normal points inward',
    state: { show: 'polyhedron', V3: [-2, -0.3, -1.5] },
  },
  tasks: [
    {
      id: 'inside-out',
      prompt: 'Drag the apex V3 through the base so that the “outward” normals of the tetrahedron point inward.',
      goals: [{ readout: 'det', max: -0.5, feedback: { high: 'det[V1 − V0; V2 − V0; V3 − V0] is not negative: the faces still run counter-clockwise seen from outside' } }],
      lock: ['V0', 'V1', 'V2'],
      hints: ['The face normals (p1 − p0) × (p2 − p1) point outward only while the vertices run counter-clockwise seen from outside.', 'The base V0 V1 V2 lies in the plane z = 0.'],
      solution: { V3: [-2, -0.3, -1.5] },
    },
    {
      id: 'flat-polygon',
      prompt: 'Move p1 and p2 so that the polygon lies flat in the plane z = 0: its normal N along z.',
      goals: [
        { readout: 'N', of: 'x', equals: 0, tol: 0.05, feedback: { off: 'the polygon still tilts: N has an x part' } },
        { readout: 'N', of: 'y', equals: 0, tol: 0.05, feedback: { off: 'the polygon still tilts: N has a y part' } },
      ],
      lock: ['V0', 'V1', 'V2', 'V3', 'p0', 'p3'],
      hints: ['N = e(0) × e(1) with e(i) = p(i+1) − p(i).', 'p0 and p3 are at height 0.'],
      solution: { p1: [3, -1, 0], p2: [3, 1, 0] },
    },
  ],

  compute(state) {
    const V = TETRA_NAMES.map((k) => v3(state, k));
    const faceNormals = TETRA_FACES.map((f) => faceOutwardNormal(f.map((i) => V[i])));
    const e1 = vectorBetween(V[0], V[1]);
    const e2 = vectorBetween(V[0], V[2]);
    const e3 = vectorBetween(V[0], V[3]);
    const p = POLY_NAMES.map((k) => v3(state, k));
    const N = polygonNormal(p);
    const n = edgeOutwardNormals(p);
    let offPlane: OutwardResult['offPlane'] = null;
    if (N.kind === 'ok') {
      const plane = planeFromPointNormal(p[0], N.value);
      if (plane.kind === 'ok') {
        const size = Math.max(...p.map((q) => length(vectorBetween(p[0], q))));
        for (let i = 1; i < p.length; i++) {
          const s = signedDistancePointPlane(p[i], plane.value);
          if (s.kind === 'ok' && !isNegligible(s.value, size) && (offPlane === null || Math.abs(s.value) > Math.abs(offPlane.distance))) {
            offPlane = { index: i, distance: s.value };
          }
        }
      }
    }
    return {
      V,
      faceNormals,
      det: signedParallelepipedVolume(e1, e2, e3),
      orientation: handedness(e1, e2, e3),
      p,
      N,
      n,
      offPlane,
    };
  },

  draw(state, r) {
    const out: Drawable[] = [];
    if (showPolyhedron(state.show)) {
      r.V.forEach((v, i) => out.push({ kind: 'point', key: TETRA_NAMES[i], at: v, color: 'input', label: TETRA_NAMES[i] }));
      const flat = r.orientation.kind === 'degenerate';
      const inward = r.orientation.kind === 'left-handed';
      out.push({ kind: 'polyhedron', key: 'tetra', vertices: r.V, faces: TETRA_FACES, color: 'surface', opacity: 0.35, faceColors: TETRA_FACES.map(() => (inward ? 'bad' : undefined)) });
      if (!flat) {
        TETRA_FACES.forEach((f, i) => {
          const nf = r.faceNormals[i];
          if (nf.kind !== 'ok') return;
          out.push(...unitArrowFrom(centroid(f.map((k) => r.V[k])), nf.value, ARROW, {
            key: `face-n${i}`,
            color: inward ? 'bad' : 'result',
            label: inward ? `N${i} (inward!)` : `N${i}`,
          }));
        });
      }
    }
    if (showPolygon(state.show)) {
      r.p.forEach((q, i) => out.push({ kind: 'point', key: POLY_NAMES[i], at: q, color: 'input2', label: POLY_NAMES[i] }));
      if (r.N.kind !== 'ok' || r.n.kind !== 'ok') {
        out.push({ kind: 'polygon', key: 'polygon', vertices: r.p, color: 'helper', opacity: 0.2 });
        return out;
      }
      const normals = r.n.value;
      out.push({ kind: 'polygon', key: 'polygon', vertices: r.p, color: 'surface', opacity: 0.4 });
      out.push(...unitArrowFrom(centroid(r.p), r.N.value, ARROW, { key: 'poly-N', color: 'input3', label: 'N' }));
      r.p.forEach((q, i) => {
        const next = r.p[(i + 1) % r.p.length];
        const e = vectorBetween(q, next);
        // e(i) is named a third of the way along it: its tip is where the next vertex is named,
        // and its middle is where n(i) starts. Short labels: n(i) = e(i) × N is in the panel.
        out.push(
          ...arrowFrom(q, e, { key: `e${i}`, color: 'helper' }),
          ...unitArrowFrom(centroid([q, next]), normals[i], ARROW, { key: `n${i}`, color: 'result', label: `n(${i})` }),
        );
        if (length(e) > 0) out.push({ kind: 'label', key: `e${i}-label`, at: add(q, scale(e, EDGE_LABEL_AT)), text: `e(${i})` });
      });
    }
    return out;
  },

  formula(state, r) {
    const lines: FormulaLine[] = [];
    const messages: string[] = [];
    if (showPolyhedron(state.show)) {
      const [a, b, c] = TETRA_FACES[3].map((k) => r.V[k]);
      const n3 = r.faceNormals[3];
      lines.push({
        symbolic: 'N = (p_1 - p_0) \\times (p_2 - p_1)',
        substituted: `\\text{face } V_1V_2V_3:\\; ${vec(vectorBetween(a, b))} \\times ${vec(vectorBetween(b, c))}`,
        result: n3.kind === 'ok' ? vec(n3.value) : '\\text{no normal}',
      });
      lines.push({
        symbolic: 'N_0, N_1, N_2, N_3',
        substituted: texTable('c|c|c', ['i', '\\text{face}', 'N_i'], TETRA_FACES.map((f, i) => {
          const nf = r.faceNormals[i];
          return [String(i), f.map((k) => `V_${k}`).join(''), nf.kind === 'ok' ? vec(nf.value) : '\\text{—}'];
        })),
      });
      lines.push({
        symbolic: '\\det[V_1 - V_0;\\, V_2 - V_0;\\, V_3 - V_0]',
        substituted: num(r.det),
        result:
          r.orientation.kind === 'right-handed' ? '> 0: \\text{ normals point out}'
          : r.orientation.kind === 'left-handed' ? '< 0: \\text{ normals point in!}'
          : '= 0: \\text{ flat}',
      });
      const m = tetraMessage(r);
      if (m) messages.push(`Tetrahedron: ${m}.`);
    }
    if (showPolygon(state.show)) {
      lines.push({
        symbolic: 'N = \\textstyle\\sum_i (p_i - p_0) \\times (p_{i+1} - p_0) \\;\\parallel\\; e(0) \\times e(1)',
        result: r.N.kind === 'ok' ? vec(r.N.value) : '\\text{no normal}',
      });
      if (r.N.kind === 'ok' && r.n.kind === 'ok') {
        const e0 = vectorBetween(r.p[0], r.p[1]);
        lines.push({
          symbolic: 'n(i) = e(i) \\times N',
          substituted: `n(0) = ${vec(e0)} \\times ${vec(r.N.value)}`,
          result: r.n.value.map((x, i) => `n(${i}) = ${vec(x)}`).join(',\\; '),
        });
      }
      const m = polygonMessage(r);
      if (m) messages.push(`Polygon: ${m}.`);
    }
    return messages.length > 0 ? warnView(lines, messages.join(' ')) : okView(lines);
  },

  readouts(_state, r) {
    const out: Record<string, readonly number[] | number | null> = {};
    r.faceNormals.forEach((f, i) => (out[`N${i}`] = f.kind === 'ok' ? f.value : null));
    out.det = r.det;
    out.N = r.N.kind === 'ok' ? r.N.value : null;
    for (let i = 0; i < 4; i++) out[`n(${i})`] = r.n.kind === 'ok' ? r.n.value[i] : null;
    return out;
  },

  describe(state, r) {
    const out: string[] = [];
    if (showPolyhedron(state.show)) {
      const det = `det[V1 − V0; V2 − V0; V3 − V0] = ${numText(r.det)}`;
      if (r.orientation.kind === 'degenerate') out.push(`The tetrahedron V0…V3 is flat (${det}), so its faces have no outside.`);
      else if (r.orientation.kind === 'left-handed') out.push(`The tetrahedron V0…V3 is turned inside out (${det} < 0): its faces run clockwise seen from outside, so all four face normals (p1 − p0) × (p2 − p1) point inward.`);
      else out.push(`The tetrahedron V0…V3 has ${det} > 0: its faces run counter-clockwise seen from outside, so all four face normals (p1 − p0) × (p2 − p1) point outward.`);
    }
    if (showPolygon(state.show)) {
      if (r.N.kind !== 'ok' || r.n.kind !== 'ok') out.push('The polygon p0…p3 has no area, so it has no normal N and no edge normals.');
      else {
        const flat = r.offPlane ? ` It is not flat: ${POLY_NAMES[r.offPlane.index]} is ${numText(Math.abs(r.offPlane.distance))} off its plane, so the n(i) only roughly lie in it.` : '';
        out.push(`The polygon p0…p3 has the normal N = ${vecText(r.N.value)}; each edge normal n(i) = e(i) × N lies in its plane and points away from it.${flat}`);
      }
    }
    return out.join(' ');
  },
});
