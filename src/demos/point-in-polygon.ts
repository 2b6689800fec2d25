// SPEC topic 15: is a point inside a convex polygon? One half-plane test per edge.
import {
  add, normalize, scale, angleBetween, edgeOutwardNormals, isNegligible, length, pointInConvexPolygon, polygonNormal,
  signedParallelogramArea, vectorBetween,
} from '../core';
import type { Built, Containment, Vec2, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, vec, vecText } from './format';
import { centroid, okView, texTable, unitArrowFrom, v2, warnView } from './lib/apps-util';

const NAMES = ['P0', 'P1', 'P2', 'P3', 'P4'] as const;
/** Display length of the edge normals and depth of the lit half-plane strip. */
const ARROW = 0.8;
const STRIP = 0.35;

/** How the vertex order actually runs, and where it stops being a convex counter-clockwise polygon. */
export interface PolygonShape {
  readonly orientation: 'ccw' | 'cw';
  /** Vertices whose corner turns against the orientation (reflex corners, or a 180° spike). */
  readonly reflex: readonly number[];
  /** How many times the boundary turns all the way round (1 for a simple convex polygon). */
  readonly winding: number;
  /** Edges of zero length (two consecutive vertices coincide). */
  readonly zeroEdges: readonly number[];
}

interface PolygonResult {
  readonly P: readonly Vec2[];
  readonly N: Built<Vec3, 'too-few-vertices' | 'collinear'>;
  readonly n: Built<Vec2[], 'too-few-vertices' | 'collinear'>;
  readonly test: Containment;
  readonly shape: PolygonShape | null;
}

/** Orientation, reflex corners and winding of the vertex order, from core signed areas and angles. */
export function polygonShape(P: readonly Vec2[], Nz: number): PolygonShape {
  const k = P.length;
  const zeroEdges = P.flatMap((q, i) => (length(vectorBetween(q, P[(i + 1) % k])) === 0 ? [i] : []));
  // Drop repeated vertices (zero edges), keeping each survivor's original index.
  const kept = P.map((q, i) => ({ q, i })).filter(({ i }) => !zeroEdges.includes(i));
  const sign = Nz > 0 ? 1 : -1;
  const reflex: number[] = [];
  let turning = 0;
  const m = kept.length;
  for (let j = 0; j < m; j++) {
    const prev = vectorBetween(kept[(j - 1 + m) % m].q, kept[j].q);
    const next = vectorBetween(kept[j].q, kept[(j + 1) % m].q);
    const ang = angleBetween(prev, next);
    if (ang.kind !== 'ok') continue;
    const s = signedParallelogramArea(prev, next);
    if (isNegligible(s, length(prev) * length(next))) {
      if (ang.value > Math.PI / 2) reflex.push(kept[j].i); // the boundary doubles back on itself
      continue;
    }
    const turn = s > 0 ? 1 : -1;
    turning += turn * ang.value;
    if (turn !== sign) reflex.push(kept[j].i);
  }
  return { orientation: sign > 0 ? 'ccw' : 'cw', reflex, winding: Math.round(Math.abs(turning) / (2 * Math.PI)), zeroEdges };
}

function shapeWarnings(r: PolygonResult): string[] {
  const s = r.shape;
  if (!s || r.N.kind !== 'ok') return [];
  const out: string[] = [];
  if (s.winding > 1) {
    out.push(`the edges cross each other (the boundary winds around ${s.winding} times): this is not a simple convex polygon, so the test's answer means little`);
  } else if (s.reflex.length > 0) {
    const at = s.reflex.map((i) => NAMES[i]).join(', ');
    out.push(`the corner at ${at} bends inward, so the polygon is not convex. The test assumes a convex polygon: it finds the points on the inner side of every edge line, which here is smaller than the polygon, so some inside points are reported outside`);
  }
  if (s.orientation === 'cw') {
    out.push(`the vertices run clockwise, while the test assumes counter-clockwise order: N = ${vecText(r.N.value)} points down (−z) instead of up. Because n(i) = e(i) × N flips with N, the edge normals still point outward and the test still works`);
  }
  for (const i of s.zeroEdges) {
    out.push(`${NAMES[i]} and ${NAMES[(i + 1) % NAMES.length]} coincide: edge ${i} has zero length, so n(${i}) = 0 and its test always passes`);
  }
  return out;
}

