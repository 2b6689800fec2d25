import { describe, expect, it } from 'vitest';
import { intersectLines, type Vec3 } from '../../src/core';
import { exactClosestPoints, qToDouble, ulpsBetween } from '../../src/core/exact';
import { lensReport } from '../../src/features/lens/lens-states';
import { stateFor } from './support';

/** The notes' t = (n1 • P1 − n1 • P0) / (n1 • v0) verbatim in doubles. */
function plainT(P0: Vec3, v0: Vec3, P1: Vec3, v1: Vec3): number {
  const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const n1 = cross(v1, cross(v0, v1));
  return (dot(n1, P1) - dot(n1, P0)) / dot(n1, v0);
}

describe('line-line lens', () => {
  it('the default state: t is the exact module\'s, the notes\' and the core\'s', () => {
    const s = stateFor('line-line', { P0: [-3.1, -1.2, -1.5], v0: [2.1, 1.1, 1], P1: [2, -2, 1], v1: [-1, 2, -0.5] });
    const rep = lensReport('line-line', s);
    const [P0, v0, P1, v1] = (['P0', 'v0', 'P1', 'v1'] as const).map((k) => s[k] as Vec3);
    const exact = exactClosestPoints({ origin: P0, direction: v0 }, { origin: P1, direction: v1 }, { firstIsRay: true });
    if (!('t' in exact)) throw new Error('not parallel');
    expect(rep.exact.value).toBe(qToDouble(exact.t));
    expect(rep.methods[0].value).toBe(plainT(P0, v0, P1, v1));
    const core = intersectLines({ origin: P0, direction: v0 }, { origin: P1, direction: v1 }, { firstIsRay: true });
    expect(rep.methods[2].value).toBe(core.kind === 'hit' ? core.t : null);
    for (const m of rep.methods) if (m.value !== null) expect(m.ulps64).toBe(ulpsBetween(m.value, exact.t));
  });
  it('skew lines (the preset): the notes\' formula gives the closest point\'s t; the core says skew, with no t', () => {
    const rep = lensReport('line-line', stateFor('line-line', {}, true));
    expect(rep.exact.answer).toMatch(/^skew, 1\.5 apart/);
    expect(rep.methods[0].ulps).toBe(0);
    expect(rep.methods[2].value).toBeNull();
    expect(rep.methods[2].answer).toMatch(/skew/);
    expect(rep.verdicts).toEqual([]);
  });
  it('nearly parallel lines (1e-13): the core calls them parallel by its tolerance — a false miss', () => {
    const rep = lensReport('line-line', stateFor('line-line', { P0: [0, 0, 0], v0: [1, 0, 0], P1: [0, 1, 0], v1: [1, 1e-13, 0], firstIsRay: false, space: 'z0' }));
    expect(rep.exact.answer).toMatch(/^cross/);
    expect(rep.methods[2].verdict).toMatchObject({ kind: 'false-miss', cause: 'tolerance' });
    expect(rep.methods[0].verdict).toBeNull();
  });
  it('0.1 + 0.2: a crossing exactly 2.8e-17 behind the ray origin, which the textbook reports at t = 0', () => {
    const rep = lensReport('line-line', stateFor('line-line', { P0: [0.1 + 0.2, 0, 0], v0: [1, 0, 0], P1: [0.1, -1, 0], v1: [0.2, 1, 0], firstIsRay: true, space: 'z0' }));
    expect(rep.exact.answer).toMatch(/behind/);
    expect(rep.methods[0].value).toBe(0);
    expect(rep.methods[0].verdict).toMatchObject({ kind: 'behind-origin', cause: 'rounding' });
  });
});
