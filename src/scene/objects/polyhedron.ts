/**
 * `polyhedron` (vertices + faces, per-face colours) and `parallelepiped` (spanned by u, v, w):
 * translucent lit faces (fan-triangulated, convex faces; back faces drawn before front faces)
 * and their edges.
 */
import { BackSide, Color, FrontSide, Group, Mesh, Vector3 } from 'three';
import type { MeshStandardMaterial, MeshBasicMaterial } from 'three';
import type { Vec3 } from '../../core/types';
import type { ColorName } from '../drawables';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { DynamicMesh } from './dynamic-mesh';
import { FatLines } from './fat-lines';
import { surfaceMaterial, restyle } from './materials';
import { newellNormal, readVertices } from './polygon';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const n = new Vector3();
const c = new Vector3();
const col = new Color();
const o = new Vector3();
const u = new Vector3();
const v = new Vector3();
const w = new Vector3();

/** The eight corners' faces of a parallelepiped (corner i = o + bit0·u + bit1·v + bit2·w). */
const BOX_FACES: readonly (readonly number[])[] = [
  [0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5],
];

class SolidShape {
  readonly group = new Group();
  private readonly fill = new DynamicMesh();
  private readonly back: MeshStandardMaterial | MeshBasicMaterial;
  private readonly front: MeshStandardMaterial | MeshBasicMaterial;
  private readonly edges: FatLines;
  private readonly label: SceneLabel;
  private readonly edgeSeen = new Set<number>();
  private readonly facePts: Vector3[] = [];

  constructor(private readonly ctx: SceneContext) {
    this.back = surfaceMaterial(0xffffff, 0.3, BackSide);
    this.front = surfaceMaterial(0xffffff, 0.3, FrontSide);
    this.back.vertexColors = this.front.vertexColors = true;
    const backMesh = new Mesh(this.fill.geometry, this.back);
    const frontMesh = new Mesh(this.fill.geometry, this.front);
    backMesh.renderOrder = 1;
    frontMesh.renderOrder = 2;
    backMesh.frustumCulled = frontMesh.frustumCulled = false;
    this.fill.onReplace = (g) => {
      backMesh.geometry = g;
      frontMesh.geometry = g;
    };
    this.edges = new FatLines(ctx.resources, 2);
    this.group.add(backMesh, frontMesh, this.edges.object);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  set(
    pts: readonly Vector3[], count: number, faces: readonly (readonly number[])[],
    color: ColorName | undefined, faceColors: readonly (ColorName | undefined)[] | undefined,
    opacity: number | undefined, label: string | undefined, dashed: boolean, ctx: SceneContext,
  ): void {
    const op = opacity ?? 0.32;
    restyle(this.back, 0xffffff, op * 0.7);
    restyle(this.front, 0xffffff, op);
    this.fill.begin();
    this.edges.style(colorHex(color, 'surface'), 1, dashed, ctx.unit);
    this.edges.begin();
    this.edgeSeen.clear();
    for (let f = 0; f < faces.length; f++) {
      const face = faces[f];
      let ok = face.length >= 2;
      for (let k = 0; k < face.length && ok; k++) ok = Number.isInteger(face[k]) && face[k] >= 0 && face[k] < count;
      if (!ok) continue;
      for (let k = 0; k < face.length; k++) {
        const i = face[k];
        const j = face[(k + 1) % face.length];
        const key = Math.min(i, j) * 65536 + Math.max(i, j);
        if (!this.edgeSeen.has(key)) {
          this.edgeSeen.add(key);
          this.edges.push(pts[i], pts[j]);
        }
      }
      if (face.length < 3) continue;
      for (let k = 0; k < face.length; k++) this.facePts[k] = pts[face[k]];
      newellNormal(this.facePts, face.length, n);
      if (n.lengthSq() < 1e-20) continue;
      n.normalize();
      col.setHex(colorHex(faceColors?.[f] ?? color, 'surface'));
      for (let k = 1; k + 1 < face.length; k++) this.fill.triangle(pts[face[0]], pts[face[k]], pts[face[k + 1]], n, col);
    }
    this.fill.end();
    this.edges.end();
    c.set(0, 0, 0);
    for (let i = 0; i < count; i++) c.add(pts[i]);
    this.label.set(label, textCss(color, 'surface'), c.divideScalar(Math.max(1, count)));
  }

  dispose(): void {
    this.fill.dispose();
    this.ctx.resources.retire(this.back);
    this.ctx.resources.retire(this.front);
    this.edges.dispose();
    this.label.dispose();
  }
}

export class PolyhedronObject implements DrawableObject<DrawableOf<'polyhedron'>> {
  private readonly shape: SolidShape;
  private readonly pts: Vector3[] = [];
  get group() {
    return this.shape.group;
  }
  constructor(ctx: SceneContext) {
    this.shape = new SolidShape(ctx);
  }
  update(d: DrawableOf<'polyhedron'>, ctx: SceneContext): boolean {
    if (!readVertices(d.vertices, this.pts)) return false;
    this.shape.set(this.pts, d.vertices.length, d.faces, d.color, d.faceColors, d.opacity, d.label, d.dashed ?? false, ctx);
    return true;
  }
  dispose(): void {
    this.shape.dispose();
  }
}

export class ParallelepipedObject implements DrawableObject<DrawableOf<'parallelepiped'>> {
  private readonly shape: SolidShape;
  private readonly pts = Array.from({ length: 8 }, () => new Vector3());
  get group() {
    return this.shape.group;
  }
  constructor(ctx: SceneContext) {
    this.shape = new SolidShape(ctx);
  }
  update(d: DrawableOf<'parallelepiped'>, ctx: SceneContext): boolean {
    const ok = lift(d.origin as Vec3, o) && lift(d.u, u) && lift(d.v, v) && lift(d.w, w);
    if (!ok) return false;
    for (let i = 0; i < 8; i++) {
      const p = this.pts[i].copy(o);
      if (i & 1) p.add(u);
      if (i & 2) p.add(v);
      if (i & 4) p.add(w);
    }
    this.shape.set(this.pts, 8, BOX_FACES, d.color, undefined, d.opacity, d.label, d.dashed ?? false, ctx);
    return true;
  }
  dispose(): void {
    this.shape.dispose();
  }
}
