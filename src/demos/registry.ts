/**
 * Every demo of the lab, in the notes' order. Adding a topic is one new file plus one line here.
 */
import type { DemoDefinition } from './types';
import handedness from './handedness';
import pointsVectors from './points-vectors';
import determinant from './determinant';
import addScale from './add-scale';
import dotProduct from './dot-product';
import projection from './projection';
import crossProduct from './cross-product';
import matrixTransform from './matrix-transform';
import lineRay from './line-ray';
import plane from './plane';
import outwardNormals from './outward-normals';
import viewerAxes from './viewer-axes';
import distancePointLine from './distance-point-line';
import distancePointPlane from './distance-point-plane';
import pointInPolygon from './point-in-polygon';
import pointInPolyhedron from './point-in-polyhedron';
import reflection from './reflection';
import raySphere from './ray-sphere';
import rayEllipsoid from './ray-ellipsoid';
import rayPlane from './ray-plane';
import rayPolygon from './ray-polygon';
import lineLine from './line-line';
import rayPolyhedron from './ray-polyhedron';
import rayTracer from './ray-tracer';

/** All demos, in the order of SPEC.md. */
export const demos: readonly DemoDefinition<any>[] = [
  handedness,
  pointsVectors,
  determinant,
  addScale,
  dotProduct,
  projection,
  crossProduct,
  matrixTransform,
  lineRay,
  plane,
  outwardNormals,
  viewerAxes,
  distancePointLine,
  distancePointPlane,
  pointInPolygon,
  pointInPolyhedron,
  reflection,
  raySphere,
  rayEllipsoid,
  rayPlane,
  rayPolygon,
  lineLine,
  rayPolyhedron,
  rayTracer,
];

/** The demo with this id, or undefined. */
export function findDemo(id: string): DemoDefinition<any> | undefined {
  return demos.find((d) => d.id === id);
}

/** The notes' four parts, for the picker. */
export const partTitles: Readonly<Record<1 | 2 | 3 | 4, string>> = {
  1: 'Part I — Basic definitions',
  2: 'Part II — Operations',
  3: 'Part III — Applications',
  4: 'Part IV — Ray intersections',
};
