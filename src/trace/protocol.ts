/**
 * The messages between the tracer pool (pool.ts) and its workers (worker.ts), the handler that
 * traces a tile, and the worker's queue — plain functions, so that a test (or a page without
 * workers) can run the worker's side in-process.
 *
 * A worker holds up to two tiles (the pool sends the next before the last is back, so the worker
 * never waits for a busy page to read its answer), traces them one per task, and between two
 * tiles drops every tile older than the newest generation it has heard of — a new render's tile
 * or a `cancel` — answering `dropped` for each, so a stale job stops after the tile in hand.
 */
import { compileScene, type CompiledScene } from './compile';
import { RenderBuffers, renderRegion } from './render';
import type { TraceOptions, TraceScene } from './types';

/** Render the band [x0, x0 + w) × [y0, y0 + h) of a width × height image of the scene. */
export interface TileRequest {
  readonly type: 'tile';
  /** The render this tile belongs to (a newer one makes it stale). */
  readonly generation: number;
  /** The pass of the render (0 = the first) and the tile's index in it. */
  readonly pass: number;
  readonly tile: number;
  readonly scene: TraceScene;
  readonly options: TraceOptions;
  readonly width: number;
  readonly height: number;
  readonly x0: number;
  readonly y0: number;
  readonly w: number;
  readonly h: number;
  /** Also return which object each pixel sees. */
  readonly ids: boolean;
}

/** Drop every tile older than `generation` (a newer render started). */
export interface CancelRequest {
  readonly type: 'cancel';
  readonly generation: number;
}

export type WorkerRequest = TileRequest | CancelRequest;

export interface TileResponse {
  readonly type: 'tile';
  readonly generation: number;
  readonly pass: number;
  readonly tile: number;
  readonly x0: number;
  readonly y0: number;
  readonly w: number;
  readonly h: number;
  readonly rgba: Uint8ClampedArray;
  readonly ids?: Int32Array;
  /** Rays traced for the tile (primary, shadow, reflection). */
  readonly rays: number;
  /** ms the worker spent tracing the tile (its renderRegion call): what the cost model learns from. */
  readonly ms: number;
}

export interface ErrorResponse {
  readonly type: 'error';
  readonly generation: number;
  readonly pass: number;
  readonly tile: number;
  readonly message: string;
}

/** A tile the worker dropped untraced (a newer generation came first). */
export interface DroppedResponse {
  readonly type: 'dropped';
  readonly generation: number;
  readonly pass: number;
  readonly tile: number;
}

export type WorkerResponse = TileResponse | ErrorResponse | DroppedResponse;

const now = (): number => (globalThis.performance ?? Date).now();

/**
 * A worker's side: renders tiles, keeping the last compiled scene (one per generation) and its
 * buffers. Returns the response and the buffers to transfer with it.
 */
export function createTileHandler(): (request: TileRequest) => { response: WorkerResponse; transfer: ArrayBuffer[] } {
  let cached: { generation: number; compiled: CompiledScene } | null = null;
  const buffers = new RenderBuffers();
  return (req) => {
    try {
      if (cached === null || cached.generation !== req.generation) {
        const c = compileScene(req.scene);
        if (c.kind !== 'ok') throw new RangeError(c.message);
        cached = { generation: req.generation, compiled: c.value };
      }
      const rgba = new Uint8ClampedArray(4 * req.w * req.h);
      const ids = req.ids ? new Int32Array(req.w * req.h) : undefined;
      const t0 = now();
      const rays = renderRegion(cached.compiled, req.options, req.width, req.height, req.x0, req.y0, req.w, req.h, rgba, ids, buffers);
      const ms = now() - t0;
      const response: TileResponse = { type: 'tile', generation: req.generation, pass: req.pass, tile: req.tile, x0: req.x0, y0: req.y0, w: req.w, h: req.h, rgba, ids, rays, ms };
      return { response, transfer: ids ? [rgba.buffer as ArrayBuffer, ids.buffer as ArrayBuffer] : [rgba.buffer as ArrayBuffer] };
    } catch (e) {
      return { response: { type: 'error', generation: req.generation, pass: req.pass, tile: req.tile, message: e instanceof Error ? e.message : String(e) }, transfer: [] };
    }
  };
}

/**
 * A worker's queue (see the module comment): feed it every request; it traces the tiles with
 * `handle`, one per call of `later` (a new task: what came in meanwhile is read first), and
 * posts every answer with `post`.
 */
export function createTileQueue(
  handle: (request: TileRequest) => { response: WorkerResponse; transfer: ArrayBuffer[] },
  post: (response: WorkerResponse, transfer: ArrayBuffer[]) => void,
  later: (f: () => void) => void,
): (request: WorkerRequest) => void {
  const queue: TileRequest[] = [];
  let newest = 0;
  let scheduled = false;
  const drop = (t: TileRequest) => post({ type: 'dropped', generation: t.generation, pass: t.pass, tile: t.tile }, []);
  const run = () => {
    scheduled = false;
    const tile = queue.shift();
    if (!tile) return;
    const { response, transfer } = handle(tile);
    post(response, transfer);
    schedule();
  };
  const schedule = () => {
    if (scheduled || queue.length === 0) return;
    scheduled = true;
    later(run);
  };
  return (request) => {
    if (request.generation > newest) {
      newest = request.generation;
      for (const t of queue.splice(0)) drop(t);
    }
    if (request.type === 'cancel') return;
    if (request.generation < newest) return drop(request);
    queue.push(request);
    schedule();
  };
}
