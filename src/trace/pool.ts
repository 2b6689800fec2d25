/**
 * The tracer pool (issue 8): progressive rendering off the main thread. A render is split into
 * bands of rows; idle workers take the next band. A coarse pass (1/coarse of the resolution in
 * each direction) comes first, then the full image. A new render supersedes the running one:
 * its generation id makes the old bands stale (their results are dropped when they arrive), its
 * queue is cleared, and its promise resolves with null. Progress reports carry the image so far
 * and the rays traced per second.
 *
 * Workers are created by `createWorker` (default: the module worker worker.ts, bundled by vite
 * as is); tests inject {@link inProcessWorker}, which runs the worker's handler in-process.
 */
import { createTileHandler, type TileRequest, type WorkerResponse } from './protocol';
import type { TracedImage, TraceOptions, TraceScene } from './types';

/** What the pool needs of a worker (a Web Worker has it). */
export interface WorkerLike {
  postMessage(message: TileRequest): void;
  onmessage: ((event: { data: WorkerResponse }) => void) | null;
  terminate(): void;
}

export interface TracerPoolOptions {
  /** Number of workers (default: navigator.hardwareConcurrency, capped at 8). */
  readonly workers?: number;
  readonly createWorker?: () => WorkerLike;
  /** Rows per band of the full pass (default 16; the coarse pass uses a quarter). */
  readonly bandRows?: number;
  /** The coarse pass's reduction in each direction (default 4; 1 skips the coarse pass). */
  readonly coarse?: number;
}

/** One progress report of the current render. */
export interface TraceProgress {
  readonly generation: number;
  readonly pass: 'coarse' | 'full';
  /** Bands of this pass done, and how many it has. */
  readonly done: number;
  readonly total: number;
  /** This pass's image so far (the coarse one is smaller: width / coarse × height / coarse). */
  readonly image: TracedImage;
  /** Rays traced per second since the render started (all workers). */
  readonly raysPerSecond: number;
  readonly rays: number;
  readonly ms: number;
}

export interface RenderRequest {
  readonly scene: TraceScene;
  readonly options: TraceOptions;
  readonly width: number;
  readonly height: number;
  /** Also fill the full image's object-id buffer. */
  readonly ids?: boolean;
}

export interface TracerPool {
  /**
   * Starts a render (superseding the running one): the full image, or null if superseded or
   * cancelled; rejects when a worker fails (e.g. a degenerate camera: check compileScene first).
   */
  render(request: RenderRequest): Promise<TracedImage | null>;
  /** Calls `listener` for every band done; returns the function that unsubscribes it. */
  onProgress(listener: (p: TraceProgress) => void): () => void;
  /** Stops the current render: its promise resolves with null. */
  cancel(): void;
  readonly workerCount: number;
  /** Terminates the workers. */
  dispose(): void;
}

/** The default number of workers: the machine's hardware threads, 1 … 8. */
export function defaultWorkerCount(): number {
  const hc = (globalThis as { navigator?: { hardwareConcurrency?: number } }).navigator?.hardwareConcurrency;
  return Math.max(1, Math.min(8, hc ?? 2));
}

/** A Web Worker running worker.ts (the form vite bundles: a URL relative to this module). */
function moduleWorker(): WorkerLike {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }) as unknown as WorkerLike;
}

/**
 * A WorkerLike that runs the worker's handler in this thread, each request in its own macrotask
 * (as a worker would answer later): for tests, and for pages without module workers.
 */
export function inProcessWorker(): WorkerLike {
  const handle = createTileHandler();
  let alive = true;
  const w: WorkerLike = {
    onmessage: null,
    postMessage(message) {
      setTimeout(() => {
        if (!alive) return;
        const { response } = handle(message);
        w.onmessage?.({ data: response });
      }, 0);
    },
    terminate() { alive = false; },
  };
  return w;
}

interface Pass {
  readonly name: 'coarse' | 'full';
  readonly width: number;
  readonly height: number;
  /**
   * The pass's pixels (and object ids when asked for), allocated when its first tile arrives: a
   * drag starts a render per move and cancels it at the next, so most full passes never get one
   * (2.4 MB zeroed per move otherwise).
   */
  data: Uint8ClampedArray | null;
  readonly withIds: boolean;
  ids?: Int32Array;
  readonly total: number;
  done: number;
}

interface Job {
  readonly generation: number;
  readonly request: RenderRequest;
  readonly passes: Pass[];
  readonly queue: TileRequest[];
  readonly start: number;
  rays: number;
  resolve(image: TracedImage | null): void;
  reject(error: Error): void;
}

