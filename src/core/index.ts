/**
 * The public API of the Vector Geometry Lab math core. Pure functions on readonly tuples;
 * no three.js, no DOM. See SPEC.md for the topic numbers cited in each function's TSDoc.
 * May import: nothing outside src/core (no three.js, no DOM: a test enforces it).
 */
export * from './types';
export * from './tolerance';
export {
  add, sub, scale, vectorBetween, dot, length, lengthSquared, normalize, angleBetween,
  isParallel, isPerpendicular, cross, crossMatrix, projectOnto, projectOntoPlane, reflect,
} from './vectors';
export { det, matMul, transpose, identity, applyTransform, compose, translation, scaling, rotationX, rotationY, rotationZ, shear, det3 } from './matrices';
export type { ShearFactors } from './matrices';
export * from './orientation';
export * from './lines';
export * from './planes';
export { polygonNormal, edgeOutwardNormals, pointInConvexPolygon, pointInConvexPolygonNotes } from './polygons';
export type { HalfSpaceTest, Containment, NotesContainment } from './polygons';
export { faceOutwardNormal, pointInConvexPolyhedron } from './polyhedra';
export type { FacePlane } from './polyhedra';
export * from './viewer';
export * from './distances';
export type { Hit, RayPoint } from './intersections/results';
export { intersectRaySphere, intersectRaySphereGeometric } from './intersections/ray-sphere';
export type { RaySphereHit, RaySphereMiss, RaySphereResult, GeometricSteps, RaySphereGeometricResult, GeometricOptions } from './intersections/ray-sphere';
export { intersectRayEllipsoid } from './intersections/ray-ellipsoid';
export type { RayEllipsoidResult } from './intersections/ray-ellipsoid';
export { intersectRayPlane } from './intersections/ray-plane';
export type { RayPlaneMiss, RayPlaneResult } from './intersections/ray-plane';
export { intersectRayPolygon } from './intersections/ray-polygon';
export type { RayPolygonHit, RayPolygonResult, RayPolygonOptions } from './intersections/ray-polygon';
export * from './intersections/line-line';
export * from './intersections/ray-polyhedron';
export type { RayBatch } from './batch/rays';
export { createRayBatch, rayBatchOf } from './batch/rays';
export { intersectRaysSphere, intersectRaysEllipsoid, intersectRaysPlane, intersectRaysPolygon, intersectRaysPolyhedron } from './batch/intersect';
export { ratio } from './scalars';
export { sideOfPlane, turnSign } from './sides';
export type { Sign } from './sides';
export { closestPointsOfLines, distanceLineLine } from './line-pairs';
export type { ClosestPointsOfLines } from './line-pairs';
export { intersectPlanes } from './intersections/plane-plane';
export { intersectLinePlane, intersectLineSphere, intersectLinePolygon } from './intersections/line-shapes';
export type { LineSphereHit } from './intersections/line-shapes';
