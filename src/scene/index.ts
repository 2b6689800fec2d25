/**
 * The room scene. three.js: turning the core's values and the demos' drawables into objects of one
 * scene (reconcile.ts, objects/), the labels and their placement (labels/), the handles and their
 * drags, the camera and its framing (camera/), the world's display options, and the view that
 * draws them (SceneView, view.ts). May import: src/util and src/core.
 */
export {};
