// SPEC topic 15: is a point inside a convex polygon? One half-plane test per edge.
import {
  add, normalize, scale, angleBetween, edgeOutwardNormals, isNegligible, length, pointInConvexPolygon,
  pointInConvexPolygonNotes, polygonNormal, signedParallelogramArea, vectorBetween,
} from '../core';
import type { Built, Containment, Vec2, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, ptText, vec, vecText } from './format';
import { centroid, okView, texTable, unitArrowFrom, v2, warnView } from './lib/apps-util';
import { LENS_INPUT, LENS_PANELS } from './lib/lens-input';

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

/** How N is found: the notes' e(0) × e(1), or the fan sum over every vertex (Newell's normal). */
type NormalMode = 'notes' | 'fan';

interface PolygonResult {
  readonly mode: NormalMode;
  readonly P: readonly Vec2[];
  readonly N: Built<Vec3, 'too-few-vertices' | 'collinear'>;
  readonly n: Built<Vec2[], 'too-few-vertices' | 'collinear'>;
  readonly test: Containment;
  /** The vertex order's own shape, from the fan-sum normal (null when the polygon has no area). */
  readonly shape: PolygonShape | null;
  /** Notes mode: e(0) × e(1) points against the fan-sum normal (a reflex corner at P1), so every n(i) points inward. */
  readonly flipped: boolean;
}

const lift = (v: Vec2): Vec3 => [v[0], v[1], 0];

/** Orientation, reflex corners and winding of the vertex order, from core signed areas and angles. */
function polygonShape(P: readonly Vec2[], Nz: number): PolygonShape {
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
  if (r.flipped) {
    out.push(`the corner at P1 bends inward, so N = e(0) × e(1) = ${vecText(r.N.value)} points against the turn of the other corners: every n(i) = e(i) × N points inward and the test is turned inside out. The fan-sum normal (choice N) uses every vertex and does not flip`);
  }
  if (s.winding > 1) {
    out.push(`the edges cross each other (the boundary winds around ${s.winding} times): this is not a simple convex polygon, so the test's answer means little`);
  } else if (s.reflex.length > 0 && !(r.flipped && s.reflex.length === 1 && s.reflex[0] === 1)) {
    const at = s.reflex.map((i) => NAMES[i]).join(', ');
    out.push(`the corner at ${at} bends inward, so the polygon is not convex. The test assumes a convex polygon: it finds the points on the inner side of every edge line, which here is smaller than the polygon, so some inside points are reported outside`);
  }
  if (s.orientation === 'cw' && !r.flipped) {
    out.push(`the vertices run clockwise, while the test assumes counter-clockwise order: N = ${vecText(r.N.value)} points down (−z) instead of up. Because n(i) = e(i) × N flips with N, the edge normals still point outward and the test still works`);
  }
  for (const i of s.zeroEdges) {
    out.push(`${NAMES[i]} and ${NAMES[(i + 1) % NAMES.length]} coincide: edge ${i} has zero length, so n(${i}) = 0 and its test always passes`);
  }
  return out;
}

function capitalized(text: string): string {
  return `${text[0].toUpperCase()}${text.slice(1)}`;
}

/** Why there is no normal, in words (the notes' normal says which edges; the fan sum, the core's reason). */
function zeroNormalWhy(r: PolygonResult): string {
  if (r.N.kind === 'ok') return r.test.kind === 'degenerate' ? r.test.message : 'the polygon has no normal';
  return r.mode === 'notes' ? r.N.message : `${r.N.message}, so the polygon normal N is the zero vector`;
}

