/**
 * The room features/tracer. The ray tracer's companion panel: the traced image rendered off the
 * main thread, picking a pixel, and what the API and Share & export ask of it. May import: what
 * src/features may import.
 */
export {};
