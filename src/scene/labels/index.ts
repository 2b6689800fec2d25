/**
 * The room scene/labels. The scene's text labels, drawn into the WebGL canvas: the glyph atlas
 * and text layout (glyph-atlas.ts), one label (scene-label.ts), the manager that places every
 * label before each frame (label-manager.ts) with the placer (label-layout.ts, pure) and the
 * picture's segments it keeps off (label-obstacles.ts). May import: src/util, src/core and the
 * rest of src/scene.
 */
export {};
