// src/core/matrices.ts (SPEC topics 3 and 8): determinants (cofactor for n ≤ 4, elimination
// above), products, transforms in row-vector form, misuse, properties, three.js Matrix4.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  det, matMul, transpose, identity, applyTransform, compose, translation, scaling,
  rotationX, rotationY, rotationZ, shear, det3,
} from '../../src/core';
import type { Matrix, Vec3 } from '../../src/core';
import {
  expectMisuse, NON_FINITE, seeded, close, expectCloseVec, hadamard, intMatrix, realMatrix, vec3,
  extreme, expectNoNaN, expectAllFinite, SAFE_LOG10, log10Norm, ordinary, transposeOf,
  uniform,
} from './helpers';

const M4 = (m: Matrix) => {
  const t = new THREE.Matrix4();
  // Matrix4.set takes its 16 arguments in ROW-major order (n11, n12, n13, n14, n21, …).
  t.set(...(m.flat() as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number]));
  return t;
};

describe('det', () => {
  it('1 × 1', () => {
    expect(det([[-7]])).toBe(-7);
  });
  it('2 × 2: ad − bc', () => {
    expect(det([[1, 2], [3, 4]])).toBe(-2);
  });
  it('3 × 3 by cofactors along the top row, exact on integers', () => {
    expect(det([[2, -3, 1], [2, 0, -1], [1, 4, 5]])).toBe(49);
    expect(det([[1, 2, 3], [4, 5, 6], [7, 8, 9]])).toBe(0);
  });
  it('4 × 4 by cofactors, exact on integers', () => {
    expect(det([[1, 0, 2, -1], [3, 0, 0, 5], [2, 1, 4, -3], [1, 0, 5, 0]])).toBe(30);
  });
  it('5 × 5 and 6 × 6 take the elimination branch (triangular and permuted matrices)', () => {
    const upper5 = [[2, 1, 1, 1, 1], [0, 3, 1, 1, 1], [0, 0, 4, 1, 1], [0, 0, 0, 5, 1], [0, 0, 0, 0, 6]];
    expect(det(upper5)).toBeCloseTo(720, 9);
    const swapped = [upper5[1], upper5[0], ...upper5.slice(2)];
    expect(det(swapped)).toBeCloseTo(-720, 9);
    expect(det(identity(6))).toBe(1);
  });
  it('elimination: a singular 5 × 5 (zero pivot column) is 0', () => {
    expect(det([[0, 1, 2, 3, 4], [0, 5, 6, 7, 8], [0, 1, 1, 1, 1], [0, 2, 2, 2, 3], [0, 3, 1, 4, 1]])).toBe(0);
  });
  it('elimination: two equal rows give (nearly) 0', () => {
    const r = [1, 2, 3, 4, 5, 6];
    const m = [r, [6, 5, 4, 3, 2, 1], [1, 0, 1, 0, 1, 0], r, [0, 1, 1, 2, 3, 5], [2, 7, 1, 8, 2, 8]];
    expect(Math.abs(det(m))).toBeLessThan(1e-10);
  });
  it('the area example: det [[4, 2], [5, 3]] = 2', () => {
    expect(det([[4, 2], [5, 3]])).toBe(2);
  });
  it('does not return NaN when products overflow: det [[1e300, 1e300], [1e300, 1e300]] = 0', () => {
    expect(det([[1e300, 1e300], [1e300, 1e300]])).toBe(0);
    expect(det([[1e300, 0, 0], [0, 1e300, 0], [0, 0, 1e-300]])).toBeCloseTo(1e300, -290);
    expect(det([[1e200, 1e200], [1e200, -1e200]])).toBe(-Infinity);
  });
  it('det3(x, y, z) is the triple product x • (y × z)', () => {
    expect(det3([1, 0, 0], [0, 1, 0], [0, 0, 1])).toBe(1);
    expect(det3([0, 1, 0], [1, 0, 0], [0, 0, 1])).toBe(-1);
    expect(det3([1, 2, 3], [4, 5, 6], [7, 8, 10])).toBe(-3);
  });
});

