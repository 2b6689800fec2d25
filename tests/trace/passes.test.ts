// The pass planner (src/trace/passes.ts) and the cost model it plans from (src/trace/cost.ts):
// the first pass traces direct light at the largest size the budget affords (and shrinks when
// tracing gets dearer), later passes add shadows, reflections and size, the last is always the
// full image with the asked-for options; bands are about BAND_MS of a worker and at least two
// per worker; the cost model learns from bands and passes and guesses kinds it has not seen.
import { describe, expect, it } from 'vitest';
import {
  BAND_MS, DEFAULT_OPTIONS, MAX_BANDS, planInstantPass, INITIAL_COSTS, bandRows, costKey, msPerPixel, planPasses, predictPassMs, previewOptions,
  recordBand, recordPass, scaledSize, type CostModel, type TraceOptions,
} from '../../src/trace';

const W = 640, H = 480;
const PREVIEW = previewOptions(DEFAULT_OPTIONS);
/** A model that knows both kinds: `preview` and `full` ms per pixel per worker, `overhead` ms per pass. */
const costs = (preview: number, full: number, overhead = 2): CostModel => ({
  perPixel: { [costKey(PREVIEW)]: preview, [costKey(DEFAULT_OPTIONS)]: full }, overheadMs: overhead,
});

describe('planPasses', () => {
  it('first direct light at the largest size within the budget, then the full image with the options', () => {
    // 1e-4 ms/px preview on 2 workers: 12 ms − 2 ms overhead affords 200 000 px → 480 × 360 (172 800 px).
    const plan = planPasses({ width: W, height: H, options: DEFAULT_OPTIONS, costs: costs(1e-4, 4e-4), workers: 2, budgetMs: 12 });
    expect(plan.map((p) => [p.width, p.height, p.options.shadows, p.options.depth, p.final])).toEqual([
      [480, 360, false, 0, false],
      [640, 480, true, 2, true],
    ]);
    expect(plan[1].options).toEqual(DEFAULT_OPTIONS);
    expect(predictPassMs(costs(1e-4, 4e-4), PREVIEW, 480 * 360, 2)).toBeLessThanOrEqual(12);
    expect(predictPassMs(costs(1e-4, 4e-4), PREVIEW, 640 * 480, 2)).toBeGreaterThan(12);
  });

  it('a dearer machine gets a smaller first pass, and intermediate passes when the full image is far off', () => {
    const plan = planPasses({ width: W, height: H, options: DEFAULT_OPTIONS, costs: costs(1e-3, 1e-2), workers: 1, budgetMs: 12 });
    // 10 ms / 1e-3 = 10 000 px → 100 × 75 (7 500 px); the full image (3 s) is reached in steps of ≥ 4×.
    expect(plan[0]).toMatchObject({ width: 100, height: 75, options: PREVIEW, final: false });
    expect(plan.at(-1)).toMatchObject({ width: W, height: H, options: DEFAULT_OPTIONS, final: true });
    expect(plan.length).toBeGreaterThan(2);
    expect(plan.length).toBeLessThanOrEqual(4);
    const ms = plan.map((p) => predictPassMs(costs(1e-3, 1e-2), p.options, p.width * p.height, 1));
    for (let i = 1; i < ms.length; i++) {
      expect(ms[i], `pass ${i} costs ≥ 4× pass ${i - 1}`).toBeGreaterThanOrEqual(4 * ms[i - 1]);
      expect(plan[i].width, `pass ${i} is larger than pass ${i - 1}`).toBeGreaterThan(plan[i - 1].width);
    }
    for (const p of plan.slice(1)) expect(p.options).toEqual(DEFAULT_OPTIONS);
  });

  it('one pass when the full image fits in the budget; the smallest first pass when nothing does', () => {
    expect(planPasses({ width: W, height: H, options: DEFAULT_OPTIONS, costs: costs(1e-6, 1e-5, 0), workers: 2, budgetMs: 12 }))
      .toEqual([{ width: W, height: H, options: DEFAULT_OPTIONS, rows: expect.any(Number), final: true }]);
    const slow = planPasses({ width: W, height: H, options: DEFAULT_OPTIONS, costs: costs(1, 10), workers: 1, budgetMs: 12 });
    expect(slow[0]).toMatchObject({ width: 80, height: 60 });
  });

  it('options that already trace direct light only: a smaller pass of the same kind first', () => {
    const plan = planPasses({ width: W, height: H, options: PREVIEW, costs: costs(1e-4, 4e-4), workers: 2, budgetMs: 12 });
    expect(plan.map((p) => [p.width, p.options])).toEqual([[480, PREVIEW], [640, PREVIEW]]);
  });

  it('the same inputs give the same plan; bad inputs throw', () => {
    const input = { width: W, height: H, options: DEFAULT_OPTIONS, costs: costs(2e-4, 9e-4), workers: 2, budgetMs: 12 };
    expect(planPasses(input)).toEqual(planPasses(input));
    expect(() => planPasses({ ...input, width: 0 })).toThrow(/width must be a positive integer/);
    expect(() => planPasses({ ...input, workers: 1.5 })).toThrow(/workers must be a positive integer/);
    expect(() => planPasses({ ...input, budgetMs: 0 })).toThrow(/budgetMs must be positive/);
  });
});

