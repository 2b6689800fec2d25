/**
 * Where a lab gets code it needs only sometimes. This module owns the first-frame budget: a deep
 * link loads at most 200 KB of JavaScript before its demo is drawn (the bench measures it:
 * DEEP_LINK_GOAL_BYTES in tests/bench/browser.ts), so code the first frame does not need is
 * loaded after it — what the rest of src/ means by "loaded after the first frame". The pages
 * load such code lazily, with `import()`, the first time it is needed or just after the first
 * frame; the library (mount.ts), one download anyway,
 * imports it statically, so that there everything answers synchronously. The lab's task
 * machinery ({@link TaskSource}, lab-tasks.ts) and the instance's state files and PNG
 * ({@link IoSource}, create-lab.ts) come from such a source.
 */

/** A module that is there at once (imported statically) or loaded on demand. */
export interface ModuleSource<M> {
  /** The module if it is there (loaded, or imported statically), else null. */
  module(): M | null;
  /** Loads it (once per page); resolves with it. */
  load(): Promise<M>;
}

/** A module loaded by `importer` the first time it is asked for (a failed load is tried again next time). */
export function lazyModule<M>(importer: () => Promise<M>): ModuleSource<M> {
  let loaded: M | null = null;
  let loading: Promise<M> | null = null;
  return {
    module: () => loaded,
    load: () => {
      loading ??= importer().then((m) => (loaded = m), (e: unknown) => {
        loading = null;
        throw e;
      });
      return loading;
    },
  };
}

/** A module imported statically: there at once. */
export function staticModule<M>(m: M): ModuleSource<M> {
  return { module: () => m, load: () => Promise.resolve(m) };
}
