// The lens plot's layout (src/features/lens/lens-plot.ts): axes that cover the data, k placed left to
// right, lines broken where a method has no value, ✗ where its answer is wrong.
import { describe, expect, it } from 'vitest';
import { fartherSeries } from '../../../src/features/lens/lens-states';
import { bitsAxis, plotDescription, plotModel, PLOT_STYLES } from '../../../src/features/lens/lens-plot';
import { stateFor } from '../../lens/support';

const none = [null, null, null, null, null, null, null, null, null, null];
const series = {
  k: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
  bitsLost: { textbook: [0, 1, 3, 7, 11, null, 19, 23, 27, 31], float32: [1, 2, 4, 8, 12, 16, 20, 24, 24, 24], stable: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0] },
  verdicts: { textbook: [null, null, null, null, null, 'false-miss', null, null, null, null], float32: none, stable: none },
} as const;

describe('bitsAxis', () => {
  it('a step of 1, 2, 4, 8 or 16 bits, at most 6 steps, covering the largest value (at least 4 bits)', () => {
    expect(bitsAxis(0)).toEqual({ step: 1, top: 4 });
    expect(bitsAxis(5.2)).toEqual({ step: 1, top: 6 });
    expect(bitsAxis(7)).toEqual({ step: 2, top: 8 });
    expect(bitsAxis(31)).toEqual({ step: 8, top: 32 });
    expect(bitsAxis(53)).toEqual({ step: 16, top: 64 });
    expect(bitsAxis(NaN)).toEqual({ step: 1, top: 4 });
    for (let m = 0; m < 70; m += 0.7) {
      const { step, top } = bitsAxis(m);
      expect(top).toBeGreaterThanOrEqual(m);
      expect(top / step).toBeLessThanOrEqual(6);
    }
  });
});

describe('plotModel', () => {
  for (const [w, h] of [[360, 180], [220, 150], [900, 200]]) {
    it(`${w}×${h}: every point inside the plotting area, which is inside the canvas`, () => {
      const m = plotModel(series, w, h, 3);
      expect(m.area.x0).toBeGreaterThan(0);
      expect(m.area.x1).toBeLessThanOrEqual(w);
      expect(m.area.y0).toBeGreaterThan(0);
      expect(m.area.y1).toBeLessThan(h);
      for (const s of PLOT_STYLES) {
        for (const p of m.points[s.method]) {
          expect(p.x).toBeGreaterThanOrEqual(m.area.x0);
          expect(p.x).toBeLessThanOrEqual(m.area.x1);
          expect(p.y).toBeGreaterThanOrEqual(m.area.y0);
          expect(p.y).toBeLessThanOrEqual(m.area.y1);
        }
      }
      expect(m.fontSize).toBe(w < 300 ? 10 : 11);
    });
  }
  it('k = 0 at the left edge, k = 9 at the right; 0 bits at the bottom, the top of the axis at the top', () => {
    const m = plotModel(series, 400, 200, null);
    expect(m.xTicks[0].x).toBe(m.area.x0);
    expect(m.xTicks[9].x).toBe(m.area.x1);
    expect(m.yMax).toBe(32);
    expect(m.yTicks.map((t) => t.value)).toEqual([0, 8, 16, 24, 32]);
    expect(m.yTicks[0].y).toBe(m.area.y1);
    expect(m.yTicks[4].y).toBeCloseTo(m.area.y0, 9);
    // Larger errors are higher up (smaller y).
    const tb = m.points.textbook;
    for (let i = 1; i < tb.length; i++) expect(tb[i].y).toBeLessThan(tb[i - 1].y);
    expect(m.current).toBeNull();
  });
  it('a line breaks where a method has no value, and its verdict is a ✗ at the top there', () => {
    const m = plotModel(series, 400, 200, 5);
    expect(m.lines.textbook.map((run) => run.map((p) => p.k))).toEqual([[0, 1, 2, 3, 4], [6, 7, 8, 9]]);
    expect(m.lines.float32).toHaveLength(1);
    expect(m.wrong.textbook).toEqual([{ x: m.xTicks[5].x, y: m.area.y0, k: 5, kind: 'false-miss' }]);
    expect(m.wrong.stable).toEqual([]);
    expect(m.current).toBe(m.xTicks[5].x);
  });
  it('works on a real series (the ray-sphere default, farther and farther)', () => {
    const real = fartherSeries('ray-sphere', stateFor('ray-sphere'));
    const m = plotModel(real, 360, 180, 0);
    const all = PLOT_STYLES.flatMap((s) => real.bitsLost[s.method]).filter((b): b is number => b !== null);
    expect(m.yMax).toBeGreaterThanOrEqual(Math.max(...all));
    expect(m.points.stable.length + m.wrong.stable.length).toBeGreaterThanOrEqual(10 - real.bitsLost.stable.filter((b) => b === null).length);
  });
});

describe('a format\'s own bits are the most it can lose', () => {
  // float32 with an error larger than its value: 30 "bits" by log₂(ulps + 1), all 24 in the lens's words.
  const over = { ...series, bitsLost: { ...series.bitsLost, float32: [1, 2, 4, 8, 12, 16, 20, 24, 30, 31.5] } };
  it('the float32 line stops at 24 bits, where the lens text says "all 24 bits lost"', () => {
    const m = plotModel(over, 300, 160, null);
    const at24 = m.area.y1 - (24 / m.yMax) * (m.area.y1 - m.area.y0);
    const f32 = m.points.float32;
    expect(f32[8].y).toBeCloseTo(at24, 9);
    expect(f32[9].y).toBeCloseTo(at24, 9);
    expect(Math.min(...f32.map((p) => p.y))).toBeCloseTo(at24, 9);
    // The float64 line still rises to its 31 bits.
    expect(m.points.textbook.at(-1)!.y).toBeLessThan(at24);
  });
  it('the text alternative says "all 24" there too', () => {
    expect(plotDescription(over)).toMatch(/float32 \(GPU\): 1, 2, 4, 8, 12, 16, 20, all 24, all 24, all 24/);
  });
});

describe('plotDescription', () => {
  it('says every value and every ✗ in words, for the canvas\'s text alternative', () => {
    const d = plotDescription(series);
    expect(d).toMatch(/^Bits lost against k = 0 … 9/);
    expect(d).toContain('textbook formula, float64: 0, 1, 3, 7, 11, ✗ false miss, 19, 23, 27, 31');
    expect(d).toContain('stable form (our core): 0, 0, 1, 0, 0, 1, 0, 0, 1, 0');
  });
});
