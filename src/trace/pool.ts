/**
 * The tracer pool: progressive rendering off the main thread. A render is a list of passes
 * (passes.ts plans them: a quick low-resolution one first, the full image last), each split into
 * bands of rows; each worker holds {@link DEPTH} bands, the next sent before the last is back, so
 * a worker never waits for a busy page to read its answer. A new render supersedes the running
 * one: its generation number makes the old bands stale — the pool tells the workers (`cancel`),
 * a worker drops the stale bands it holds and finishes only the one in hand (bands are small),
 * and a stale result is dropped when it arrives — its queue is cleared, and its promise
 * resolves with null. A gated render holds each later pass until {@link TracerPool.proceed}
 * (the page calls it once the previous pass is on screen, so the workers do not take the cores
 * from the frame that shows it). Progress reports carry the pass's image so far, the band just
 * done with the worker's own time for it, and the rays traced per second.
 *
 * Workers are created by `createWorker` (default: the module worker worker.ts, bundled by vite
 * as is); tests inject {@link inProcessWorker}, which runs the worker's handler in-process.
 */
import { createTileHandler, createTileQueue, type TileRequest, type WorkerRequest, type WorkerResponse } from './protocol';
import type { PassSpec } from './passes';
import type { TracedImage, TraceOptions, TraceScene } from './types';

/** What the pool needs of a worker (a Web Worker has it). */
export interface WorkerLike {
  postMessage(message: WorkerRequest): void;
  onmessage: ((event: { data: WorkerResponse }) => void) | null;
  terminate(): void;
}

export interface TracerPoolOptions {
  /** Number of workers (default: navigator.hardwareConcurrency, capped at 8). */
  readonly workers?: number;
  readonly createWorker?: () => WorkerLike;
  /** Rows per band of the full pass of a render without `passes` (default 16; its coarse pass uses 1/coarse of it). */
  readonly bandRows?: number;
  /** A render without `passes`: the coarse pass's reduction in each direction (default 4; 1 skips it). */
  readonly coarse?: number;
}

/** One progress report of the current render: a band of one pass is in. */
export interface TraceProgress {
  readonly generation: number;
  /** The pass (0 = the first) and how many the render has; `final` for the last (the full image). */
  readonly pass: number;
  readonly passes: number;
  readonly final: boolean;
  /** The options the pass traces with. */
  readonly options: TraceOptions;
  /** Bands of this pass done, and how many it has. */
  readonly done: number;
  readonly total: number;
  /** The band just done (rows y0 … y0 + h − 1 of the pass's image) and the ms its worker spent on it. */
  readonly band: { readonly y0: number; readonly h: number; readonly ms: number };
  /** This pass's image so far (bands not done yet are transparent: alpha 0). */
  readonly image: TracedImage;
  /** ms from the pass's first band sent to now, and its bands' tracing time so far (summed over workers). */
  readonly passMs: number;
  readonly passTracedMs: number;
  /** Rays traced per second since the render started (all workers). */
  readonly raysPerSecond: number;
  readonly rays: number;
  readonly ms: number;
}

export interface RenderRequest {
  readonly scene: TraceScene;
  /** The full image's options (a render without `passes` traces every pass with them). */
  readonly options: TraceOptions;
  /** The full image's size. */
  readonly width: number;
  readonly height: number;
  /** Also fill the full image's object-id buffer. */
  readonly ids?: boolean;
  /** The passes, first to last, the last being the full image (planPasses); default: a coarse pass, then the full one. */
  readonly passes?: readonly PassSpec[];
  /** Hold each pass after the first until proceed(generation) is called. */
  readonly gated?: boolean;
}

export interface TracerPool {
  /**
   * Starts a render (superseding the running one): the full image, or null if superseded or
   * cancelled; rejects when a worker fails (e.g. a degenerate camera: check compileScene first).
   */
  render(request: RenderRequest): Promise<TracedImage | null>;
  /** The generation of the last render started (0 before any); progress reports carry it. */
  readonly generation: number;
  /**
   * Lets the pass after `pass` of a gated render of `generation` start (at once if `pass` is
   * complete, else when it is); a stale generation or pass is ignored.
   */
  proceed(generation: number, pass: number): void;
  /** Calls `listener` for every band done; returns the function that unsubscribes it. */
  onProgress(listener: (p: TraceProgress) => void): () => void;
  /** Stops the current render: its promise resolves with null. */
  cancel(): void;
  readonly workerCount: number;
  /** Terminates the workers. */
  dispose(): void;
}

