// src/core/orientation.ts (SPEC topics 1 and 3): handedness from the sign of det [x; y; z],
// signed areas and volumes.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  handedness, signedParallelogramArea, parallelogramArea, signedParallelepipedVolume, parallelepipedVolume, cross, dot,
} from '../../src/core';
import type { Vec, Vec3 } from '../../src/core';
import {
  expectMisuse, NON_FINITE, seeded, close, vec2, vec3, rotation3, rowTimes, det3Of, norm, ordinary,
  extremeVec3, extremeVec2, expectNoNaN, expectAllFinite, log10Norm, SAFE_LOG10,
} from './helpers';

/** Three axes that are clearly not coplanar: |det| of the unit axes ≥ 1e-3. */
const axes = fc.tuple(vec3, vec3, vec3).filter(([x, y, z]) => {
  const p = norm(x) * norm(y) * norm(z);
  return p > 1e-6 && Math.abs(det3Of([x, y, z])) >= 1e-3 * p;
});

describe('handedness', () => {
  it('the standard axes i, j, k are right-handed, det = 1', () => {
    expect(handedness([1, 0, 0], [0, 1, 0], [0, 0, 1])).toEqual({ kind: 'right-handed', det: 1 });
  });
  it('swapping two axes makes them left-handed, det = −1', () => {
    expect(handedness([0, 1, 0], [1, 0, 0], [0, 0, 1])).toEqual({ kind: 'left-handed', det: -1 });
  });
  it('a mirrored axis (z → −z) is left-handed', () => {
    expect(handedness([1, 0, 0], [0, 1, 0], [0, 0, -1]).kind).toBe('left-handed');
  });
  it('the reported det is det [x; y; z], exact on integers', () => {
    expect(handedness([2, 0, 0], [1, 3, 0], [5, 7, 4])).toEqual({ kind: 'right-handed', det: 24 });
  });
  it('handedness reports coplanar axes', () => {
    const r = handedness([1, 0, 0], [0, 1, 0], [1, 1, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'coplanar' });
  });
  it('handedness reports a zero axis as coplanar', () => {
    expect(handedness([1, 0, 0], [0, 0, 0], [0, 0, 1])).toMatchObject({ kind: 'degenerate', reason: 'coplanar' });
  });
  it('handedness reports two equal axes as coplanar', () => {
    expect(handedness([1, 2, 3], [1, 2, 3], [0, 0, 1])).toMatchObject({ kind: 'degenerate', reason: 'coplanar' });
  });
  it('handedness reports nearly coplanar axes (relative to their lengths) as coplanar', () => {
    expect(handedness([1, 0, 0], [0, 1, 0], [1, 1, 1e-14]).kind).toBe('degenerate');
    expect(handedness([1, 0, 0], [0, 1, 0], [1, 1, 1e-9]).kind).toBe('right-handed');
  });
  it('long axes are not "coplanar" (the product of their lengths used to overflow)', () => {
    expect(handedness([1e200, 0, 0], [0, 1e200, 0], [0, 0, 1e200]).kind).toBe('right-handed');
    expect(handedness([0, 1e300, 0], [1e300, 0, 0], [0, 0, 1e300]).kind).toBe('left-handed');
  });
  it('short axes are not "coplanar" (the product of their lengths used to underflow)', () => {
    expect(handedness([1e-200, 0, 0], [0, 1e-200, 0], [0, 0, 1e-200]).kind).toBe('right-handed');
    expect(handedness([1e-300, 0, 0], [0, 1, 0], [0, 0, -1e300]).kind).toBe('left-handed');
  });
});

