/**
 * The tracer's Web Worker (module worker): renders the tiles the pool sends (protocol.ts) and
 * posts each back with its pixels transferred. Created by pool.ts as
 * `new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' })`.
 */
import { createTileHandler, type TileRequest, type WorkerResponse } from './protocol';

/** The worker global scope, as far as this module uses it. */
interface WorkerScope {
  onmessage: ((event: { data: TileRequest }) => void) | null;
  postMessage(message: WorkerResponse, transfer: ArrayBuffer[]): void;
}

const scope = globalThis as unknown as WorkerScope;
const handle = createTileHandler();
scope.onmessage = (event) => {
  const { response, transfer } = handle(event.data);
  scope.postMessage(response, transfer);
};
