/** `axes`: an axis triad, three arrows from `origin` coloured x / y / z, with labels. */
import { Group, Vector3 } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { ArrowShape } from './arrow';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const o = new Vector3();
const tip = new Vector3();
const AXES = ['x', 'y', 'z'] as const;

export class AxesObject implements DrawableObject<DrawableOf<'axes'>> {
  readonly group = new Group();
  private readonly arrows: ArrowShape[];
  private readonly label: SceneLabel;
  constructor(ctx: SceneContext) {
    this.arrows = AXES.map(() => new ArrowShape(ctx));
    for (const a of this.arrows) this.group.add(a.group);
    this.label = new SceneLabel(ctx.labels, this.group);
  }
  update(d: DrawableOf<'axes'>): boolean {
    if (!lift(d.origin, o)) return false;
    const names = d.labels ?? ['x', 'y', 'z'];
    for (let i = 0; i < 3; i++) {
      if (!lift(d[AXES[i]], tip)) return false;
      tip.add(o);
      this.arrows[i].set(o, tip, colorHex(AXES[i], AXES[i]), {
        opacity: d.opacity, dashed: d.dashed, label: names[i], labelCss: textCss(AXES[i], AXES[i]), thin: true,
      });
    }
    // The triad's own label (e.g. "viewer") sits at its origin.
    this.label.set(d.label, textCss(d.color, 'helper'), o, 10);
    return true;
  }
  dispose(): void {
    for (const a of this.arrows) a.dispose();
    this.label.dispose();
  }
}
