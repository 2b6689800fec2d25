/**
 * Framing: where the camera goes so a demo's content fills the canvas (any aspect, portrait
 * phones included) with room for its labels, beside what covers the canvas (toolbar, help box).
 * Pure helpers; {@link SceneView.fit} applies them.
 */
import { Matrix4, Vector3 } from 'three';
import { displayMatrix, type WorldOptions } from './world';

/** A rectangle in CSS px, canvas coordinates, y down. */
export interface ScreenRect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The default direction from the target to the camera of a right-handed world (three.js coordinates). */
const VIEW_3D = new Vector3(0.58, 0.45, 0.68).normalize();
/** 2D demos look at the plane z = 0 from +z. */
const VIEW_2D = new Vector3(0, 0, 1);
/** Room left on each side of the framed content for labels (CSS px, at least; or this share of the size). */
export const LABEL_ROOM_PX = 28;
const LABEL_ROOM_SHARE = 0.05;
/** An occluder spanning at least this share of a canvas edge takes a band off the framing. */
const BAND_SHARE = 0.4;
/** How close to an edge (CSS px) an occluder must start to count as lying along it. */
const EDGE_PX = 12;
/** Below this half field of view (radians) framing gives up shrinking (a degenerate canvas). */
const MIN_HALF_ANGLE = 0.001;

const m = new Matrix4();

/**
 * The default direction from the target to the camera, in three.js coordinates, for `world`.
 * A left-handed world is the mirror image of the right-handed one, and so is its default camera:
 * the camera sits on the same side of the figure in math coordinates (the same face of a plane
 * faces the viewer), so a picture that reads well right-handed reads as well left-handed.
 */
export function defaultViewDirection(world: WorldOptions, dim: 2 | 3, target = new Vector3()): Vector3 {
  if (dim === 2) return target.copy(VIEW_2D);
  // Back to math coordinates through the right-handed mapping, then out through this world's.
  m.copy(displayMatrix({ handedness: 'right', up: world.up }, 3)).invert();
  target.copy(VIEW_3D).transformDirection(m);
  return target.transformDirection(displayMatrix(world, 3, m));
}

/**
 * The part of a `width × height` canvas that is not covered along its edges: each occluder (flat
 * x, y, w, h) that lies along an edge and spans at least 40 % of it takes a band off that side.
 * Never less than half of either dimension.
 */
export function freeRect(width: number, height: number, occluders: readonly number[]): ScreenRect {
  let top = 0;
  let bottom = height;
  let left = 0;
  let right = width;
  for (let i = 0; i < occluders.length; i += 4) {
    const x = Math.max(0, occluders[i]);
    const y = Math.max(0, occluders[i + 1]);
    const x1 = Math.min(width, occluders[i] + occluders[i + 2]);
    const y1 = Math.min(height, occluders[i + 1] + occluders[i + 3]);
    if (x1 <= x || y1 <= y) continue;
    if (x1 - x >= BAND_SHARE * width) {
      if (y <= EDGE_PX) top = Math.max(top, y1);
      else if (y1 >= height - EDGE_PX) bottom = Math.min(bottom, y);
    } else if (y1 - y >= BAND_SHARE * height) {
      if (x <= EDGE_PX) left = Math.max(left, x1);
      else if (x1 >= width - EDGE_PX) right = Math.min(right, x);
    }
  }
  if (bottom - top < height / 2) [top, bottom] = [0, height];
  if (right - left < width / 2) [left, right] = [0, width];
  return { x: left, y: top, w: right - left, h: bottom - top };
}

/**
 * The camera distance at which a sphere of radius `r` fits inside `free` (a part of the canvas)
 * with room for labels around it, for a camera of vertical field of view `vfov` (radians) over a
 * `width × height` canvas.
 */
export function fitDistance(r: number, vfov: number, width: number, height: number, free: ScreenRect): number {
  const room = (size: number) => Math.max(LABEL_ROOM_PX, LABEL_ROOM_SHARE * size);
  const fw = Math.max(free.w - 2 * room(width), free.w / 2);
  const fh = Math.max(free.h - 2 * room(height), free.h / 2);
  const t = Math.tan(vfov / 2);
  const aspect = width / Math.max(1, height);
  // Half-angles of the frustum part that `free` (minus the label room) covers, vertically and horizontally.
  const half = Math.atan(Math.min(t * (fh / Math.max(1, height)), t * aspect * (fw / Math.max(1, width))));
  return r / Math.sin(Math.max(half, MIN_HALF_ANGLE));
}
