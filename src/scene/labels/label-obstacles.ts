/**
 * The picture's segments that labels keep off (label-layout.ts), projected to the screen before
 * each frame: arrow shafts (tail to tip), segments, lines and rays (clipped to the same box the
 * scene draws them in), polygon and polyhedron edges, parallelepiped edges, angle arcs (as a few
 * chords), right-angle marks and a demo's own axis triads. Every segment is clipped to the
 * camera's near plane, so one running behind the camera still projects to what is seen of it.
 *
 * Left out on purpose: planes, spheres and other surfaces (a label may sit on a surface, it
 * names it), points (a handle is a disc the layout avoids already; other dots are small), and the
 * world axes and grid, which run through every picture.
 *
 * Faint or dashed helpers weigh less than solid lines and arrows: when a label cannot avoid
 * everything, it rather covers a construction line than an arrow.
 *
 * No allocation per frame: a flat array grown by doubling, scratch vectors and one matrix.
 */
import { Matrix4, Vector3, type Camera } from 'three';
import type { Vec } from '../../core/types';
import type { Drawable } from '../drawables';
import { lift } from '../vec';

/** The weight of a faint (opacity < {@link FAINT_OPACITY}) or dashed segment; solid ones weigh 1. */
export const FAINT_WEIGHT = 0.5;
const FAINT_OPACITY = 0.6;
/** An angle arc is counted as this many chords per half turn (it is small on screen). */
const ARC_CHORDS = 8;
/** The default arc radius of an angle mark, in units (as objects/marks.ts draws it). */
const ANGLE_RADIUS = 0.6;

const a = new Vector3();
const b = new Vector3();
const c = new Vector3();
const u = new Vector3();
const v = new Vector3();
const w = new Vector3();

/** What the projection needs of the view. */
export interface ObstacleContext {
  /** The view's length unit (math units). */
  readonly unit: number;
  /** Half-size of the box lines and rays are clipped to. */
  readonly lineExtent: number;
}

/** The drawables' segments on screen: flat (x0, y0, x1, y1, weight), CSS px, canvas coordinates, y down. */
export class SegmentObstacles {
  /** The segments: {@link count} quintuples (the array may be longer). */
  flat = new Float64Array(5 * 64);
  count = 0;
  private readonly m = new Matrix4();
  private width = 1;
  private height = 1;
  private weight = 1;
  /** Clip coordinates of the two ends being projected. */
  private readonly ca = [0, 0, 0, 0];
  private readonly cb = [0, 0, 0, 0];

