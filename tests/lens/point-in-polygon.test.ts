import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/core';
import pointInPolygonDemo from '../../src/demos/point-in-polygon';
import { exactHalfSpaceSigns, qToDouble, ulpsBetween } from '../../src/core/exact';
import { ulpMap, ulpMapCell } from '../../src/lens';
import { lensReport } from '../../src/features/lens/lens-states';
import { stateFor } from './support';

const NAMES = ['P0', 'P1', 'P2', 'P3', 'P4'];

/** The notes' test of edge i verbatim in doubles: n(i) • p − n(i) • P(i), n(i) = e(i) × N, N = e(0) × e(1) (the demo's default). */
function plainSide(P: readonly Vec2[], p: Vec2, i: number): number {
  const Nz = (P[1][0] - P[0][0]) * (P[2][1] - P[1][1]) - (P[1][1] - P[0][1]) * (P[2][0] - P[1][0]);
  const a = P[i], b = P[(i + 1) % P.length];
  const n = [(b[1] - a[1]) * Nz, -((b[0] - a[0]) * Nz)];
  return (n[0] * p[0] + n[1] * p[1]) - (n[0] * a[0] + n[1] * a[1]);
}

function polygonOf(s: ReturnType<typeof stateFor>): Vec2[] {
  return NAMES.map((n) => s[n] as unknown as Vec2);
}

describe('point-in-polygon lens', () => {
  const states = [
    stateFor('point-in-polygon'),
    stateFor('point-in-polygon', {}, true),
    stateFor('point-in-polygon', { P0: [2.1, -1.9], P1: [3.05, 1.1], p: [2.6, -0.3] }),
  ];
  for (const [i, s] of states.entries()) {
    it(`state ${i}: the decisive edge's test value is the exact module's, the notes' and the core's`, () => {
      const P = polygonOf(s), p = s.p as unknown as Vec2;
      const rep = lensReport('point-in-polygon', s);
      const exact = exactHalfSpaceSigns(p, P, { normal: 'first-edges' });
      if (exact.kind === 'degenerate') throw new Error('a real polygon');
      const k = Number(/edge (\d)/.exec(rep.quantity)![1]);
      expect(rep.exact.value).toBe(qToDouble(exact.tests[k].side));
      expect(rep.methods[0].value).toBe(plainSide(P, p, k));
      const n = pointInPolygonDemo.compute(s).n;
      const coreSide = n.kind === 'ok' ? n.value[k][0] * (p[0] - P[k][0]) + n.value[k][1] * (p[1] - P[k][1]) : NaN;
      expect(rep.methods[2].value).toBe(coreSide);
      expect(rep.methods[0].ulps).toBe(ulpsBetween(rep.methods[0].value!, exact.tests[k].side));
      expect(rep.edges!.map((e) => e.exactSign)).toEqual(exact.tests.map((t) => t.sign));
      expect(rep.edges!.map((e) => e.textbookSign)).toEqual(P.map((_, j) => Math.sign(plainSide(P, p, j)) + 0));
      const core = pointInPolygonDemo.compute(s).test;
      expect(rep.edges!.map((e) => e.stablePasses)).toEqual(core.kind !== 'degenerate' ? core.tests.map((t) => t.passes) : []);
      expect(rep.methods[2].answer.startsWith(core.kind)).toBe(true);
    });
  }

  it('a wrong sign: at a cell the ulp map marks, the lens says the textbook gets the edge wrong', () => {
    const s = stateFor('point-in-polygon', { P0: [0.1, -0.2], P1: [3.3, 1.1], P4: [-2, -0.5] });
    const P = polygonOf(s);
    const map = ulpMap({ test: 'half-plane', polygon: P, edge: 0, centre: [(0.1 + 3.3) / 2, (-0.2 + 1.1) / 2], size: 64 });
    const c = map.differs.indexOf(1);
    expect(c).toBeGreaterThanOrEqual(0);
    const p = ulpMapCell(map, c % 64, Math.floor(c / 64));
    const rep = lensReport('point-in-polygon', { ...s, p });
    const v = rep.methods[0].verdict;
    expect(v?.kind === 'wrong-sign' || v?.kind === 'wrong-side').toBe(true);
    expect(v!.message).toMatch(/edge 0|edge 0's/);
    expect(Math.sign(plainSide(P, p, 0))).toBe(map.naive[c]);
    const exact = exactHalfSpaceSigns(p, P, { normal: 'first-edges' });
    expect(exact.kind !== 'degenerate' && exact.tests[0].sign).toBe(map.exact[c]);
  });

  it('a point one ulp outside an edge: the core counts it inside (its tolerance), exactly it is outside', () => {
    const rep = lensReport('point-in-polygon', stateFor('point-in-polygon', { p: [0, -2 - 2 ** -51] }));
    expect(rep.exact.answer).toMatch(/^outside/);
    expect(rep.methods[2].verdict).toMatchObject({ kind: 'wrong-side', cause: 'tolerance' });
  });

  it('a polygon without area has no lens numbers, and says so', () => {
    const rep = lensReport('point-in-polygon', stateFor('point-in-polygon', { P0: [0, 0], P1: [1, 1], P2: [2, 2], P3: [3, 3], P4: [4, 4] }));
    expect(rep.exact.value).toBeNull();
    expect(rep.methods.every((m) => m.value === null)).toBe(true);
    expect(rep.exact.answer).toMatch(/area|polygon/);
  });
});
