// The op table: every row's value equals the core's, every reason a row can give has words,
// and every formula is TeX that KaTeX renders.
import { describe, expect, it } from 'vitest';
import katex from 'katex';
import * as core from '../../src/core';
import type { Line, Plane, Sphere, Vec3 } from '../../src/core';
import { evaluate, formulaOf, OPS, opRow, opsFor } from '../../src/construct';
import { construction, freeValue as fv, resultOf, valueOf } from './fixture';

const okOf = <T>(b: { kind: string; value?: T; point?: unknown; t?: unknown }): T => {
  if (b.kind !== 'ok') throw new Error(`core result is ${b.kind}`);
  return b.value as T;
};
const hitOf = (r: { kind: string }) => {
  if (r.kind !== 'hit') throw new Error(`core result is ${r.kind}`);
  return r as unknown as { t: number; point: Vec3 };
};
const corners = ['c0', 'c1', 'c2', 'c3'];
const rz = fv<Line<Vec3>>('rz');
const S = fv<Sphere>('S');
const π = fv<Plane>('π');

/** Each row: its arguments (ids of FIXTURE objects) and the value the core gives for them. */
const VALUE_CASES: Record<string, { args: string[]; expected: () => unknown }> = {
  sum: { args: ['u', 'v'], expected: () => core.add(fv('u'), fv('v')) },
  difference: { args: ['P', 'Q'], expected: () => core.sub(fv('P'), fv('Q')) },
  'vector-between': { args: ['P', 'Q'], expected: () => core.vectorBetween(fv('P'), fv('Q')) },
  translate: { args: ['P', 'u'], expected: () => core.add(fv('P'), fv('u')) },
  scale: { args: ['u', 'k'], expected: () => core.scale(fv('u'), 2.5) },
  ratio: { args: ['k', 'm'], expected: () => okOf(core.ratio(2.5, -4)) },
  dot: { args: ['u', 'P'], expected: () => core.dot(fv('u'), fv('P')) },
  cross: { args: ['u', 'v'], expected: () => core.cross(fv('u'), fv('v')) },
  length: { args: ['v'], expected: () => core.length(fv('v')) },
  normalize: { args: ['u'], expected: () => okOf(core.normalize(fv('u'))) },
  angle: { args: ['u', 'v'], expected: () => okOf(core.angleBetween(fv('u'), fv('v'))) },
  triple: { args: ['u', 'v', 'w'], expected: () => core.det3(fv('u'), fv('v'), fv('w')) },
  line: { args: ['P', 'u'], expected: () => ({ origin: fv('P'), direction: fv('u') }) },
  'line-through': { args: ['P', 'Q'], expected: () => okOf(core.lineThrough(fv('P'), fv('Q'))) },
  ray: { args: ['P', 'u'], expected: () => ({ origin: fv('P'), direction: fv('u') }) },
  'ray-through': { args: ['P', 'Q'], expected: () => okOf(core.lineThrough(fv('P'), fv('Q'))) },
  segment: { args: ['P', 'Q'], expected: () => okOf(core.lineThrough(fv('P'), fv('Q'))) },
  'point-at': { args: ['l', 'k'], expected: () => core.pointAt(fv('l'), 2.5) },
  plane: { args: ['P', 'u'], expected: () => okOf(core.planeFromPointNormal(fv('P'), fv('u'))) },
  'plane-through': { args: ['P', 'Q', 'R'], expected: () => okOf(core.planeFromPoints(fv('P'), fv('Q'), fv('R'))) },
  'plane-normal-d': { args: ['u', 'k'], expected: () => ({ normal: fv('u'), d: 2.5 }) },
  sphere: { args: ['P', 'k'], expected: () => ({ center: fv('P'), radius: 2.5 }) },
  polygon: { args: corners, expected: () => corners.map((c) => fv(c)) },
  'polygon-normal': { args: ['Q4'], expected: () => okOf(core.polygonNormal(fv('Q4'))) },
  normal: { args: ['π'], expected: () => π.normal },
  offset: { args: ['π'], expected: () => π.d },
  origin: { args: ['l2'], expected: () => fv<Line<Vec3>>('l2').origin },
  direction: { args: ['l2'], expected: () => fv<Line<Vec3>>('l2').direction },
  center: { args: ['S'], expected: () => S.center },
  radius: { args: ['S'], expected: () => S.radius },
  project: { args: ['u', 'v'], expected: () => okOf(core.projectOnto(fv('u'), fv('v'))) },
  'project-onto-plane': { args: ['u', 'v'], expected: () => okOf(core.projectOntoPlane(fv('u'), fv('v'))) },
  'foot-on-line': { args: ['P', 'l'], expected: () => okOf(core.closestPointOnLine(fv('P'), fv('l'))).point },
  'foot-on-plane': { args: ['P', 'π'], expected: () => okOf(core.closestPointOnPlane(fv('P'), π)) },
  reflect: { args: ['u', 'v'], expected: () => okOf(core.reflect(fv('u'), fv('v'))) },
  // The ray comes straight down onto z = 1 and goes straight back up from (0.2, 0.1, 1).
  'reflect-ray-plane': { args: ['rz', 'π'], expected: () => ({ origin: [0.2, 0.1, 1], direction: [0, 0, 1] }) },
  'reflect-ray-sphere': {
    args: ['rz', 'S'],
    expected: () => {
      const h = hitOf(core.intersectRaySphere(rz, S));
      return { origin: h.point, direction: okOf(core.reflect(core.scale(rz.direction, -1), core.sub(h.point, S.center))) };
    },
  },
  'distance-point-line': { args: ['P', 'l'], expected: () => okOf(core.distancePointLine(fv('P'), fv('l'))) },
  'distance-point-plane': { args: ['P', 'π'], expected: () => okOf(core.distancePointPlane(fv('P'), π)) },
  'signed-distance': { args: ['Q', 'π'], expected: () => okOf(core.signedDistancePointPlane(fv('Q'), π)) },
  'distance-line-line': { args: ['l', 'l2'], expected: () => okOf(core.distanceLineLine(fv('l'), fv('l2'))) },
  'closest-point': { args: ['l', 'l2'], expected: () => okOf<core.ClosestPointsOfLines>(core.closestPointsOfLines(fv('l'), fv('l2'))).p },
  side: { args: ['Q', 'π'], expected: () => okOf(core.sideOfPlane(fv('Q'), π)) },
  turn: { args: ['v', 'u'], expected: () => core.turnSign(fv('v'), fv('u')) },
  'intersect-ray-plane': { args: ['rz', 'π'], expected: () => hitOf(core.intersectRayPlane(rz, π)).point },
  'intersect-ray-plane-t': { args: ['rz', 'π'], expected: () => hitOf(core.intersectRayPlane(rz, π)).t },
  'intersect-ray-sphere': { args: ['rz', 'S'], expected: () => hitOf(core.intersectRaySphere(rz, S)).point },
  'intersect-ray-sphere-t': { args: ['rz', 'S'], expected: () => hitOf(core.intersectRaySphere(rz, S)).t },
  'intersect-ray-polygon': { args: ['rz', 'Q4'], expected: () => hitOf(core.intersectRayPolygon(rz, fv('Q4'))).point },
  'intersect-ray-polygon-t': { args: ['rz', 'Q4'], expected: () => hitOf(core.intersectRayPolygon(rz, fv('Q4'))).t },
  'intersect-line-plane': { args: ['lz', 'π'], expected: () => hitOf(core.intersectLinePlane(fv('lz'), π)).point },
  'intersect-line-sphere': { args: ['lz', 'S'], expected: () => hitOf(core.intersectLineSphere(fv('lz'), S)).point },
  'intersect-line-polygon': { args: ['lz', 'Q4'], expected: () => hitOf(core.intersectLinePolygon(fv('lz'), fv('Q4'))).point },
  'intersect-lines': { args: ['l', 'l3'], expected: () => hitOf(core.intersectLines(fv('l'), fv('l3'))).point },
  'intersect-planes': { args: ['π', 'σ'], expected: () => okOf(core.intersectPlanes(π, fv('σ'))) },
};

