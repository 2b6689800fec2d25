// The ray–sphere kernel's cheap miss test (src/core/kernels/sphere.ts, sphereRoots): a clear
// miss is decided from |A|² |v|² − (A • v)² with a margin of ROUNDING_TOLERANCE |A|² |v|² (isClearMiss), which
// must never claim a miss that the robust discriminant |v|² r² − |A × v|² would not. Checked on
// near-tangent rays (the only ones where the two could disagree) over scales 1e−8 … 1e8, far
// and near spheres, and directions of any length: the kernel misses with no real roots exactly
// when the robust discriminant, computed as the kernel computes it, is negative.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HIT, MISS_NO_ROOTS } from '../../../src/core/kernels/scalar';
import { OUT_OF_RANGE, QUADRIC_RAYS_OUT_LENGTH, sphereRoots } from '../../../src/core/kernels/sphere';
import { intersectRaySphere, intersectRaysSphere, rayBatchOf, type Ray, type Vec3 } from '../../../src/core';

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
    const out = new Float64Array(QUADRIC_RAYS_OUT_LENGTH);
    let decided = 0;
    fc.assert(
      fc.property(nearTangent, ({ r, o, v }) => {
        const ax = -o[0], ay = -o[1], az = -o[2];
        const code = sphereRoots(ax, ay, az, v[0], v[1], v[2], r, r * r, out);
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
    const out = new Float64Array(QUADRIC_RAYS_OUT_LENGTH);
    expect(sphereRoots(0, 10, 0, 1, 0, 0, 1, 1, out)).toBe(MISS_NO_ROOTS);
    expect(sphereRoots(10, 0, 0, 1, 0, 0, 1, 1, out)).toBe(HIT);
    expect(out[0]).toBe(9);
  });
});

// The sphere loop (quadric-rays.ts) decides clear misses for a whole batch first and writes
// sphereHit's arithmetic out for the rest: each ray's t must still be the double that the
// per-call function (sphereRoots) gives it alone, in batches of every size and mix.
describe('the sphere loop: every ray of a large batch as sphereRoots decides it alone', () => {
  const rng = (seed: number) => () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  /** n rays toward the sphere (C, r): aimed near it, grazing (1 ± 1e-9), from inside, from the surface, random; at scale s. */
  function mixedRays(n: number, c: Vec3, r: number, s: number, seed: number): Ray[] {
    const rand = rng(seed), p = (k: number): Vec3 => [(rand() * 2 - 1) * k, (rand() * 2 - 1) * k, (rand() * 2 - 1) * k];
    return Array.from({ length: n }, (_, i): Ray => {
      const o = p(10 * s);
      const kind = i % 5;
      if (kind === 2) return { origin: [c[0] + r * 0.3, c[1] - r * 0.2, c[2]], direction: p(1) };
      if (kind === 3) return { origin: [c[0] + r, c[1], c[2]], direction: p(1) };
      if (kind === 4) return { origin: o, direction: p(1) };
      const to: Vec3 = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
      const side = Math.abs(to[0]) < 0.9 * Math.hypot(...to) ? [0, -to[2], to[1]] : [-to[2], 0, to[0]];
      const ls = Math.hypot(...side);
      const off = kind === 1 ? r * (1 + (rand() * 2 - 1) * 1e-9) : r * 2 * rand();
      return { origin: o, direction: [to[0] + (side[0] / ls) * off, to[1] + (side[1] / ls) * off, to[2] + (side[2] / ls) * off] };
    });
  }
  function expectPerCall(rays: Ray[], sphere: { center: Vec3; radius: number }): number {
    const tOut = new Float64Array(rays.length).fill(NaN);
    const hits = intersectRaysSphere(rayBatchOf(rays), sphere, tOut);
    let want = 0;
    rays.forEach((ray, i) => {
      const res = intersectRaySphere(ray, sphere);
      if (res.kind === 'hit') want++;
      if (!Object.is(tOut[i], res.kind === 'hit' ? res.t : Infinity)) expect.fail(`ray ${i} ${JSON.stringify(ray)}: batch ${tOut[i]}, alone ${JSON.stringify(res)}`);
    });
    expect(hits).toBe(want);
    return hits;
  }
  it('4,000 mixed rays at scales 1e-30 … 1e30, and a unit sphere 1e7 away', () => {
    for (const [c, r, s] of [[[1, 2, 3], 2, 1], [[1e-30, 2e-30, 3e-30], 2e-30, 1e-30], [[1e30, -2e30, 3e30], 5e29, 1e30], [[1e7, 3, -2], 1, 1]] as const) {
      expect(expectPerCall(mixedRays(4000, [...c] as Vec3, r, s, 7), { center: [...c] as Vec3, radius: r })).toBeGreaterThan(800);
    }
  });
  it('a batch with a ray outside the ordinary range, a zero direction; a centre beyond 1e299; a batch of large rays (done ray by ray)', () => {
    const rays = mixedRays(500, [1, 2, 3], 2, 1, 9);
    rays[250] = { origin: [0, 0, 0], direction: [1e-200, 0, 0] };
    rays[251] = { origin: [0, 0, 0], direction: [0, 0, 0] };
    expectPerCall(rays, { center: [1, 2, 3], radius: 2 });
    const far = mixedRays(300, [1.5e299, 0, 0], 1e298, 1e298, 11);
    expectPerCall(far, { center: [1.5e299, 0, 0], radius: 1e298 });
    // Each ray in the ordinary range, but so many so large that their qa + m sum past 2e100
    // (the loop's bound on the batch): done ray by ray, the same doubles.
    const big = mixedRays(2000, [3e48, -1e48, 2e48], 2e48, 1e48, 13);
    expect(expectPerCall(big, { center: [3e48, -1e48, 2e48], radius: 2e48 })).toBeGreaterThan(300);
  });
});
