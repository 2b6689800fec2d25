import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bitLength, FLOAT32, qAbs, qAdd, qCompare, qDiv, qFloorLog2, qFromDouble, qFromInteger, qMax, qMin, qMul, qMulPow2, qNeg,
  qNormalize, qRound, qSign, qSub, qToDouble, Q_ONE, Q_ZERO, exactDecimal,
} from '../../../src/core/exact';
import { anyDouble, seeded } from './support';

describe('qFromDouble: the exact value of a double', () => {
  it('0.1 is 3602879701896397 · 2^-55 (hand-checked)', () => {
    expect(qFromDouble(0.1)).toEqual({ n: 3602879701896397n, d: 1n, e: -55 });
  });
  it('integers keep only their odd part: 12 = 3 · 2^2, −1 = −1 · 2^0', () => {
    expect(qFromDouble(12)).toEqual({ n: 3n, d: 1n, e: 2 });
    expect(qFromDouble(-1)).toEqual({ n: -1n, d: 1n, e: 0 });
  });
  it('the smallest subnormal is 2^-1074, the largest double (2^53 − 1) · 2^971', () => {
    expect(qFromDouble(5e-324)).toEqual({ n: 1n, d: 1n, e: -1074 });
    expect(qFromDouble(Number.MAX_VALUE)).toEqual({ n: 2n ** 53n - 1n, d: 1n, e: 971 });
  });
  it('0 and −0 are both zero', () => {
    expect(qSign(qFromDouble(0))).toBe(0);
    expect(qSign(qFromDouble(-0))).toBe(0);
  });
  it('NaN and ±Infinity are misuse, named', () => {
    expect(() => qFromDouble(NaN)).toThrow(/qFromDouble: x/);
    expect(() => qFromDouble(Infinity)).toThrow(/qFromDouble: x/);
  });
  it('round trip: qToDouble(qFromDouble(x)) === x for every finite double', () => {
    fc.assert(fc.property(anyDouble, (x) => Object.is(qToDouble(qFromDouble(x)), x === 0 ? 0 : x)), seeded(101));
  });
});

describe('arithmetic (exact), checked against IEEE operations, which round exactly once', () => {
  const ops: [string, (a: number, b: number) => number, typeof qAdd][] = [
    ['+', (a, b) => a + b, qAdd],
    ['−', (a, b) => a - b, qSub],
    ['×', (a, b) => a * b, qMul],
  ];
  for (const [name, float, exact] of ops) {
    it(`round(a ${name} b) equals the double a ${name} b`, () => {
      fc.assert(fc.property(anyDouble, anyDouble, (a, b) => {
        expect(qToDouble(exact(qFromDouble(a), qFromDouble(b))) + 0).toBe(float(a, b) + 0); // + 0: ±0 alike
      }), seeded(102));
    });
  }
  it('round(a / b) equals the double a / b (b ≠ 0)', () => {
    fc.assert(fc.property(anyDouble, anyDouble.filter((b) => b !== 0), (a, b) => {
      expect(qToDouble(qDiv(qFromDouble(a), qFromDouble(b))) + 0).toBe(a / b + 0);
    }), seeded(103));
  });
  it('to float32: round(x) equals Math.fround(x), subnormals and overflow included', () => {
    fc.assert(fc.property(anyDouble, (x) => {
      expect(qRound(qFromDouble(x), FLOAT32) + 0).toBe(Math.fround(x) + 0);
    }), seeded(104));
  });
  it('0.1 + 0.2 is exactly 0.3000000000000000166533453693773481063544750213623046875 (hand-checked)', () => {
    expect(exactDecimal(qAdd(qFromDouble(0.1), qFromDouble(0.2)), 60)).toBe('0.3000000000000000166533453693773481063544750213623046875');
  });
  it('1 / 3 is no double: it rounds to 0.3333333333333333 and compares exactly', () => {
    const third = qDiv(Q_ONE, qFromInteger(3));
    expect(qToDouble(third)).toBe(1 / 3);
    expect(qCompare(third, qFromDouble(1 / 3))).toBe(1); // 1/3 as a double is below 1/3
    expect(qCompare(qMul(third, qFromInteger(3)), Q_ONE)).toBe(0);
  });
  it('division by zero throws a RangeError naming qDiv', () => {
    expect(() => qDiv(Q_ONE, Q_ZERO)).toThrow(/qDiv/);
  });
  it('ties round to even: 1 + 2^-53 → 1, 1 + 3 · 2^-53 → 1 + 2^-51', () => {
    expect(qToDouble(qAdd(Q_ONE, qFromInteger(1, -53)))).toBe(1);
    expect(qToDouble(qAdd(Q_ONE, qFromInteger(3, -53)))).toBe(1 + 2 ** -51);
  });
  it('rounding overflows to ±Infinity past the largest double, and underflows to ±0', () => {
    expect(qToDouble(qFromInteger(1, 1024))).toBe(Infinity);
    expect(qToDouble(qNeg(qFromInteger(1, 1024)))).toBe(-Infinity);
    expect(qToDouble(qFromInteger(1, -1076))).toBe(0);
    expect(qToDouble(qFromInteger(-1, -1076))).toBe(-0); // IEEE keeps the sign of an underflow
    expect(qToDouble(qFromInteger(3, -1076))).toBe(5e-324); // 0.75 of the smallest subnormal rounds up
  });
});

