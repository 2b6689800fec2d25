/**
 * The room demos. One declaration per topic of the notes (a DemoDefinition: inputs, compute with
 * the core, drawables, formula, readouts, tasks), and the registry (registry.ts) in the notes'
 * order. Adding a topic is one file and one line of the registry. May import: src/core,
 * src/scene's drawable types, src/trace (the ray tracer demo).
 */
export {};
