/**
 * `segment` (from–to) and `line` (an infinite line, or a ray when `ray`, clipped to the box
 * |x|, |y|, |z| ≤ lineExtent so it reaches the edge of the view).
 */
import { Group, Vector3 } from 'three';
import { colorHex, textCss } from '../palette';
import { SceneLabel } from '../labels/label-manager';
import { lift } from '../vec';
import { FatLines } from './fat-lines';
import type { DrawableObject, DrawableOf, SceneContext } from './types';

const a = new Vector3();
const b = new Vector3();
const o = new Vector3();
const v = new Vector3();
const mid = new Vector3();

/**
 * The parameter interval [t0, t1] of `origin + t·direction` inside the cube of half-size
 * `extent` around the origin (t0 ≥ 0 for a ray), or null when the line misses it.
 */
export function clipLine(origin: Vector3, direction: Vector3, extent: number, ray: boolean): [number, number] | null {
  let t0 = ray ? 0 : -Infinity;
  let t1 = Infinity;
  const os = [origin.x, origin.y, origin.z];
  const ds = [direction.x, direction.y, direction.z];
  for (let i = 0; i < 3; i++) {
    if (Math.abs(ds[i]) < 1e-12) {
      if (Math.abs(os[i]) > extent) return null;
      continue;
    }
    let lo = (-extent - os[i]) / ds[i];
    let hi = (extent - os[i]) / ds[i];
    if (lo > hi) [lo, hi] = [hi, lo];
    t0 = Math.max(t0, lo);
    t1 = Math.min(t1, hi);
  }
  return t0 < t1 && Number.isFinite(t0) && Number.isFinite(t1) ? [t0, t1] : null;
}

export class SegmentObject implements DrawableObject<DrawableOf<'segment'>> {
  readonly group = new Group();
  private readonly lines: FatLines;
  private readonly label: SceneLabel;
  constructor(ctx: SceneContext) {
    this.lines = new FatLines(ctx.resources, 2.5);
    this.group.add(this.lines.object);
    this.label = new SceneLabel(ctx.labels, this.group);
  }
  update(d: DrawableOf<'segment'>, ctx: SceneContext): boolean {
    if (!lift(d.from, a) || !lift(d.to, b)) return false;
    this.lines.style(colorHex(d.color, 'helper'), d.opacity ?? 1, d.dashed ?? false, ctx.unit);
    this.lines.begin();
    this.lines.push(a, b);
    this.lines.end();
    this.label.set(d.label, textCss(d.color, 'helper'), mid.addVectors(a, b).multiplyScalar(0.5));
    return true;
  }
  dispose(): void {
    this.lines.dispose();
    this.label.dispose();
  }
}

export class LineObject implements DrawableObject<DrawableOf<'line'>> {
  readonly group = new Group();
  private readonly lines: FatLines;
  private readonly label: SceneLabel;
  constructor(ctx: SceneContext) {
    this.lines = new FatLines(ctx.resources, 2);
    this.group.add(this.lines.object);
    this.label = new SceneLabel(ctx.labels, this.group);
  }
  update(d: DrawableOf<'line'>, ctx: SceneContext): boolean {
    if (!lift(d.origin, o) || !lift(d.direction, v) || v.lengthSq() < 1e-24) return false;
    // Clip around the origin, but always far enough to reach past the line's own origin.
    const extent = Math.max(ctx.lineExtent, Math.abs(o.x) + ctx.unit, Math.abs(o.y) + ctx.unit, Math.abs(o.z) + ctx.unit);
    const range = clipLine(o, v, extent, d.ray ?? false);
    if (!range) return false;
    a.copy(o).addScaledVector(v, range[0]);
    b.copy(o).addScaledVector(v, range[1]);
    this.lines.style(colorHex(d.color, 'helper'), d.opacity ?? 1, d.dashed ?? false, ctx.unit);
    this.lines.begin();
    this.lines.push(a, b);
    this.lines.end();
    // The label sits a little along the direction from the origin (inside the view).
    const t = Math.min(range[1], Math.max(range[0], 0) + (2 * ctx.unit) / v.length());
    this.label.set(d.label, textCss(d.color, 'helper'), mid.copy(o).addScaledVector(v, t));
    return true;
  }
  dispose(): void {
    this.lines.dispose();
    this.label.dispose();
  }
}
