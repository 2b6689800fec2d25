/**
 * A demo's deferred code (`DemoDefinition.load`, types.ts), loaded once per page and known to be
 * there: what the shell, the task checker and the library's entries go through, so that each
 * knows whether a demo's compute gives its complete result yet.
 */
import type { DemoDefinition } from './types';

const loading = new WeakMap<DemoDefinition<any>, Promise<void>>();
const loaded = new WeakSet<DemoDefinition<any>>();

/** True when the demo's compute gives its complete result: it has no `load`, or {@link loadDemoCode} has resolved for it. */
export function isDemoCodeLoaded(demo: DemoDefinition<any>): boolean {
  return !demo.load || loaded.has(demo);
}

/**
 * Loads the demo's deferred code (its `load`), once: every caller gets the same promise; a
 * rejected load is tried again by the next call. Resolves at once for a demo without `load`.
 */
export function loadDemoCode(demo: DemoDefinition<any>): Promise<void> {
  if (isDemoCodeLoaded(demo)) return Promise.resolve();
  let p = loading.get(demo);
  if (!p) {
    p = Promise.resolve()
      .then(() => demo.load?.())
      .then(() => void loaded.add(demo), (e: unknown) => {
        loading.delete(demo);
        throw e;
      });
    loading.set(demo, p);
  }
  return p;
}

/** {@link loadDemoCode} for each demo (the library's entries: every demo complete before its first call). */
export async function loadDemoCodes(demos: readonly DemoDefinition<any>[]): Promise<void> {
  await Promise.all(demos.map(loadDemoCode));
}