/** Bands a worker holds at once: the one it traces and the next. */
export const DEPTH = 2;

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
  let alive = true;
  const later = (f: () => void) => setTimeout(() => { if (alive) f(); }, 0);
  const feed = createTileQueue(createTileHandler(), (response) => later(() => w.onmessage?.({ data: response })), later);
  const w: WorkerLike = {
    onmessage: null,
    postMessage(message) { later(() => feed(message)); },
    terminate() { alive = false; },
  };
  return w;
}

interface Pass {
  readonly spec: PassSpec;
  /**
   * The pass's pixels (and object ids when asked for), allocated when its first tile arrives: a
   * drag starts a render per move and supersedes it at the next, so most later passes never get
   * one (2.4 MB zeroed per move otherwise).
   */
  data: Uint8ClampedArray | null;
  readonly withIds: boolean;
  ids?: Int32Array;
  readonly total: number;
  done: number;
  /** When its first band was sent (NaN until then) and its bands' worker time so far. */
  started: number;
  traced: number;
}

interface Job {
  readonly generation: number;
  readonly request: RenderRequest;
  readonly passes: Pass[];
  /** The next pass to queue, and whether it may be (a gated render waits for proceed()). */
  next: number;
  released: boolean;
  readonly queue: TileRequest[];
  readonly start: number;
  rays: number;
  resolve(image: TracedImage | null): void;
  reject(error: Error): void;
}

/** The default passes of a render without `passes`: a coarse one (1/coarse of the size) when it is smaller, then the full image. */
function defaultPasses(request: RenderRequest, bandRows: number, coarse: number): PassSpec[] {
  const { width, height, options } = request;
  const out: PassSpec[] = [];
  const cw = Math.ceil(width / coarse), ch = Math.ceil(height / coarse);
  if (coarse > 1 && (cw < width || ch < height)) out.push({ width: cw, height: ch, options, rows: Math.max(1, Math.ceil(bandRows / coarse)), final: false });
  out.push({ width, height, options, rows: bandRows, final: true });
  return out;
}

