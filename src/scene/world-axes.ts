/** The world axes: x, y (and z in 3D) from the origin, coloured and labelled, with a fainter negative half. */
import { Group, Vector3 } from 'three';
import { SceneLabel } from './labels/label-manager';
import { PALETTE, textCss } from './palette';
import { FatLines } from './objects/fat-lines';
import type { SceneContext } from './objects/types';

const NAMES = ['x', 'y', 'z'] as const;

export class WorldAxes {
  readonly group = new Group();
  private readonly pos: FatLines[];
  private readonly neg: FatLines[];
  private readonly labels: SceneLabel[];

  constructor(ctx: SceneContext) {
    this.pos = NAMES.map(() => new FatLines(ctx.resources, 1.75));
    this.neg = NAMES.map(() => new FatLines(ctx.resources, 1.25));
    for (const l of [...this.pos, ...this.neg]) {
      l.object.renderOrder = -1;
      this.group.add(l.object);
    }
    this.labels = NAMES.map(() => new SceneLabel(ctx.labels, this.group, false, 2));
  }

  /** Shows the axes of a `dim`-D world, `length` long each way, axis i labelled at `labelAt[i]` (≤ length). */
  set(dim: 2 | 3, length: number, unit: number, labelAt: readonly number[] = [length, length, length]): void {
    const a = new Vector3();
    const b = new Vector3();
    for (let i = 0; i < 3; i++) {
      const show = i < dim;
      this.pos[i].object.visible = this.neg[i].object.visible = show;
      if (!show) {
        this.labels[i].hide();
        continue;
      }
      const hex = PALETTE[NAMES[i]];
      this.pos[i].style(hex, 0.85, false, unit);
      this.neg[i].style(hex, 0.35, true, unit);
      a.set(0, 0, 0);
      b.set(0, 0, 0).setComponent(i, length);
      this.pos[i].begin();
      this.pos[i].push(a, b);
      this.pos[i].end();
      b.setComponent(i, -length);
      this.neg[i].begin();
      this.neg[i].push(a, b);
      this.neg[i].end();
      b.setComponent(i, Math.min(length, labelAt[i] ?? length));
      this.labels[i].set(NAMES[i], textCss(NAMES[i], NAMES[i]), b, 4, a.set(0, 0, 0));
    }
  }

  dispose(): void {
    for (const l of [...this.pos, ...this.neg]) l.dispose();
    for (const l of this.labels) l.dispose();
  }
}