describe('the instant pass (on the page’s own thread)', () => {
  it('direct light at 80 × 60 or 64 × 48, whichever fits the budget; none on a slower thread', () => {
    const input = { width: W, height: H, options: DEFAULT_OPTIONS, budgetMs: 0.5 };
    expect(planInstantPass({ ...input, costs: costs(1e-4, 4e-4) })).toEqual({ width: 80, height: 60, options: PREVIEW, rows: 60, final: false });
    expect(planInstantPass({ ...input, costs: costs(1e-4 * 1.5, 4e-4) })).toMatchObject({ width: 64, height: 48 });
    expect(planInstantPass({ ...input, costs: costs(4e-4, 4e-4) })).toBeNull(); // a phone 4× slower: the workers only
    expect(planInstantPass({ ...input, costs: costs(4e-4, 4e-4), budgetMs: Infinity, smallest: true })).toMatchObject({ width: 64, height: 48 }); // a probe
  });

  it('the workers’ first pass is left out when it would be no larger than the instant one', () => {
    const base = { width: W, height: H, options: DEFAULT_OPTIONS, workers: 2, budgetMs: 12 };
    // Dear tracing: the workers could afford 80 × 60 only — the instant pass already drew that.
    const dear = planPasses({ ...base, costs: costs(4e-3, 4e-2), above: 80 * 60 });
    expect(dear[0].options).toEqual(DEFAULT_OPTIONS);
    expect(dear[0].width * dear[0].height).toBeGreaterThan(80 * 60);
    expect(dear.at(-1)!.final).toBe(true);
    // Cheap tracing: the workers' first pass (480 × 360) is larger, so it stays.
    expect(planPasses({ ...base, costs: costs(1e-4, 4e-4), above: 80 * 60 })[0]).toMatchObject({ width: 480, options: PREVIEW });
  });
});

describe('bands and sizes', () => {
  it('rows per band: about BAND_MS of a worker, at least two bands per worker, at most MAX_BANDS bands', () => {
    const c = costs(1e-4, 4e-4);
    expect(bandRows(640, 480, DEFAULT_OPTIONS, c, 2)).toBe(Math.floor(BAND_MS / (640 * 4e-4))); // 23 rows ≈ 6 ms
    expect(bandRows(160, 120, PREVIEW, c, 2)).toBe(30); // time allows 375: two bands per worker instead
    expect(bandRows(640, 480, DEFAULT_OPTIONS, costs(1, 1), 2)).toBe(480 / MAX_BANDS); // a slow machine: bigger bands, not more
    expect(bandRows(4, 3, DEFAULT_OPTIONS, costs(1, 1), 2)).toBe(1);
  });

  it('scaledSize rounds and keeps at least a pixel', () => {
    expect(scaledSize(640, 480, 1.6)).toEqual({ width: 400, height: 300 });
    expect(scaledSize(3, 2, 8)).toEqual({ width: 1, height: 1 });
  });
});

describe('the cost model', () => {
  const full: TraceOptions = DEFAULT_OPTIONS;
  it('learns ms per pixel from bands (a moving average) and the overhead from passes', () => {
    let m = recordBand(INITIAL_COSTS, full, 1000, 2);
    expect(msPerPixel(m, full)).toBeCloseTo(0.002, 12);
    m = recordBand(m, full, 1000, 4);
    expect(msPerPixel(m, full)).toBeCloseTo(0.002 + 0.3 * 0.002, 12);
    expect(recordBand(m, full, 0, 5)).toBe(m);
    // fastDown: a cheaper sample at once, a dearer one a third as much.
    const f = recordBand(m, full, 1000, 1, true);
    expect(msPerPixel(f, full)).toBeCloseTo(0.001, 12);
    expect(msPerPixel(recordBand(f, full, 1000, 4, true), full)).toBeCloseTo(0.001 + 0.1 * 0.003, 12);
    expect(recordBand(m, full, 10, Number.NaN)).toBe(m);
    // 40 ms of wall for 60 ms of tracing on 2 workers: 10 ms of overhead, averaged in.
    const o = recordPass(INITIAL_COSTS, 40, 60, 2);
    expect(o.overheadMs).toBeCloseTo(INITIAL_COSTS.overheadMs + 0.3 * (10 - INITIAL_COSTS.overheadMs), 12);
  });

  it('guesses a kind it has not measured from one it has (more rays, more cost), or from the first guess', () => {
    expect(msPerPixel(INITIAL_COSTS, full)).toBeGreaterThan(msPerPixel(INITIAL_COSTS, PREVIEW));
    const m = recordBand(INITIAL_COSTS, PREVIEW, 1000, 0.1);
    expect(msPerPixel(m, PREVIEW)).toBeCloseTo(1e-4, 12);
    expect(msPerPixel(m, full)).toBeGreaterThan(2 * msPerPixel(m, PREVIEW));
    expect(costKey(full)).not.toBe(costKey(PREVIEW));
    expect(costKey({ ...full, offsetOrigins: false })).toBe(costKey(full));
  });
});
