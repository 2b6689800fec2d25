/**
 * The room surfaces. Where labs are assembled with their features (features.ts) and offered to
 * pages: create-lab.ts (one lab in an element), mount.ts, element.ts (<vector-lab>), the public
 * types (types.ts), and the pages' entries: surfaces/page (index.html: main.ts, window.vectorLab,
 * share & export) and surfaces/embed (embed.html, postMessage, its height). May import: everything
 * but src/lib and src/course.
 */
export {};
