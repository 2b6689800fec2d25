// The tracer pool (src/trace/pool.ts) in Node, its workers run in-process (inProcessWorker runs
// the real worker handler): the full image equals a direct render; the coarse pass comes
// first; planned passes trace with their own size and options; a gated render waits for
// proceed(); a new render cancels the running one (its promise gives null, its late bands are
// dropped, its image never mixes into the new one); progress and rays/s; a failing worker.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_OPTIONS, DEFAULT_SCENE, compileScene, createTracerPool, inProcessWorker, renderRegion,
  DEPTH, type PassSpec, type TraceOptions, type TraceProgress, type TraceScene, type WorkerLike, type WorkerRequest,
} from '../../src/trace';

const W = 40, H = 30;

function direct(scene: TraceScene, options: TraceOptions = DEFAULT_OPTIONS, w = W, h = H): Uint8ClampedArray {
  const c = compileScene(scene);
  if (c.kind !== 'ok') throw new Error(c.message);
  const rgba = new Uint8ClampedArray(4 * w * h);
  renderRegion(c.value, options, w, h, 0, 0, w, h, rgba);
  return rgba;
}

const PREVIEW: TraceOptions = { depth: 0, shadows: false, offsetOrigins: true };
const PLAN: PassSpec[] = [
  { width: 10, height: 8, options: PREVIEW, rows: 3, final: false },
  { width: 20, height: 15, options: DEFAULT_OPTIONS, rows: 4, final: false },
  { width: W, height: H, options: DEFAULT_OPTIONS, rows: 7, final: true },
];

/** The default scene with its red sphere moved (a "drag"). */
const moved: TraceScene = {
  ...DEFAULT_SCENE,
  objects: DEFAULT_SCENE.objects.map((o) => (o.id === 'sphere-red' && o.kind === 'sphere' ? { ...o, center: [0.4, 0.8, 0.9] } : o)),
};

