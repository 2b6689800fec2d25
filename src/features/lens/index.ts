/**
 * The room features/lens. The precision lens's panel (lens-panel.ts), its plot, its marks in the
 * scene, the ulp map's view and worker client, and how a demo's state becomes the lens's input
 * (lens-states.ts). May import: what src/features may import.
 */
export {};
