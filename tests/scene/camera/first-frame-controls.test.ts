// The orbit controls' stand-in before OrbitControls has loaded (src/scene/camera/first-frame-controls.ts):
// its update() does what OrbitControls' does without a gesture (checked against three.js's own),
// says when the camera moved, and the real controls take over its settings and its target.
import { MOUSE, PerspectiveCamera, TOUCH, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { describe, expect, it } from 'vitest';
import { FirstFrameControls } from '../../../src/scene/camera/first-frame-controls';

function camera(position: Vector3): PerspectiveCamera {
  const c = new PerspectiveCamera(42, 1, 0.05, 2000);
  c.position.copy(position);
  return c;
}

describe('FirstFrameControls', () => {
  it('update() turns the camera to the target and keeps the distance within the limits, as OrbitControls.update() does', () => {
    const cases = [
      { position: new Vector3(3, 4, 12), target: new Vector3(1, -2, 0.5), min: 0, max: Infinity },
      { position: new Vector3(0, 0, 100), target: new Vector3(0, 0, 0), min: 1, max: 40 }, // too far
      { position: new Vector3(0.1, 0.2, 0.3), target: new Vector3(0, 0, 0), min: 2, max: 40 }, // too close
      { position: new Vector3(-5, 2, -7), target: new Vector3(2, 2, 2), min: 0.5, max: 30 },
    ];
    for (const c of cases) {
      const ours = camera(c.position);
      const three = camera(c.position);
      const stand = new FirstFrameControls(ours, () => undefined);
      stand.target.copy(c.target);
      stand.minDistance = c.min;
      stand.maxDistance = c.max;
      const real = new OrbitControls(three); // no DOM element: nothing is listened to
      real.target.copy(c.target);
      real.minDistance = c.min;
      real.maxDistance = c.max;
      stand.update();
      real.update();
      expect(ours.position.distanceTo(three.position), JSON.stringify(c)).toBeLessThan(1e-9);
      expect(Math.abs(ours.quaternion.dot(three.quaternion)), JSON.stringify(c)).toBeCloseTo(1, 9);
    }
  });

  it('says when the camera moved, once per move (a second update without a move is quiet)', () => {
    const cam = camera(new Vector3(0, 0, 10));
    let changes = 0;
    const stand = new FirstFrameControls(cam, () => changes++);
    expect(stand.update()).toBe(true);
    expect(changes).toBe(1);
    expect(stand.update()).toBe(false);
    expect(changes).toBe(1);
    stand.target.set(1, 0, 0);
    expect(stand.update()).toBe(true);
    cam.position.set(0, 5, 10);
    expect(stand.update()).toBe(true);
    expect(changes).toBe(3);
  });

  it('the real controls take over its settings, its very target vector, and a touch-action the shell set', () => {
    const cam = camera(new Vector3(0, 0, 10));
    const stand = new FirstFrameControls(cam, () => undefined);
    stand.target.set(1, 2, 3);
    stand.enabled = false;
    stand.enableZoom = false;
    stand.enableRotate = false;
    stand.mouseButtons = { LEFT: MOUSE.PAN, MIDDLE: MOUSE.DOLLY, RIGHT: MOUSE.PAN };
    stand.touches = { ONE: TOUCH.PAN, TWO: TOUCH.DOLLY_PAN };
    stand.minDistance = 0.25;
    stand.maxDistance = 80;
    const canvas = { style: { touchAction: 'pan-x pan-y' } } as unknown as HTMLCanvasElement;
    // OrbitControls' own constructor connects to the element and sets touch-action: none.
    class Fake extends OrbitControls {
      constructor(object: PerspectiveCamera, element: HTMLCanvasElement) {
        super(object);
        element.style.touchAction = 'none';
      }
    }
    const real = stand.upgrade(Fake, canvas);
    expect(real).toBeInstanceOf(OrbitControls);
    expect(real.target).toBe(stand.target);
    expect([real.enabled, real.enableZoom, real.enableRotate, real.enableDamping]).toEqual([false, false, false, false]);
    expect(real.mouseButtons).toEqual(stand.mouseButtons);
    expect(real.touches).toEqual(stand.touches);
    expect([real.minDistance, real.maxDistance]).toEqual([0.25, 80]);
    expect(canvas.style.touchAction).toBe('pan-x pan-y');
    // Without one set by the shell, OrbitControls' none stays.
    const bare = { style: { touchAction: '' } } as unknown as HTMLCanvasElement;
    new FirstFrameControls(cam, () => undefined).upgrade(Fake, bare);
    expect(bare.style.touchAction).toBe('none');
  });
});