describe('createTracerPool with in-process workers', () => {
  it('renders the full image, equal to a direct render, after the coarse pass', async () => {
    const pool = createTracerPool({ workers: 3, createWorker: inProcessWorker, bandRows: 8, coarse: 4 });
    const seen: TraceProgress[] = [];
    pool.onProgress((p) => seen.push(p));
    const image = await pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H, ids: true });
    expect(image).not.toBeNull();
    expect(image!.data).toEqual(direct(DEFAULT_SCENE));
    expect(image!.ids?.length).toBe(W * H);
    // The coarse pass (10 × 8 pixels, bands of 2 rows) completes before any full band.
    const firstFull = seen.findIndex((p) => p.final);
    expect(seen.slice(0, firstFull).every((p) => p.pass === 0 && !p.final)).toBe(true);
    expect(seen[firstFull - 1]).toMatchObject({ pass: 0, passes: 2, done: 4, total: 4, image: { width: 10, height: 8 } });
    expect(seen.at(-1)).toMatchObject({ pass: 1, final: true, done: 4, total: 4 });
    expect(seen.every((p) => p.band.ms >= 0 && p.band.h > 0)).toBe(true);
    expect(seen.at(-1)!.rays).toBeGreaterThan(W * H);
    expect(seen.at(-1)!.raysPerSecond).toBeGreaterThan(0);
    pool.dispose();
  });

  it('a new render cancels the running one: null for the old, and only the new scene in the image', async () => {
    const pool = createTracerPool({ workers: 2, createWorker: inProcessWorker, bandRows: 4 });
    const generations = new Set<number>();
    pool.onProgress((p) => generations.add(p.generation));
    const first = pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H });
    const second = pool.render({ scene: moved, options: DEFAULT_OPTIONS, width: W, height: H });
    expect(await first).toBeNull();
    const image = await second;
    expect(image!.data).toEqual(direct(moved));
    expect(image!.data).not.toEqual(direct(DEFAULT_SCENE)); // (the drag does change the picture)
    // The bands of the first render in flight when it was cancelled were dropped: no progress for it.
    expect([...generations]).toEqual([2]);
    pool.dispose();
  });

  it('cancel() resolves the running render with null; a failing worker rejects its render', async () => {
    const pool = createTracerPool({ workers: 1, createWorker: inProcessWorker });
    const job = pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H });
    pool.cancel();
    expect(await job).toBeNull();
    const flat: TraceScene = { ...DEFAULT_SCENE, camera: { ...DEFAULT_SCENE.camera, lookat: DEFAULT_SCENE.camera.eye } };
    await expect(pool.render({ scene: flat, options: DEFAULT_OPTIONS, width: W, height: H })).rejects.toThrow(/tracer worker: the camera has no frame/);
    // …and the pool still works afterwards.
    expect((await pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H }))!.data).toEqual(direct(DEFAULT_SCENE));
    pool.dispose();
  });

  it('traces planned passes in order, each with its own size, options and bands; the last is the full image', async () => {
    const pool = createTracerPool({ workers: 2, createWorker: inProcessWorker });
    const seen: TraceProgress[] = [];
    pool.onProgress((p) => seen.push(p));
    const image = await pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H, passes: PLAN });
    expect(image!.data).toEqual(direct(DEFAULT_SCENE));
    expect(seen.map((p) => p.pass)).toEqual([0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2]);
    for (const k of [0, 1]) {
      const last = seen.filter((p) => p.pass === k).at(-1)!;
      expect(last).toMatchObject({ done: last.total, final: false, options: PLAN[k].options });
      expect(last.image.data).toEqual(direct(DEFAULT_SCENE, PLAN[k].options, PLAN[k].width, PLAN[k].height));
    }
    expect(seen.filter((p) => p.pass === 2).map((p) => p.band.h).sort()).toEqual([2, 7, 7, 7, 7]);
    expect(() => pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H, passes: PLAN.slice(0, 2) })).toThrow(/last pass must be the final, full-size one/);
    pool.dispose();
  });

  it('a gated render holds each later pass until proceed(generation, pass); stale calls do nothing', async () => {
    const pool = createTracerPool({ workers: 2, createWorker: inProcessWorker });
    const seen: TraceProgress[] = [];
    pool.onProgress((p) => seen.push(p));
    const done = pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H, passes: PLAN, gated: true });
    const gen = pool.generation;
    const until = async (ok: () => boolean) => { for (let i = 0; i < 500 && !ok(); i++) await new Promise((r) => setTimeout(r, 5)); };
    const settle = () => new Promise((r) => setTimeout(r, 60));
    await until(() => seen.length === 3);
    await settle();
    expect(seen.map((p) => p.pass)).toEqual([0, 0, 0]);
    pool.proceed(gen - 1, 0); // an older render's
    pool.proceed(gen, 1); // not the pass that is waiting
    await settle();
    expect(seen.length).toBe(3);
    pool.proceed(gen, 0);
    await until(() => seen.filter((p) => p.pass === 1).length === 4);
    await settle();
    expect(seen.filter((p) => p.pass === 1).length).toBe(4);
    expect(seen.some((p) => p.pass === 2)).toBe(false);
    pool.proceed(gen, 1);
    expect((await done)!.data).toEqual(direct(DEFAULT_SCENE));
    pool.dispose();
  });

  it('a worker holds at most DEPTH bands; a new render cancels the stale ones and goes to the workers at once', async () => {
    // Workers that read their messages only when told: the first render's bands are all in flight when the second starts.
    const held: (() => void)[] = [];
    const sent: WorkerRequest[][] = [];
    const slow = (): WorkerLike => {
      const w = inProcessWorker();
      const post = w.postMessage.bind(w);
      const mine: WorkerRequest[] = [];
      sent.push(mine);
      w.postMessage = (m) => { mine.push(m); held.push(() => post(m)); };
      return w;
    };
    const pool = createTracerPool({ workers: 2, createWorker: slow });
    const seen: TraceProgress[] = [];
    pool.onProgress((p) => seen.push(p));
    const first = pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H, passes: PLAN });
    expect(sent.map((m) => m.length)).toEqual([DEPTH, 1]); // pass 0 has 3 bands: 2 + 1, no more than DEPTH each
    const second = pool.render({ scene: moved, options: DEFAULT_OPTIONS, width: W, height: H, passes: PLAN });
    // Each worker is told to drop the stale bands, and gets the new render's first bands at once.
    for (const m of sent) expect(m.find((x) => x.type === 'cancel')).toEqual({ type: 'cancel', generation: 2 });
    expect(sent.flat().filter((x) => x.type === 'tile' && x.generation === 2).length).toBe(3);
    const pump = setInterval(() => { while (held.length) held.shift()!(); }, 1);
    expect(await first).toBeNull();
    expect((await second)!.data).toEqual(direct(moved));
    clearInterval(pump);
    expect(new Set(seen.map((p) => p.generation))).toEqual(new Set([2]));
    pool.dispose();
  });

  it('spreads the bands over its workers, and checks the size', async () => {
    const used = new Set<number>();
    let n = 0;
    const counting = (): WorkerLike => {
      const id = n++;
      const w = inProcessWorker();
      const post = w.postMessage.bind(w);
      w.postMessage = (m) => { used.add(id); post(m); };
      return w;
    };
    const pool = createTracerPool({ workers: 3, createWorker: counting, bandRows: 2, coarse: 1 });
    expect(pool.workerCount).toBe(3);
    await pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: W, height: H });
    expect(used.size).toBe(3);
    expect(() => pool.render({ scene: DEFAULT_SCENE, options: DEFAULT_OPTIONS, width: 0, height: H })).toThrow(/TracerPool\.render: width must be a positive integer/);
    pool.dispose();
  });
});
