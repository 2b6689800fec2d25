// The progressive tracer (src/trace/progressive.ts) over a pool of in-process workers, and the
// display rule (src/trace/display.ts): the plan starts with a direct-light pass and ends with the
// full image; the next pass waits until the page has drawn the last (or the gate's timeout);
// the cost model learns both kinds; the final image is the same bytes whatever the drag history
// (superseded renders, a different cost model, so a different plan); a stale pass never
// replaces a newer one on screen.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_OPTIONS, DEFAULT_SCENE, compileScene, costKey, createProgressiveTracer, createTracerPool, inProcessWorker, mayShow,
  INSTANT_PROBE_EVERY, previewOptions, renderRegion, type PassPicture, type TraceProgress, type TraceScene,
} from '../../src/trace';

const W = 64, H = 48;

function direct(scene: TraceScene): Uint8ClampedArray {
  const c = compileScene(scene);
  if (c.kind !== 'ok') throw new Error(c.message);
  const rgba = new Uint8ClampedArray(4 * W * H);
  renderRegion(c.value, DEFAULT_OPTIONS, W, H, 0, 0, W, H, rgba);
  return rgba;
}

/** The default scene with the red sphere's centre moved by dx (a drag's state). */
const at = (dx: number): TraceScene => ({
  ...DEFAULT_SCENE,
  objects: DEFAULT_SCENE.objects.map((o) => (o.id === 'sphere-red' && o.kind === 'sphere' ? { ...o, center: [o.center[0] + dx, o.center[1], o.center[2]] } : o)),
});

const tick = () => new Promise((r) => setTimeout(r, 0));

describe('createProgressiveTracer', () => {
  it('plans a direct-light pass first and the full image last; the next pass waits for shown() or the timeout', async () => {
    const pool = createTracerPool({ workers: 2, createWorker: inProcessWorker });
    const timers: (() => void)[] = [];
    // A tiny budget: the full image never fits, so there is always a first, cheaper pass.
    const tracer = createProgressiveTracer(pool, { budgetMs: 0.01, setTimeout: (f) => timers.push(f) });
    const seen: TraceProgress[] = [];
    pool.onProgress((p) => seen.push(p));
    const done = tracer.render(DEFAULT_SCENE, DEFAULT_OPTIONS, W, H);
    expect(tracer.plan[0].options).toEqual(previewOptions(DEFAULT_OPTIONS));
    expect(tracer.plan.at(-1)).toMatchObject({ width: W, height: H, options: DEFAULT_OPTIONS, final: true });
    while (!seen.some((p) => p.pass === 0 && p.done === p.total)) await tick();
    for (let i = 0; i < 20; i++) await tick();
    expect(seen.every((p) => p.pass === 0), 'nothing of pass 1 before the page drew pass 0').toBe(true);
    expect(timers.length).toBe(1);
    tracer.shown(tracer.generation, 0);
    // The rest: each later pass released by its gate's timeout (as on a page that draws no frame).
    while (seen.at(-1)?.final !== true || seen.at(-1)!.done !== seen.at(-1)!.total) {
      timers.splice(0).forEach((f) => f());
      await tick();
    }
    expect((await done)!.data).toEqual(direct(DEFAULT_SCENE));
    expect(Object.keys(tracer.costs.perPixel).sort()).toEqual([costKey(DEFAULT_OPTIONS), costKey(previewOptions(DEFAULT_OPTIONS))].sort());
    pool.dispose();
  });

  it('the final image is the same bytes whatever came before (superseded renders, another cost model and plan)', async () => {
    const run = async (history: number[], budgetMs: number) => {
      const pool = createTracerPool({ workers: 3, createWorker: inProcessWorker });
      const tracer = createProgressiveTracer(pool, { budgetMs, setTimeout: (f) => setTimeout(f, 0) });
      pool.onProgress((p) => { if (p.done === p.total && !p.final) tracer.shown(p.generation, p.pass); });
      const superseded: Promise<unknown>[] = [];
      for (const [i, dx] of history.entries()) {
        superseded.push(tracer.render(at(dx), DEFAULT_OPTIONS, W, H));
        for (let k = 0; k < i; k++) await tick(); // some bands of it get done
      }
      const image = await tracer.render(at(0.3), DEFAULT_OPTIONS, W, H);
      expect(await Promise.all(superseded)).toEqual(history.map(() => null));
      const plan = tracer.plan.map((p) => `${p.width}×${p.height}`);
      pool.dispose();
      return { image: image!.data, plan };
    };
    const fresh = await run([], 1000);
    const dragged = await run([0.1, 0.2, -0.4, 0.25, 0.3], 0.01);
    expect(fresh.plan).toEqual([`${W}×${H}`]);
    expect(dragged.plan.length).toBeGreaterThan(1);
    expect(dragged.image).toEqual(fresh.image);
    expect(fresh.image).toEqual(direct(at(0.3)));
  });
});

