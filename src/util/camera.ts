/**
 * A saved view as outside text gives it: the lab's links, mount's option, a state file, a course
 * step. One reader, so that every way in accepts and refuses the same cameras.
 */

/** A saved view: the camera position and its orbit target, in the scene's display coordinates. */
export interface CameraView {
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
}

/** The largest coordinate a camera from outside may have. */
const CAMERA_LIMIT = 1e6;

function validTriple(v: unknown): v is [number, number, number] {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= CAMERA_LIMIT);
}

/**
 * A camera from outside: `"px,py,pz,tx,ty,tz"` (the link form) or `{ position, target }`.
 * Null with a reason when it is not six finite, reasonable numbers with distinct position and target.
 */
export function parseCamera(value: unknown): { ok: true; value: CameraView } | { ok: false; reason: string } {
  let position: unknown;
  let target: unknown;
  if (typeof value === 'string') {
    const parts = value.split(',');
    if (parts.length !== 6) return { ok: false, reason: 'expected 6 numbers: position x,y,z then target x,y,z' };
    const nums = parts.map((p) => (/^\s*-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(p) ? Number(p) : NaN));
    position = nums.slice(0, 3);
    target = nums.slice(3);
  } else if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
    position = (value as { position?: unknown }).position;
    target = (value as { target?: unknown }).target;
  } else {
    return { ok: false, reason: 'expected { position: [x, y, z], target: [x, y, z] }' };
  }
  if (!validTriple(position) || !validTriple(target)) return { ok: false, reason: `expected finite numbers of at most ${CAMERA_LIMIT}` };
  const d = Math.hypot(position[0] - target[0], position[1] - target[1], position[2] - target[2]);
  if (!(d > 1e-6)) return { ok: false, reason: 'the position equals the target' };
  return { ok: true, value: { position: [...position], target: [...target] } };
}
