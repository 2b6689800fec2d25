/**
 * `right-angle` (a small square corner between directions u and v at `at`) and `angle` (an arc
 * from u to v with a faint filled sector and an optional label at its middle).
 */
import { Color, DoubleSide, Group, Mesh, MeshBasicMaterial, Vector3 } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift, perpendicular } from '../vec';
import { DynamicMesh } from './dynamic-mesh';
import { FatLines } from './fat-lines';
import { SINGLE_PASS } from './materials';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const at = new Vector3();
const u = new Vector3();
const v = new Vector3();
const w = new Vector3();
const n = new Vector3();
const p0 = new Vector3();
const p1 = new Vector3();
const p2 = new Vector3();
const col = new Color();

/** Reads at, u, v and normalizes u and v; false when not finite or either is zero. */
function readFrame(d: { at: readonly number[]; u: readonly number[]; v: readonly number[] }): boolean {
  if (!lift(d.at, at) || !lift(d.u, u) || !lift(d.v, v)) return false;
  if (u.lengthSq() < 1e-20 || v.lengthSq() < 1e-20) return false;
  u.normalize();
  v.normalize();
  return true;
}

export class RightAngleObject implements DrawableObject<DrawableOf<'right-angle'>> {
  readonly group = new Group();
  private readonly lines: FatLines;
  constructor(ctx: SceneContext) {
    this.lines = new FatLines(ctx.resources, 1.75);
    this.group.add(this.lines.object);
  }
  update(d: DrawableOf<'right-angle'>, ctx: SceneContext): boolean {
    if (!readFrame(d)) return false;
    if (n.crossVectors(u, v).lengthSq() < 1e-12) return false;
    const s = d.size !== undefined && Number.isFinite(d.size) && d.size > 0 ? d.size : 0.28 * ctx.unit;
    p0.copy(at).addScaledVector(u, s);
    p1.copy(p0).addScaledVector(v, s);
    p2.copy(at).addScaledVector(v, s);
    this.lines.style(colorHex(d.color, 'helper'), d.opacity ?? 1, d.dashed ?? false, ctx.unit);
    this.lines.begin();
    this.lines.push(p0, p1);
    this.lines.push(p1, p2);
    this.lines.end();
    return true;
  }
  dispose(): void {
    this.lines.dispose();
  }
}

const SEGMENTS = 40;

export class AngleObject implements DrawableObject<DrawableOf<'angle'>> {
  readonly group = new Group();
  private readonly arc: FatLines;
  private readonly sector = new DynamicMesh();
  private readonly material = new MeshBasicMaterial({ transparent: true, opacity: 0.16, side: DoubleSide, forceSinglePass: SINGLE_PASS, depthWrite: false });
  private readonly label: SceneLabel;

  constructor(private readonly ctx: SceneContext) {
    this.arc = new FatLines(ctx.resources, 2);
    const mesh = new Mesh(this.sector.geometry, this.material);
    mesh.frustumCulled = false;
    this.sector.onReplace = (g) => (mesh.geometry = g);
    this.group.add(mesh, this.arc.object);
    this.label = new SceneLabel(ctx.labels, this.group, true);
    // Out through the angle's opening, clear of the arc and of the two sides.
    this.label.slide = true;
  }

  update(d: DrawableOf<'angle'>, ctx: SceneContext): boolean {
    if (!readFrame(d)) return false;
    const r = d.radius !== undefined && Number.isFinite(d.radius) && d.radius > 0 ? d.radius : 0.6 * ctx.unit;
    const cos = Math.min(1, Math.max(-1, u.dot(v)));
    const theta = Math.acos(cos);
    // w: the unit direction perpendicular to u in the plane of u and v, toward v.
    w.copy(v).addScaledVector(u, -cos);
    if (w.lengthSq() < 1e-16) perpendicular(u, w);
    else w.normalize();
    n.crossVectors(u, w);
    const hex = colorHex(d.color, 'helper');
    this.arc.style(hex, d.opacity ?? 1, d.dashed ?? false, ctx.unit);
    this.material.color.setHex(hex);
    col.setHex(hex);
    this.arc.begin();
    this.sector.begin();
    const steps = Math.max(2, Math.ceil((SEGMENTS * theta) / Math.PI));
    p0.copy(at).addScaledVector(u, r);
    for (let i = 1; i <= steps; i++) {
      const phi = (theta * i) / steps;
      p1.copy(at).addScaledVector(u, r * Math.cos(phi)).addScaledVector(w, r * Math.sin(phi));
      this.arc.push(p0, p1);
      this.sector.triangle(at, p0, p1, n, col);
      p0.copy(p1);
    }
    this.arc.end();
    this.sector.end();
    const half = theta / 2;
    p2.copy(at).addScaledVector(u, 1.45 * r * Math.cos(half)).addScaledVector(w, 1.45 * r * Math.sin(half));
    this.label.set(d.label, textCss(d.color, 'helper'), p2, 6, at);
    return theta > 1e-9;
  }

  dispose(): void {
    this.arc.dispose();
    this.sector.dispose();
    this.ctx.resources.retire(this.material);
    this.label.dispose();
  }
}
