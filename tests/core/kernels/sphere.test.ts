// The ray–sphere kernel's cheap miss test (src/core/kernels/sphere.ts, sphereRoots): a clear
// miss is decided from |A|² |v|² − (A • v)² with a margin of ROUNDING_TOLERANCE |A|² |v|², which
// must never claim a miss that the robust discriminant |v|² r² − |A × v|² would not. Checked on
// near-tangent rays (the only ones where the two could disagree) over scales 1e−8 … 1e8, far
// and near spheres, and directions of any length: the kernel misses with no real roots exactly
// when the robust discriminant, computed as the kernel computes it, is negative.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HIT, MISS_NO_ROOTS } from '../../../src/core/kernels/scalar';
import { OUT_OF_RANGE, sphereRoots } from '../../../src/core/kernels/sphere';

const RUNS = { seed: 0x5be7e, numRuns: 3000 } as const;

/** The robust discriminant, operation for operation as the kernel computes it. */
function robustDiscriminant(ax: number, ay: number, az: number, wx: number, wy: number, wz: number, r: number): number {
  const qa = wx * wx + wy * wy + wz * wz;
  const px = ay * wz - az * wy, py = az * wx - ax * wz, pz = ax * wy - ay * wx;
  return qa * (r * r) - (px * px + py * py + pz * pz);
}

const unit = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l] as const;
  });

/** A ray tangent to the sphere (C = 0, radius r) up to a relative gap of 10^−e, seen from anywhere along its line. */
const nearTangent = fc
  .record({
    scale: fc.double({ min: -8, max: 8, noNaN: true }), // log10 of r
    gap: fc.double({ min: 0, max: 17, noNaN: true }), // the line passes at r (1 ± 10^−gap)
    sign: fc.boolean(),
    along: fc.double({ min: -1e4, max: 1e4, noNaN: true }), // where the origin sits along the line, in radii
    length: fc.double({ min: -3, max: 3, noNaN: true }), // log10 of |v|
    u: unit,
    w: unit,
  })
  .map(({ scale, gap, sign, along, length, u, w }) => {
    const r = 10 ** scale;
    // w made perpendicular to u: the tangent direction at the point P = u · r (1 ± 10^−gap).
    const d = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
    const t = [w[0] - d * u[0], w[1] - d * u[1], w[2] - d * u[2]];
    const k = r * (1 + (sign ? 1 : -1) * 10 ** -gap);
    const o = [u[0] * k - t[0] * along * r, u[1] * k - t[1] * along * r, u[2] * k - t[2] * along * r];
    const vs = 10 ** length;
    return { r, o, v: [t[0] * vs, t[1] * vs, t[2] * vs] };
  })
  .filter(({ v }) => Math.hypot(v[0], v[1], v[2]) > 0);

describe('sphereRoots: the cheap miss test decides as the robust discriminant', () => {
  it('near-tangent rays at every scale: MISS_NO_ROOTS exactly when the robust discriminant is negative', () => {
    const out = new Float64Array(3);
    let decided = 0;
    fc.assert(
      fc.property(nearTangent, ({ r, o, v }) => {
        const ax = -o[0], ay = -o[1], az = -o[2];
        const code = sphereRoots(ax, ay, az, v[0], v[1], v[2], r, r * r, Math.abs(o[0]) + Math.abs(o[1]) + Math.abs(o[2]), out);
        if (code === OUT_OF_RANGE) return;
        decided++;
        const disc = robustDiscriminant(ax, ay, az, v[0], v[1], v[2], r);
        expect(code === MISS_NO_ROOTS).toBe(!(disc >= 0));
      }),
      RUNS,
    );
    expect(decided).toBeGreaterThan(RUNS.numRuns / 2);
  });

  it('a clear miss and a clear hit', () => {
    const out = new Float64Array(3);
    expect(sphereRoots(0, 10, 0, 1, 0, 0, 1, 1, 0, out)).toBe(MISS_NO_ROOTS);
    expect(sphereRoots(10, 0, 0, 1, 0, 0, 1, 1, 0, out)).toBe(HIT);
    expect(out[0]).toBe(9);
  });
});
