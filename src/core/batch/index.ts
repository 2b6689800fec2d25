/**
 * The room core/batch. Rays in bulk: a ray batch's flat arrays and the batch intersections (many
 * rays against one object), the core's fast path. May import: src/core.
 */
export {};
