// The one display rule for numbers (formula panel, scene labels, readouts table): no rounding
// noise, real minus signs, exact where exact.
import { describe, expect, it } from 'vitest';
import { cleanNumber, num, numText, pt, vec, vecText, scaleOf, minusSign } from '../../src/demos/format';
import { formatNumber, formatTuple } from '../../src/shell/panel/format';

describe('cleanNumber', () => {
  it('shows cos 90° (6.123e−17) as 0', () => {
    expect(cleanNumber(Math.cos(Math.PI / 2))).toBe(0);
  });
  it('shows 0.1 + 0.2 as 0.3 and 1 − ε/2 as 1', () => {
    expect(cleanNumber(0.1 + 0.2)).toBe(0.3);
    expect(cleanNumber(1 - Number.EPSILON / 2)).toBe(1);
  });
  it('keeps a small value that is not noise relative to its scale', () => {
    expect(cleanNumber(1e-12, 1e-9)).toBe(1e-12);
    expect(cleanNumber(1e-6)).toBe(1e-6);
  });
  it('cleans relative to the scale: 1e−6 is noise next to 1e12', () => {
    expect(cleanNumber(1e-6, 1e12)).toBe(0);
  });
  it('never turns −0 into "-0" and passes non-finite values through', () => {
    expect(Object.is(cleanNumber(-1e-20), 0)).toBe(true);
    expect(cleanNumber(Infinity)).toBe(Infinity);
    expect(Number.isNaN(cleanNumber(NaN))).toBe(true);
  });
  it('scaleOf is the largest |component|, at least 1', () => {
    expect(scaleOf([0.5, -3, 2])).toBe(3);
    expect(scaleOf([1e-3])).toBe(1);
  });
});

describe('formatting uses it everywhere', () => {
  it('TeX: y′ = (0, 6.123e−17, 1) is written (0, 0, 1)', () => {
    expect(pt([0, Math.cos(Math.PI / 2), 1])).toBe('(0, 0, 1)');
    expect(vec([Math.sin(Math.PI), 2])).toBe('\\langle 0, 2 \\rangle');
    expect(num(7.1e-15)).toBe('0');
  });
  it('a huge integer (1.8e308 is one) is written as a power of ten, not in 17 digits', () => {
    expect(num(1.7974840128779562e308)).toBe('1.797\\times10^{308}');
    expect(numText(-1.7974840128779562e308)).toBe('−1.797e308');
    expect(numText(123456789)).toBe('123456789');
  });
  it('plain text uses the minus sign U+2212', () => {
    expect(numText(-2.5)).toBe('−2.5');
    expect(vecText([-1, 2, -0])).toBe('⟨−1, 2, 0⟩');
    expect(minusSign('a-b')).toBe('a−b');
  });
  it('readouts: no noise, minus signs, a tuple cleaned by its own magnitude', () => {
    expect(formatNumber(Math.cos(Math.PI / 2))).toBe('0');
    expect(formatNumber(-1e-5)).toBe('−1e−5');
    expect(formatTuple([0, 6.123e-17, 1])).toBe('(0, 0, 1)');
  });
});