describe('matMul, transpose, identity', () => {
  it('(n × m)(m × p) = (n × p), entry (i, j) = row i • column j', () => {
    expect(matMul([[1, 2, 3], [4, 5, 6]], [[7, 8], [9, 10], [11, 12]])).toEqual([[58, 64], [139, 154]]);
    expect(matMul([[1, 2, 3]], [[1], [1], [1]])).toEqual([[6]]);
  });
  it('is not commutative', () => {
    const A = [[1, 2], [3, 4]];
    const B = [[0, 1], [1, 0]];
    expect(matMul(A, B)).not.toEqual(matMul(B, A));
  });
  it('BA may not even be defined: a size mismatch throws naming matMul (and compose names compose)', () => {
    expect(() => matMul([[1, 2, 3]], [[1, 2, 3]])).toThrow(/^matMul: cannot multiply a 1 × 3 matrix by a 1 × 3 matrix: a needs/);
    expect(() => compose(identity(2), identity(3))).toThrow(/^compose: cannot multiply a 2 × 2 matrix by a 3 × 3 matrix: t1 needs/);
  });
  it('the identity is neutral', () => {
    const A = [[1, 2, 3], [4, 5, 6]];
    expect(matMul(identity(2), A)).toEqual(A);
    expect(matMul(A, identity(3))).toEqual(A);
  });
  it('transpose swaps rows and columns of a rectangular matrix', () => {
    expect(transpose([[1, 2, 3], [4, 5, 6]])).toEqual([[1, 4], [2, 5], [3, 6]]);
  });
  it('identity(n) is n × n', () => {
    expect(identity(1)).toEqual([[1]]);
    expect(identity(3)).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  });
  it('matMul does not return NaN when a row • column overflows with mixed signs', () => {
    expect(matMul([[1e300, 1e300]], [[1e300], [-1e300]])).toEqual([[0]]);
  });
});

