/**
 * The lens panel's side of the ulp-map worker (src/lens/ulp-map.worker.ts): one worker, one map
 * in the works at a time, and only the latest request waiting behind it — while p is dragged the
 * maps in between are skipped, never queued up. Where workers are not available (or the worker
 * fails to start) the map is computed on the page after a tick, the same way.
 */
import type { DemoState } from '../../demos/types';
import type { PolygonUlpMapOptions } from '../../lens';
import { answer, type UlpMapReply, type UlpMapRequest } from '../../lens/ulp-map.worker';
import { lensInput } from './lens-states';

/** What a request ends with: the reply, or `superseded` when a newer request took its place. */
export type UlpMapOutcome = UlpMapReply | { readonly superseded: true };

interface Waiting {
  readonly request: UlpMapRequest;
  readonly resolve: (o: UlpMapOutcome) => void;
}

export class UlpMapClient {
  private worker: Worker | null = null;
  private noWorker = false;
  private seq = 0;
  private running: Waiting | null = null;
  private queued: Waiting | null = null;
  private idleWaiters: (() => void)[] = [];
  private disposed = false;

  /** Asks for the map of a point-in-polygon `state`; resolves with the reply, or superseded by a later request. */
  request(state: DemoState, options: PolygonUlpMapOptions): Promise<UlpMapOutcome> {
    return new Promise((resolve) => {
      const w: Waiting = { request: { id: ++this.seq, input: lensInput('point-in-polygon', state), options }, resolve };
      this.queued?.resolve({ superseded: true });
      this.queued = w;
      if (!this.running) this.next();
    });
  }

  /** Resolves when nothing is running or waiting. */
  idle(): Promise<void> {
    if (!this.running && !this.queued) return Promise.resolve();
    return new Promise((ok) => this.idleWaiters.push(ok));
  }

  dispose(): void {
    this.disposed = true;
    this.worker?.terminate();
    this.worker = null;
    this.queued?.resolve({ superseded: true });
    this.running?.resolve({ superseded: true });
    this.queued = this.running = null;
    this.settle();
  }

  private next(): void {
    const w = this.queued;
    this.queued = null;
    this.running = w;
    if (!w || this.disposed) {
      this.settle();
      return;
    }
    const worker = this.ensureWorker();
    if (worker) worker.postMessage(w.request);
    else setTimeout(() => this.done(answer(w.request).reply), 0);
  }

  private done(reply: UlpMapReply): void {
    const w = this.running;
    if (!w || w.request.id !== reply.id) return;
    this.running = null;
    w.resolve(reply);
    this.next();
  }

  private settle(): void {
    if (this.running || this.queued) return;
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const f of waiters) f();
  }

  private ensureWorker(): Worker | null {
    if (this.worker || this.noWorker) return this.worker;
    try {
      const worker = new Worker(new URL('../../lens/ulp-map.worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (e: MessageEvent<UlpMapReply>) => this.done(e.data);
      worker.onerror = (e) => {
        // A worker that cannot run (blocked, failed to load): compute on the page from now on.
        e.preventDefault();
        this.noWorker = true;
        this.worker?.terminate();
        this.worker = null;
        const w = this.running;
        if (w) setTimeout(() => this.done(answer(w.request).reply), 0);
      };
      this.worker = worker;
    } catch {
      this.noWorker = true;
    }
    return this.worker;
  }
}