export default defineDemo<PolygonResult>({
  id: 'point-in-polygon',
  title: 'Point inside a convex polygon',
  part: 3,
  topics: [15],
  explanation:
    'Walk round a convex polygon counter-clockwise. Each edge e(i) has an outward normal n(i) = e(i) × N, and the polygon is the set of points on the inner side of every edge: n(i) • p ≤ n(i) • P(i). The point is inside exactly when all five tests pass; a single failing edge (lit red) puts it outside. Points on an edge count as inside.',
  dim: 2,
  inputs: [
    { kind: 'point', name: 'P0', description: 'polygon vertex 0 (counter-clockwise order)', default: [2, -2], color: 'input' },
    { kind: 'point', name: 'P1', description: 'polygon vertex 1', default: [3, 1], color: 'input' },
    { kind: 'point', name: 'P2', description: 'polygon vertex 2', default: [0, 3], color: 'input' },
    { kind: 'point', name: 'P3', description: 'polygon vertex 3', default: [-3, 1], color: 'input' },
    { kind: 'point', name: 'P4', description: 'polygon vertex 4', default: [-2, -2], color: 'input' },
    { kind: 'point', name: 'p', description: 'the test point', default: [0.5, 0.5], color: 'input2' },
  ],
  preset: {
    label: 'Instructive: p just outside one edge of the pentagon — only the test of edge 0 fails',
    state: { P0: [2, -2], P1: [3, 1], P2: [0, 3], P3: [-3, 1], P4: [-2, -2], p: [3, -1] },
  },
  tasks: [
    {
      id: 'one-edge',
      prompt: 'Drag p out of the polygon across one edge, so that exactly one edge test fails.',
      goals: [{ readout: 'failing', equals: 1, feedback: { low: 'every test n(i) • p ≤ n(i) • p(i) holds: p is still inside', high: 'more than one edge test fails' } }],
      lock: ['P0', 'P1', 'P2', 'P3', 'P4'],
      hints: ['p is inside when n(i) • p ≤ n(i) • p(i) for every edge i.', 'Crossing one edge breaks only that edge’s test.'],
      solution: { p: [3, -1] },
    },
    {
      id: 'two-edges',
      prompt: 'Put p beyond a corner of the polygon, where two edge tests fail at once.',
      goals: [{ readout: 'failing', equals: 2, feedback: { low: 'fewer than two edge tests fail', high: 'more than two edge tests fail' } }],
      lock: ['P0', 'P1', 'P2', 'P3', 'P4'],
      hints: ['Near a corner p(i), both edges that meet there can see p on their outer side.'],
      solution: { p: [5, 2] },
    },
  ],

  compute(state) {
    const P = NAMES.map((k) => v2(state, k));
    const p = v2(state, 'p');
    const N = polygonNormal(P);
    return {
      P,
      N,
      n: edgeOutwardNormals(P),
      test: pointInConvexPolygon(p, P),
      shape: N.kind === 'ok' ? polygonShape(P, N.value[2]) : null,
    };
  },

  draw(state, r) {
    const p = v2(state, 'p');
    const out: Drawable[] = r.P.map((q, i) => ({ kind: 'point', key: NAMES[i], at: q, color: 'input', label: NAMES[i] }) as Drawable);
    if (r.test.kind === 'degenerate' || r.n.kind !== 'ok') {
      r.P.forEach((q, i) => out.push({ kind: 'segment', key: `outline${i}`, from: q, to: r.P[(i + 1) % r.P.length], color: 'helper', dashed: true }));
      out.push({ kind: 'point', key: 'p', at: p, color: 'input2', label: 'p' });
      return out;
    }
    const tests = r.test.tests;
    const normals = r.n.value;
    out.push({ kind: 'polygon', key: 'polygon', vertices: r.P, color: 'surface', opacity: 0.2 });
    r.P.forEach((q, i) => {
      const next = r.P[(i + 1) % r.P.length];
      const e = vectorBetween(q, next);
      const color = tests[i].passes ? 'ok' : 'bad';
      const nHat = normalize(normals[i]);
      if (length(e) > 0) out.push({ kind: 'line', key: `edge-line${i}`, origin: q, direction: e, color, dashed: true, opacity: 0.5 });
      if (nHat.kind === 'ok') {
        const inward = scale(nHat.value, -STRIP);
        out.push({ kind: 'polygon', key: `half${i}`, vertices: [q, next, add(next, inward), add(q, inward)], color, opacity: 0.3 });
      }
      out.push(
        { kind: 'segment', key: `edge${i}`, from: q, to: next, color },
        ...unitArrowFrom(centroid([q, next]), normals[i], ARROW, { key: `n${i}`, color, label: `n(${i}) ${tests[i].passes ? 'ok' : 'fails'}` }),
      );
    });
    const inside = r.test.kind === 'inside';
    out.push({ kind: 'point', key: 'p', at: p, color: inside ? 'ok' : 'bad', label: inside ? 'p (inside)' : 'p (outside)' });
    return out;
  },

  formula(state, r) {
    const p = v2(state, 'p');
    const lines: FormulaLine[] = [];
    if (r.N.kind !== 'ok' || r.test.kind === 'degenerate' || r.n.kind !== 'ok') {
      const why = r.test.kind === 'degenerate' ? r.test.message : r.N.kind !== 'ok' ? r.N.message : 'no polygon';
      lines.push({ symbolic: 'N = \\textstyle\\sum_i (P_i - P_0) \\times (P_{i+1} - P_0)', result: '\\text{no normal (zero area)}' });
      return warnView(lines, `${why}: the polygon normal N is zero, so there are no edge normals and no inside to test.`);
    }
    const tests = r.test.tests;
    const e0 = vectorBetween(r.P[0], r.P[1]);
    lines.push(
      {
        symbolic: 'N = \\textstyle\\sum_i (P_i - P_0) \\times (P_{i+1} - P_0) \\;\\parallel\\; e(0) \\times e(1)',
        result: vec(r.N.value),
      },
      {
        symbolic: 'n(i) = e(i) \\times N',
        substituted: `n(0) = ${vec([e0[0], e0[1], 0])} \\times ${vec(r.N.value)}`,
        result: vec(r.n.value[0]),
      },
      {
        symbolic: `n(i) \\bullet p \\le n(i) \\bullet P_i,\\; p = ${vec(p)}`,
        substituted: texTable('c|c|rcl|c', ['i', 'n(i)', 'n(i) \\bullet p', '', 'n(i) \\bullet P_i', ''], tests.map((t, i) => [
          String(i),
          vec(r.n.kind === 'ok' ? r.n.value[i] : [0, 0]),
          num(t.value),
          t.passes ? '\\le' : '>',
          num(t.limit),
          t.passes ? '\\text{ok}' : '\\text{fails}',
        ])),
        result: r.test.kind === 'inside'
          ? '\\text{inside}'
          : `\\text{outside (fails edge${tests.filter((t) => !t.passes).length > 1 ? 's' : ''} ${tests.filter((t) => !t.passes).map((t) => t.index).join(', ')})}`,
      },
    );
    const warnings = shapeWarnings(r);
    return warnings.length > 0 ? warnView(lines, warnings.map((w) => `${w[0].toUpperCase()}${w.slice(1)}.`).join(' ')) : okView(lines);
  },

  readouts(_state, r) {
    const out: Record<string, readonly number[] | number | null> = {
      N: r.N.kind === 'ok' ? r.N.value : null,
    };
    const tests = r.test.kind === 'degenerate' ? null : r.test.tests;
    NAMES.forEach((name, i) => {
      out[`n(${i})`] = r.n.kind === 'ok' ? r.n.value[i] : null;
      out[`n(${i})•p`] = tests ? tests[i].value : null;
      out[`n(${i})•${name}`] = tests ? tests[i].limit : null;
    });
    out.failing = tests ? tests.filter((t) => !t.passes).length : null;
    return out;
  },
});
