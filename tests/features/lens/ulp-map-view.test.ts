// The ulp map's picture (src/features/lens/ulp-map-view.ts): one 4 × 4 block per cell, the naive sign's
// colour, a white × on every wrong cell (so nothing is told by colour alone), the exact line in
// black; pointer positions to cells and points to cells.
import { describe, expect, it } from 'vitest';
import { ulpMap, ulpMapCell } from '../../../src/lens';
import { CELL_PX, cellAt, cellOf, MAP_COLORS, paintUlpMap } from '../../../src/features/lens/ulp-map-view';

// Kettner et al.'s classroom example: about 17 % of the cells wrong.
const map = ulpMap({ test: 'orientation', q: [12, 12], r: [24, 24], centre: [0.5, 0.5], offset: 0, size: 64 });

const rgb = (px: { data: Uint8ClampedArray; width: number }, x: number, y: number) => {
  const o = (y * px.width + x) * 4;
  return [px.data[o], px.data[o + 1], px.data[o + 2]];
};

describe('paintUlpMap', () => {
  const px = paintUlpMap(map);
  it('is size · 4 pixels square, fully opaque', () => {
    expect(px.width).toBe(64 * CELL_PX);
    expect(px.data.length).toBe(px.width * px.width * 4);
    for (let o = 3; o < px.data.length; o += 4 * 97) expect(px.data[o]).toBe(255);
  });
  it('every wrong cell has its white × on a dark fill, every right cell its light sign colour (row 0 at the bottom)', () => {
    expect(map.wrong).toBeGreaterThan(0);
    const bad: string[] = [];
    const same = (a: number[], b: readonly number[]) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
    let right = 0;
    for (let j = 0; j < 64; j++) {
      for (let i = 0; i < 64; i++) {
        const c = j * 64 + i;
        const s = map.naive[c] as -1 | 0 | 1;
        const x = i * CELL_PX, y = (63 - j) * CELL_PX + 1; // (0, 1) in the cell: off its ×'s diagonals and off the border lines
        if (map.differs[c]) {
          if (!same(rgb(px, x + 1, y), MAP_COLORS.cross)) bad.push(`no × at ${i},${j}`);
          if (!same(rgb(px, x, y), MAP_COLORS.wrong[s])) bad.push(`no dark fill at ${i},${j}`);
        } else {
          right++;
          if (!same(rgb(px, x, y), MAP_COLORS.right[s])) bad.push(`not light at ${i},${j}`);
        }
      }
    }
    expect(bad).toEqual([]);
    expect(right).toBeGreaterThan(1000);
  });
  it('the exact line is drawn where the exact sign changes from one column to the next', () => {
    const j = 20;
    const row = Array.from(map.exact.subarray(j * 64, j * 64 + 64));
    const i = row.findIndex((s, k) => k + 1 < 64 && s !== row[k + 1]);
    expect(i).toBeGreaterThanOrEqual(0);
    expect(rgb(px, i * CELL_PX + CELL_PX - 1, (63 - j) * CELL_PX + 2)).toEqual([...MAP_COLORS.line]);
  });
  it('wrong colours are darker than right ones (luminance, not hue alone)', () => {
    const lum = (c: readonly number[]) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    for (const s of [-1, 0, 1] as const) expect(lum(MAP_COLORS.right[s]) - lum(MAP_COLORS.wrong[s])).toBeGreaterThan(100);
  });
});

describe('cellAt and cellOf', () => {
  it('maps a pointer to the cell under it (row 0 at the bottom), null outside', () => {
    expect(cellAt(0, 0, 256, 256, 256)).toEqual({ i: 0, j: 255 });
    expect(cellAt(255.9, 255.9, 256, 256, 256)).toEqual({ i: 255, j: 0 });
    expect(cellAt(100.5, 30.2, 300, 300, 64)).toEqual({ i: 21, j: 63 - 6 });
    expect(cellAt(-1, 3, 100, 100, 64)).toBeNull();
    expect(cellAt(3, 100, 100, 100, 64)).toBeNull();
  });
  it('finds the cell whose point is exactly p, and nothing for a point off the grid', () => {
    for (const [i, j] of [[0, 0], [17, 40], [63, 63]]) expect(cellOf(map, ulpMapCell(map, i, j))).toEqual({ i, j });
    expect(cellOf(map, [0.5 - 2 ** -50, 0.5])).toBeNull();
    expect(cellOf(map, [100, 100])).toBeNull();
  });
});
