// src/core/vectors.ts (SPEC topics 2, 4, 5, 6, 7, 17): one named test per degenerate branch,
// misuse, exactness on small integers, seeded properties, three.js differential tests and
// extreme values.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  add, sub, scale, vectorBetween, dot, length, lengthSquared, normalize, angleBetween,
  isParallel, isPerpendicular, cross, crossMatrix, projectOnto, projectOntoPlane, reflect, matMul,
} from '../../src/core';
import type { Vec, Vec3 } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, close, closeVec, expectCloseVec, norm, dotOf,
  vec3, vecPairAnyDim, nonZeroVec3, extreme, extremeVec3, extremeVecN, expectNoNaN, expectAllFinite,
  log10Norm, log10Abs, SAFE_LOG10,
} from './helpers';

const v3 = (v: Vec3) => new THREE.Vector3(v[0], v[1], v[2]);
const arr = (v: THREE.Vector3): Vec3 => [v.x, v.y, v.z];

describe('add, sub, vectorBetween, scale', () => {
  it('add works in any dimension', () => {
    expect(add([1, 2], [3, 4])).toEqual([4, 6]);
    expect(add([1, 2, 3, 4], [1, 1, 1, 1])).toEqual([2, 3, 4, 5]);
  });
  it('sub is a − b', () => {
    expect(sub([7, 5, 5], [5, 1, 6])).toEqual([2, 4, -1]);
  });
  it('vectorBetween p and q is q − p: from (x1, y1) to (x2, y2) it is <x2 − x1, y2 − y1>', () => {
    expect(vectorBetween([1, 2], [4, 6])).toEqual([3, 4]);
    expect(vectorBetween([2, 1, 3], [4, 0, 5])).toEqual([2, -1, 2]);
  });
  it('scale by 0 gives the zero vector, by −1 the opposite one', () => {
    expect(scale([2, -3], 0)).toEqual([0, -0]);
    expect(scale([2, -3, 1], -1)).toEqual([-2, 3, -1]);
  });
  it('A + 3B = A + B + B + B (tip to tail)', () => {
    const A: Vec3 = [1, -2, 3];
    const B: Vec3 = [0.5, 4, -1];
    expect(add(A, scale(B, 3))).toEqual(add(add(add(A, B), B), B));
  });
  it('returns new tuples and leaves the inputs alone', () => {
    const a = Object.freeze([1, 2, 3]) as unknown as Vec3;
    const b = Object.freeze([4, 5, 6]) as unknown as Vec3;
    const s = add(a, b);
    expect(s).not.toBe(a);
    expect(a).toEqual([1, 2, 3]);
  });
});

describe('dot, length, lengthSquared', () => {
  it('dot is commutative and 0 for perpendicular vectors', () => {
    expect(dot([1, 2, 3], [4, 5, 6])).toBe(dot([4, 5, 6], [1, 2, 3]));
    expect(dot([1, 1, 0], [1, -1, 5])).toBe(0);
  });
  it('u • u = |u|²', () => {
    expect(dot([3, 4, 12], [3, 4, 12])).toBe(169);
    expect(length([3, 4, 12])).toBe(13);
  });
  it('length is exact on Pythagorean integers', () => {
    expect(length([3, 4])).toBe(5);
    expect(length([2, 3, 6])).toBe(7);
    expect(length([1, 2, 2, 4])).toBe(5);
  });
  it('length of the zero vector (and of −0) is 0', () => {
    expect(length([0, 0, 0])).toBe(0);
    expect(length([-0, -0])).toBe(0);
  });
  it('length does not overflow for long vectors', () => {
    expect(length([1e200, 1e200])).toBeCloseTo(Math.SQRT2 * 1e200, -190);
    expect(Number.isFinite(length([1e300, 1e300, 1e300]))).toBe(true);
  });
  it('length does not underflow for short vectors', () => {
    expect(length([1e-200, 0])).toBe(1e-200);
    expect(length([3e-300, 4e-300])).toBeCloseTo(5e-300, 310);
  });
  it('lengthSquared is exact for integers', () => {
    expect(lengthSquared([2, 3])).toBe(13);
    expect(lengthSquared([1, 2, 3, 4])).toBe(30);
  });
  it('dot does not return NaN when products of opposite signs overflow (the true value is 0)', () => {
    expect(dot([1e300, 1e300], [1e300, -1e300])).toBe(0);
    // The true value 2 is far below the rounding of the 1e600 terms: only "finite" is promised.
    expect(Number.isFinite(dot([1e300, 1e300, 1], [1e300, -1e300, 2]))).toBe(true);
    // A true value in range though the products are not: 1e300 · 1e10 − 1e299 · 1e11 … = 1e308 − 1e308 + 5e307.
    expect(dot([1e300, 1e299, 5e299], [1e10, -1e11, 1e8])).toBeCloseTo(5e307, -300);
  });
  it('dot overflows to ±Infinity only when the true value is not representable', () => {
    expect(dot([1e200, 1e200], [1e200, 1e200])).toBe(Infinity);
    expect(dot([1e200, 0], [-1e200, 5])).toBe(-Infinity);
  });
});

