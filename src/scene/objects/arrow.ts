/** `arrow`: a shaft (cylinder, or a dashed fat line) and a cone head, from `from` to `to`. */
import { Group, Mesh, Quaternion, Vector3 } from 'three';
import type { MeshStandardMaterial } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { FatLines } from './fat-lines';
import { restyle, solidMaterial } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const Y = new Vector3(0, 1, 0);
const a = new Vector3();
const b = new Vector3();
const dir = new Vector3();
const shaftEnd = new Vector3();
const q = new Quaternion();

/** Draws one arrow; also used by the axis triad. */
export class ArrowShape {
  readonly group = new Group();
  private readonly material: MeshStandardMaterial;
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private dash: FatLines | null = null;
  private readonly label: SceneLabel;

  constructor(private readonly ctx: SceneContext) {
    this.material = solidMaterial(0x000000);
    this.shaft = new Mesh(ctx.resources.cylinder, this.material);
    this.head = new Mesh(ctx.resources.cone, this.material);
    this.shaft.frustumCulled = this.head.frustumCulled = false;
    this.group.add(this.shaft, this.head);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  /** Sets the arrow from `from` to `to` (three.js vectors in math coordinates). */
  set(from: Vector3, to: Vector3, hex: number, opts: { opacity?: number; dashed?: boolean; label?: string; labelCss?: string; thin?: boolean }): void {
    const u = this.ctx.unit;
    dir.subVectors(to, from);
    const len = dir.length();
    restyle(this.material, hex, opts.opacity ?? 1);
    const point = len < 1e-9;
    if (point) {
      this.shaft.visible = this.head.visible = false;
      if (this.dash) this.dash.object.visible = false;
    } else {
      dir.divideScalar(len);
      q.setFromUnitVectors(Y, dir);
      const headLen = Math.min(0.3 * u, len * 0.4);
      const headR = headLen * (opts.thin ? 0.28 : 0.34);
      const shaftR = (opts.thin ? 0.016 : 0.024) * u;
      const shaftLen = len - headLen;
      this.head.visible = true;
      this.head.position.copy(from).addScaledVector(dir, shaftLen);
      this.head.quaternion.copy(q);
      this.head.scale.set(headR, headLen, headR);
      if (opts.dashed) {
        this.shaft.visible = false;
        if (!this.dash) {
          this.dash = new FatLines(this.ctx.resources, 2.5);
          this.group.add(this.dash.object);
        }
        this.dash.style(hex, opts.opacity ?? 1, true, this.ctx.unit);
        this.dash.begin();
        this.dash.push(from, shaftEnd.copy(from).addScaledVector(dir, shaftLen));
        this.dash.end();
      } else {
        if (this.dash) this.dash.object.visible = false;
        this.shaft.visible = true;
        this.shaft.position.copy(from);
        this.shaft.quaternion.copy(q);
        this.shaft.scale.set(shaftR, shaftLen, shaftR);
      }
    }
    this.label.set(opts.label, opts.labelCss ?? '#000', to, 6, point ? undefined : from);
  }

  dispose(): void {
    this.ctx.resources.retire(this.material);
    this.dash?.dispose();
    this.label.dispose();
  }
}

export class ArrowObject implements DrawableObject<DrawableOf<'arrow'>> {
  private readonly shape: ArrowShape;
  get group() {
    return this.shape.group;
  }
  constructor(ctx: SceneContext) {
    this.shape = new ArrowShape(ctx);
  }
  update(d: DrawableOf<'arrow'>): boolean {
    if (!lift(d.from, a) || !lift(d.to, b)) return false;
    this.shape.set(a, b, colorHex(d.color, 'input'), {
      opacity: d.opacity, dashed: d.dashed, label: d.label, labelCss: textCss(d.color, 'input'),
    });
    return true;
  }
  dispose(): void {
    this.shape.dispose();
  }
}
