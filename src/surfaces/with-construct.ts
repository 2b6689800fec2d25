/**
 * Using Construct mode from a source (lazy-construct.ts on the pages, the module itself in the
 * library): its type, the feature that opens construction links, and running code with it once
 * it is there. No import of Construct mode itself: the library's static source and the pages'
 * lazy one both fit.
 */
import type { ModuleSource } from '../shell/lab/module-source';
import type { ConstructOpening, LabCore } from '../shell/lab/lab-types';

/** What the surfaces use of Construct mode. */
export type ConstructModule = typeof import('../features/construct/ui/entry');

/** Where a lab gets Construct mode: lazily on the pages, at once in the library. */
export type ConstructSource = ModuleSource<ConstructModule>;

/** Runs `f` with the module: at once when it is in, else once it has loaded (a failed load is said in the lab's notice). */
export function withConstruct(source: ConstructSource, lab: LabCore, f: (m: ConstructModule) => void): void {
  const m = source.module();
  if (m) {
    f(m);
    return;
  }
  source.load().then((loaded) => {
    if (!lab.isDisposed) f(loaded);
  }, (e: unknown) => {
    console.error('Vector Geometry Lab: Construct mode could not be loaded', e);
    if (!lab.isDisposed) lab.notice.show('Construct mode could not be loaded (a network problem?). Reload the page to try again.');
  });
}

/** The lab feature that opens construction links (LabFeatures.construct) with Construct mode from `source`. */
export function constructOpener(source: ConstructSource): (lab: LabCore, code: string, opts: ConstructOpening) => void {
  return (lab, code, opts) => withConstruct(source, lab, (m) => void m.openLinkedConstruction(lab, code, opts));
}
