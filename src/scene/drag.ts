/**
 * Where a dragged handle goes, in math coordinates (pure; tested in Node).
 *
 * Modes (the lab's documented scheme):
 * - 'view'   (default): the plane through the handle facing the camera;
 * - 'ground' (hold Shift): the horizontal plane through the handle, so its height is kept;
 * - 'x' | 'y' | 'z' (hold the key, or pick it in the toolbar): the line through the handle along that math axis.
 * 2D demos stay in the plane z = 0: 'view', 'ground' and 'z' all mean that plane.
 */
import { Ray, Vector3 } from 'three';

export type DragMode = 'view' | 'ground' | 'x' | 'y' | 'z';

export interface DragFrame {
  readonly dim: 2 | 3;
  /** Index of the math axis shown vertically (1 for y up, 2 for z up; 2 in 2D). */
  readonly upAxis: 0 | 1 | 2;
  /** The camera's viewing direction in math coordinates (unit). */
  readonly viewDir: Vector3;
}

/** Coordinates are kept within ±LIMIT so a grazing drag cannot throw a handle to 1e12. */
export const LIMIT = 1000;

const n = new Vector3();
const w0 = new Vector3();
const axis = new Vector3();

/** The mode a 2D demo really uses for `mode`. */
export function effectiveMode(mode: DragMode, frame: DragFrame): DragMode {
  if (frame.dim === 2 && (mode === 'z' || mode === 'ground' || mode === 'view')) return 'view';
  return mode;
}

function axisVector(i: number, target: Vector3): Vector3 {
  return target.set(i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0);
}

/**
 * The point where `ray` (math coordinates) meets the constraint of `mode` through `anchor`;
 * null when the ray misses it (parallel, or behind the camera).
 */
export function constrainedPoint(ray: Ray, mode: DragMode, anchor: Vector3, frame: DragFrame, target: Vector3): Vector3 | null {
  const m = effectiveMode(mode, frame);
  if (m === 'x' || m === 'y' || m === 'z') {
    axisVector(m === 'x' ? 0 : m === 'y' ? 1 : 2, axis);
    // Closest point of the line anchor + s·axis to the ray origin + t·direction.
    const d = ray.direction;
    w0.subVectors(anchor, ray.origin);
    const b = axis.dot(d);
    const c = d.dot(d);
    const denom = c - b * b; // |axis| = 1
    if (denom < 1e-6 * c) return null;
    const dd = axis.dot(w0);
    const e = d.dot(w0);
    const s = (b * e - c * dd) / denom;
    const t = (e - b * dd) / denom;
    if (t < 0) return null;
    target.copy(anchor).addScaledVector(axis, s);
  } else {
    if (frame.dim === 2) n.set(0, 0, 1);
    else if (m === 'ground') axisVector(frame.upAxis, n);
    else n.copy(frame.viewDir);
    const denom = n.dot(ray.direction);
    if (Math.abs(denom) < 1e-6) return null;
    const t = n.dot(w0.subVectors(anchor, ray.origin)) / denom;
    if (t < 0 || !Number.isFinite(t)) return null;
    ray.at(t, target);
    if (frame.dim === 2) target.z = 0;
  }
  target.set(clamp(target.x), clamp(target.y), clamp(target.z));
  return Number.isFinite(target.x + target.y + target.z) ? target : null;
}

function clamp(x: number): number {
  return Math.max(-LIMIT, Math.min(LIMIT, x));
}

/** Rounds the coordinates the mode moves to multiples of `step` (no-op when step ≤ 0). */
export function snapPoint(p: Vector3, mode: DragMode, step: number, frame: DragFrame): Vector3 {
  if (!(step > 0)) return p;
  const m = effectiveMode(mode, frame);
  const snap = (x: number) => Math.round(x / step) * step;
  const free = [true, true, frame.dim === 3];
  if (m === 'x' || m === 'y' || m === 'z') {
    free.fill(false);
    free[m === 'x' ? 0 : m === 'y' ? 1 : 2] = true;
  } else if (m === 'ground' && frame.dim === 3) {
    free[frame.upAxis] = false;
  }
  if (free[0]) p.x = snap(p.x);
  if (free[1]) p.y = snap(p.y);
  if (free[2]) p.z = snap(p.z);
  return p;
}

/** Rounds to 1e-6 and turns −0 into 0, so dragged values stay readable and the URL short. */
export function tidy(x: number): number {
  const r = Math.round(x * 1e6) / 1e6;
  return r === 0 ? 0 : r;
}
