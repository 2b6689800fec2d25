/**
 * The room shell/stage. The scene's stage: the view and its camera (stage.ts, lab-view.ts), the
 * handles and drags (handle-control.ts), the toolbar and help, the camera keys and buttons, an
 * embed's activation, the scene's text alternative. May import: src/core, src/scene, src/demos,
 * and the rest of src/shell.
 */
export {};
