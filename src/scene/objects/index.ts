/**
 * The room scene/objects. The scene's object kinds, one file each (arrow, point, segment, plane,
 * polygon, quadric…): what reconcile.ts builds for each kind of drawable. May import: src/core and
 * the rest of src/scene.
 */
export {};
