/** `sphere` and `ellipsoid`: a translucent lit surface (back faces first, then front) with a light wireframe. */
import { BackSide, FrontSide, Group, LineBasicMaterial, LineSegments, Mesh, Vector3 } from 'three';
import type { MeshStandardMaterial, MeshBasicMaterial } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { restyle, surfaceMaterial } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const c = new Vector3();
const r = new Vector3();
const at = new Vector3();

export class QuadricObject implements DrawableObject<DrawableOf<'sphere'> | DrawableOf<'ellipsoid'>> {
  readonly group = new Group();
  private readonly body = new Group();
  private readonly back: MeshStandardMaterial | MeshBasicMaterial;
  private readonly front: MeshStandardMaterial | MeshBasicMaterial;
  private readonly wireMaterial = new LineBasicMaterial({ transparent: true, opacity: 0.35, depthWrite: false });
  private readonly label: SceneLabel;

  constructor(private readonly ctx: SceneContext) {
    this.back = surfaceMaterial(0, 0.3, BackSide);
    this.front = surfaceMaterial(0, 0.3, FrontSide);
    const backMesh = new Mesh(ctx.resources.sphere, this.back);
    const frontMesh = new Mesh(ctx.resources.sphere, this.front);
    const wire = new LineSegments(ctx.resources.sphereWire, this.wireMaterial);
    backMesh.renderOrder = 1;
    frontMesh.renderOrder = 2;
    for (const o of [backMesh, frontMesh, wire]) o.frustumCulled = false;
    this.body.add(backMesh, frontMesh, wire);
    this.group.add(this.body);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  update(d: DrawableOf<'sphere'> | DrawableOf<'ellipsoid'>): boolean {
    if (!lift(d.center, c)) return false;
    if (d.kind === 'sphere') r.setScalar(d.radius);
    else if (!lift(d.radii, r)) return false;
    if (!(r.x > 0 && r.y > 0 && r.z > 0) || !Number.isFinite(r.x + r.y + r.z)) return false;
    const hex = colorHex(d.color, 'surface');
    const opacity = d.opacity ?? 0.32;
    restyle(this.back, hex, opacity * 0.7);
    restyle(this.front, hex, opacity);
    this.wireMaterial.color.setHex(hex).multiplyScalar(0.55);
    this.body.position.copy(c);
    this.body.scale.copy(r);
    at.set(c.x + r.x * 0.72, c.y + r.y * 0.72, c.z);
    this.label.set(d.label, textCss(d.color, 'surface'), at);
    return true;
  }

  dispose(): void {
    this.ctx.resources.retire(this.back);
    this.ctx.resources.retire(this.front);
    this.ctx.resources.retire(this.wireMaterial);
    this.label.dispose();
  }
}
