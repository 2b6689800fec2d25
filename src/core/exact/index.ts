/**
 * The exact reference (`dist/lib/exact.js`): every finite double is an exact rational, so the
 * operations the precision lens shows can be evaluated exactly for the doubles a demo holds —
 * BigInt rationals ({@link Rational}), square roots as surds `p + q √r` enclosed to 256 bits and
 * rounded correctly ({@link Surd}), signs and comparisons decided exactly, no tolerance anywhere.
 *
 * - ray–sphere (SPEC 18): {@link exactRaySphere}, {@link exactSphereSurfaceDistance};
 * - ray–plane (SPEC 21): {@link exactRayPlane}, {@link exactPlaneThrough}, {@link exactPlaneDistance};
 * - point in a convex polygon (SPEC 15) and ray–polygon (SPEC 22): {@link exactHalfSpaceSigns}, {@link exactRayPolygon};
 * - two lines (SPEC 23): {@link exactClosestPoints};
 * - orientation (SPEC 1, 3): {@link orient2dExact}, {@link orient2dSign}, {@link orient3dExact}, {@link det2Exact}, {@link det3Exact};
 * - error measures: {@link ulpsBetween}, {@link bitsLost}, {@link relativeError}, {@link absoluteError}, {@link exactDecimal}.
 *
 * Never imported by the rest of src/core (a test enforces it), so the core's bundle does not grow.
 */
export * from './rational';
export * from './float';
export * from './surd';
export * from './vec';
export * from './orientation';
export * from './ray-sphere';
export * from './ray-plane';
export * from './polygons';
export * from './line-line';
export * from './error';
