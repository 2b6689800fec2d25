// The readouts table's matrix patching (src/shell/panel/readouts-panel.ts): a matrix readout of the same
// size is rewritten in its text nodes, only where an entry changed; another size is rebuilt.
import { describe, expect, it } from 'vitest';
import { patchMatrix } from '../../../src/shell/panel/readouts-panel';

/** Stand-ins for Text nodes that count their writes. */
function cells(rows: string[][]): { data: string; writes: number }[][] {
  return rows.map((row) => row.map((x) => {
    let data = x;
    const c = { writes: 0, get data() { return data; }, set data(v: string) { data = v; c.writes++; } };
    return c;
  }));
}

describe('patchMatrix', () => {
  it('rewrites only the entries that changed', () => {
    const c = cells([['1', '0'], ['0', '1']]);
    expect(patchMatrix(c, [['1', '0.5'], ['0', '1']])).toBe(true);
    expect(c.map((r) => r.map((x) => x.data))).toEqual([['1', '0.5'], ['0', '1']]);
    expect(c.flat().map((x) => x.writes)).toEqual([0, 1, 0, 0]);
  });

  it('refuses without a table', () => {
    expect(patchMatrix(null, [['1']])).toBe(false);
  });

  it('refuses another number of rows or columns, writing nothing', () => {
    const c = cells([['1', '0'], ['0', '1']]);
    expect(patchMatrix(c, [['1', '0', '0'], ['0', '1', '0'], ['0', '0', '1']])).toBe(false);
    expect(patchMatrix(c, [['1', '0', '0'], ['0', '1', '0']])).toBe(false);
    expect(c.flat().every((x) => x.writes === 0)).toBe(true);
  });
});