  /**
   * Projects the segments of `drawables` (math coordinates, under `root`, the display mapping)
   * for `camera` (world matrices current) onto a `width × height` CSS px canvas.
   */
  update(drawables: readonly Drawable[], ctx: ObstacleContext, root: Matrix4, camera: Camera, width: number, height: number): void {
    this.count = 0;
    this.width = width;
    this.height = height;
    this.m.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).multiply(root);
    for (let i = 0; i < drawables.length; i++) {
      const d = drawables[i];
      if (!d) continue;
      try {
        this.add(d, ctx);
      } catch {
        // A malformed drawable (the scene hides it) has no segments.
      }
    }
  }

  /** Adds the segments of one drawable. */
  private add(d: Drawable, ctx: ObstacleContext): void {
    this.weight = d.dashed || (d.opacity !== undefined && d.opacity < FAINT_OPACITY) ? FAINT_WEIGHT : 1;
    switch (d.kind) {
      case 'arrow':
      case 'segment':
        if (lift(d.from, a) && lift(d.to, b)) this.segment(a, b);
        break;
      case 'line':
        this.line(d.origin, d.direction, d.ray ?? false, ctx);
        break;
      case 'polygon':
        this.loop(d.vertices);
        break;
      case 'polyhedron':
        this.edges(d.vertices, d.faces);
        break;
      case 'parallelepiped':
        this.box(d.origin, d.u, d.v, d.w);
        break;
      case 'axes':
        if (!lift(d.origin, a)) break;
        if (lift(d.x, b)) this.segment(a, b.add(a));
        if (lift(d.y, b)) this.segment(a, b.add(a));
        if (lift(d.z, b)) this.segment(a, b.add(a));
        break;
      case 'right-angle':
        this.rightAngle(d.at, d.u, d.v, d.size, ctx);
        break;
      case 'angle':
        this.arc(d.at, d.u, d.v, d.radius, ctx);
        break;
      default:
        break;
    }
  }

  /** A line or ray, clipped to the cube the scene draws it in (see objects/segment.ts). */
  private line(origin: Vec, direction: Vec, ray: boolean, ctx: ObstacleContext): void {
    if (!lift(origin, c) || !lift(direction, u) || u.lengthSq() < 1e-24) return;
    const extent = Math.max(ctx.lineExtent, Math.abs(c.x) + ctx.unit, Math.abs(c.y) + ctx.unit, Math.abs(c.z) + ctx.unit);
    let t0 = ray ? 0 : -Infinity;
    let t1 = Infinity;
    for (let i = 0; i < 3; i++) {
      const o = c.getComponent(i);
      const s = u.getComponent(i);
      if (Math.abs(s) < 1e-12) {
        if (Math.abs(o) > extent) return;
        continue;
      }
      const lo = (-extent - o) / s;
      const hi = (extent - o) / s;
      t0 = Math.max(t0, Math.min(lo, hi));
      t1 = Math.min(t1, Math.max(lo, hi));
    }
    if (!(t0 < t1) || !Number.isFinite(t0) || !Number.isFinite(t1)) return;
    this.segment(a.copy(c).addScaledVector(u, t0), b.copy(c).addScaledVector(u, t1));
  }

  /** A closed polygon's edges. */
  private loop(vertices: readonly Vec[]): void {
    if (!Array.isArray(vertices) || vertices.length < 2) return;
    for (let i = 0; i < vertices.length; i++) {
      if (lift(vertices[i], a) && lift(vertices[(i + 1) % vertices.length], b)) this.segment(a, b);
    }
  }

  /** A polyhedron's edges, each once (faces wind consistently: a shared edge runs both ways). */
  private edges(vertices: readonly Vec[], faces: readonly (readonly number[])[]): void {
    if (!Array.isArray(vertices) || !Array.isArray(faces)) return;
    for (const f of faces) {
      if (!Array.isArray(f)) continue;
      for (let i = 0; i < f.length; i++) {
        const p = f[i];
        const q = f[(i + 1) % f.length];
        if (p < q && lift(vertices[p], a) && lift(vertices[q], b)) this.segment(a, b);
      }
    }
  }

  /** The twelve edges of the parallelepiped spanned by e1, e2, e3 at `origin`. */
  private box(origin: Vec, e1: Vec, e2: Vec, e3: Vec): void {
    if (!lift(origin, c) || !lift(e1, u) || !lift(e2, v) || !lift(e3, w)) return;
    for (let k = 0; k < 3; k++) {
      const along = k === 0 ? u : k === 1 ? v : w;
      const s = k === 0 ? v : k === 1 ? w : u;
      const t = k === 0 ? w : k === 1 ? u : v;
      for (let corner = 0; corner < 4; corner++) {
        a.copy(c);
        if (corner & 1) a.add(s);
        if (corner & 2) a.add(t);
        this.segment(a, b.copy(a).add(along));
      }
    }
  }

  /** A right-angle mark's two short sides (as objects/marks.ts draws them). */
  private rightAngle(at: Vec, du: Vec, dv: Vec, size: number | undefined, ctx: ObstacleContext): void {
    if (!lift(at, c) || !lift(du, u) || !lift(dv, v) || u.lengthSq() < 1e-20 || v.lengthSq() < 1e-20) return;
    const s = size !== undefined && Number.isFinite(size) && size > 0 ? size : 0.28 * ctx.unit;
    u.normalize().multiplyScalar(s);
    v.normalize().multiplyScalar(s);
    a.copy(c).add(u);
    b.copy(a).add(v);
    this.segment(a, b);
    a.copy(c).add(v);
    this.segment(b, a);
  }

  /** An angle's arc from u toward v at radius r, as chords. */
  private arc(at: Vec, du: Vec, dv: Vec, radius: number | undefined, ctx: ObstacleContext): void {
    if (!lift(at, c) || !lift(du, u) || !lift(dv, v) || u.lengthSq() < 1e-20 || v.lengthSq() < 1e-20) return;
    const r = radius !== undefined && Number.isFinite(radius) && radius > 0 ? radius : ANGLE_RADIUS * ctx.unit;
    u.normalize();
    v.normalize();
    const cos = Math.min(1, Math.max(-1, u.dot(v)));
    const theta = Math.acos(cos);
    w.copy(v).addScaledVector(u, -cos);
    if (w.lengthSq() < 1e-16) return; // a straight or zero angle: no opening to keep clear
    w.normalize();
    const steps = Math.max(2, Math.ceil((ARC_CHORDS * theta) / Math.PI));
    a.copy(c).addScaledVector(u, r);
    for (let i = 1; i <= steps; i++) {
      const phi = (theta * i) / steps;
      b.copy(c).addScaledVector(u, r * Math.cos(phi)).addScaledVector(w, r * Math.sin(phi));
      this.segment(a, b);
      a.copy(b);
    }
  }

  /** Projects the segment p–q (math coordinates), clipped to the near plane, and appends it. */
  private segment(p: Vector3, q: Vector3): void {
    const A = this.ca;
    const B = this.cb;
    this.clip(p, A);
    this.clip(q, B);
    // In front of the near plane: z + w ≥ 0 in clip space.
    const da = A[2] + A[3];
    const db = B[2] + B[3];
    if (da < 0 && db < 0) return;
    if (da < 0 || db < 0) {
      const t = da / (da - db);
      const from = da < 0 ? A : B;
      for (let i = 0; i < 4; i++) from[i] = A[i] + (B[i] - A[i]) * t;
    }
    if (!(A[3] > 0 && B[3] > 0)) return;
    let n = this.count * 5;
    if (n + 5 > this.flat.length) {
      const grown = new Float64Array(this.flat.length * 2);
      grown.set(this.flat);
      this.flat = grown;
    }
    const f = this.flat;
    f[n++] = ((A[0] / A[3] + 1) / 2) * this.width;
    f[n++] = ((1 - A[1] / A[3]) / 2) * this.height;
    f[n++] = ((B[0] / B[3] + 1) / 2) * this.width;
    f[n++] = ((1 - B[1] / B[3]) / 2) * this.height;
    f[n] = this.weight;
    this.count++;
  }

  /** Clip coordinates (x, y, z, w) of the math point p. */
  private clip(p: Vector3, out: number[]): void {
    const e = this.m.elements;
    out[0] = e[0] * p.x + e[4] * p.y + e[8] * p.z + e[12];
    out[1] = e[1] * p.x + e[5] * p.y + e[9] * p.z + e[13];
    out[2] = e[2] * p.x + e[6] * p.y + e[10] * p.z + e[14];
    out[3] = e[3] * p.x + e[7] * p.y + e[11] * p.z + e[15];
  }
}
