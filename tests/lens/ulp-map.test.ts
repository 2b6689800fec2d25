import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/core';
import { exactHalfSpaceSigns, orient2dSign, stepFloat } from '../../src/core/exact';
import { edgeMapCentre, ulpMap, ulpMapCell } from '../../src/lens';
import { pointInPolygonUlpMap } from '../../src/features/lens/lens-states';
import { stateFor } from './support';
import { lcg } from '../core/exact/support';

/** Kettner et al.'s naive orientation, p first. */
const naive = (p: Vec2, q: Vec2, r: Vec2) => (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);

describe('the ulp map of the orientation test (Kettner et al.\'s classroom example)', () => {
  // p = (0.5 + i u, 0.5 + j u), u = 2^-53, i, j = 0 … 255; q = (12, 12), r = (24, 24): all on y = x.
  const map = ulpMap({ test: 'orientation', q: [12, 12], r: [24, 24], centre: [0.5, 0.5], offset: 0 });
  it('its cells are adjacent doubles from (0.5, 0.5) up', () => {
    expect(map.size).toBe(256);
    expect(ulpMapCell(map, 0, 0)).toEqual([0.5, 0.5]);
    expect(map.xs[1]).toBe(0.5 + 2 ** -53);
    for (let i = 1; i < 256; i++) expect(map.xs[i]).toBe(stepFloat(map.xs[i - 1], 1));
  });
  it('about 17% of the grid gets the wrong sign (Kettner et al. report that share for such pictures)', () => {
    expect(map.wrongFraction).toBeGreaterThan(0.12);
    expect(map.wrongFraction).toBeLessThan(0.25);
    expect(map.wrong).toBe(map.differs.reduce((a, b) => a + b, 0));
  });
  it('the exact signs: the diagonal y = x is exactly collinear (0), above it counter-clockwise', () => {
    for (let i = 0; i < 256; i++) expect(map.exact[i * 256 + i]).toBe(0);
    expect(map.exact[10 * 256 + 3]).toBe(orient2dSign([map.xs[3], map.ys[10]], [12, 12], [24, 24]));
  });
  it('every cell matches orient2dSign and the naive formula (sampled), and differs where they disagree', () => {
    const rand = lcg(5);
    for (let n = 0; n < 3000; n++) {
      const i = Math.floor(rand() * 256), j = Math.floor(rand() * 256);
      const p: Vec2 = [map.xs[i], map.ys[j]];
      const c = j * 256 + i;
      expect(map.exact[c]).toBe(orient2dSign(p, [12, 12], [24, 24]));
      expect(map.naive[c]).toBe(Math.sign(naive(p, [12, 12], [24, 24])) + 0);
      expect(map.differs[c]).toBe(map.naive[c] !== map.exact[c] ? 1 : 0);
    }
  });
  it('a centred map around a point off a line with no exact zero: the signs change once per row', () => {
    const m = ulpMap({ test: 'orientation', q: [17.3, 17.3], r: [24.00000000000005, 24.0000000000000517765], centre: [0.50000000000002531, 0.5000000000000171], size: 32 });
    for (let j = 0; j < 32; j++) {
      const row = Array.from(m.exact.subarray(j * 32, j * 32 + 32));
      const changes = row.filter((s, i) => i > 0 && s !== row[i - 1]).length;
      expect(changes).toBeLessThanOrEqual(2);
      for (let i = 0; i < 32; i++) expect(row[i]).toBe(orient2dSign([m.xs[i], m.ys[j]], [17.3, 17.3], [24.00000000000005, 24.0000000000000517765]));
    }
  });
});

describe('the ulp map of the notes\' half-plane test (SPEC topic 15)', () => {
  const polygon: Vec2[] = [[0.1, -0.2], [3.3, 1.1], [0, 3], [-3, 1], [-2, -0.5]];
  const centre: Vec2 = [(0.1 + 3.3) / 2, (-0.2 + 1.1) / 2];
  const map = ulpMap({ test: 'half-plane', polygon, edge: 0, centre, size: 48 });
  it('exact signs are the exact module\'s; some cells near the edge are wrong', () => {
    for (let j = 0; j < 48; j += 3) {
      for (let i = 0; i < 48; i += 3) {
        const e = exactHalfSpaceSigns([map.xs[i], map.ys[j]], polygon);
        expect(e.kind !== 'degenerate' && e.tests[0].sign).toBe(map.exact[j * 48 + i]);
      }
    }
    expect(map.wrong).toBeGreaterThan(0);
    expect(map.wrongFraction).toBeLessThan(0.5);
  });
  it('misuse: a bad size or edge index', () => {
    expect(() => ulpMap({ test: 'half-plane', polygon, edge: 5, centre })).toThrow(/ulpMap: edge/);
    expect(() => ulpMap({ test: 'orientation', q: [0, 0], r: [1, 1], centre, size: 0 })).toThrow(/ulpMap: size/);
  });
});

describe('the point-in-polygon demo\'s ulp map', () => {
  const state = stateFor('point-in-polygon', { P0: [0.1, -0.2], P1: [3.3, 1.1], P4: [-2, -0.5], p: [1.7, 0.45] }); // convex, p on edge 0
  it('is centred on the edge nearest p, within an ulp of its line; both tests are available', () => {
    const map = pointInPolygonUlpMap(state, { size: 32 })!;
    expect(map.edge).toBe(0);
    const [cx, cy] = ulpMapCell(map, 16, 16);
    expect(edgeMapCentre([0.1, -0.2], [3.3, 1.1], [1.7, 0.45])).toEqual([cx, cy]);
    // (cx, cy) is within a few ulps of the line through P0 and P1.
    const off = ((3.3 - 0.1) * (cy + 0.2) - (1.1 + 0.2) * (cx - 0.1)) / Math.hypot(3.2, 1.3);
    expect(Math.abs(off)).toBeLessThan(1e-15);
    const orient = pointInPolygonUlpMap(state, { size: 32, test: 'orientation' })!;
    expect(orient.exact[16 * 32 + 16]).toBe(orient2dSign([cx, cy], [0.1, -0.2], [3.3, 1.1]));
    expect(pointInPolygonUlpMap(stateFor('point-in-polygon', { P0: [0, 0], P1: [1, 1], P2: [2, 2], P3: [3, 3], P4: [4, 4] }))).toBeNull();
  });
});
