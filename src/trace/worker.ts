/**
 * The tracer's Web Worker (module worker): renders the tiles the pool sends (protocol.ts), one
 * per task, and posts each back with its pixels transferred. Created by pool.ts as
 * `new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' })`.
 */
import { createTileHandler, createTileQueue, type WorkerRequest, type WorkerResponse } from './protocol';

/** The worker global scope, as far as this module uses it. */
interface WorkerScope {
  onmessage: ((event: { data: WorkerRequest }) => void) | null;
  postMessage(message: WorkerResponse, transfer: ArrayBuffer[]): void;
}

const scope = globalThis as unknown as WorkerScope;
// The next tile in a task of its own, queued behind the messages that came in meanwhile (a
// MessageChannel: a zero timeout would be clamped to 4 ms after a few).
const channel = new MessageChannel();
let next: (() => void) | null = null;
channel.port1.onmessage = () => {
  const f = next;
  next = null;
  f?.();
};
const feed = createTileQueue(createTileHandler(), (r, transfer) => scope.postMessage(r, transfer), (f) => {
  next = f;
  channel.port2.postMessage(0);
});
scope.onmessage = (event) => feed(event.data);
