/**
 * The convex solids of the ray–polyhedron demo: a cube, a regular tetrahedron and a regular
 * octahedron around a centre, each face counter-clockwise seen from outside (so the core's
 * face normals point out). Vertices are placed with core `add` / `scale`.
 */
import { add, scale, type Polyhedron, type Vec3 } from '../../core';

export type Solid = 'cube' | 'tetrahedron' | 'octahedron';

export const solids: readonly { readonly value: Solid; readonly label: string }[] = [
  { value: 'cube', label: 'cube (half-edge = size)' },
  { value: 'tetrahedron', label: 'tetrahedron (corners of the cube of half-edge size)' },
  { value: 'octahedron', label: 'octahedron (corners at ± size on the axes)' },
];

interface Unit {
  readonly vertices: readonly Vec3[];
  readonly faces: readonly (readonly number[])[];
}

/** Vertex i has x = ±1 by bit 0, y by bit 1, z by bit 2. */
const cube: Unit = {
  vertices: Array.from({ length: 8 }, (_, i) => [i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1] as Vec3),
  faces: [
    [0, 4, 6, 2], // x = −1
    [1, 3, 7, 5], // x = +1
    [0, 1, 5, 4], // y = −1
    [2, 6, 7, 3], // y = +1
    [0, 2, 3, 1], // z = −1
    [4, 5, 7, 6], // z = +1
  ],
};

const tetrahedron: Unit = {
  vertices: [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
  faces: [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]],
};

/** Vertices +x, −x, +y, −y, +z, −z; one face per octant, turned to face outward. */
const octahedron: Unit = {
  vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
  faces: [1, -1].flatMap((sx) => [1, -1].flatMap((sy) => [1, -1].map((sz) => {
    const x = sx > 0 ? 0 : 1, y = sy > 0 ? 2 : 3, z = sz > 0 ? 4 : 5;
    return sx * sy * sz > 0 ? [x, y, z] : [x, z, y];
  }))),
};

const units: Readonly<Record<Solid, Unit>> = { cube, tetrahedron, octahedron };

/** The solid `shape` scaled by `size` around `center`. */
export function solidOf(shape: string, center: Vec3, size: number): Polyhedron {
  const unit = units[(shape in units ? shape : 'cube') as Solid];
  return { vertices: unit.vertices.map((p) => add(center, scale(p, size))), faces: unit.faces };
}
