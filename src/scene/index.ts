/**
 * The room scene. three.js: turning the core's values and the demos' drawables into objects of one
 * scene (reconcile.ts), the labels and their placement, the handles and their drags, the camera,
 * its framing and the world's display options (SceneView, view.ts). May import: src/util and
 * src/core.
 */
export {};
