/**
 * The display mapping from the notes' (math) coordinates to three.js coordinates.
 *
 * three.js is right-handed with y up. The core computes in math coordinates; a root group with
 * this matrix shows them
 * - right-handed (default) or left-handed (math z mirrored: x right, y up, z into the screen),
 * - y up (default: math y is up) or z up (math z is up, math y points away from the viewer).
 * 2D demos ignore these options: the plane z = 0 is always seen from +z, x right, y up.
 */
import { Matrix4 } from 'three';

export type Handedness = 'right' | 'left';
export type UpAxis = 'y' | 'z';

export interface WorldOptions {
  readonly handedness: Handedness;
  readonly up: UpAxis;
}

export const DEFAULT_WORLD: WorldOptions = { handedness: 'right', up: 'y' };

/** The matrix taking math coordinates to three.js coordinates (orthogonal, det ±1). */
export function displayMatrix(world: WorldOptions, dim: 2 | 3, target = new Matrix4()): Matrix4 {
  if (dim === 2) return target.identity();
  const m = world.handedness === 'left' ? -1 : 1;
  if (world.up === 'y') {
    // three = (x, y, m·z)
    return target.set(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, m, 0, 0, 0, 0, 1);
  }
  // z up: three = (x, z, −m·y): math y points away from the default camera.
  return target.set(1, 0, 0, 0, 0, 0, 1, 0, 0, -m, 0, 0, 0, 0, 0, 1);
}

/** Index (0, 1, 2) of the math axis shown vertically. 2D demos: z, the plane's normal. */
export function upAxisIndex(world: WorldOptions, dim: 2 | 3): 0 | 1 | 2 {
  if (dim === 2) return 2;
  return world.up === 'y' ? 1 : 2;
}
