/**
 * The room scene/camera. Where the view's camera goes: what a fit frames (bounds.ts), the fit
 * itself for any aspect beside what covers the canvas (framing.ts, pure; view-framing.ts applies
 * it to one view), camera moves by steps for keys and buttons (camera-moves.ts), and the orbit
 * controls' stand-in until three.js's OrbitControls has loaded (first-frame-controls.ts). May
 * import: src/util, src/core and the rest of src/scene.
 */
export {};
