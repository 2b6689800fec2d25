/** `plane`: a translucent square patch of `normal • P = d`, centred at the plane point nearest `center`, with its outline. */
import { Group, Mesh, Quaternion, Vector3 } from 'three';
import type { MeshStandardMaterial, MeshBasicMaterial } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { FatLines } from './fat-lines';
import { restyle, surfaceMaterial } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const Z = new Vector3(0, 0, 1);
const n = new Vector3();
const c = new Vector3();
const foot = new Vector3();
const e1 = new Vector3();
const e2 = new Vector3();
const q = new Quaternion();
const g0 = new Vector3();
const g1 = new Vector3();
const corners = [new Vector3(), new Vector3(), new Vector3(), new Vector3()];

export class PlaneObject implements DrawableObject<DrawableOf<'plane'>> {
  readonly group = new Group();
  private readonly material: MeshStandardMaterial | MeshBasicMaterial;
  private readonly mesh: Mesh;
  private readonly outline: FatLines;
  private readonly grid: FatLines;
  private readonly label: SceneLabel;

  constructor(private readonly ctx: SceneContext) {
    this.material = surfaceMaterial(0, 0.3, undefined, true);
    this.mesh = new Mesh(ctx.resources.square, this.material);
    this.mesh.frustumCulled = false;
    this.outline = new FatLines(ctx.resources, 2);
    this.grid = new FatLines(ctx.resources, 1);
    this.group.add(this.mesh, this.outline.object, this.grid.object);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  update(d: DrawableOf<'plane'>, ctx: SceneContext): boolean {
    if (!lift(d.normal, n) || !Number.isFinite(d.d)) return false;
    const nn = n.lengthSq();
    if (nn < 1e-20) return false;
    if (d.center) {
      if (!lift(d.center, c)) return false;
    } else c.set(0, 0, 0);
    // Nearest plane point to c: c − ((n•c − d)/|n|²) n.
    foot.copy(c).addScaledVector(n, -(n.dot(c) - d.d) / nn);
    n.normalize();
    const size = d.size !== undefined && Number.isFinite(d.size) && d.size > 0 ? d.size : 6 * ctx.unit;
    const hex = colorHex(d.color, 'surface');
    restyle(this.material, hex, d.opacity ?? 0.3);
    q.setFromUnitVectors(Z, n);
    this.mesh.position.copy(foot);
    this.mesh.quaternion.copy(q);
    this.mesh.scale.set(size, size, 1);

    e1.set(1, 0, 0).applyQuaternion(q);
    e2.set(0, 1, 0).applyQuaternion(q);
    const h = size / 2;
    corners[0].copy(foot).addScaledVector(e1, -h).addScaledVector(e2, -h);
    corners[1].copy(foot).addScaledVector(e1, h).addScaledVector(e2, -h);
    corners[2].copy(foot).addScaledVector(e1, h).addScaledVector(e2, h);
    corners[3].copy(foot).addScaledVector(e1, -h).addScaledVector(e2, h);
    this.outline.style(colorHex(d.color, 'surface'), 1, d.dashed ?? false, ctx.unit);
    this.outline.begin();
    this.outline.polyline(corners, true);
    this.outline.end();

    // A few grid lines on the patch make its tilt readable.
    this.grid.style(hex, 0.45, false, ctx.unit);
    this.grid.begin();
    const steps = 4;
    for (let i = 1; i < steps; i++) {
      const s = -h + (i * size) / steps;
      g0.copy(foot).addScaledVector(e1, s).addScaledVector(e2, -h);
      g1.copy(foot).addScaledVector(e1, s).addScaledVector(e2, h);
      this.grid.push(g0, g1);
      g0.copy(foot).addScaledVector(e2, s).addScaledVector(e1, -h);
      g1.copy(foot).addScaledVector(e2, s).addScaledVector(e1, h);
      this.grid.push(g0, g1);
    }
    this.grid.end();
    this.label.set(d.label, textCss(d.color, 'surface'), corners[2]);
    return true;
  }

  dispose(): void {
    this.ctx.resources.retire(this.material);
    this.outline.dispose();
    this.grid.dispose();
    this.label.dispose();
  }
}
