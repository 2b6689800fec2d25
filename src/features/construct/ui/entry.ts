/**
 * Construct mode as the surfaces load it: lazily on the pages (src/surfaces/lazy-construct.ts),
 * at once in the library (src/surfaces/mount.ts). Only they import this module; the parts of
 * Construct mode import open.ts, so that this door stays the one lazy chunk's entry.
 */
export { CONSTRUCT_DEMO_ID, ConstructSession, editAsConstruction, openConstruction, openLinkedConstruction, sessionOf, type OpenResult } from './open';