describe('normalize', () => {
  it('normalize reports the zero vector', () => {
    const r = normalize([0, 0, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/zero vector/);
  });
  it('normalize reports the zero vector written with −0', () => {
    expect(normalize([-0, 0, -0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('normalize of an axis vector is exact', () => {
    expect(ok(normalize([0, 0, -7]))).toEqual([0, 0, -1]);
    expect(ok(normalize([3, 4]))).toEqual([0.6, 0.8]);
  });
  it('normalize works for very short and very long vectors', () => {
    expect(ok(normalize([1e-300, 0]))).toEqual([1, 0]);
    expect(ok(normalize([1e300, 0, 0]))).toEqual([1, 0, 0]);
    expect(norm(ok(normalize([1e300, -1e300, 1e300])))).toBeCloseTo(1, 14);
  });
});

describe('angleBetween', () => {
  it('angleBetween reports a zero first vector', () => {
    expect(angleBetween([0, 0, 0], [1, 0, 0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('angleBetween reports a zero second vector', () => {
    expect(angleBetween([1, 2], [0, 0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('right, straight and zero angles', () => {
    expect(ok(angleBetween([1, 0, 0], [0, 3, 0]))).toBe(Math.PI / 2);
    expect(ok(angleBetween([2, 0], [-5, 0]))).toBe(Math.PI);
    expect(ok(angleBetween([1, 2, 3], [2, 4, 6]))).toBe(0);
    expect(ok(angleBetween([1, 1], [1, 0]))).toBeCloseTo(Math.PI / 4, 15);
  });
  it('stays accurate for nearly parallel vectors (where acos loses half the digits)', () => {
    const theta = ok(angleBetween([1, 0, 0], [1, 1e-10, 0]));
    expect(theta / 1e-10).toBeCloseTo(1, 10);
  });
  it('works in n dimensions', () => {
    expect(ok(angleBetween([1, 0, 0, 0], [0, 0, 0, 2]))).toBe(Math.PI / 2);
  });
});

describe('isParallel, isPerpendicular', () => {
  it('isParallel: a scalar multiple, either direction', () => {
    expect(isParallel([1, 2, 3], [-2, -4, -6])).toBe(true);
    expect(isParallel([1, 2, 3], [1, 2, 3.001])).toBe(false);
  });
  it('isParallel: the zero vector is parallel to every vector', () => {
    expect(isParallel([0, 0, 0], [1, 2, 3])).toBe(true);
    expect(isParallel([1, 2], [0, 0])).toBe(true);
  });
  it('isParallel: within the tolerance, and just beyond it', () => {
    expect(isParallel([1, 0, 0], [1, 1e-14, 0])).toBe(true);
    expect(isParallel([1, 0, 0], [1, 1e-9, 0])).toBe(false);
  });
  it('isParallel does not depend on the scale of the inputs', () => {
    expect(isParallel([1e-200, 2e-200], [3e200, 6e200])).toBe(true);
    expect(isParallel([1e-200, 2e-200], [3e200, 6.1e200])).toBe(false);
  });
  it('isPerpendicular: true at 90°, false otherwise', () => {
    expect(isPerpendicular([1, 1, 0], [1, -1, 7])).toBe(true);
    expect(isPerpendicular([1, 1, 0], [1, -0.99, 0])).toBe(false);
  });
  it('isPerpendicular: the zero vector is perpendicular to every vector', () => {
    expect(isPerpendicular([0, 0], [3, 4])).toBe(true);
  });
  it('isPerpendicular does not depend on the scale of the inputs', () => {
    expect(isPerpendicular([1e300, 0], [0, 1e-300])).toBe(true);
  });
});

describe('cross, crossMatrix', () => {
  it('i × j = k, j × k = i, k × i = j', () => {
    expect(cross([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(cross([0, 1, 0], [0, 0, 1])).toEqual([1, 0, 0]);
    expect(cross([0, 0, 1], [1, 0, 0])).toEqual([0, 1, 0]);
  });
  it('is anti-commutative and exact on small integers', () => {
    expect(cross([1, 2, 3], [4, 5, 6])).toEqual([-3, 6, -3]);
    expect(cross([4, 5, 6], [1, 2, 3])).toEqual([3, -6, 3]);
  });
  it('is the zero vector (written without −0) for parallel vectors', () => {
    expect(cross([1, 2, 3], [-2, -4, -6])).toEqual([0, 0, 0]);
    expect(cross([0, 0, 0], [1, 2, 3])).toEqual([0, 0, 0]);
  });
  it('|a × b| is the parallelogram area |a| |b| sin θ', () => {
    expect(length(cross([2, 0, 0], [3, 3, 0]))).toBe(6);
  });
  it('does not return NaN for long parallel vectors (a × a = 0)', () => {
    expect(cross([1e300, 1e300, 0], [1e300, 1e300, 0])).toEqual([0, 0, 0]);
    expect(cross([1e300, -1e300, 1e300], [1e300, -1e300, 1e300])).toEqual([0, 0, 0]);
  });
  it('overflows to ±Infinity only where the true component is not representable', () => {
    const c = cross([1e300, 0, 0], [0, 1e300, 0]);
    expect(c).toEqual([0, 0, Infinity]);
  });
  it('crossMatrix is [[0, −a3, a2], [a3, 0, −a1], [−a2, a1, 0]], with no −0', () => {
    expect(crossMatrix([1, 2, 3])).toEqual([[0, -3, 2], [3, 0, -1], [-2, 1, 0]]);
    expect(crossMatrix([1, 0, 0])).toEqual([[0, 0, 0], [0, 0, -1], [0, 1, 0]]);
  });
});

describe('projectOnto, projectOntoPlane, reflect', () => {
  it('projectOnto is exact on small integers: projectOnto([3, 4], [1, 0]) = [3, 0]', () => {
    expect(ok(projectOnto([3, 4], [1, 0]))).toEqual([3, 0]);
    expect(ok(projectOnto([3, 4, 5], [0, 0, 2]))).toEqual([0, 0, 5]);
    expect(ok(projectOnto([1, 2, 3], [1, 1, 1]))).toEqual([2, 2, 2]);
  });
  it('projectOnto does not assume |A| = 1', () => {
    expect(ok(projectOnto([2, 7], [0, 10]))).toEqual([0, 7]);
  });
  it('projectOnto reports the zero vector A', () => {
    const r = projectOnto([1, 2, 3], [0, 0, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('projectOnto of the zero vector is the zero vector', () => {
    expect(ok(projectOnto([0, 0], [3, 4]))).toEqual([0, 0]);
  });
  it('projectOnto: a long B onto a short A and the reverse do not overflow or underflow', () => {
    expect(ok(projectOnto([1e300, 1e300, 0], [1e100, 1e100, 0]))).toSatisfy((p: Vec) => closeVec(p, [1e300, 1e300, 0], 1e-14, 1e300));
    expect(ok(projectOnto([1e300, -1e300], [1e100, 1e100]))).toEqual([0, 0]);
    expect(ok(projectOnto([1e-300, 1e-300], [1e-100, 0]))).toEqual([1e-300, 0]);
  });
  it('projectOntoPlane is exact on small integers', () => {
    expect(ok(projectOntoPlane([3, 4, 5], [0, 0, 2]))).toEqual([3, 4, 0]);
    expect(ok(projectOntoPlane([1, 2, 3], [1, 1, 1]))).toEqual([-1, 0, 1]);
  });
  it('projectOntoPlane reports a zero normal', () => {
    expect(projectOntoPlane([1, 2, 3], [0, 0, 0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('reflect is exact on small integers: R = 2 ((N • L) / |N|²) N − L', () => {
    expect(ok(reflect([1, 1, 0], [0, 2, 0]))).toEqual([-1, 1, 0]);
    expect(ok(reflect([1, 2, 3], [1, 1, 1]))).toEqual([3, 2, 1]);
  });
  it('reflect: L along N comes back unchanged, L in the surface is reversed', () => {
    expect(ok(reflect([0, 5, 0], [0, 1, 0]))).toEqual([0, 5, 0]);
    expect(ok(reflect([3, 0, 0], [0, 1, 0]))).toEqual([-3, 0, 0]);
  });
  it('reflect reports a zero normal', () => {
    expect(reflect([1, 2, 3], [0, 0, 0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [];
  const pairs = { add, sub, dot, isParallel, isPerpendicular, angleBetween, projectOnto, projectOntoPlane, reflect, vectorBetween } as const;
  const names: Record<string, [string, string]> = {
    add: ['a', 'b'], sub: ['a', 'b'], dot: ['a', 'b'], isParallel: ['a', 'b'], isPerpendicular: ['a', 'b'],
    angleBetween: ['a', 'b'], projectOnto: ['b', 'a'], projectOntoPlane: ['b', 'n'], reflect: ['l', 'n'], vectorBetween: ['p', 'q'],
  };
  for (const [fn, f] of Object.entries(pairs)) {
    const g = f as (a: Vec, b: Vec) => unknown;
    const [first, second] = names[fn];
    cases.push([fn, second, () => g([1, 2, 3], [1, 2])]);
    cases.push([fn, second, () => g([1, 2], [1, 2, 3])]);
    cases.push([fn, first, () => g([], [])]);
    cases.push([fn, first, () => g('abc' as unknown as Vec, [1, 2, 3])]);
    for (const bad of NON_FINITE) {
      cases.push([fn, first, () => g([1, bad, 3], [1, 2, 3])]);
      cases.push([fn, second, () => g([1, 2, 3], [bad, 2, 3])]);
    }
  }
  for (const [fn, f] of Object.entries({ length, lengthSquared, normalize })) {
    const g = f as (v: Vec) => unknown;
    cases.push([fn, 'v', () => g([])]);
    cases.push([fn, 'v', () => g(undefined as unknown as Vec)]);
    for (const bad of NON_FINITE) cases.push([fn, 'v', () => g([0, bad])]);
  }
  cases.push(['scale', 'v', () => scale([1, NaN], 2)]);
  for (const bad of NON_FINITE) cases.push(['scale', 'k', () => scale([1, 2], bad)]);
  cases.push(['scale', 'k', () => scale([1, 2], '2' as unknown as number)]);
  cases.push(['cross', 'a', () => cross([1, 2] as unknown as Vec3, [1, 2, 3])]);
  cases.push(['cross', 'b', () => cross([1, 2, 3], [1, 2, 3, 4] as unknown as Vec3)]);
  cases.push(['crossMatrix', 'a', () => crossMatrix([1, 2] as unknown as Vec3)]);
  for (const bad of NON_FINITE) {
    cases.push(['cross', 'a', () => cross([bad, 0, 0], [1, 2, 3])]);
    cases.push(['cross', 'b', () => cross([1, 2, 3], [0, 0, bad])]);
    cases.push(['crossMatrix', 'a', () => crossMatrix([0, bad, 0])]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('a × b is perpendicular to a and to b', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        const c = cross(a, b);
        const s = norm(a) * norm(b);
        expect(Math.abs(dotOf(c, a))).toBeLessThanOrEqual(1e-13 * s * norm(a) + 1e-300);
        expect(Math.abs(dotOf(c, b))).toBeLessThanOrEqual(1e-13 * s * norm(b) + 1e-300);
      }),
      seeded(1001),
    );
  });
  it('|a × b|² + (a • b)² = |a|² |b|² (Lagrange), relative tolerance', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        const c = cross(a, b);
        const lhs = dot(c, c) + dot(a, b) ** 2;
        const rhs = lengthSquared(a) * lengthSquared(b);
        expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-13 * rhs);
      }),
      seeded(1002),
    );
  });
  it('crossMatrix(a) · b = a × b (b as a column), exactly', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        const col = matMul(crossMatrix(a), [[b[0]], [b[1]], [b[2]]]).map((r) => r[0]);
        const c = cross(a, b);
        expect(col.every((x, i) => x === c[i])).toBe(true);
      }),
      seeded(1003),
    );
  });
  it('a × b = −(b × a), and a × (k a) = 0', () => {
    fc.assert(
      fc.property(vec3, vec3, fc.integer({ min: -8, max: 8 }), (a, b, k) => {
        const ab = cross(a, b);
        const ba = cross(b, a);
        expect(ab.every((x, i) => x === -ba[i])).toBe(true);
        const z = cross(a, [a[0] * k, a[1] * k, a[2] * k]);
        expect(norm(z)).toBeLessThanOrEqual(1e-15 * norm(a) ** 2 * Math.abs(k));
      }),
      seeded(1004),
    );
  });
  it('reflection keeps the length and the angle with N: |R| = |L|, R • N = L • N', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([, n]) => norm(n) > 1e-2), ([l, n]) => {
        const r = ok(reflect(l, n));
        const ln = norm(l);
        expect(close(norm(r), ln, 1e-13, ln)).toBe(true);
        expect(close(dotOf(r, n), dotOf(l, n), 1e-13, ln * norm(n))).toBe(true);
        // ... and R + L is along N (L, N, R are coplanar, R is L mirrored about N).
        expect(isParallel(addOfVec(r, l), n) || norm(addOfVec(r, l)) <= 1e-12 * ln).toBe(true);
      }),
      seeded(1005),
    );
  });
  it('projection is idempotent: proj_A(proj_A B) = proj_A B', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([, a]) => norm(a) > 1e-2), ([b, a]) => {
        const p = ok(projectOnto(b, a));
        expectCloseVec(ok(projectOnto(p, a)), p, 1e-13, Math.max(norm(b), 1e-300));
        // and p is along A, B − p is perpendicular to A
        expect(Math.abs(dotOf(b.map((x, i) => x - p[i]), a))).toBeLessThanOrEqual(1e-13 * norm(b) * norm(a) + 1e-300);
      }),
      seeded(1006),
    );
  });
  it('plane projection: p + r = B (r the projection onto N), p ⟂ N, and it is idempotent', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([, n]) => norm(n) > 1e-2), ([b, n]) => {
        const p = ok(projectOntoPlane(b, n));
        const r = ok(projectOnto(b, n));
        expectCloseVec(p.map((x, i) => x + r[i]), b, 1e-13, Math.max(norm(b), 1e-300));
        expect(Math.abs(dotOf(p, n))).toBeLessThanOrEqual(1e-13 * norm(b) * norm(n) + 1e-300);
        expectCloseVec(ok(projectOntoPlane(p, n)), p, 1e-13, Math.max(norm(b), 1e-300));
      }),
      seeded(1007),
    );
  });
  it('normalize gives a unit vector along v', () => {
    fc.assert(
      fc.property(vecPairAnyDim.map(([v]) => v).filter((v) => norm(v) > 0), (v) => {
        const u = ok(normalize(v));
        expect(close(norm(u), 1, 1e-15)).toBe(true);
        expect(isParallel(u, v) && dotOf(u, v) > 0).toBe(true);
      }),
      seeded(1008),
    );
  });
  it('u • v = |u| |v| cos θ with θ = angleBetween(u, v) ∈ [0, π]', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([u, v]) => norm(u) > 1e-2 && norm(v) > 1e-2), ([u, v]) => {
        const t = ok(angleBetween(u, v));
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThanOrEqual(Math.PI);
        expect(close(dot(u, v), norm(u) * norm(v) * Math.cos(t), 1e-12, norm(u) * norm(v))).toBe(true);
      }),
      seeded(1009),
    );
  });
});

function addOfVec(a: Vec, b: Vec): number[] {
  return a.map((x, i) => x + b[i]);
}

describe('differential tests against three.js (Vector3), ordinary random inputs', () => {
  const opts = (seed: number) => seeded(seed);
  it('Vector3.cross = cross', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        expectCloseVec(cross(a, b), arr(v3(a).cross(v3(b))), 1e-15, norm(a) * norm(b) + 1e-300);
      }),
      opts(1101),
    );
  });
  it('Vector3.dot and .length = dot and length', () => {
    fc.assert(
      fc.property(vec3, vec3, (a, b) => {
        expect(close(dot(a, b), v3(a).dot(v3(b)), 1e-15, norm(a) * norm(b))).toBe(true);
        expect(close(length(a), v3(a).length(), 1e-15, norm(a))).toBe(true);
      }),
      opts(1102),
    );
  });
  it('Vector3.projectOnVector = projectOnto', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), (b, a) => {
        expectCloseVec(ok(projectOnto(b, a)), arr(v3(b).projectOnVector(v3(a))), 1e-13, norm(b) + 1e-300);
      }),
      opts(1103),
    );
  });
  it('Vector3.projectOnPlane = projectOntoPlane', () => {
    fc.assert(
      fc.property(vec3, nonZeroVec3(), (b, n) => {
        expectCloseVec(ok(projectOntoPlane(b, n)), arr(v3(b).projectOnPlane(v3(n))), 1e-13, norm(b) + 1e-300);
      }),
      opts(1104),
    );
  });
  it('Vector3.reflect(n̂) = −reflect (three reflects an incident vector, the notes a vector toward the light)', () => {
    // three: v.reflect(n) = v − 2 (v • n) n for a UNIT n: the incident direction bounced off the
    // plane. The notes: R = 2 ((N • L) / |N|²) N − L with L pointing away from the surface.
    // For unit n the two are negatives of each other: v − 2(v•n)n = −(2(n•v)n − v).
    // So three's reflect(L, n̂) = −R, and three needs n normalized where the core does not.
    fc.assert(
      fc.property(vec3, nonZeroVec3(), (l, n) => {
        const r = ok(reflect(l, n));
        const t = arr(v3(l).reflect(v3(n).normalize()));
        expectCloseVec(r, t.map((x) => -x), 1e-13, norm(l) + 1e-300);
      }),
      opts(1105),
    );
  });
  it('Vector3.angleTo = angleBetween (three uses acos: agree to 1e-7)', () => {
    fc.assert(
      fc.property(nonZeroVec3(), nonZeroVec3(), (a, b) => {
        expect(Math.abs(ok(angleBetween(a, b)) - v3(a).angleTo(v3(b)))).toBeLessThanOrEqual(1e-7);
      }),
      opts(1106),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('every function of vectors.ts on finite inputs from 1e-300 to 1e300, −0 and mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extreme, (a, b, k) => {
        const la = log10Norm(a);
        const lb = log10Norm(b);
        for (const [name, f] of [['add', add], ['sub', sub], ['vectorBetween', vectorBetween]] as const) {
          expectAllFinite(name, f(a, b));
        }
        const s = scale(a, k);
        if (la + log10Abs(k) < SAFE_LOG10) expectAllFinite('scale', s);
        else expectNoNaN('scale', s);
        const d = dot(a, b);
        expectNoNaN('dot', d);
        if (la + lb < SAFE_LOG10) expectAllFinite('dot', d);
        const c = cross(a, b);
        expectNoNaN('cross', c);
        if (la + lb < SAFE_LOG10) expectAllFinite('cross', c);
        expectAllFinite('length', length(a));
        const l2 = lengthSquared(a);
        expectNoNaN('lengthSquared', l2);
        if (2 * la < SAFE_LOG10) expectAllFinite('lengthSquared', l2);
        // Results bounded by the inputs are always representable.
        for (const [name, r] of [
          ['normalize', normalize(a)], ['angleBetween', angleBetween(a, b)], ['projectOnto', projectOnto(b, a)],
          ['projectOntoPlane', projectOntoPlane(b, a)], ['reflect', reflect(b, a)],
        ] as const) {
          expectAllFinite(name, r);
        }
        expect(typeof isParallel(a, b)).toBe('boolean');
        expect(typeof isPerpendicular(a, b)).toBe('boolean');
        expectAllFinite('crossMatrix', crossMatrix(a));
      }),
      seeded(1201),
    );
  });
  it('in other dimensions too (2D and 5D)', () => {
    fc.assert(
      fc.property(fc.constantFrom(2, 5).chain((n) => fc.tuple(extremeVecN(n), extremeVecN(n))), ([a, b]) => {
        expectNoNaN('dot', dot(a, b));
        expectAllFinite('length', length(a));
        for (const r of [normalize(a), angleBetween(a, b), projectOnto(b, a), projectOntoPlane(b, a), reflect(b, a)]) {
          expectAllFinite('bounded', r);
        }
      }),
      seeded(1202),
    );
  });
  it('the unit vector, the angle and parallelism do not depend on the scale (10^e, any e)', () => {
    fc.assert(
      fc.property(nonZeroVec3(), nonZeroVec3(), fc.integer({ min: -290, max: 290 }), fc.integer({ min: -290, max: 290 }), (a, b, ea, eb) => {
        const A = a.map((x) => x * 10 ** ea) as unknown as Vec3;
        const B = b.map((x) => x * 10 ** eb) as unknown as Vec3;
        expectCloseVec(ok(normalize(A)), ok(normalize(a)), 1e-14);
        expect(close(ok(angleBetween(A, B)), ok(angleBetween(a, b)), 1e-12)).toBe(true);
        const pA = ok(projectOnto(B, A));
        const pa = ok(projectOnto(b, a)).map((x) => x * 10 ** eb);
        expectCloseVec(pA, pa, 1e-12, norm(B));
      }),
      seeded(1203),
    );
  });
});