describe('applyTransform, compose and the presets (row vectors: x T)', () => {
  it('x T for a point with as many entries as T has rows', () => {
    expect(applyTransform([1, 2], [[0, 1], [-1, 0]])).toEqual([-2, 1]);
  });
  it('a homogeneous point: extended with w = 1 (translation is the last row)', () => {
    expect(applyTransform([1, 2, 3], translation(10, 20, 30))).toEqual([11, 22, 33]);
  });
  it('a projective T: divided by the resulting w', () => {
    const T = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 0]]; // w = z
    expect(applyTransform([2, 4, 2], T)).toEqual([1, 2, 1]);
  });
  it('applyTransform throws when T sends the point to infinity (w = 0)', () => {
    const T = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 0]];
    expect(() => applyTransform([1, 1, 0], T)).toThrow(/^applyTransform: T sends x to infinity/);
  });
  it('applyTransform throws when the sizes do not fit', () => {
    expect(() => applyTransform([1, 2], identity(4))).toThrow(/^applyTransform: x has 2 entries but T is 4 × 4/);
    expect(() => applyTransform([1, 2, 3], [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]])).toThrow(/^applyTransform: x has 3 entries/);
  });
  it('first T1, then T2: x T1 T2 = x (T1 T2), and the order matters', () => {
    const x: Vec3 = [1, 0, 0];
    const T1 = rotationZ(Math.PI / 2);
    const T2 = translation(5, 0, 0);
    const stepwise = applyTransform(applyTransform(x, T1), T2);
    expectCloseVec(applyTransform(x, compose(T1, T2)), stepwise, 1e-15);
    expectCloseVec(stepwise, [5, 1, 0], 1e-15);
    expectCloseVec(applyTransform(x, compose(T2, T1)), [0, 6, 0], 1e-15);
  });
  it('rotationZ takes x toward y, rotationX y toward z, rotationY z toward x (right-handed, counter-clockwise)', () => {
    expectCloseVec(applyTransform([1, 0, 0], rotationZ(Math.PI / 2)), [0, 1, 0], 1e-15);
    expectCloseVec(applyTransform([0, 1, 0], rotationX(Math.PI / 2)), [0, 0, 1], 1e-15);
    expectCloseVec(applyTransform([0, 0, 1], rotationY(Math.PI / 2)), [1, 0, 0], 1e-15);
  });
  it('rotations keep lengths and have det 1', () => {
    for (const R of [rotationX(0.7), rotationY(-2), rotationZ(3)]) {
      expect(det(R)).toBeCloseTo(1, 14);
      expect(Math.hypot(...applyTransform([1, 2, 3], R))).toBeCloseTo(Math.hypot(1, 2, 3), 14);
    }
  });
  it('scaling scales along the axes', () => {
    expect(applyTransform([1, 2, 3], scaling(2, -1, 0.5))).toEqual([2, -2, 1.5]);
    expect(det(scaling(2, 3, 4))).toBe(24);
  });
  it("shear: x' = x + xy·y + xz·z, y' = y + yx·x + yz·z, z' = z + zx·x + zy·y", () => {
    expect(applyTransform([1, 2, 3], shear({ xy: 1 }))).toEqual([3, 2, 3]);
    expect(applyTransform([1, 2, 3], shear({ xz: 2, yx: 3, zy: -1 }))).toEqual([7, 5, 1]);
    expect(applyTransform([1, 2, 3], shear({}))).toEqual([1, 2, 3]);
    expect(det(shear({ xy: 5 }))).toBe(1);
  });
  it('applyTransform does not return NaN when the homogeneous product overflows', () => {
    const T = [[1e300, 0, 0, 1e300], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]; // w = 1e300 x + 1
    const y = applyTransform([1e300, 0, 0], T);
    expectNoNaN('applyTransform', y);
    expect(y[0]).toBeCloseTo(1, 12);
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [
    ['det', 'm', () => det([[1, 2, 3], [4, 5, 6]])],
    ['det', 'm', () => det([])],
    ['det', 'm', () => det([[1, 2], [3]])],
    ['det', 'm', () => det('m' as unknown as Matrix)],
    ['det', 'm[0]', () => det([[]])],
    ['matMul', 'a', () => matMul([], [[1]])],
    ['matMul', 'b', () => matMul([[1]], [[1, 2], [3]])],
    ['transpose', 'm', () => transpose([[1], [2, 3]])],
    ['identity', 'n', () => identity(0)],
    ['identity', 'n', () => identity(-2)],
    ['identity', 'n', () => identity(1.5)],
    ['applyTransform', 'x', () => applyTransform([], identity(2))],
    ['applyTransform', 'T', () => applyTransform([1, 2], [[1, 2], [3]])],
    ['compose', 't1', () => compose([[1, 2], [3]], identity(2))],
    ['compose', 't2', () => compose(identity(2), [])],
    ['shear', 'f', () => shear(undefined as unknown as object)],
    ['shear', 'f', () => shear(null as unknown as object)],
    ['det3', 'x', () => det3([1, 2] as unknown as Vec3, [0, 1, 0], [0, 0, 1])],
    ['det3', 'y', () => det3([1, 0, 0], [0, 1, 0, 0] as unknown as Vec3, [0, 0, 1])],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['det', 'm[1]', () => det([[1, 2], [bad, 4]])]);
    cases.push(['det', 'm[4]', () => det(identity(5).map((r, i) => (i === 4 ? [0, 0, 0, 0, bad] : r)))]);
    cases.push(['matMul', 'a[0]', () => matMul([[bad]], [[1]])]);
    cases.push(['matMul', 'b[1]', () => matMul([[1, 2]], [[1], [bad]])]);
    cases.push(['transpose', 'm[0]', () => transpose([[bad, 1]])]);
    cases.push(['identity', 'n', () => identity(bad)]);
    cases.push(['applyTransform', 'x', () => applyTransform([1, bad, 3], identity(4))]);
    cases.push(['applyTransform', 'T[3]', () => applyTransform([1, 2, 3], translation(1, 2, 3).map((r, i) => (i === 3 ? [0, 0, bad, 1] : r)))]);
    cases.push(['compose', 't2[0]', () => compose(identity(2), [[bad, 0], [0, 1]])]);
    cases.push(['translation', 'tx', () => translation(bad, 0, 0)]);
    cases.push(['translation', 'ty', () => translation(0, bad, 0)]);
    cases.push(['translation', 'tz', () => translation(0, 0, bad)]);
    cases.push(['scaling', 'sx', () => scaling(bad, 1, 1)]);
    cases.push(['scaling', 'sy', () => scaling(1, bad, 1)]);
    cases.push(['scaling', 'sz', () => scaling(1, 1, bad)]);
    cases.push(['rotationX', 'angle', () => rotationX(bad)]);
    cases.push(['rotationY', 'angle', () => rotationY(bad)]);
    cases.push(['rotationZ', 'angle', () => rotationZ(bad)]);
    cases.push(['shear', 'xy', () => shear({ xy: bad })]);
    cases.push(['shear', 'zy', () => shear({ zy: bad })]);
    cases.push(['det3', 'z', () => det3([1, 0, 0], [0, 1, 0], [0, 0, bad])]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

/** |x − y| ≤ tol · bound: determinants are compared relative to Hadamard's bound, since a
 * nearly singular random matrix has a tiny det with an absolute (not relative) rounding error. */
function closeDet(x: number, y: number, bound: number, tol = 1e-12): boolean {
  return Math.abs(x - y) <= tol * bound;
}

describe('properties (seeded, 1,000 runs each)', () => {
  for (const n of [2, 3, 4]) {
    it(`det(AB) = det A · det B exactly for integer ${n} × ${n} matrices (cofactor branch)`, () => {
      fc.assert(
        fc.property(intMatrix(n), intMatrix(n), (A, B) => {
          // `+ 0`: compare values, not the sign of a zero.
          expect(det(matMul(A, B)) + 0).toBe(det(A) * det(B) + 0);
        }),
        seeded(2000 + n),
      );
    });
  }
  for (const n of [2, 3, 4, 5, 6]) {
    it(`det(AB) = det A · det B for real ${n} × ${n} matrices${n > 4 ? ' (elimination branch)' : ''}`, () => {
      fc.assert(
        fc.property(realMatrix(n), realMatrix(n), (A, B) => {
          const AB = matMul(A, B);
          const bound = Math.max(hadamard(A) * hadamard(B), hadamard(AB));
          expect(closeDet(det(AB), det(A) * det(B), bound)).toBe(true);
        }),
        seeded(2010 + n),
      );
    });
    it(`det(Aᵀ) = det A for real ${n} × ${n} matrices`, () => {
      fc.assert(
        fc.property(realMatrix(n), (A) => {
          expect(closeDet(det(transpose(A)), det(A), hadamard(A))).toBe(true);
        }),
        seeded(2020 + n),
      );
    });
  }
  it('det(Aᵀ) = det A exactly for integer 2 × 2 … 4 × 4 matrices', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 4 }).chain(intMatrix), (A) => {
        expect(det(transpose(A)) + 0).toBe(det(A) + 0);
      }),
      seeded(2030),
    );
  });
  it('swapping two rows negates det; scaling a row by k scales det by k (5 × 5 and 6 × 6 too)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 6 }).chain(realMatrix), ordinary, (A, k) => {
        const swapped = [A[1], A[0], ...A.slice(2)];
        expect(closeDet(det(swapped), -det(A), hadamard(A))).toBe(true);
        const scaled = [A[0].map((x) => x * k), ...A.slice(1)];
        expect(closeDet(det(scaled), k * det(A), hadamard(A) * Math.max(1, Math.abs(k)))).toBe(true);
      }),
      seeded(2031),
    );
  });
  it('(AB)C = A(BC) and (AB)ᵀ = BᵀAᵀ', () => {
    fc.assert(
      fc.property(realMatrix(3), realMatrix(3), realMatrix(3), (A, B, C) => {
        const l = matMul(matMul(A, B), C).flat();
        const r = matMul(A, matMul(B, C)).flat();
        const frob = (M: number[][]) => Math.hypot(...M.flat());
        expectCloseVec(l, r, 1e-14, frob(A) * frob(B) * frob(C) + 1e-300);
        expect(transpose(matMul(A, B))).toEqual(matMul(transpose(B), transpose(A)));
      }),
      seeded(2032),
    );
  });
  it('applying T1 then T2 equals applying compose(T1, T2) once', () => {
    const preset = fc.oneof(
      uniform(-4, 4).map(rotationX),
      uniform(-4, 4).map(rotationY),
      uniform(-4, 4).map(rotationZ),
      fc.tuple(ordinary, ordinary, ordinary).map(([a, b, c]) => translation(a, b, c)),
      fc.tuple(ordinary, ordinary, ordinary).map(([a, b, c]) => scaling(a, b, c)),
      fc.tuple(ordinary, ordinary).map(([a, b]) => shear({ xy: a / 10, zx: b / 10 })),
    );
    fc.assert(
      fc.property(vec3, preset, preset, (x, T1, T2) => {
        const a = applyTransform(applyTransform(x, T1), T2);
        const b = applyTransform(x, compose(T1, T2));
        expectCloseVec(a, b, 1e-11, 1e4);
      }),
      seeded(2033),
    );
  });
});

