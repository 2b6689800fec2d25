// Wächter & Binder's offset for float64 (src/trace/offset.ts): integer ulp steps of each
// coordinate along the normal, an absolute step near the origin; seeded properties.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { offsetOrigin, stepUlps } from '../../src/trace';

const RUNS = { seed: 0x0ff5e7, numRuns: 1000 } as const;
const ulp = (x: number) => stepUlps(Math.abs(x), 1) - Math.abs(x);

describe('stepUlps', () => {
  it('steps the bit pattern: 1 + one ulp, back again, across a power of two', () => {
    expect(stepUlps(1, 1)).toBe(1 + Number.EPSILON);
    expect(stepUlps(stepUlps(1, 1), -1)).toBe(1);
    expect(stepUlps(2, -1)).toBe(2 - Number.EPSILON);
    expect(stepUlps(-1, 1)).toBe(-(1 + Number.EPSILON)); // the magnitude grows
  });
  it('k steps then −k steps return x, for any finite x ≠ 0 and |k| ≤ 4096', () => {
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e300, max: 1e300 }).filter((x) => Math.abs(x) > 1e-300), fc.integer({ min: -4096, max: 4096 }), (x, k) => {
      expect(stepUlps(stepUlps(x, k), -k)).toBe(x);
    }), RUNS);
  });
});

describe('offsetOrigin', () => {
  const at = (p: number[], n: number[]) => {
    const g = Float64Array.from([...p, ...n]), out = new Float64Array(3);
    offsetOrigin(g, 0, out, 0);
    return [...out];
  };
  it('moves each coordinate by 4096 · n ulps away from the surface (scale-relative)', () => {
    const [x, y, z] = at([10, -10, 1000], [1, 0, 0]);
    expect(x).toBe(10 + 4096 * ulp(10));
    expect(y).toBe(-10);
    expect(z).toBe(1000);
    const [, y2] = at([10, -10, 1000], [0, 1, 0]);
    expect(y2).toBe(-10 + 4096 * ulp(10)); // toward +y: a smaller magnitude
  });
  it('near the origin (|p| < 1/32) the step is absolute: 2^-40 · n', () => {
    expect(at([0, 0.01, -0.02], [0, 0.6, -0.8])).toEqual([0, 0.01 + 2 ** -40 * 0.6, -0.02 - 2 ** -40 * 0.8]);
  });
  it('never moves a coordinate against the normal, and by at most 1e-11 of its size (or 1e-12 absolute)', () => {
    fc.assert(fc.property(fc.tuple(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.double({ min: -1e6, max: 1e6, noNaN: true })),
      fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((n) => Math.hypot(...n) > 0.1),
      (p, n0) => {
        const l = Math.hypot(...n0);
        const n = n0.map((c) => c / l);
        const q = at(p, n);
        for (let i = 0; i < 3; i++) {
          const moved = q[i] - p[i];
          expect(moved * n[i]).toBeGreaterThanOrEqual(0);
          expect(Math.abs(moved)).toBeLessThanOrEqual(Math.max(1e-11 * Math.abs(p[i]), 1e-12));
        }
      }), RUNS);
  });
});
