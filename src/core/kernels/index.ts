/**
 * The room core/kernels. The numerical kernels under the intersections (compensated arithmetic,
 * the stable roots of the sphere, the plane, polygon and polyhedron tests), shared by the per-call
 * and the batch APIs. May import: src/core.
 */
export {};
