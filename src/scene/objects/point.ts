/** `point`: a small lit sphere; `size` scales the default radius (1 = default, 1.4 = 40 % larger). */
import { Group, Mesh, Vector3 } from 'three';
import type { MeshStandardMaterial } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { restyle, solidMaterial } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const p = new Vector3();

export class PointObject implements DrawableObject<DrawableOf<'point'>> {
  readonly group = new Group();
  private readonly material: MeshStandardMaterial;
  private readonly mesh: Mesh;
  private readonly label: SceneLabel;

  constructor(private readonly ctx: SceneContext) {
    this.material = solidMaterial(0);
    this.mesh = new Mesh(ctx.resources.smallSphere, this.material);
    this.mesh.frustumCulled = false;
    this.group.add(this.mesh);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  update(d: DrawableOf<'point'>, ctx: SceneContext): boolean {
    if (!lift(d.at, p)) return false;
    const k = d.size !== undefined && Number.isFinite(d.size) && d.size > 0 ? Math.min(d.size, 10) : 1;
    const r = 0.075 * ctx.unit * k;
    restyle(this.material, colorHex(d.color, 'input'), d.opacity ?? 1);
    this.mesh.position.copy(p);
    this.mesh.scale.setScalar(r);
    this.label.set(d.label, textCss(d.color, 'input'), p, 8);
    return true;
  }

  dispose(): void {
    this.ctx.resources.retire(this.material);
    this.label.dispose();
  }
}