function checkPasses(request: RenderRequest, passes: readonly PassSpec[]): void {
  const last = passes[passes.length - 1];
  if (!last || last.width !== request.width || last.height !== request.height || !last.final) {
    throw new RangeError('TracerPool.render: the last pass must be the final, full-size one');
  }
  for (const p of passes) {
    for (const [name, v] of [['width', p.width], ['height', p.height], ['rows', p.rows]] as const) {
      if (!Number.isInteger(v) || v < 1) throw new RangeError(`TracerPool.render: a pass's ${name} must be a positive integer, got ${v}`);
    }
  }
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
  const workers: WorkerLike[] = [];
  /** Bands of the current render each worker holds. */
  const held = new Map<WorkerLike, number>();

  const now = () => (globalThis.performance ?? Date).now();

  /** Sends the next bands to the workers holding fewest, up to DEPTH each. */
  function feed(): void {
    while (job && job.queue.length > 0) {
      let w: WorkerLike | null = null;
      for (const x of workers) if ((held.get(x) ?? 0) < DEPTH && (w === null || held.get(x)! < held.get(w)!)) w = x;
      if (!w) return;
      const tile = job.queue.shift()!;
      const pass = job.passes[tile.pass];
      if (Number.isNaN(pass.started)) pass.started = now();
      held.set(w, held.get(w)! + 1);
      w.postMessage(tile);
    }
  }

  /** Queues the bands of the job's next pass. */
  function queueNext(j: Job): void {
    const k = j.next++;
    j.released = false;
    const { spec } = j.passes[k];
    const { scene } = j.request;
    for (let y0 = 0, tile = 0; y0 < spec.height; y0 += spec.rows, tile++) {
      j.queue.push({
        type: 'tile', generation: j.generation, pass: k, tile, scene, options: spec.options, width: spec.width, height: spec.height,
        x0: 0, y0, w: spec.width, h: Math.min(spec.rows, spec.height - y0), ids: j.passes[k].withIds,
      });
    }
  }

  /** After a pass is complete (or released): queue the next one when it is both. */
  function advance(j: Job): void {
    const previous = j.passes[j.next - 1];
    if (j.next < j.passes.length && previous.done === previous.total && (j.released || !j.request.gated)) queueNext(j);
  }

  function onResponse(worker: WorkerLike, msg: WorkerResponse): void {
    const j = job;
    if (!j || msg.generation !== j.generation) { feed(); return; } // stale: a newer render runs
    held.set(worker, Math.max(0, (held.get(worker) ?? 0) - 1));
    if (msg.type === 'dropped') { feed(); return; }
    if (msg.type === 'error') {
      job = null;
      j.reject(new Error(`tracer worker: ${msg.message}`));
      feed();
      return;
    }
    const pass = j.passes[msg.pass];
    const { width, height } = pass.spec;
    pass.data ??= new Uint8ClampedArray(4 * width * height);
    if (pass.withIds) pass.ids ??= new Int32Array(width * height);
    for (let y = 0; y < msg.h; y++) {
      pass.data.set(msg.rgba.subarray(4 * y * msg.w, 4 * (y + 1) * msg.w), 4 * ((msg.y0 + y) * width + msg.x0));
      if (pass.ids && msg.ids) pass.ids.set(msg.ids.subarray(y * msg.w, (y + 1) * msg.w), (msg.y0 + y) * width + msg.x0);
    }
    pass.done++;
    pass.traced += msg.ms;
    j.rays += msg.rays;
    const t = now();
    const ms = t - j.start;
    const image: TracedImage = { width, height, data: pass.data, ...(pass.ids ? { ids: pass.ids } : {}) };
    const progress: TraceProgress = {
      generation: j.generation, pass: msg.pass, passes: j.passes.length, final: pass.spec.final, options: pass.spec.options,
      done: pass.done, total: pass.total, band: { y0: msg.y0, h: msg.h, ms: msg.ms }, image,
      passMs: t - pass.started, passTracedMs: pass.traced, rays: j.rays, ms, raysPerSecond: ms > 0 ? (j.rays * 1000) / ms : 0,
    };
    if (pass.spec.final && pass.done === pass.total) job = null;
    else if (pass.done === pass.total) advance(j);
    for (const l of listeners) l(progress);
    if (pass.spec.final && pass.done === pass.total) j.resolve(image);
    feed();
  }

  for (let i = 0; i < count; i++) {
    const w = create();
    w.onmessage = (e) => onResponse(w, e.data);
    workers.push(w);
    held.set(w, 0);
  }

  function cancel(): void {
    const j = job;
    if (!j) return;
    job = null;
    // The workers drop what they hold of it (the next render's generation is the next number).
    for (const w of workers) w.postMessage({ type: 'cancel', generation: j.generation + 1 });
    j.resolve(null);
  }

  return {
    workerCount: count,
    get generation() { return generation; },
    render(request) {
      const { width, height } = request;
      for (const [name, v] of [['width', width], ['height', height]] as const) {
        if (!Number.isInteger(v) || v < 1) throw new RangeError(`TracerPool.render: ${name} must be a positive integer, got ${v}`);
      }
      const specs = request.passes ?? defaultPasses(request, bandRows, coarse);
      checkPasses(request, specs);
      cancel();
      // The new render's bands go to the workers at once: they come after the stale ones, which
      // a worker drops on reading them, so it takes them up as soon as the band in hand is done.
      for (const w of workers) held.set(w, 0);
      return new Promise<TracedImage | null>((resolve, reject) => {
        const passes: Pass[] = specs.map((spec) => ({
          spec, data: null, withIds: spec.final && !!request.ids, total: Math.ceil(spec.height / spec.rows), done: 0, started: NaN, traced: 0,
        }));
        const j: Job = { generation: ++generation, request, passes, next: 0, released: false, queue: [], start: now(), rays: 0, resolve, reject };
        job = j;
        queueNext(j);
        feed();
      });
    },
    proceed(gen, pass) {
      const j = job;
      if (!j || j.generation !== gen || j.next !== pass + 1 || j.next >= j.passes.length) return;
      j.released = true;
      advance(j);
      feed();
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
      held.clear();
    },
  };
}
