import { describe, expect, it, vi } from 'vitest';
import katex from 'katex';
import { num, pt, vec } from '../../src/demos/format';
import { texMatrix, texName, texNum, texPoint, texTerm, texVec } from '../../src/construct/tex';

describe('texName', () => {
  it('writes a letter, a subscript, primes and longer names as the notes do', () => {
    expect(texName('P')).toBe('P');
    expect(texName('P0')).toBe('P_{0}');
    expect(texName('N_2')).toBe('N_{2}');
    expect(texName("u''")).toBe("u''");
    expect(texName('foot')).toBe('\\mathrm{foot}');
    expect(texName('θ')).toBe('\\theta');
    expect(texName('θL')).toBe('\\theta_{L}');
    expect(texName('ψ')).toBe('ψ');
  });

  it('keeps Greek letters out of text mode, where KaTeX has no metrics for them (it would warn)', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    try {
      for (const id of ['θL', 'θR', 'αβγ', 'winkelθ', 'ψ_2', 'вектор', 'ベクトル', 'é', 'Ωmega']) {
        const tex = texName(id);
        expect(() => katex.renderToString(tex, { throwOnError: true, strict: 'ignore' }), `${id} → ${tex}`).not.toThrow();
      }
      expect(warn).not.toHaveBeenCalled();
    } finally {
      warn.mockRestore();
    }
  });
});

describe('texNum, texVec, texPoint: the display rule of the demos (src/core/display.ts)', () => {
  const cos90 = Math.cos(Math.PI / 2);

  it('writes rounding noise as 0, as the demos do, and keeps small values that are not noise', () => {
    expect(cos90).not.toBe(0);
    expect(texNum(cos90)).toBe('0');
    expect(texNum(1e-17)).toBe('0');
    expect(texNum(-0)).toBe('0');
    expect(texNum(0.1 + 0.2)).toBe('0.3');
    expect(texNum(2.5e-7)).toBe('2.5\\times10^{-7}');
    expect(texNum(1234567.5)).toBe('1.235\\times10^{6}');
    expect(texNum(1234567)).toBe('1234567');
    expect(texNum(Math.SQRT2)).toBe('1.414');
    expect(texNum(Infinity)).toBe('\\infty');
    expect(texTerm(-2)).toBe('(-2)');
    expect(texTerm(cos90)).toBe('0');
  });

  it('reads cos 90° in a vector or point as 0 beside its other entries, relative to their magnitude', () => {
    const v = [cos90, 1, -2.5] as const;
    expect(texVec(v)).toBe('\\langle 0, 1, -2.5 \\rangle');
    expect(texPoint(v)).toBe('(0, 1, -2.5)');
    // Noise of a large vector is larger in absolute terms: 1e-9 beside 1e5 is noise, alone it is not.
    expect(texVec([1e-9, 1e5, 0])).toBe('\\langle 0, 100000, 0 \\rangle');
    expect(texNum(1e-9)).toBe('1\\times10^{-9}');
    expect(texMatrix([[1, cos90, 0], [0, 1, 0], [0, 0, 1]])).toBe('\\begin{bmatrix} 1 & 0 & 0 \\\\ 0 & 1 & 0 \\\\ 0 & 0 & 1 \\end{bmatrix}');
  });

  it('agrees with the demos\' formatting (src/demos/format.ts) number for number', () => {
    for (const x of [cos90, 1e-17, 0.1 + 0.2, 1 / 3, -2 / 3, 2.5e-7, 1e15, 123456789, -0, 7]) expect(texNum(x)).toBe(num(x));
    for (const v of [[cos90, 1, 2], [1e-9, 1e5, 0], [0.1 + 0.2, -1 / 3, 4]] as const) {
      expect(texVec(v)).toBe(vec(v));
      expect(texPoint(v)).toBe(pt(v));
    }
  });
});
