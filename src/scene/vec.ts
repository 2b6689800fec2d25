/** Small helpers to read the demos' tuples (2 or 3 entries, math coordinates) into three.js vectors. */
import { Vector3 } from 'three';
import type { Vec } from '../core/types';

/** Writes `v` (lifted to z = 0 when it has 2 entries) into `target`. Returns false when not finite. */
export function lift(v: Vec | undefined, target: Vector3): boolean {
  if (!v || v.length < 2) {
    target.set(0, 0, 0);
    return false;
  }
  target.set(v[0], v[1], v.length > 2 ? v[2] : 0);
  return Number.isFinite(target.x) && Number.isFinite(target.y) && Number.isFinite(target.z);
}

/** True when every number in `v` is finite. */
export function finite(...values: readonly (number | undefined)[]): boolean {
  for (const x of values) if (x === undefined || !Number.isFinite(x)) return false;
  return true;
}

/** Any unit vector perpendicular to the unit vector `n`. */
export function perpendicular(n: Vector3, target: Vector3): Vector3 {
  if (Math.abs(n.x) < 0.9) target.set(1, 0, 0);
  else target.set(0, 1, 0);
  return target.cross(n).normalize();
}
