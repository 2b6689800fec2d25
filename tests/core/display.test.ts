// The lab's one display rule (src/core/display.ts): what the formula, the labels, the drag label
// and the values table all show for a double.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cleanNumber, decimalParts, DISPLAY_DECIMALS, numberText } from '../../src/core/display';
import { num, numText } from '../../src/demos/format';
import { formatReadout, formatTuple } from '../../src/shell/panel/format';
import { dragText } from '../../src/scene/handles';
import { Vector3 } from 'three';

describe('numberText', () => {
  it('shows at most 3 decimals, trailing zeros dropped', () => {
    expect(DISPLAY_DECIMALS).toBe(3);
    expect(numberText(Math.SQRT2)).toBe('1.414');
    expect(numberText(3.19749)).toBe('3.197');
    expect(numberText(2.5)).toBe('2.5');
    expect(numberText(0.7071067811865476)).toBe('0.707');
  });
  it('writes integers exactly, −0 as 0, and a real minus sign', () => {
    expect(numberText(123456)).toBe('123456');
    expect(numberText(-0)).toBe('0');
    expect(numberText(-2)).toBe('−2');
  });
  it('uses powers of ten below 1e−3 and from 1e6, with the mantissa trimmed', () => {
    expect(numberText(0.0003)).toBe('3e−4');
    expect(numberText(-1.23456e-7)).toBe('−1.235e−7');
    expect(numberText(2.5e6 + 0.5)).toBe('2.5e6');
    expect(numberText(1e300)).toBe('1e300');
  });
  it('spells out NaN and the infinities', () => {
    expect(numberText(NaN)).toBe('NaN');
    expect(numberText(Infinity)).toBe('∞');
    expect(numberText(-Infinity)).toBe('−∞');
  });
  it('cleans rounding noise relative to the inputs\' magnitude', () => {
    expect(numberText(6.123e-17)).toBe('0');
    expect(numberText(7.1e-15, 180)).toBe('0');
    expect(cleanNumber(0.30000000000000004)).toBe(0.3);
  });
});

describe('one rule everywhere', () => {
  const finite = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e9, max: 1e9 });
  it('the TeX, the labels\' text and the values table show the same digits', () => {
    fc.assert(fc.property(finite, (x) => {
      const { digits, exponent } = decimalParts(x);
      const tex = exponent === null ? digits : `${digits}\\times10^{${exponent}}`;
      expect(num(x)).toBe(tex);
      expect(numText(x)).toBe(numberText(x));
      expect(formatReadout(x)).toBe(numberText(x));
    }));
  });
  it('the drag label shows what the point\'s label and the values table show', () => {
    const p: [number, number, number] = [3.19749, 3.79912, -0.5];
    const text = dragText({ name: 'P', position: new Vector3(...p) }, 3);
    expect(text).toBe('P (3.197, 3.799, −0.5)');
    expect(text.slice(2)).toBe(formatTuple(p));
    expect(dragText({ name: 'v', position: new Vector3(), vector: [3.197, 3.8] }, 2)).toBe('v = ⟨3.197, 3.8⟩');
  });
});
