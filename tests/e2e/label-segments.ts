/**
 * The browser tests' own view of what lies across a label: the demo's arrows, segments, lines
 * and rays (from window.vectorLab.debug.drawables()) projected to the screen with the camera the
 * page reports (debug.camera()), independently of the scene's code — and how much of each runs
 * inside a label's box. Default world only (right-handed, y up: math coordinates are three.js
 * coordinates), and demos whose length unit is 1 (lines are drawn out to a cube of half-size 25).
 * {@link projectionError} checks the projection against the handles' screen positions.
 */
import { PerspectiveCamera, Vector3, Vector4 } from 'three';

/** The view's vertical field of view (src/scene/view.ts). */
const FOV = 42;
/** Half-size of the cube lines and rays are drawn in, for a demo of unit 1 (src/scene/view.ts, objects/segment.ts). */
const LINE_EXTENT = 25;

/** A segment on screen (viewport CSS px), with the drawable it belongs to. */
export interface ScreenSegment {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
  /** The drawable's key, and the label it carries (the text the label shows), if any. */
  readonly key: string;
  readonly label?: string;
}

export interface CameraState {
  readonly position: number[];
  readonly target: number[];
  readonly up: number[];
}

export interface CanvasRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

type Tuple = readonly number[];
interface DrawableLike {
  readonly kind: string;
  readonly key?: string;
  readonly label?: string;
  readonly from?: Tuple;
  readonly to?: Tuple;
  readonly origin?: Tuple;
  readonly direction?: Tuple;
  readonly ray?: boolean;
}

const v3 = (t: Tuple) => new Vector3(t[0], t[1], t.length > 2 ? t[2] : 0);

/** A camera like the page's. */
export function cameraOf(c: CameraState, canvas: CanvasRect): PerspectiveCamera {
  const cam = new PerspectiveCamera(FOV, canvas.width / canvas.height, 0.001, 1e5);
  cam.position.fromArray(c.position);
  cam.up.fromArray(c.up);
  cam.lookAt(v3(c.target));
  cam.updateMatrixWorld();
  cam.updateProjectionMatrix();
  return cam;
}

/** Math point → viewport CSS px (no clipping). */
export function toScreen(p: Vector3, cam: PerspectiveCamera, canvas: CanvasRect): { x: number; y: number } {
  const v = p.clone().project(cam);
  return { x: canvas.x + ((v.x + 1) / 2) * canvas.width, y: canvas.y + ((1 - v.y) / 2) * canvas.height };
}

/** The arrows, segments and lines of `drawables` on screen (clipped to the space in front of the camera). */
export function screenSegments(drawables: readonly DrawableLike[], camera: CameraState, canvas: CanvasRect): ScreenSegment[] {
  const cam = cameraOf(camera, canvas);
  const m = cam.projectionMatrix.clone().multiply(cam.matrixWorldInverse);
  const out: ScreenSegment[] = [];
  const push = (d: DrawableLike, p: Vector3, q: Vector3) => {
    let a = new Vector4(p.x, p.y, p.z, 1).applyMatrix4(m);
    let b = new Vector4(q.x, q.y, q.z, 1).applyMatrix4(m);
    // Keep what is in front of the camera (w > a small epsilon).
    const eps = 1e-3;
    if (a.w < eps && b.w < eps) return;
    if (a.w < eps) a = a.clone().lerp(b, (eps - a.w) / (b.w - a.w));
    if (b.w < eps) b = b.clone().lerp(a, (eps - b.w) / (a.w - b.w));
    const sx = (v: Vector4) => canvas.x + ((v.x / v.w + 1) / 2) * canvas.width;
    const sy = (v: Vector4) => canvas.y + ((1 - v.y / v.w) / 2) * canvas.height;
    out.push({ x0: sx(a), y0: sy(a), x1: sx(b), y1: sy(b), key: d.key ?? d.kind, label: d.label });
  };
  for (const d of drawables) {
    if ((d.kind === 'arrow' || d.kind === 'segment') && d.from && d.to) push(d, v3(d.from), v3(d.to));
    if (d.kind === 'line' && d.origin && d.direction) {
      const o = v3(d.origin);
      const dir = v3(d.direction);
      const extent = Math.max(LINE_EXTENT, Math.abs(o.x) + 1, Math.abs(o.y) + 1, Math.abs(o.z) + 1);
      let t0 = d.ray ? 0 : -Infinity;
      let t1 = Infinity;
      for (const k of ['x', 'y', 'z'] as const) {
        if (Math.abs(dir[k]) < 1e-12) continue;
        const lo = (-extent - o[k]) / dir[k];
        const hi = (extent - o[k]) / dir[k];
        t0 = Math.max(t0, Math.min(lo, hi));
        t1 = Math.min(t1, Math.max(lo, hi));
      }
      if (t0 < t1) push(d, o.clone().addScaledVector(dir, t0), o.clone().addScaledVector(dir, t1));
    }
  }
  return out;
}

/** The length of segment s inside the box (x, y, w, h) shrunk by `inset` px on every side (Liang–Barsky). */
export function lengthInside(s: ScreenSegment, box: CanvasRect, inset = 1): number {
  const bx = box.x + inset;
  const by = box.y + inset;
  const bw = box.width - 2 * inset;
  const bh = box.height - 2 * inset;
  if (bw <= 0 || bh <= 0) return 0;
  const dx = s.x1 - s.x0;
  const dy = s.y1 - s.y0;
  let t0 = 0;
  let t1 = 1;
  const sides: [number, number][] = [[-dx, s.x0 - bx], [dx, bx + bw - s.x0], [-dy, s.y0 - by], [dy, by + bh - s.y0]];
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return 0;
      continue;
    }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t);
    else t1 = Math.min(t1, t);
    if (t0 > t1) return 0;
  }
  return (t1 - t0) * Math.hypot(dx, dy);
}

/** The largest distance (px) between where `points` (math) project and where the page says they are. */
export function projectionError(points: readonly { at: Tuple; x: number; y: number }[], camera: CameraState, canvas: CanvasRect): number {
  const cam = cameraOf(camera, canvas);
  let worst = 0;
  for (const p of points) {
    const s = toScreen(v3(p.at), cam, canvas);
    worst = Math.max(worst, Math.hypot(s.x - p.x, s.y - p.y));
  }
  return worst;
}
