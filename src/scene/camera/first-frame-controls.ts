/**
 * The view's orbit controls until three.js's OrbitControls has loaded: they are loaded after the
 * first frame (see src/shell/lab/module-source.ts), since drawing a frame needs no mouse.
 * This stand-in holds what the shell sets and reads — the orbit target, the zoom limits, which
 * gestures are on — and does what `update()` does without a gesture: keep the distance within
 * the limits, look at the target, and say when the camera moved. So fit, getCamera / setCamera
 * and the camera keys work from the start; {@link loadOrbitControls} then brings the real
 * controls (a lazy chunk, requested after the first frame) with the same settings and the same
 * target vector, and the view swaps them in.
 */
import { MOUSE, TOUCH, Quaternion, Vector3, type PerspectiveCamera } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** What the view and the shell use of the orbit controls (OrbitControls has all of it). */
export type ViewControls = Pick<OrbitControls, 'target' | 'enabled' | 'enableZoom' | 'enableRotate' | 'mouseButtons' | 'touches' | 'minDistance' | 'maxDistance'> & {
  update(): boolean;
  dispose(): void;
};

/** Camera moves smaller than this (squared distance, or 8 × (1 − quaternion dot)) are no change: OrbitControls' own threshold. */
const EPS = 1e-6;

const offset = new Vector3();

/** The orbit controls' settings and target before the real ones exist (see the file's header). */
export class FirstFrameControls implements ViewControls {
  readonly target = new Vector3();
  enabled = true;
  enableZoom = true;
  enableRotate = true;
  mouseButtons: OrbitControls['mouseButtons'] = { LEFT: MOUSE.ROTATE, MIDDLE: MOUSE.DOLLY, RIGHT: MOUSE.PAN };
  touches: OrbitControls['touches'] = { ONE: TOUCH.ROTATE, TWO: TOUCH.DOLLY_PAN };
  minDistance = 0;
  maxDistance = Infinity;
  private readonly lastPosition = new Vector3();
  private readonly lastQuaternion = new Quaternion();
  private readonly lastTarget = new Vector3();

  constructor(private readonly camera: PerspectiveCamera, private readonly changed: () => void) {}

  /** The distance clamped to the limits, the camera turned to the target; true (and `changed`) when it moved. */
  update(): boolean {
    const cam = this.camera;
    offset.subVectors(cam.position, this.target);
    const d = offset.length();
    const clamped = Math.max(this.minDistance, Math.min(this.maxDistance, d));
    if (d > 0 && clamped !== d) cam.position.copy(this.target).addScaledVector(offset, clamped / d);
    cam.lookAt(this.target);
    const moved = this.lastPosition.distanceToSquared(cam.position) > EPS
      || 8 * (1 - this.lastQuaternion.dot(cam.quaternion)) > EPS
      || this.lastTarget.distanceToSquared(this.target) > EPS;
    if (!moved) return false;
    this.lastPosition.copy(cam.position);
    this.lastQuaternion.copy(cam.quaternion);
    this.lastTarget.copy(this.target);
    this.changed();
    return true;
  }

  dispose(): void {
    // Nothing is listened to yet.
  }

  /**
   * The real OrbitControls on `canvas` with these settings and this very target vector. The
   * canvas keeps a `touch-action` the shell has set (OrbitControls sets `none`: an inactive
   * embed must let a swipe scroll its page).
   */
  upgrade(Controls: new (camera: PerspectiveCamera, element: HTMLCanvasElement) => OrbitControls, canvas: HTMLCanvasElement): OrbitControls {
    const touchAction = canvas.style.touchAction;
    const c = new Controls(this.camera, canvas);
    if (touchAction) canvas.style.touchAction = touchAction;
    c.target = this.target;
    c.enableDamping = false;
    c.enabled = this.enabled;
    c.enableZoom = this.enableZoom;
    c.enableRotate = this.enableRotate;
    c.mouseButtons = this.mouseButtons;
    c.touches = this.touches;
    c.minDistance = this.minDistance;
    c.maxDistance = this.maxDistance;
    c.update();
    return c;
  }
}

/** three.js's OrbitControls class, loaded once per page. */
let loading: Promise<typeof OrbitControls> | null = null;
export function loadOrbitControls(): Promise<typeof OrbitControls> {
  loading ??= import('three/addons/controls/OrbitControls.js').then((m) => m.OrbitControls, (e: unknown) => {
    loading = null; // a later view may try again
    throw e;
  });
  return loading;
}