/** The panel's words for the fan-sum option. */
const FAN_NOTE =
  'N here is the fan sum Σ (Pi − P0) × (Pi+1 − P0) over every vertex (Newell\'s normal), not the notes\' e(0) × e(1): ' +
  'for a convex counter-clockwise polygon both point the same way, so each n(i) is the notes\' one times a positive ' +
  'number and every test gives the same answer; the sum also works when P0, P1 and P2 happen to lie on one line.';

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
    {
      kind: 'choice', name: 'N', description: "how the polygon normal N is found", default: 'notes',
      options: [
        { value: 'notes', label: "e(0) × e(1), the notes' normal" },
        { value: 'fan', label: 'the fan sum over every vertex (Newell)' },
      ],
    },
    LENS_INPUT,
  ],
  panels: LENS_PANELS,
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
    const fan = polygonNormal(P);
    const shape = fan.kind === 'ok' ? polygonShape(P, fan.value[2]) : null;
    if (state.N === 'fan') {
      return { mode: 'fan', P, N: fan, n: edgeOutwardNormals(P), test: pointInConvexPolygon(p, P), shape, flipped: false };
    }
    const notes = pointInConvexPolygonNotes(p, P);
    const flipped = notes.N.kind === 'ok' && fan.kind === 'ok' && Math.sign(notes.N.value[2]) !== Math.sign(fan.value[2]);
    return { mode: 'notes', P, ...notes, shape, flipped };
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
    const e0 = lift(vectorBetween(r.P[0], r.P[1]));
    const e1 = lift(vectorBetween(r.P[1], r.P[2]));
    const normalLine = r.mode === 'notes'
      ? { symbolic: 'N = e(0) \\times e(1)', substituted: `${vec(e0)} \\times ${vec(e1)}` }
      : { symbolic: 'N = \\textstyle\\sum_i (P_i - P_0) \\times (P_{i+1} - P_0) \\;\\parallel\\; e(0) \\times e(1)' };
    if (r.N.kind !== 'ok' || r.test.kind === 'degenerate' || r.n.kind !== 'ok') {
      lines.push({ ...normalLine, result: r.mode === 'notes' ? '0' : '\\text{no normal (zero area)}' });
      const fix = r.mode === 'notes' && r.shape ? ' The fan-sum normal (choice N) uses every vertex and still finds one.' : '';
      return warnView(lines, `${capitalized(zeroNormalWhy(r))}: there are no edge normals and no inside to test.${fix}`);
    }
    const tests = r.test.tests;
    lines.push(
      { ...normalLine, result: vec(r.N.value) },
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
    if (warnings.length > 0) return warnView(lines, warnings.map((w) => `${capitalized(w)}.`).join(' '));
    return r.mode === 'fan' ? okView(lines, FAN_NOTE) : okView(lines);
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

  describe(state, r) {
    const p = `The point p ${ptText(v2(state, 'p'))}`;
    if (r.N.kind !== 'ok' || r.test.kind === 'degenerate') {
      return `${p} cannot be tested: ${zeroNormalWhy(r)}, so there are no edge normals and no inside.`;
    }
    const how = r.mode === 'notes' ? `N = e(0) × e(1) = ${vecText(r.N.value)}` : `N the fan sum ${vecText(r.N.value)}`;
    const caveat = shapeWarnings(r).length > 0 && (r.flipped || (r.shape?.reflex.length ?? 0) > 0 || (r.shape?.winding ?? 1) > 1)
      ? ' The polygon is not a convex counter-clockwise one, so this answer may be wrong.'
      : '';
    const tests = r.test.tests;
    if (r.test.kind === 'inside') {
      return `${p} is inside the pentagon P0…P4: it is on the inner side of all five edges, n(i) • p ≤ n(i) • P(i) with n(i) = e(i) × N and ${how}.${caveat}`;
    }
    const bad = tests.filter((t) => !t.passes);
    const first = bad[0];
    const fails = bad.length === 1
      ? `it fails the test of edge ${first.index} (n(${first.index}) • p = ${numText(first.value)} > n(${first.index}) • P${first.index} = ${numText(first.limit)}) and passes the other four`
      : `it fails the tests of edges ${bad.map((t) => t.index).join(', ')}`;
    return `${p} is outside the pentagon P0…P4: ${fails}, with n(i) = e(i) × N and ${how}.${caveat}`;
  },
});
