/**
 * A few convex solids for the applications demos (point-in-polyhedron, viewer-axes): unit
 * shapes around the origin with faces counter-clockwise seen from outside (so core
 * `faceOutwardNormal` points out), placed with a centre and a size through core add/scale.
 */
import { add, scale } from '../../core';
import type { Polyhedron, Vec3 } from '../../core';

export type SolidName = 'cube' | 'tetrahedron' | 'octahedron';

const unitSolids: Readonly<Record<SolidName, Polyhedron>> = {
  /** Vertex i has x = +1 when bit 0 of i is set, y with bit 1, z with bit 2 (else −1). */
  cube: {
    vertices: [
      [-1, -1, -1], [1, -1, -1], [-1, 1, -1], [1, 1, -1],
      [-1, -1, 1], [1, -1, 1], [-1, 1, 1], [1, 1, 1],
    ],
    faces: [
      [0, 4, 6, 2], // x = −1
      [1, 3, 7, 5], // x = +1
      [0, 1, 5, 4], // y = −1
      [2, 6, 7, 3], // y = +1
      [0, 2, 3, 1], // z = −1
      [4, 5, 7, 6], // z = +1
    ],
  },
  tetrahedron: {
    vertices: [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
    faces: [[3, 2, 1], [0, 2, 3], [3, 1, 0], [0, 1, 2]],
  },
  octahedron: {
    vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
    faces: [[0, 2, 4], [5, 2, 0], [4, 3, 0], [0, 3, 5], [4, 2, 1], [1, 2, 5], [1, 3, 4], [5, 3, 1]],
  },
};

export const solidNames: readonly SolidName[] = ['cube', 'tetrahedron', 'octahedron'];

/** The solid `name` scaled by `size` about the origin and moved to `center`. */
export function placeSolid(name: SolidName, center: Vec3, size: number): Polyhedron {
  const unit = unitSolids[name] ?? unitSolids.cube;
  return { vertices: unit.vertices.map((v) => add(scale(v, size), center)), faces: unit.faces };
}
