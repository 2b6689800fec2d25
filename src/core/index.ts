/**
 * The public API of the Vector Geometry Lab math core. Pure functions on readonly tuples;
 * no three.js, no DOM. See SPEC.md for the topic numbers cited in each function's TSDoc.
 */
export * from './types';
export * from './tolerance';
export {
  add, sub, scale, vectorBetween, dot, length, lengthSquared, normalize, angleBetween,
  isParallel, isPerpendicular, cross, crossMatrix, projectOnto, projectOntoPlane, reflect,
} from './vectors';
