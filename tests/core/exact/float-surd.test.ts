import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  absoluteError, bitsLost, exactDecimal, FLOAT32, FLOAT64, floatAtOrdinal, floatOrdinal, isqrt, qAdd, qDiv, qFromDouble, qFromInteger,
  qRound, qToDouble, relativeError, sqrtEnclosure, stepFloat, surdCompare, surdEnclosure, surdRound, surdSign, surdSqrt, surdToDouble,
  ulpOf, ulpsBetween, Q_ONE, type Surd,
} from '../../../src/core/exact';
import { anyDouble, seeded } from './support';

const q = (x: number) => qFromDouble(x);

describe('float ordinals, nextafter and ulp', () => {
  it('adjacent doubles differ by one ordinal; ±0 share ordinal 0', () => {
    expect(floatOrdinal(1) - floatOrdinal(1 - 2 ** -53)).toBe(1n);
    expect(floatOrdinal(0)).toBe(0n);
    expect(floatOrdinal(-0)).toBe(0n);
    expect(floatOrdinal(-5e-324)).toBe(-1n);
  });
  it('stepFloat walks adjacent doubles across binades and zero', () => {
    expect(stepFloat(1, 1)).toBe(1 + 2 ** -52);
    expect(stepFloat(1, -1)).toBe(1 - 2 ** -53);
    expect(stepFloat(5e-324, -2)).toBe(-5e-324);
    expect(stepFloat(Number.MAX_VALUE, 1)).toBe(Infinity);
    expect(stepFloat(0.5, 3)).toBe(0.5 + 3 * 2 ** -53);
  });
  it('float32 ordinals step float32 values', () => {
    expect(stepFloat(1, 1, FLOAT32)).toBe(1 + 2 ** -23);
    expect(ulpOf(1, FLOAT32)).toBe(2 ** -23);
    expect(ulpOf(1)).toBe(Number.EPSILON);
  });
  it('floatAtOrdinal inverts floatOrdinal (both formats)', () => {
    fc.assert(fc.property(anyDouble, (x) => {
      expect(floatAtOrdinal(floatOrdinal(x))).toBe(x + 0);
      expect(floatAtOrdinal(floatOrdinal(x, FLOAT32), FLOAT32)).toBe(Math.fround(x) + 0);
    }), seeded(201));
  });
});

describe('square roots and surds p + q √r', () => {
  it('isqrt is ⌊√n⌋ for random big integers (checked by squaring)', () => {
    fc.assert(fc.property(fc.bigInt({ min: 0n, max: 2n ** 700n }), (n) => {
      const s = isqrt(n);
      expect(s * s <= n && (s + 1n) * (s + 1n) > n).toBe(true);
    }), seeded(202));
  });
  it('√x rounds to Math.sqrt(x) (which IEEE rounds correctly) for every double x ≥ 0', () => {
    fc.assert(fc.property(anyDouble.map(Math.abs), (x) => {
      expect(surdToDouble(surdSqrt(q(x)))).toBe(Math.sqrt(x));
    }), seeded(203));
  });
  it('√x to float32 is Math.fround(Math.sqrt(x)) (double rounding is innocuous for sqrt)', () => {
    fc.assert(fc.property(anyDouble.map((x) => Math.fround(Math.abs(x))).filter(Number.isFinite), (x) => {
      expect(surdRound(surdSqrt(q(x)), FLOAT32)).toBe(Math.fround(Math.sqrt(x)));
    }), seeded(204));
  });
  it('a perfect square has an exact root: √(9/4 · 2^-20) = 3/2 · 2^-10', () => {
    const e = sqrtEnclosure({ n: 9n, d: 4n, e: -20 });
    expect(e.exact).toBe(true);
    expect(qToDouble(e.lo)).toBe(1.5 * 2 ** -10);
  });
  it('enclosures are tight to the stated precision: √2 to 256 bits', () => {
    const e = sqrtEnclosure(qFromInteger(2), 256);
    expect(e.exact).toBe(false);
    const width = qDiv(qAdd(e.hi, { ...e.lo, n: -e.lo.n }), e.lo);
    expect(qToDouble(width)).toBeLessThanOrEqual(2 ** -256);
    expect(qToDouble(width)).toBeGreaterThan(0);
  });
  it('signs are exact, even when p and q √r cancel to 0: 3 − 2 √(9/4) = 0, 3 − 2 √(9/4 + 2^-200) < 0', () => {
    const r = { n: 9n, d: 4n, e: 0 };
    expect(surdSign({ p: qFromInteger(3), q: qFromInteger(-2), r })).toBe(0);
    const nudged = qAdd(r, qFromInteger(1, -200));
    expect(surdSign({ p: qFromInteger(3), q: qFromInteger(-2), r: nudged })).toBe(-1);
    expect(surdSign({ p: qFromInteger(-3), q: qFromInteger(2), r: nudged })).toBe(1);
  });
  it('a cancelling surd is still enclosed to full relative precision (conjugate form)', () => {
    // 1e8 − √(1e16 − 1) ≈ 5e-9: the plain difference would keep no correct digit in doubles.
    const x: Surd = { p: qFromInteger(1e8), q: qFromInteger(-1), r: { n: 10n ** 16n - 1n, d: 1n, e: 0 } };
    const { lo, hi } = surdEnclosure(x);
    expect(qToDouble(lo)).toBeCloseTo(5.00000000000000012e-9, 22);
    expect(qToDouble(hi)).toBe(qToDouble(lo));
    expect(exactDecimal(x, 20)).toBe('5.0000000000000001250…e−9');
  });
  it('surdCompare decides x ≶ y exactly: √2 against its double and the next one', () => {
    const s2 = surdSqrt(qFromInteger(2));
    expect(surdCompare(s2, Math.SQRT2)).toBe(-1); // Math.SQRT2 = 1.41421356237309514… is above √2
    expect(surdCompare(s2, stepFloat(Math.SQRT2, -1))).toBe(1);
    expect(surdCompare({ p: Q_ONE, q: qFromInteger(0), r: Q_ONE }, 1)).toBe(0);
  });
});

