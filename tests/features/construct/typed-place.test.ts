// What the tool bar's field reads (src/features/construct/ui/tool-bar-view.ts, readTyped): a
// place as two or three numbers in the ways people type them, or one number; anything else,
// nothing (the tool then says what it waits for).
import { describe, expect, it } from 'vitest';
import { readTyped } from '../../../src/features/construct/ui/tool-bar-view';

describe('readTyped', () => {
  it('reads places and numbers', () => {
    expect(readTyped('1, 2, 3', 3)).toEqual({ place: [1, 2, 3] });
    expect(readTyped('(1 2 -3.5)', 3)).toEqual({ place: [1, 2, -3.5] });
    expect(readTyped('⟨.5; 2e1; 0⟩', 3)).toEqual({ place: [0.5, 20, 0] });
    expect(readTyped('1, 2', 3)).toEqual({ place: [1, 2, 0] });
    expect(readTyped('1, 2, 3', 2)).toEqual({ place: [1, 2, 0] });
    expect(readTyped(' 2.5 ', 3)).toEqual({ number: 2.5 });
  });
  it('refuses anything else: words, four numbers, NaN, huge values, nothing', () => {
    for (const bad of ['', 'x', '1, 2, 3, 4', '1, NaN, 2', '1e7, 0, 0', '1,,', 'Infinity', '<b>1</b>']) expect(readTyped(bad, 3), bad).toBeNull();
  });
});