describe('signed areas and volumes', () => {
  it('signedParallelogramArea = det [u; v], positive when v is counter-clockwise from u', () => {
    expect(signedParallelogramArea([4, 2], [5, 3])).toBe(2);
    expect(signedParallelogramArea([1, 0], [0, 1])).toBe(1);
    expect(signedParallelogramArea([0, 1], [1, 0])).toBe(-1);
  });
  it('signedParallelogramArea is 0 for parallel vectors', () => {
    expect(signedParallelogramArea([1, 2], [-2, -4])).toBe(0);
    expect(signedParallelogramArea([1e300, 1e300], [1e300, 1e300])).toBe(0);
  });
  it('parallelogramArea: |det [u; v]| in 2D, |u × v| in 3D', () => {
    expect(parallelogramArea([0, 1], [1, 0])).toBe(1);
    expect(parallelogramArea([2, 0, 0], [3, 3, 0])).toBe(6);
    expect(parallelogramArea([1, 2, 3], [2, 4, 6])).toBe(0);
  });
  it('signedParallelepipedVolume = det [u; v; w], positive for a right-handed triple', () => {
    expect(signedParallelepipedVolume([1, 0, 0], [0, 1, 0], [0, 0, 1])).toBe(1);
    expect(signedParallelepipedVolume([0, 0, 1], [0, 1, 0], [1, 0, 0])).toBe(-1);
    expect(signedParallelepipedVolume([2, 0, 0], [0, 3, 0], [1, 1, 4])).toBe(24);
  });
  it('parallelepipedVolume = |det|, 0 for coplanar vectors', () => {
    expect(parallelepipedVolume([0, 0, 1], [0, 1, 0], [1, 0, 0])).toBe(1);
    expect(parallelepipedVolume([1, 0, 0], [0, 1, 0], [1, 1, 0])).toBe(0);
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [
    ['handedness', 'x', () => handedness([1, 0] as unknown as Vec3, [0, 1, 0], [0, 0, 1])],
    ['handedness', 'y', () => handedness([1, 0, 0], [0, 1, 0, 0] as unknown as Vec3, [0, 0, 1])],
    ['handedness', 'z', () => handedness([1, 0, 0], [0, 1, 0], undefined as unknown as Vec3)],
    ['signedParallelogramArea', 'u', () => signedParallelogramArea([1, 2, 3], [1, 2])],
    ['signedParallelogramArea', 'v', () => signedParallelogramArea([1, 2], [1])],
    ['parallelogramArea', 'u', () => parallelogramArea([1, 2, 3, 4], [1, 2, 3, 4])],
    ['parallelogramArea', 'u', () => parallelogramArea([1], [1])],
    ['parallelogramArea', 'v', () => parallelogramArea([1, 2, 3], [1, 2])],
    ['signedParallelepipedVolume', 'u', () => signedParallelepipedVolume([1, 2] as unknown as Vec3, [0, 1, 0], [0, 0, 1])],
    ['parallelepipedVolume', 'u', () => parallelepipedVolume([1, 2] as unknown as Vec3, [0, 1, 0], [0, 0, 1])],
    ['parallelepipedVolume', 'w', () => parallelepipedVolume([1, 0, 0], [0, 1, 0], [0, 1] as unknown as Vec3)],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['handedness', 'x', () => handedness([bad, 0, 0], [0, 1, 0], [0, 0, 1])]);
    cases.push(['handedness', 'z', () => handedness([1, 0, 0], [0, 1, 0], [0, 0, bad])]);
    cases.push(['signedParallelogramArea', 'u', () => signedParallelogramArea([bad, 0], [0, 1])]);
    cases.push(['parallelogramArea', 'v', () => parallelogramArea([1, 0, 0], [0, bad, 0])]);
    cases.push(['signedParallelepipedVolume', 'v', () => signedParallelepipedVolume([1, 0, 0], [bad, 1, 0], [0, 0, 1])]);
    cases.push(['parallelepipedVolume', 'v', () => parallelepipedVolume([1, 0, 0], [0, 1, bad], [0, 0, 1])]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('handedness is invariant under rotations', () => {
    fc.assert(
      fc.property(axes, rotation3, ([x, y, z], R) => {
        const before = handedness(x, y, z).kind;
        expect(before).not.toBe('degenerate');
        expect(handedness(rowTimes(x, R), rowTimes(y, R), rowTimes(z, R)).kind).toBe(before);
      }),
      seeded(3001),
    );
  });
  it('handedness flips under a mirror (a Householder reflection about a random plane)', () => {
    fc.assert(
      fc.property(axes, vec3.filter((n) => norm(n) > 1e-2), ([x, y, z], n) => {
        const nn = norm(n) ** 2;
        const mirror = (v: Vec3): Vec3 => {
          const k = (2 * (v[0] * n[0] + v[1] * n[1] + v[2] * n[2])) / nn;
          return [v[0] - k * n[0], v[1] - k * n[1], v[2] - k * n[2]];
        };
        const before = handedness(x, y, z).kind;
        const after = handedness(mirror(x), mirror(y), mirror(z)).kind;
        expect(after).toBe(before === 'right-handed' ? 'left-handed' : 'right-handed');
      }),
      seeded(3002),
    );
  });
  it('handedness flips when an axis is negated or two axes are swapped, and agrees with the sign of det', () => {
    fc.assert(
      fc.property(axes, ([x, y, z]) => {
        const h = handedness(x, y, z);
        if (h.kind === 'degenerate') throw new Error('unexpected degenerate');
        expect(h.kind).toBe(det3Of([x, y, z]) > 0 ? 'right-handed' : 'left-handed');
        expect(close(h.det, det3Of([x, y, z]), 1e-12, norm(x) * norm(y) * norm(z))).toBe(true);
        const flip = h.kind === 'right-handed' ? 'left-handed' : 'right-handed';
        expect(handedness(y, x, z).kind).toBe(flip);
        expect(handedness(x, y, [-z[0], -z[1], -z[2]]).kind).toBe(flip);
        expect(handedness(y, z, x).kind).toBe(h.kind); // a cyclic permutation keeps it
      }),
      seeded(3003),
    );
  });
  it('handedness does not depend on the length of each axis (scaled independently by 10^e, any e)', () => {
    const e = fc.integer({ min: -300, max: 300 });
    fc.assert(
      fc.property(axes, e, e, e, ([x, y, z], a, b, c) => {
        const s = (v: Vec3, k: number): Vec3 => [v[0] * 10 ** k, v[1] * 10 ** k, v[2] * 10 ** k];
        expect(handedness(s(x, a), s(y, b), s(z, c)).kind).toBe(handedness(x, y, z).kind);
      }),
      seeded(3004),
    );
  });
  it('det [u; v; w] = u • (v × w), and |det [u; v]| = |u × v| for the 2D vectors lifted to z = 0', () => {
    fc.assert(
      fc.property(vec3, vec3, vec3, vec2, vec2, (u, v, w, a, b) => {
        const scale = norm(u) * norm(v) * norm(w);
        expect(close(signedParallelepipedVolume(u, v, w), dot(u, cross(v, w)), 1e-13, scale)).toBe(true);
        expect(parallelepipedVolume(u, v, w)).toBe(Math.abs(signedParallelepipedVolume(u, v, w)));
        const lifted = cross([a[0], a[1], 0], [b[0], b[1], 0]);
        expect(signedParallelogramArea(a, b) === lifted[2]).toBe(true); // (=== : either sign of zero)
        expect(parallelogramArea(a, b)).toBe(Math.abs(lifted[2]));
      }),
      seeded(3005),
    );
  });
  it('signed area is antisymmetric, det [u; v] = −det [v; u], and shear-invariant, det [u; v + k u] = det [u; v]', () => {
    fc.assert(
      fc.property(vec2, vec2, ordinary, (u, v, k) => {
        expect(signedParallelogramArea(u, v) === -signedParallelogramArea(v, u)).toBe(true);
        const sheared: Vec = [v[0] + k * u[0], v[1] + k * u[1]];
        expect(close(signedParallelogramArea(u, sheared), signedParallelogramArea(u, v), 1e-12, norm(u) * (norm(v) + Math.abs(k) * norm(u)))).toBe(true);
      }),
      seeded(3006),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('every function of orientation.ts on inputs from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, extremeVec2, extremeVec2, (u, v, w, a, b) => {
        const h = handedness(u, v, w);
        expectNoNaN('handedness', h);
        const vol = signedParallelepipedVolume(u, v, w);
        expectNoNaN('signedParallelepipedVolume', vol);
        expectNoNaN('parallelepipedVolume', parallelepipedVolume(u, v, w));
        if (log10Norm(u) + log10Norm(v) + log10Norm(w) < SAFE_LOG10) {
          expectAllFinite('signedParallelepipedVolume', vol);
          expectAllFinite('handedness', h);
        }
        expectNoNaN('signedParallelogramArea', signedParallelogramArea(a, b));
        expectNoNaN('parallelogramArea', parallelogramArea(a, b));
        expectNoNaN('parallelogramArea 3D', parallelogramArea(u, v));
        if (log10Norm(a) + log10Norm(b) < SAFE_LOG10) expectAllFinite('signedParallelogramArea', signedParallelogramArea(a, b));
        if (log10Norm(u) + log10Norm(v) < SAFE_LOG10) expectAllFinite('parallelogramArea', parallelogramArea(u, v));
      }),
      seeded(3101),
    );
  });
});
