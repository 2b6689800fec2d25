// Number fields accept numbers only (lil-gui alone would take "1abc" as 1).
import { describe, expect, it } from 'vitest';
import { parseNumberField } from '../../../src/shell/panel/number-field';

describe('parseNumberField', () => {
  it('accepts plain, signed, decimal, exponent and typographic-minus numbers', () => {
    for (const [t, v] of [['2', 2], [' -1.5 ', -1.5], ['.5', 0.5], ['3.', 3], ['1e3', 1000], ['\u22122', -2], ['+4', 4]] as const) {
      expect(parseNumberField(t)).toEqual({ ok: true, value: v });
    }
  });
  it('refuses letters, NaN, empty text and overflow', () => {
    for (const t of ['abc', '1abc', 'NaN', '', '   ', 'Infinity', '1e999', '1,5', '--1']) {
      expect(parseNumberField(t).ok).toBe(false);
    }
  });
});