/** Creates a pool of tracer workers (see the module comment). */
export function createTracerPool(options: TracerPoolOptions = {}): TracerPool {
  const count = Math.max(1, Math.floor(options.workers ?? defaultWorkerCount()));
  const create = options.createWorker ?? moduleWorker;
  const bandRows = Math.max(1, Math.floor(options.bandRows ?? 16));
  const coarse = Math.max(1, Math.floor(options.coarse ?? 4));
  const listeners = new Set<(p: TraceProgress) => void>();
  let generation = 0;
  let job: Job | null = null;
  const idle: WorkerLike[] = [];
  const workers: WorkerLike[] = [];

  const now = () => (globalThis.performance ?? Date).now();

  function feed(): void {
    while (job && job.queue.length > 0 && idle.length > 0) idle.pop()!.postMessage(job.queue.shift()!);
  }

  function passOf(j: Job, tile: number): Pass {
    return j.passes[tile < j.passes[0].total ? 0 : j.passes.length - 1];
  }

  function onResponse(worker: WorkerLike, msg: WorkerResponse): void {
    idle.push(worker);
    const j = job;
    if (!j || msg.generation !== j.generation) { feed(); return; } // stale: a newer render runs
    if (msg.type === 'error') {
      job = null;
      j.reject(new Error(`tracer worker: ${msg.message}`));
      feed();
      return;
    }
    const pass = passOf(j, msg.tile);
    pass.data ??= new Uint8ClampedArray(4 * pass.width * pass.height);
    if (pass.withIds) pass.ids ??= new Int32Array(pass.width * pass.height);
    for (let y = 0; y < msg.h; y++) {
      pass.data.set(msg.rgba.subarray(4 * y * msg.w, 4 * (y + 1) * msg.w), 4 * ((msg.y0 + y) * pass.width + msg.x0));
      if (pass.ids && msg.ids) pass.ids.set(msg.ids.subarray(y * msg.w, (y + 1) * msg.w), (msg.y0 + y) * pass.width + msg.x0);
    }
    pass.done++;
    j.rays += msg.rays;
    const ms = now() - j.start;
    const image: TracedImage = { width: pass.width, height: pass.height, data: pass.data, ...(pass.ids ? { ids: pass.ids } : {}) };
    const progress: TraceProgress = { generation: j.generation, pass: pass.name, done: pass.done, total: pass.total, image, rays: j.rays, ms, raysPerSecond: ms > 0 ? (j.rays * 1000) / ms : 0 };
    for (const l of listeners) l(progress);
    const full = j.passes[j.passes.length - 1];
    if (full.done === full.total) {
      job = null;
      j.resolve(image);
    }
    feed();
  }

  for (let i = 0; i < count; i++) {
    const w = create();
    w.onmessage = (e) => onResponse(w, e.data);
    workers.push(w);
    idle.push(w);
  }

  function bands(j: Omit<Job, 'queue' | 'passes'>, pass: Pass, rows: number, first: number): TileRequest[] {
    const out: TileRequest[] = [];
    const { scene, options: opts } = j.request;
    for (let y0 = 0, tile = first; y0 < pass.height; y0 += rows, tile++) {
      out.push({ type: 'tile', generation: j.generation, tile, scene, options: opts, width: pass.width, height: pass.height, x0: 0, y0, w: pass.width, h: Math.min(rows, pass.height - y0), ids: pass.withIds });
    }
    return out;
  }

  function cancel(): void {
    const j = job;
    job = null;
    j?.resolve(null);
  }

  return {
    workerCount: count,
    render(request) {
      const { width, height } = request;
      for (const [name, v] of [['width', width], ['height', height]] as const) {
        if (!Number.isInteger(v) || v < 1) throw new RangeError(`TracerPool.render: ${name} must be a positive integer, got ${v}`);
      }
      cancel();
      return new Promise<TracedImage | null>((resolve, reject) => {
        const gen = ++generation;
        const base = { generation: gen, request, start: now(), rays: 0, resolve, reject };
        const passes: Pass[] = [];
        const queue: TileRequest[] = [];
        const cw = Math.ceil(width / coarse), ch = Math.ceil(height / coarse);
        if (coarse > 1 && (cw < width || ch < height)) {
          const rows = Math.max(1, Math.ceil(bandRows / coarse));
          const p: Pass = { name: 'coarse', width: cw, height: ch, data: null, withIds: false, total: Math.ceil(ch / rows), done: 0 };
          passes.push(p);
          queue.push(...bands(base, p, rows, 0));
        }
        const full: Pass = { name: 'full', width, height, data: null, withIds: !!request.ids, total: Math.ceil(height / bandRows), done: 0 };
        passes.push(full);
        queue.push(...bands(base, full, bandRows, queue.length));
        job = { ...base, passes, queue };
        feed();
      });
    },
    onProgress(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    cancel,
    dispose() {
      cancel();
      for (const w of workers) w.terminate();
      workers.length = 0;
      idle.length = 0;
    },
  };
}
