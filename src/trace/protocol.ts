/**
 * The messages between the tracer pool (pool.ts) and its workers (worker.ts), and the handler
 * that answers them — plain functions, so that a test (or a page without workers) can run the
 * worker's side in-process.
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

export type WorkerResponse = TileResponse | ErrorResponse;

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
