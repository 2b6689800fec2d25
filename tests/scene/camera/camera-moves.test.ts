// Camera steps for the keyboard and the camera buttons (src/scene/camera/camera-moves.ts), on a real
// three.js camera with OrbitControls' bookkeeping stood in (target, distance limits, update).
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { moveCamera, ORBIT_STEP, PAN_SHARE, ZOOM_FACTOR, type OrbitLike } from '../../../src/scene/camera/camera-moves';

function setup(position = new Vector3(0, 0, 10), target = new Vector3(0, 0, 0)) {
  const camera = new PerspectiveCamera(42, 1, 0.05, 2000);
  camera.position.copy(position);
  camera.lookAt(target);
  let updates = 0;
  const controls: OrbitLike & { updates: () => number } = {
    target, minDistance: 1, maxDistance: 40,
    update: () => {
      updates++;
      camera.lookAt(target);
      return true;
    },
    updates: () => updates,
  };
  return { camera, controls };
}

/** The camera's right direction (world coordinates). */
function right(camera: PerspectiveCamera): Vector3 {
  camera.updateMatrixWorld();
  return new Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
}

describe('moveCamera', () => {
  it('orbit left / right: the camera circles to its left / right at the same distance, by one step', () => {
    const { camera, controls } = setup();
    const r0 = right(camera);
    expect(moveCamera(camera, controls, { kind: 'orbit', dx: -1, dy: 0 })).toBe(true);
    expect(camera.position.length()).toBeCloseTo(10, 9);
    expect(camera.position.dot(r0)).toBeLessThan(0); // went to its left
    expect(camera.position.angleTo(new Vector3(0, 0, 10))).toBeCloseTo(ORBIT_STEP, 9);
    expect(controls.updates()).toBe(1);
    moveCamera(camera, controls, { kind: 'orbit', dx: 1, dy: 0 });
    expect(camera.position.distanceTo(new Vector3(0, 0, 10))).toBeLessThan(1e-9);
  });

  it('orbit up: the camera rises (sees the scene from higher up); it stops short of the pole', () => {
    const { camera, controls } = setup();
    moveCamera(camera, controls, { kind: 'orbit', dx: 0, dy: 1 });
    expect(camera.position.y).toBeGreaterThan(0);
    expect(camera.position.length()).toBeCloseTo(10, 9);
    for (let i = 0; i < 12; i++) moveCamera(camera, controls, { kind: 'orbit', dx: 0, dy: 1 });
    expect(camera.position.y).toBeLessThan(10);
    expect(Math.hypot(camera.position.x, camera.position.z)).toBeGreaterThan(0);
    expect(moveCamera(camera, controls, { kind: 'orbit', dx: 0, dy: 1 })).toBe(false); // at the limit
  });

  it('pan: camera and target move together, sideways, by a share of what is seen', () => {
    const { camera, controls } = setup();
    moveCamera(camera, controls, { kind: 'pan', dx: 1, dy: 0 });
    const seen = 2 * Math.tan((42 * Math.PI) / 360) * 10;
    expect(controls.target.x).toBeCloseTo(PAN_SHARE * seen, 9);
    expect(camera.position.x).toBeCloseTo(PAN_SHARE * seen, 9);
    expect(camera.position.z).toBeCloseTo(10, 9);
    moveCamera(camera, controls, { kind: 'pan', dx: 0, dy: -1 });
    expect(controls.target.y).toBeCloseTo(-PAN_SHARE * seen, 9);
  });

  it('zoom: in divides the distance by the factor, out multiplies it, within the limits', () => {
    const { camera, controls } = setup();
    moveCamera(camera, controls, { kind: 'zoom', steps: 1 });
    expect(camera.position.z).toBeCloseTo(10 / ZOOM_FACTOR, 9);
    moveCamera(camera, controls, { kind: 'zoom', steps: -2 });
    expect(camera.position.z).toBeCloseTo(10 * ZOOM_FACTOR, 9);
    for (let i = 0; i < 30; i++) moveCamera(camera, controls, { kind: 'zoom', steps: 1 });
    expect(camera.position.z).toBeCloseTo(controls.minDistance, 9);
    expect(moveCamera(camera, controls, { kind: 'zoom', steps: 1 })).toBe(false);
    for (let i = 0; i < 30; i++) moveCamera(camera, controls, { kind: 'zoom', steps: -1 });
    expect(camera.position.z).toBeCloseTo(controls.maxDistance, 9);
  });
});
