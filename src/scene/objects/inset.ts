/**
 * `inset-view`: no object of its own; it records the camera (eye, lookat, up in math
 * coordinates) that the view renders into a small second viewport.
 */
import { Group, Vector3 } from 'three';
import { lift } from '../vec';
import type { DrawableObject, DrawableOf } from './types';

const dir = new Vector3();

export class InsetObject implements DrawableObject<DrawableOf<'inset-view'>> {
  readonly group = new Group();
  readonly eye = new Vector3();
  readonly lookat = new Vector3();
  readonly up = new Vector3();
  label: string | undefined;
  /** The near plane's distance from the eye (0: the default). */
  near = 0;
  /** False when eye = lookat or up ∥ the view direction (no camera frame). */
  valid = false;

  update(d: DrawableOf<'inset-view'>): boolean {
    this.label = d.label;
    this.near = typeof d.near === 'number' && Number.isFinite(d.near) && d.near > 0 ? d.near : 0;
    this.valid = lift(d.eye, this.eye) && lift(d.lookat, this.lookat) && lift(d.up, this.up);
    if (this.valid) {
      dir.subVectors(this.lookat, this.eye);
      const l = dir.length();
      this.valid = l > 1e-9 && this.up.lengthSq() > 1e-18 && dir.cross(this.up).lengthSq() > 1e-12 * l * l * this.up.lengthSq();
    }
    return true;
  }

  dispose(): void {}
}
