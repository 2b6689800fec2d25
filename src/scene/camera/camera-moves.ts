/**
 * Camera moves by steps, for the keyboard and the camera buttons (everything a mouse
 * does to the view, without a mouse): orbit the camera around its target, pan it sideways, zoom
 * it in or out. Each move is one discrete step, applied at once (no animation, so nothing moves
 * by itself for a reader who prefers reduced motion), and goes through the orbit controls'
 * `update()`, which keeps their limits and tells the view the camera moved.
 *
 * Directions say where the CAMERA goes: orbit left = the camera circles to its left around the
 * target (the picture turns the other way), orbit up = it rises to see the scene from higher up.
 */
import { Spherical, Vector3, type PerspectiveCamera } from 'three';

/** One step of the keyboard or the camera buttons. */
export type CameraStep =
  | { readonly kind: 'orbit'; readonly dx: -1 | 0 | 1; readonly dy: -1 | 0 | 1 }
  | { readonly kind: 'pan'; readonly dx: -1 | 0 | 1; readonly dy: -1 | 0 | 1 }
  | { readonly kind: 'zoom'; readonly steps: number };

/** What a camera move needs of the orbit controls (OrbitControls has all of it). */
export interface OrbitLike {
  readonly target: Vector3;
  minDistance: number;
  maxDistance: number;
  update(): boolean;
}

/** The angle of one orbit step (radians): 15°, 24 steps make a full turn. */
export const ORBIT_STEP = Math.PI / 12;
/** One pan step, as a share of the height the camera sees at the target's depth. */
export const PAN_SHARE = 0.1;
/** One zoom step divides (zoom in) or multiplies (zoom out) the camera's distance by this. */
export const ZOOM_FACTOR = 1.25;
/** The camera stays this far (radians) from straight above or below the target (the controls' up would flip). */
const POLE_MARGIN = 0.01;

const offset = new Vector3();
const spherical = new Spherical();

/**
 * Moves `camera` by one `step` around `controls.target` (three.js coordinates, y up). Returns
 * whether the camera moved (false at a limit: a pole, the closest or farthest zoom).
 */
export function moveCamera(camera: PerspectiveCamera, controls: OrbitLike, step: CameraStep): boolean {
  const before = camera.position.clone();
  const target = controls.target;
  if (step.kind === 'orbit') {
    offset.subVectors(camera.position, target);
    spherical.setFromVector3(offset);
    // theta grows counter-clockwise seen from above: the camera's left is theta − step.
    spherical.theta += step.dx * ORBIT_STEP;
    spherical.phi = Math.min(Math.PI - POLE_MARGIN, Math.max(POLE_MARGIN, spherical.phi - step.dy * ORBIT_STEP));
    camera.position.copy(target).add(offset.setFromSpherical(spherical));
    camera.lookAt(target);
  } else if (step.kind === 'pan') {
    camera.updateMatrixWorld();
    const dist = camera.position.distanceTo(target);
    const seen = 2 * Math.tan((camera.fov * Math.PI) / 360) * dist;
    const right = new Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const up = new Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    const move = right.multiplyScalar(step.dx * PAN_SHARE * seen).addScaledVector(up, step.dy * PAN_SHARE * seen);
    camera.position.add(move);
    target.add(move);
  } else {
    offset.subVectors(camera.position, target);
    const d = offset.length();
    const next = Math.min(controls.maxDistance, Math.max(controls.minDistance, d / Math.pow(ZOOM_FACTOR, step.steps)));
    if (d > 0 && Number.isFinite(next)) camera.position.copy(target).addScaledVector(offset, next / d);
  }
  controls.update();
  return camera.position.distanceToSquared(before) > 0;
}