/** Arguments for which a row gives no value, and the reason (the core's, or the row's own). */
const FAILURES: readonly [op: string, args: string[], reason: string][] = [
  ['ratio', ['k', 'zero'], 'zero-divisor'],
  ['normalize', ['z'], 'zero-vector'],
  ['angle', ['u', 'z'], 'zero-vector'],
  ['line', ['P', 'z'], 'zero-vector'],
  ['ray', ['P', 'z'], 'zero-vector'],
  ['line-through', ['P', 'P'], 'coincident'],
  ['ray-through', ['Q', 'Q'], 'coincident'],
  ['segment', ['R', 'R'], 'coincident'],
  ['plane', ['P', 'z'], 'zero-vector'],
  ['plane-through', ['P', 'P', 'Q'], 'coincident'],
  ['plane-through', ['c0', 'c2', 'x0'], 'collinear'],
  ['plane-normal-d', ['z', 'k'], 'zero-vector'],
  ['sphere', ['P', 'm'], 'negative-radius'],
  ['polygon', ['c0', 'x0', 'c2'], 'collinear'],
  ['polygon', ['c0', 'c1', 'c2', 'P'], 'not-planar'],
  ['project', ['u', 'z'], 'zero-vector'],
  ['project-onto-plane', ['u', 'z'], 'zero-vector'],
  ['reflect', ['u', 'z'], 'zero-vector'],
  ['reflect-ray-plane', ['rx', 'π'], 'parallel'],
  ['reflect-ray-sphere', ['rx', 'S'], 'no-real-roots'],
  ['reflect-ray-sphere', ['rc', 'S0'], 'zero-vector'],
  ['closest-point', ['l', 'lp'], 'parallel'],
  ['intersect-ray-plane', ['rx', 'π'], 'parallel'],
  ['intersect-ray-plane-t', ['rx', 'π2'], 'parallel'],
  ['intersect-ray-sphere', ['rx', 'S'], 'no-real-roots'],
  ['intersect-ray-sphere-t', ['rx', 'S'], 'no-real-roots'],
  ['intersect-ray-polygon', ['rx', 'Q4'], 'parallel'],
  ['intersect-ray-polygon-t', ['rx', 'Q4'], 'parallel'],
  ['intersect-line-plane', ['l', 'σ0'], 'parallel'],
  ['intersect-line-sphere', ['lm', 'S'], 'no-real-roots'],
  ['intersect-line-polygon', ['l2', 'Q4'], 'outside'],
  ['intersect-lines', ['l', 'l2'], 'skew'],
  ['intersect-lines', ['l', 'lp'], 'coincident'],
  ['intersect-planes', ['π', 'π2'], 'parallel'],
];