describe('comparisons: exact, antisymmetric, consistent with order', () => {
  it('qCompare(a, b) = −qCompare(b, a), and agrees with < on doubles', () => {
    fc.assert(fc.property(anyDouble, anyDouble, (a, b) => {
      const c = qCompare(qFromDouble(a), qFromDouble(b));
      expect(qCompare(qFromDouble(b), qFromDouble(a))).toBe(-c === 0 ? 0 : -c);
      expect(c).toBe(a < b ? -1 : a > b ? 1 : 0);
    }), seeded(105));
  });
  it('sorting by qCompare sorts the doubles (transitivity)', () => {
    fc.assert(fc.property(fc.array(anyDouble, { maxLength: 12 }), (xs) => {
      const sorted = xs.map(qFromDouble).sort(qCompare).map(qToDouble);
      expect(sorted).toEqual([...xs].sort((a, b) => a - b).map((x) => x + 0));
    }), seeded(106));
  });
  it('min, max, abs, sign', () => {
    const a = qFromDouble(-2.5), b = qFromDouble(1);
    expect(qToDouble(qMin(a, b))).toBe(-2.5);
    expect(qToDouble(qMax(a, b))).toBe(1);
    expect(qToDouble(qAbs(a))).toBe(2.5);
    expect(qSign(a)).toBe(-1);
  });
});

describe('normalisation and helpers', () => {
  it('qNormalize gives lowest terms with the powers of two in e: 6/4 = 3 · 2^-1', () => {
    expect(qNormalize({ n: 6n, d: 4n, e: 0 })).toEqual({ n: 3n, d: 1n, e: -1 });
    expect(qNormalize({ n: -10n, d: 15n, e: 3 })).toEqual({ n: -1n, d: 3n, e: 4 });
  });
  it('qFloorLog2 is exact at and around powers of two', () => {
    expect(qFloorLog2(qFromDouble(1))).toBe(0);
    expect(qFloorLog2(qFromDouble(1 - 2 ** -53))).toBe(-1);
    expect(qFloorLog2(qDiv(Q_ONE, qFromInteger(3)))).toBe(-2);
    expect(qFloorLog2(qFromDouble(5e-324))).toBe(-1074);
  });
  it('bitLength counts the binary digits of any bigint', () => {
    fc.assert(fc.property(fc.bigInt({ min: -(2n ** 3000n), max: 2n ** 3000n }), (n) => {
      expect(bitLength(n)).toBe(n === 0n ? 0 : (n < 0n ? -n : n).toString(2).length);
    }), seeded(107));
    for (let k = 1; k < 1100; k += 7) {
      const p = 1n << BigInt(k);
      expect([bitLength(p - 1n), bitLength(p), bitLength(p + 1n)]).toEqual([k, k + 1, k + 1]);
    }
  });
  it('bitLength and qMulPow2', () => {
    expect(bitLength(0n)).toBe(0);
    expect(bitLength(255n)).toBe(8);
    expect(bitLength(-256n)).toBe(9);
    expect(qToDouble(qMulPow2(qFromDouble(3), -2))).toBe(0.75);
  });
});
