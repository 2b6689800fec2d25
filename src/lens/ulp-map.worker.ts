/**
 * The ulp map in a worker: a 256 × 256 map costs about 10–70 ms of BigInt work (more on a
 * slow phone), so the lens panel asks for it here and the page never stalls. A message
 * `{ id, input, options }` (a point-in-polygon lens input — the page reads it from the demo's
 * state — and PolygonUlpMapOptions) is answered with
 * `{ id, map }` — the map's typed arrays transferred, not copied — or `{ id, map: null }` for a
 * polygon without area, or `{ id, error }`. Started with
 * `new Worker(new URL('../lens/ulp-map.worker.ts', import.meta.url), { type: 'module' })`.
 */
import { pointInPolygonUlpMapOf, type PointInPolygonLensInput, type PolygonUlpMapOptions } from './point-in-polygon';

/** A request to the worker. */
export interface UlpMapRequest {
  readonly id: number;
  readonly input: PointInPolygonLensInput;
  readonly options: PolygonUlpMapOptions;
}

/** The worker's answer. */
export type UlpMapReply =
  | { readonly id: number; readonly map: ReturnType<typeof pointInPolygonUlpMapOf> }
  | { readonly id: number; readonly error: string };

/** The part of the worker scope this file uses (the project's TypeScript libs are the DOM's, not the worker's). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<UlpMapRequest>) => void) | null;
  postMessage(message: UlpMapReply, transfer: Transferable[]): void;
}

/** Answers one request (exported for Node tests: the worker is this plus the message plumbing). */
export function answer(req: UlpMapRequest): { reply: UlpMapReply; transfer: Transferable[] } {
  try {
    const map = pointInPolygonUlpMapOf(req.input, req.options);
    const transfer = map ? [map.xs.buffer, map.ys.buffer, map.naive.buffer, map.exact.buffer, map.differs.buffer] : [];
    return { reply: { id: req.id, map }, transfer };
  } catch (e) {
    return { reply: { id: req.id, error: e instanceof Error ? e.message : String(e) }, transfer: [] };
  }
}

const scope = globalThis as unknown as WorkerScope;
if ('WorkerGlobalScope' in globalThis) {
  scope.onmessage = (e) => {
    const { reply, transfer } = answer(e.data);
    scope.postMessage(reply, transfer);
  };
}