describe('differential tests against three.js', () => {
  it('Matrix4.determinant = det (random real 4 × 4; Matrix4.set takes row-major arguments)', () => {
    fc.assert(
      fc.property(realMatrix(4), (A) => {
        expect(closeDet(M4(A).determinant(), det(A), hadamard(A))).toBe(true);
      }),
      seeded(2101),
    );
  });
  it('Matrix4.determinant = det for the transform presets', () => {
    for (const T of [rotationX(0.3), rotationY(1.1), rotationZ(-2), translation(1, 2, 3), scaling(2, -3, 4), shear({ xy: 2, zx: -1 })]) {
      expect(close(M4(T).determinant(), det(T), 1e-14)).toBe(true);
    }
  });
  it('the row-vector presets are the transposes of three.js column-vector matrices', () => {
    const pairs: [Matrix, THREE.Matrix4][] = [
      [rotationX(0.3), new THREE.Matrix4().makeRotationX(0.3)],
      [rotationY(-1.2), new THREE.Matrix4().makeRotationY(-1.2)],
      [rotationZ(2.5), new THREE.Matrix4().makeRotationZ(2.5)],
      [translation(1, -2, 3), new THREE.Matrix4().makeTranslation(1, -2, 3)],
      [scaling(2, 3, -4), new THREE.Matrix4().makeScale(2, 3, -4)],
    ];
    for (const [ours, theirs] of pairs) {
      // three stores column-major: elements[c * 4 + r] is row r, column c of the column-vector matrix,
      // which is row c, column r of ours.
      const rowsOfOurs = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => theirs.elements[r * 4 + c]));
      expectCloseVec(ours.flat(), rowsOfOurs.flat(), 1e-15);
      // and applying to a point agrees with Vector3.applyMatrix4
      const p = new THREE.Vector3(1, 2, 3).applyMatrix4(theirs);
      expectCloseVec(applyTransform([1, 2, 3], ours), [p.x, p.y, p.z], 1e-14);
    }
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  const extremeMatrix = (n: number) => fc.array(fc.array(extreme, { minLength: n, maxLength: n }), { minLength: n, maxLength: n });
  it('det (every branch), transpose, matMul on entries from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 6 }).chain((n) => fc.tuple(extremeMatrix(n), extremeMatrix(n))), ([A, B]) => {
        const d = det(A);
        expectNoNaN('det', d);
        // Hadamard's bound: if the product of the row lengths is representable, so is det.
        const logBound = A.reduce((s, r) => s + log10Norm(r), 0);
        if (logBound < SAFE_LOG10) expectAllFinite('det', d);
        expectAllFinite('transpose', transpose(A));
        const P = matMul(A, B);
        expectNoNaN('matMul', P);
        const Bt = transposeOf(B);
        P.forEach((row, i) => row.forEach((x, j) => {
          if (log10Norm(A[i]) + log10Norm(Bt[j]) < SAFE_LOG10) expectAllFinite(`matMul[${i}][${j}]`, x);
        }));
        expectNoNaN('det3', A.length === 3 ? det3(A[0] as unknown as Vec3, A[1] as unknown as Vec3, A[2] as unknown as Vec3) : 0);
      }),
      seeded(2201),
    );
  });
  it('applyTransform and the presets on extreme inputs', () => {
    fc.assert(
      fc.property(fc.tuple(extreme, extreme, extreme), extreme, extreme, extremeMatrix(4), (x, a, b, T) => {
        for (const M of [translation(a, b, a), scaling(a, b, a), rotationX(a), rotationY(b), rotationZ(a), shear({ xy: a, yz: b })]) {
          expectAllFinite('preset', M);
          expectNoNaN('applyTransform', applyTransform(x, M));
        }
        try {
          expectNoNaN('applyTransform (projective)', applyTransform(x, T));
        } catch (e) {
          // The only allowed throw: w = 0, the point goes to infinity.
          expect((e as Error).message).toMatch(/^applyTransform: T sends x to infinity/);
        }
      }),
      seeded(2202),
    );
  });
});
