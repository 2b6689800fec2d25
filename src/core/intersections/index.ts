/**
 * The room core/intersections. Ray and line intersections, one subject a file: ray–sphere,
 * ray–ellipsoid, ray–plane, ray–polygon, ray–polyhedron, line–line, plane–plane, lines with
 * shapes; their hit / miss results. May import: src/core.
 */
export {};
