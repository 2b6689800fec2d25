// The shell's plain-text numbers (src/shell/panel/format.ts): readouts cleaned relative to the state's
// magnitude, tuples to their own, matrices as rows.
import { describe, expect, it } from 'vitest';
import { formatNumber, formatReadout, formatTuple, matrixRows, stateScale } from '../../../src/shell/panel/format';

describe('formatReadout', () => {
  it('cleans a scalar relative to the state scale: noise of a big state is 0, a real small value is kept', () => {
    expect(formatReadout(7.1e-15, 180)).toBe('0');
    expect(formatReadout(0.0003, 1)).toBe('3e−4');
    expect(formatReadout(-2.5)).toBe('−2.5');
    expect(formatReadout(null)).toBe('— (not defined)');
  });
  it('cleans a tuple relative to its own magnitude', () => {
    expect(formatReadout([6.123e-17, 0, -1])).toBe('(0, 0, −1)');
    expect(formatTuple([0.30000000000000004, 2])).toBe('(0.3, 2)');
  });
  it('spells out NaN and infinities', () => {
    expect(formatNumber(NaN)).toBe('NaN');
    expect(formatNumber(-Infinity)).toBe('−∞');
  });
});

describe('stateScale', () => {
  it('is the largest magnitude of the numbers in a state, at least 1', () => {
    expect(stateScale({ a: 0.5, b: [3, -40, 2], mode: '2D', on: true })).toBe(40);
    expect(stateScale({ k: 0.1 })).toBe(1);
  });
});

describe('matrixRows', () => {
  it('shows 9 or 16 numbers as 3 or 4 rows, cleaned relative to the whole matrix', () => {
    expect(matrixRows([1, 0, 0, 0, 6.123e-17, -1, 0, 1, 6.123e-17])).toEqual([['1', '0', '0'], ['0', '0', '−1'], ['0', '1', '0']]);
    expect(matrixRows(new Array(16).fill(0).map((_, i) => (i % 5 === 0 ? 1 : 0)))).toHaveLength(4);
  });
  it('is null for anything that is not a square matrix', () => {
    expect(matrixRows([1, 2, 3])).toBeNull();
    expect(matrixRows(5)).toBeNull();
    expect(matrixRows(null)).toBeNull();
  });
});
