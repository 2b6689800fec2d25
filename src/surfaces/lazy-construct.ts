/**
 * The pages' Construct mode (src/features/construct/ui/entry.ts) as a lazy chunk: loaded the
 * first time a page opens a construction — a `#construct=` link (its entry starts loading it
 * beside the lab), the home page's Construct entry, a dropped construction file, a message, a
 * script. A demo never downloads it before its first frame.
 */
import { lazyModule } from '../shell/lab/module-source';
import type { ConstructSource } from './with-construct';

/** Construct mode, loaded on demand (once per page; a failed load is tried again next time). */
export const lazyConstruct: ConstructSource = lazyModule(() => import('../features/construct/ui/entry'));
