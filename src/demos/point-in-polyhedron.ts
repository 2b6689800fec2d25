// SPEC topic 16: is a point inside a convex polyhedron? One half-space test per face.
import { cross, faceOutwardNormal, pointInConvexPolyhedron, vectorBetween } from '../core';
import type { Containment, Polyhedron, Vec3 } from '../core';
import type { ColorName, Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { FormulaLine } from './types';
import { num, numText, ptText, vec } from './format';
import { centroid, okView, scalar, texTable, unitArrowFrom, v3, warnView } from './lib/apps-util';
import { placeSolid, solidNames } from './lib/apps-solids';
import type { SolidName } from './lib/apps-solids';

interface PolyhedronResult {
  readonly solid: Polyhedron;
  /** null when the size is not positive (no solid to test against). */
  readonly test: Containment<'too-few-vertices' | 'collinear'> | null;
}

function solidOf(value: unknown): SolidName {
  return solidNames.includes(value as SolidName) ? (value as SolidName) : 'cube';
}

export default defineDemo<PolyhedronResult>({
  id: 'point-in-polyhedron',
  title: 'Point inside a convex polyhedron',
  part: 3,
  topics: [16],
  explanation:
    'Every face of a convex solid has an outward normal n(i), and the solid is what lies on the inner side of all the face planes: n(i) • p ≤ n(i) • p(i) for a vertex p(i) of face i. Drag p around — it is inside only while every face test passes; each face it fails is lit red. A point on a face counts as inside.',
  dim: 3,
  inputs: [
    { kind: 'choice', name: 'solid', description: 'the convex polyhedron', default: 'cube', options: [
      { value: 'cube', label: 'cube' },
      { value: 'tetrahedron', label: 'tetrahedron' },
      { value: 'octahedron', label: 'octahedron' },
    ] },
    { kind: 'point', name: 'C', description: 'centre of the polyhedron', default: [0, 0, 0], color: 'input' },
    { kind: 'scalar', name: 's', description: 'size: the solid is scaled by s about C (s is half the cube’s edge)', default: 1.5, min: 0.25, max: 4, step: 0.05 },
    { kind: 'point', name: 'p', description: 'the test point', default: [2.2, 0.5, 0.3], color: 'input2' },
  ],
  preset: {
    label: 'Instructive: p beyond a corner of the cube fails three faces at once (x, y and z = +1.5)',
    state: { solid: 'cube', C: [0, 0, 0], s: 1.5, p: [2, 2, 2] },
    // Well off the cube's diagonal (along which p would sit in front of the cube's middle and
    // look inside): p shows beyond the corner, and the three failing faces stay in sight.
    view: [-0.5, 0.5, 1],
  },
  tasks: [
    {
      id: 'inside',
      prompt: 'Move p into the cube.',
      goals: [{ readout: 'failing', equals: 0, feedback: { high: 'at least one face test n(i) • p ≤ n(i) • p(i) fails: p is outside' } }],
      lock: ['solid', 'C', 's'],
      hints: ['p is inside when n(i) • p ≤ n(i) • p(i) for every face i.', 'The cube spans s = 1.5 on each side of C.'],
      solution: { p: [1, 0.5, 0.3] },
    },
    {
      id: 'corner',
      prompt: 'Put p beyond a corner of the cube, where three face tests fail.',
      goals: [{ readout: 'failing', equals: 3, feedback: { low: 'fewer than three face tests fail', high: 'more than three face tests fail' } }],
      lock: ['solid', 'C', 's'],
      hints: ['Each coordinate beyond ±s breaks the test of one face.'],
      solution: { p: [2, 2, 2] },
    },
    {
      id: 'grow',
      prompt: 'Without moving p, grow the cube until p is inside.',
      goals: [{ readout: 'failing', equals: 0, feedback: { high: 'a face test still fails: the cube is too small' } }],
      lock: ['solid', 'C', 'p'],
      hints: ['s is half the edge of the cube: every coordinate of p − C must be at most s.'],
      solution: { s: 2.3 },
    },
  ],

  compute(state) {
    const solid = placeSolid(solidOf(state.solid), v3(state, 'C'), scalar(state, 's'));
    const test = scalar(state, 's') > 0 ? pointInConvexPolyhedron(v3(state, 'p'), solid) : null;
    return { solid, test };
  },

  draw(state, r) {
    const p = v3(state, 'p');
    const C = v3(state, 'C');
    const out: Drawable[] = [{ kind: 'point', key: 'C', at: C, color: 'input', label: 'C' }];
    if (r.test === null || r.test.kind === 'degenerate') {
      out.push({ kind: 'point', key: 'p', at: p, color: 'input2', label: 'p' });
      return out;
    }
    const tests = r.test.tests;
    const faceColors: (ColorName | undefined)[] = tests.map((t) => (t.passes ? undefined : 'bad'));
    out.push({ kind: 'polyhedron', key: 'solid', vertices: r.solid.vertices, faces: r.solid.faces, color: 'surface', opacity: 0.35, faceColors });
    r.solid.faces.forEach((f, i) => {
      if (tests[i].passes) return;
      const pts = f.map((k) => r.solid.vertices[k]);
      out.push(...unitArrowFrom(centroid(pts), tests[i].normal, 1, { key: `n${i}`, color: 'bad', label: `n(${i}): fails` }));
    });
    const inside = r.test.kind === 'inside';
    out.push({ kind: 'point', key: 'p', at: p, color: inside ? 'ok' : 'bad', label: inside ? 'p (inside)' : 'p (outside)' });
    return out;
  },

  formula(state, r) {
    const p = v3(state, 'p');
    const lines: FormulaLine[] = [
      { symbolic: 'p \\text{ inside} \\iff n(i) \\bullet p \\le n(i) \\bullet p(i) \\text{ for every face } i' },
    ];
    if (r.test === null) {
      return warnView(lines, `the size s = ${numText(scalar(state, 's'))} is not positive, so there is no solid to be inside.`);
    }
    if (r.test.kind === 'degenerate') return warnView(lines, `${r.test.message}: the polyhedron is degenerate, so it has no inside.`);
    const tests = r.test.tests;
    const f0 = r.solid.faces[0].map((k) => r.solid.vertices[k]);
    const n0 = faceOutwardNormal(f0);
    lines.push(
      {
        symbolic: 'n(i) \\parallel (p_1 - p_0) \\times (p_2 - p_1)',
        substituted: `(${vec(f0[1])} - ${vec(f0[0])}) \\times (${vec(f0[2])} - ${vec(f0[1])}) = ${vec(cross(vectorBetween(f0[0], f0[1]), vectorBetween(f0[1], f0[2])))}`,
        result: n0.kind === 'ok' ? `n(0) = ${vec(n0.value)}` : '\\text{—}',
      },
      {
        symbolic: `p = ${vec(p)}`,
        substituted: texTable('c|c|rcl|c', ['i', 'n(i)', 'n(i) \\bullet p', '', 'n(i) \\bullet p(i)', ''], tests.map((t, i) => [
          String(i),
          vec(t.normal),
          num(t.value),
          t.passes ? '\\le' : '>',
          num(t.limit),
          t.passes ? '\\text{ok}' : '\\text{fails}',
        ])),
        result: r.test.kind === 'inside'
          ? '\\text{inside}'
          : `\\text{outside: face${tests.filter((t) => !t.passes).length > 1 ? 's' : ''} ${tests.filter((t) => !t.passes).map((t) => t.index).join(', ')} fail${tests.filter((t) => !t.passes).length > 1 ? '' : 's'}}`,
      },
    );
    return okView(lines);
  },

  readouts(_state, r) {
    const out: Record<string, readonly number[] | number | null> = {};
    const tests = r.test && r.test.kind !== 'degenerate' ? r.test.tests : null;
    r.solid.faces.forEach((_f, i) => {
      out[`n(${i})`] = tests ? tests[i].normal : null;
      out[`n(${i})•p`] = tests ? tests[i].value : null;
      out[`n(${i})•p(${i})`] = tests ? tests[i].limit : null;
    });
    out.failing = tests ? tests.filter((t) => !t.passes).length : null;
    return out;
  },

  describe(state, r) {
    const p = `The point p ${ptText(v3(state, 'p'))}`;
    const name = solidOf(state.solid);
    const size = numText(scalar(state, 's'));
    if (r.test === null) return `${p} has no solid to be in: the size s = ${size} is not positive.`;
    if (r.test.kind === 'degenerate') return `${p} has no solid to be in: ${r.test.message}.`;
    const solid = `the ${name} (centre C ${ptText(v3(state, 'C'))}, scaled by s = ${size})`;
    const tests = r.test.tests;
    const count = ['no', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight'];
    if (r.test.kind === 'inside') return `${p} is inside ${solid}: it is on the inner side of all ${count[tests.length] ?? tests.length} face planes, n(i) • p ≤ n(i) • p(i).`;
    const bad = tests.filter((t) => !t.passes);
    const first = bad[0];
    const fails = bad.length === 1
      ? `the test of face ${first.index} (n(${first.index}) • p = ${numText(first.value)} > n(${first.index}) • p(${first.index}) = ${numText(first.limit)})`
      : `the tests of faces ${bad.map((t) => t.index).join(', ')}`;
    return `${p} is outside ${solid}: it fails ${fails} and passes the other ${count[tests.length - bad.length] ?? tests.length - bad.length}.`;
  },
});
