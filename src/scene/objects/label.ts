/** `label`: text alone at a point (centred on it). */
import { Group, Vector3 } from 'three';
import { textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const p = new Vector3();

export class LabelObject implements DrawableObject<DrawableOf<'label'>> {
  readonly group = new Group();
  private readonly label: SceneLabel;
  constructor(ctx: SceneContext) {
    this.label = new SceneLabel(ctx.labels, this.group, true);
  }
  update(d: DrawableOf<'label'>): boolean {
    if (!lift(d.at, p)) return false;
    this.label.set(d.text || d.label, textCss(d.color, 'helper'), p);
    return true;
  }
  dispose(): void {
    this.label.dispose();
  }
}
