// The tracer pool (src/trace/pool.ts) in Node, its workers run in-process (inProcessWorker runs
// the real worker handler): the full image equals a direct render; the coarse pass comes
// first; a new render cancels the running one (its promise gives null, its late bands are
// dropped, its image never mixes into the new one); progress and rays/s; a failing worker.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_OPTIONS, DEFAULT_SCENE, compileScene, createTracerPool, inProcessWorker, renderRegion,
  type TraceProgress, type TraceScene, type WorkerLike,
} from '../../src/trace';

const W = 40, H = 30;

function direct(scene: TraceScene): Uint8ClampedArray {
  const c = compileScene(scene);
  if (c.kind !== 'ok') throw new Error(c.message);
  const rgba = new Uint8ClampedArray(4 * W * H);
  renderRegion(c.value, DEFAULT_OPTIONS, W, H, 0, 0, W, H, rgba);
  return rgba;
}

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
    const firstFull = seen.findIndex((p) => p.pass === 'full');
    expect(seen.slice(0, firstFull).every((p) => p.pass === 'coarse')).toBe(true);
    expect(seen[firstFull - 1]).toMatchObject({ pass: 'coarse', done: 4, total: 4, image: { width: 10, height: 8 } });
    expect(seen.at(-1)).toMatchObject({ pass: 'full', done: 4, total: 4 });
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