describe('error measures: ulps (Herbie), bits lost, relative error', () => {
  it('the correctly rounded value is 0 ulps and 0 bits off; its neighbours 1 ulp, 1 bit', () => {
    const third = qDiv(Q_ONE, qFromInteger(3));
    expect(ulpsBetween(1 / 3, third)).toBe(0);
    expect(ulpsBetween(stepFloat(1 / 3, 1), third)).toBe(1);
    expect(ulpsBetween(stepFloat(1 / 3, -3), third)).toBe(3);
    expect(bitsLost(0)).toBe(0);
    expect(bitsLost(1)).toBe(1);
    expect(bitsLost(3)).toBe(2);
  });
  it('float32 results are counted in float32 ulps', () => {
    const third = qDiv(Q_ONE, qFromInteger(3));
    expect(ulpsBetween(Math.fround(1 / 3), third, FLOAT32)).toBe(0);
    expect(ulpsBetween(stepFloat(Math.fround(1 / 3), 2, FLOAT32), third, FLOAT32)).toBe(2);
    // … and as a double, the float32 1/3 is ~1.5e-8 relative off: ~ 6.7e7 float64 ulps.
    expect(ulpsBetween(Math.fround(1 / 3), third, FLOAT64)).toBeGreaterThan(1e7);
  });
  it('NaN is infinitely many ulps off', () => {
    expect(ulpsBetween(NaN, Q_ONE)).toBe(Infinity);
  });
  it('relative and absolute errors come from the exact difference', () => {
    expect(relativeError(0.1, qDiv(Q_ONE, qFromInteger(10)))).toBe(5.551115123125783e-18 / 0.1);
    expect(absoluteError(0.1, qDiv(Q_ONE, qFromInteger(10)))).toBe(5.551115123125783e-18);
    expect(relativeError(0, qFromInteger(0))).toBe(0);
    expect(relativeError(1e-300, qFromInteger(0))).toBe(Infinity);
    expect(relativeError(Math.SQRT2, surdSqrt(qFromInteger(2)))).toBeLessThan(2 ** -53);
  });
  it('exactDecimal: exact values end plainly, cut ones with …', () => {
    expect(exactDecimal(qFromDouble(123.5))).toBe('123.5');
    expect(exactDecimal(qFromDouble(-2))).toBe('−2');
    expect(exactDecimal(qFromDouble(1e25), 5)).toBe('1.0000…e+25');
    expect(exactDecimal(qDiv(Q_ONE, qFromInteger(3)), 5)).toBe('0.33333…');
    expect(exactDecimal(qFromDouble(2 ** -30), 4)).toBe('9.313…e−10');
    expect(qRound(qFromDouble(1.5), FLOAT32)).toBe(1.5);
  });
});
