/**
 * `polygon`: a translucent filled planar polygon (triangulated with earcut in its own plane, so
 * a vertex dragged into a non-convex shape still fills correctly) and its outline.
 */
import { Color, Group, Mesh, ShapeUtils, Vector2, Vector3 } from 'three';
import type { MeshBasicMaterial, MeshStandardMaterial } from 'three';
import type { Vec } from '../../core/types';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift, perpendicular } from '../vec';
import { DynamicMesh } from './dynamic-mesh';
import { FatLines } from './fat-lines';
import { restyle, surfaceMaterial } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const n = new Vector3();
const e1 = new Vector3();
const e2 = new Vector3();
const c = new Vector3();
const col = new Color();

/** Reads `vertices` into `pts` (reusing its vectors); false if any is not finite. */
export function readVertices(vertices: readonly Vec[], pts: Vector3[]): boolean {
  for (let i = 0; i < vertices.length; i++) {
    if (!pts[i]) pts[i] = new Vector3();
    if (!lift(vertices[i], pts[i])) return false;
  }
  return true;
}

/** Newell's normal of the polygon (unnormalized; zero when degenerate). */
export function newellNormal(pts: readonly Vector3[], count: number, target: Vector3): Vector3 {
  target.set(0, 0, 0);
  for (let i = 0; i < count; i++) {
    const p = pts[i];
    const q = pts[(i + 1) % count];
    target.x += (p.y - q.y) * (p.z + q.z);
    target.y += (p.z - q.z) * (p.x + q.x);
    target.z += (p.x - q.x) * (p.y + q.y);
  }
  return target;
}

/**
 * True when the polygon (2D, `count` vertices) is convex and simple: every turn the same way
 * (straight ones allowed) and one full turn in all. Fan triangulation is then exact.
 */
export function convex(pts: readonly Vector2[], count: number): boolean {
  if (count < 3) return false;
  let sign = 0;
  let turning = 0;
  for (let i = 0; i < count; i++) {
    const a = pts[(i + count - 1) % count];
    const b = pts[i];
    const c = pts[(i + 1) % count];
    const ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    const cr = ux * vy - uy * vx;
    const dt = ux * vx + uy * vy;
    if (ux * ux + uy * uy === 0 || vx * vx + vy * vy === 0) return false; // repeated vertex
    const scale = Math.hypot(ux, uy) * Math.hypot(vx, vy);
    if (Math.abs(cr) <= 1e-12 * scale) {
      if (dt < 0) return false; // the boundary doubles back
      continue;
    }
    const s = cr > 0 ? 1 : -1;
    if (sign === 0) sign = s;
    else if (s !== sign) return false;
    turning += Math.atan2(cr, dt);
  }
  return sign !== 0 && Math.abs(Math.abs(turning) - 2 * Math.PI) < 1e-6;
}

export class PolygonObject implements DrawableObject<DrawableOf<'polygon'>> {
  readonly group = new Group();
  private readonly fill = new DynamicMesh();
  private readonly material: MeshStandardMaterial | MeshBasicMaterial;
  private readonly mesh: Mesh;
  private readonly outline: FatLines;
  private readonly label: SceneLabel;
  private readonly pts: Vector3[] = [];
  private readonly flat: Vector2[] = [];

  constructor(private readonly ctx: SceneContext) {
    this.material = surfaceMaterial(0, 0.25, undefined, false);
    this.mesh = new Mesh(this.fill.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.fill.onReplace = (g) => (this.mesh.geometry = g);
    this.outline = new FatLines(ctx.resources, 2);
    this.group.add(this.mesh, this.outline.object);
    this.label = new SceneLabel(ctx.labels, this.group);
  }

  update(d: DrawableOf<'polygon'>, ctx: SceneContext): boolean {
    const count = d.vertices.length;
    if (count < 2 || !readVertices(d.vertices, this.pts)) return false;
    const hex = colorHex(d.color, 'surface');
    restyle(this.material, hex, d.opacity ?? 0.28);
    this.outline.style(hex, 1, d.dashed ?? false, ctx.unit);
    this.outline.begin();
    this.outline.polyline(this.pts, true, count);
    this.outline.end();

    this.fill.begin();
    newellNormal(this.pts, count, n);
    if (count >= 3 && n.lengthSq() > 1e-20) {
      n.normalize();
      perpendicular(n, e1);
      e2.crossVectors(n, e1);
      for (let i = 0; i < count; i++) {
        if (!this.flat[i]) this.flat[i] = new Vector2();
        this.flat[i].set(this.pts[i].dot(e1), this.pts[i].dot(e2));
      }
      this.flat.length = count;
      col.setHex(hex);
      if (convex(this.flat, count)) {
        // The usual case (and every drag step of it): a fan, no allocation.
        for (let k = 1; k + 1 < count; k++) this.fill.triangle(this.pts[0], this.pts[k], this.pts[k + 1], n, col);
      } else {
        for (const [i, j, k] of ShapeUtils.triangulateShape(this.flat, [])) {
          this.fill.triangle(this.pts[i], this.pts[j], this.pts[k], n, col);
        }
      }
    }
    this.fill.end();
    this.mesh.visible = this.fill.vertexCount > 0;

    c.set(0, 0, 0);
    for (let i = 0; i < count; i++) c.add(this.pts[i]);
    this.label.set(d.label, textCss(d.color, 'surface'), c.divideScalar(count));
    return true;
  }

  dispose(): void {
    this.fill.dispose();
    this.ctx.resources.retire(this.material);
    this.outline.dispose();
    this.label.dispose();
  }
}
