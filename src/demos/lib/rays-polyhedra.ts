/**
 * The convex solids of the ray–polyhedron demo: the shared catalogue of `apps-solids.ts`
 * (cube, regular tetrahedron, regular octahedron, faces counter-clockwise from outside), with
 * the labels this demo's dropdown shows.
 */
import type { Polyhedron, Vec3 } from '../../core';
import { placeSolid, type SolidName } from './apps-solids';

export type Solid = SolidName;

export const solids: readonly { readonly value: Solid; readonly label: string }[] = [
  { value: 'cube', label: 'cube (half-edge = size)' },
  { value: 'tetrahedron', label: 'tetrahedron (corners of the cube of half-edge size)' },
  { value: 'octahedron', label: 'octahedron (corners at ± size on the axes)' },
];

/** The solid `shape` (the cube for an unknown name) scaled by `size` around `center`. */
export function solidOf(shape: string, center: Vec3, size: number): Polyhedron {
  return placeSolid(shape as SolidName, center, size);
}