describe('the instant pass', () => {
  it('is traced on this thread at a size that fits its budget, is what the renderer gives at that size, and learns its cost', () => {
    const pool = createTracerPool({ workers: 1, createWorker: inProcessWorker });
    // A budget any machine meets (what the page's budget allows depends on the machine: not tested here).
    const tracer = createProgressiveTracer(pool, { setTimeout: () => 0, instantBudgetMs: 1000 });
    const c = compileScene(DEFAULT_SCENE);
    if (c.kind !== 'ok') throw new Error(c.message);
    expect(tracer.instant(c.value, DEFAULT_OPTIONS, 640, 480), 'not before a probe measured this thread').toBeNull();
    expect(tracer.probe(c.value, DEFAULT_OPTIONS, 640, 480)).toBe(true);
    expect(tracer.probe(c.value, DEFAULT_OPTIONS, 640, 480), 'no probe once an instant pass fits').toBe(false);
    const shot = tracer.instant(c.value, DEFAULT_OPTIONS, 640, 480);
    expect(shot).not.toBeNull();
    const { width: w, height: h } = shot!.pass;
    expect([w, h]).toEqual([80, 60]);
    const rgba = new Uint8ClampedArray(4 * w * h);
    renderRegion(c.value, previewOptions(DEFAULT_OPTIONS), w, h, 0, 0, w, h, rgba);
    expect(shot!.image.data).toEqual(rgba);
    expect(tracer.instantCosts.perPixel[costKey(previewOptions(DEFAULT_OPTIONS))]).toBeGreaterThan(0);
    const none = createProgressiveTracer(pool, { instantBudgetMs: 0 });
    expect(none.instant(c.value, DEFAULT_OPTIONS, 640, 480)).toBeNull();
    // A budget nothing fits in: no instant pass, but every INSTANT_PROBE_EVERY-th render a probe at the smallest size.
    const tight = createProgressiveTracer(pool, { instantBudgetMs: 1e-9 });
    expect(tight.probe(c.value, DEFAULT_OPTIONS, 640, 480)).toBe(true);
    const shots = Array.from({ length: 2 * INSTANT_PROBE_EVERY }, () => tight.instant(c.value, DEFAULT_OPTIONS, 640, 480));
    expect(shots.map((x, i) => (x ? i : -1)).filter((i) => i >= 0)).toEqual([INSTANT_PROBE_EVERY - 1, 2 * INSTANT_PROBE_EVERY - 1]);
    expect(shots[INSTANT_PROBE_EVERY - 1]!.pass).toMatchObject({ width: 64, height: 48 });
    pool.dispose();
  });
});

describe('mayShow (what may replace the picture on screen)', () => {
  const pic = (generation: number, pass: number, complete = true): PassPicture => ({ generation, pass, complete });
  it('a newer scene only once its pass is complete; an older scene never', () => {
    expect(mayShow(null, pic(1, 0))).toBe(true);
    expect(mayShow(null, pic(1, 0, false))).toBe(false);
    expect(mayShow(pic(3, 1), pic(4, 0))).toBe(true);
    expect(mayShow(pic(3, 1), pic(4, 1, false))).toBe(false);
    expect(mayShow(pic(4, 0), pic(3, 2))).toBe(false);
    expect(mayShow(pic(4, 0, false), pic(3, 1))).toBe(false);
  });

  it('the same scene: a later pass band by band, the pass on screen its remaining bands, never an earlier pass', () => {
    expect(mayShow(pic(5, 0), pic(5, 1, false))).toBe(true);
    expect(mayShow(pic(5, 1, false), pic(5, 1, false))).toBe(true);
    expect(mayShow(pic(5, 1, false), pic(5, 1))).toBe(true);
    expect(mayShow(pic(5, 2), pic(5, 1))).toBe(false);
  });
});
