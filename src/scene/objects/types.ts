/** What every scene object built from a {@link Drawable} looks like to the reconciler. */
import type { Object3D } from 'three';
import type { Drawable } from '../drawables';
import type { LabelManager } from '../labels/label-manager';
import type { SharedResources } from '../resources';

/** Per-view context handed to every object. */
export interface SceneContext {
  readonly resources: SharedResources;
  readonly labels: LabelManager;
  /** The view's length unit (math units): arrowheads, points and markers scale with it. */
  unit: number;
  /** Half-size of the box around the origin that infinite lines and rays are clipped to. */
  lineExtent: number;
}

/** A three.js object kept in sync with one drawable (same key) from update to update. */
export interface DrawableObject<D extends Drawable = Drawable> {
  readonly group: Object3D;
  /** Re-reads the drawable. Returns false when it cannot be shown (non-finite numbers, zero normal…). */
  update(d: D, ctx: SceneContext): boolean;
  /** Frees its geometries, materials and label textures. */
  dispose(): void;
}

export type DrawableOf<K extends Drawable['kind']> = Extract<Drawable, { kind: K }>;
