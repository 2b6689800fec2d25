import { describe, expect, it, vi } from 'vitest';
import katex from 'katex';
import { texName } from '../../src/construct/tex';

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