/** Objects the failures need beyond FIXTURE: the midpoint of c0 and c2, a plane parallel to l, a line 5 from S's centre. */
const FAILURE_EXTRA = [
  { id: 'x0', type: 'point', value: [0, 0, 1] },
  { id: 'σ0', type: 'plane', value: { normal: [0, 0, 1], d: 7 } },
  { id: 'lm', type: 'line', value: { origin: [5, 0, 0], direction: [0, 1, 0] } },
];

describe('every row of the op table', () => {
  it('has a value case here (adding a row means adding its test)', () => {
    expect(OPS.map((r) => r.name).filter((n) => !(n in VALUE_CASES))).toEqual([]);
    expect(Object.keys(VALUE_CASES).filter((n) => !opRow(n))).toEqual([]);
  });

  for (const row of OPS) {
    it(`${row.name}: the core's value (${row.core.join(', ') || 'an accessor'})`, () => {
      const c = VALUE_CASES[row.name];
      const r = resultOf(row.name, c.args);
      expect(r.type).toBe(row.result);
      expect(valueOf(r)).toEqual(c.expected());
    });
  }

  for (const [op, args, reason] of FAILURES) {
    it(`${op}(${args.join(', ')}) is undefined: ${reason}, in the row's words with the ids`, () => {
      const r = resultOf(op, args, FAILURE_EXTRA);
      expect(r).toMatchObject({ kind: 'undefined', root: 'x', reason });
      if (r.kind !== 'undefined') return;
      expect(opRow(op)!.reasons[reason]).toBeDefined();
      expect(r.words).not.toMatch(/[{}]/);
      expect(r.message).toBe(r.words);
      const argIds = new Set(args);
      if (/\{/.test(opRow(op)!.reasons[reason])) expect([...argIds].some((id) => r.words.includes(id))).toBe(true);
    });
  }
});

describe('the formulas', () => {
  const c = construction([...FAILURE_EXTRA, ...Object.entries(VALUE_CASES).map(([op, k], i) => ({ id: `f${i}`, op, args: k.args }))]);
  const e = evaluate(c);
  it('every row\'s symbolic, substituted and result TeX renders in KaTeX', () => {
    const bad: string[] = [];
    Object.keys(VALUE_CASES).forEach((op, i) => {
      const f = formulaOf(e, `f${i}`)!;
      for (const tex of [f.symbolic, f.substituted!, f.result]) {
        try {
          katex.renderToString(tex, { throwOnError: true, strict: 'ignore' });
        } catch (err) {
          bad.push(`${op}: ${tex} (${(err as Error).message})`);
        }
      }
      expect(f.substituted).not.toBeNull();
    });
    expect(bad).toEqual([]);
  });
  it('shows the live numbers: n = u × v', () => {
    const f = formulaOf(evaluate(construction([{ id: 'n', op: 'cross', args: ['u', 'v'] }])), 'n')!;
    expect(f).toEqual({ symbolic: 'n = u \\times v', substituted: '\\langle 3, 1, 0 \\rangle \\times \\langle 1, 2, 2 \\rangle', result: '\\langle 2, -6, 5 \\rangle' });
  });
  it('an undefined object: \\text{undefined} and the words', () => {
    const f = formulaOf(evaluate(construction([{ id: 'n', op: 'normalize', args: ['z'] }, { id: 'm2', op: 'length', args: ['n'] }])), 'm2')!;
    expect(f.result).toBe('\\text{undefined}');
    expect(f.substituted).toBeNull();
    expect(f.message).toBe('undefined because n is undefined: z is the zero vector: it has no direction, so no unit vector');
  });
});

describe('opsFor: the tools for a selection', () => {
  it('a point and a plane: the foot, the distances, the side', () => {
    expect(opsFor(['point', 'plane'], 3).map((r) => r.name)).toEqual(['foot-on-plane', 'distance-point-plane', 'signed-distance', 'side']);
  });
  it('two vectors in 2D: no cross product', () => {
    const names = opsFor(['vector', 'vector'], 2).map((r) => r.name);
    expect(names).toContain('dot');
    expect(names).not.toContain('cross');
  });
});
