/**
 * Framing: where the camera goes so a demo's content fills the canvas (any aspect, portrait
 * phones included) with room for its labels, beside what covers the canvas (toolbar, help box).
 * Pure helpers; {@link SceneView.fit} applies them.
 */
import { Box3, Matrix4, Sphere, Vector3, type PerspectiveCamera } from 'three';
import { displayMatrix, type WorldOptions } from '../world';

/** A rectangle in CSS px, canvas coordinates, y down. */
export interface ScreenRect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The default direction from the target to the camera of a right-handed world (three.js coordinates). */
const VIEW_3D = new Vector3(0.58, 0.45, 0.68).normalize();
/** 2D demos look at the plane z = 0 from +z. */
const VIEW_2D = new Vector3(0, 0, 1);
/** Room left on each side of the framed content for labels (CSS px, at least; or this share of the size). */
export const LABEL_ROOM_PX = 28;
export const LABEL_ROOM_SHARE = 0.05;
/**
 * A tight fit comes no closer than this share of the distance that fits the bounding sphere of
 * what the picture is about: a compact 3D picture, loosely framed by its sphere, grows by at most
 * 1 / 0.8 = 1.25, keeping room around it to drag its handles out and a gentle perspective; a
 * scene whose far parts only have to stay in view (drawables marked frame: false, the handles)
 * is framed by its points.
 */
export const SPHERE_DISTANCE_SHARE = 0.8;
/** Below this half field of view (radians) framing gives up shrinking (a degenerate canvas). */
const MIN_HALF_ANGLE = 0.001;
/** An occluder spanning at least this share of a canvas edge takes a band off the framing. */
const BAND_SHARE = 0.4;
/** How close to an edge (CSS px) an occluder must start to count as lying along it. */
const EDGE_PX = 12;

const m = new Matrix4();

/**
 * The default direction from the target to the camera, in three.js coordinates, for `world`.
 * A left-handed world is the mirror image of the right-handed one, and so is its default camera:
 * the camera sits on the same side of the figure in math coordinates (the same face of a plane
 * faces the viewer), so a picture that reads well right-handed reads as well left-handed.
 */
export function defaultViewDirection(world: WorldOptions, dim: 2 | 3, target = new Vector3()): Vector3 {
  if (dim === 2) return target.copy(VIEW_2D);
  // Back to math coordinates through the right-handed mapping, then out through this world's.
  m.copy(displayMatrix({ handedness: 'right', up: world.up }, 3)).invert();
  target.copy(VIEW_3D).transformDirection(m);
  return target.transformDirection(displayMatrix(world, 3, m));
}

/**
 * The part of a `width × height` canvas that is not covered along its edges. The occluders (flat
 * x, y, w, h) lying along an edge (starting within a few px of it, and longer along it than deep)
 * take a band off that side as deep as the deepest of them, when together they cover at least
 * 40 % of the edge — one toolbar, or a row of separate button groups. Never less than half of
 * either dimension.
 */
export function freeRect(width: number, height: number, occluders: readonly number[]): ScreenRect {
  // Per edge (top, bottom, left, right): the intervals covered along it, and the deepest reach in.
  const spans: [number, number][][] = [[], [], [], []];
  const depth = [0, 0, 0, 0];
  const add = (edge: number, a: number, b: number, d: number) => {
    spans[edge].push([a, b]);
    depth[edge] = Math.max(depth[edge], d);
  };
  for (let i = 0; i < occluders.length; i += 4) {
    const x = Math.max(0, occluders[i]);
    const y = Math.max(0, occluders[i + 1]);
    const x1 = Math.min(width, occluders[i] + occluders[i + 2]);
    const y1 = Math.min(height, occluders[i + 1] + occluders[i + 3]);
    if (x1 <= x || y1 <= y) continue;
    if (x1 - x >= y1 - y) {
      if (y <= EDGE_PX) add(0, x, x1, y1);
      else if (y1 >= height - EDGE_PX) add(1, x, x1, height - y);
    } else {
      if (x <= EDGE_PX) add(2, y, y1, x1);
      else if (x1 >= width - EDGE_PX) add(3, y, y1, width - x);
    }
  }
  const band = (edge: number, length: number) => (covered(spans[edge]) >= BAND_SHARE * length ? depth[edge] : 0);
  let top = band(0, width);
  let bottom = height - band(1, width);
  let left = band(2, height);
  let right = width - band(3, height);
  if (bottom - top < height / 2) [top, bottom] = [0, height];
  if (right - left < width / 2) [left, right] = [0, width];
  return { x: left, y: top, w: right - left, h: bottom - top };
}

/** The total length of the union of intervals. */
function covered(intervals: [number, number][]): number {
  intervals.sort((a, b) => a[0] - b[0]);
  let total = 0;
  let end = -Infinity;
  for (const [a, b] of intervals) {
    if (b <= end) continue;
    total += b - Math.max(a, end);
    end = b;
  }
  return total;
}

/**
 * The camera distance at which a sphere of radius `r` fits inside `free` (a part of the canvas)
 * with room for labels around it, for a camera of vertical field of view `vfov` (radians) over a
 * `width × height` canvas.
 */
export function fitDistance(r: number, vfov: number, width: number, height: number, free: ScreenRect): number {
  const room = (size: number) => Math.max(LABEL_ROOM_PX, LABEL_ROOM_SHARE * size);
  const fw = Math.max(free.w - 2 * room(width), free.w / 2);
  const fh = Math.max(free.h - 2 * room(height), free.h / 2);
  const t = Math.tan(vfov / 2);
  const aspect = width / Math.max(1, height);
  // Half-angles of the frustum part that `free` (minus the label room) covers, vertically and horizontally.
  const half = Math.atan(Math.min(t * (fh / Math.max(1, height)), t * aspect * (fw / Math.max(1, width))));
  return r / Math.sin(Math.max(half, MIN_HALF_ANGLE));
}

/** Where {@link fitPoints} puts the camera (three.js coordinates). */
export interface CameraFit {
  /** The camera's position, and its orbit target: on the viewing axis, at the depth of the content's middle. */
  readonly position: Vector3;
  readonly target: Vector3;
  /** From the camera to the target. */
  readonly distance: number;
}

/**
 * The closest camera, looking along −`dir` (a unit vector from the content toward the camera)
 * with the world's y up, for which every sphere of `spheres` (flat x, y, z, radius, three.js
 * coordinates; radius 0 for a point) projects inside `free` less the label room, for a camera of
 * vertical field of view `vfov` (radians) over a `width × height` canvas. Exact for a perspective
 * camera: each side of that part of the frustum is a plane, and a sphere is inside when it lies
 * at least its radius inside all four; the camera's sideways offset that centres the content
 * between the binding pair of sides, and its distance, follow in closed form. With `minDistance`
 * the camera stands back to that distance from the content's middle (still centred), and never
 * comes closer than just in front of the nearest point.
 */
export function fitPoints(spheres: ArrayLike<number>, dir: Vector3, vfov: number, width: number, height: number, free: ScreenRect, minDistance = 0): CameraFit {
  const W = Math.max(1, width);
  const H = Math.max(1, height);
  const room = (size: number) => Math.max(LABEL_ROOM_PX, LABEL_ROOM_SHARE * size);
  const fw = Math.max(free.w - 2 * room(W), free.w / 2);
  const fh = Math.max(free.h - 2 * room(H), free.h / 2);
  const left = free.x + (free.w - fw) / 2;
  const top = free.y + (free.h - fh) / 2;
  const t = Math.tan(vfov / 2);
  const aspect = W / H;
  // The free part's edges as slopes (tangents) of the camera's view: x / depth and y / depth.
  const xl = ((2 * left) / W - 1) * t * aspect;
  const xr = ((2 * (left + fw)) / W - 1) * t * aspect;
  const yt = (1 - (2 * top) / H) * t;
  const yb = (1 - (2 * (top + fh)) / H) * t;
  const kl = Math.hypot(1, xl);
  const kr = Math.hypot(1, xr);
  const kt = Math.hypot(1, yt);
  const kb = Math.hypot(1, yb);
  // The camera's axes: z toward the camera, x to the right, y up — as Object3D.lookAt makes them
  // for a camera whose up is y, so the camera looking from the position at the target is the one
  // fitted here. A view straight down (or up) is nudged the way lookAt nudges it, but by enough
  // that lookAt sees the nudge too.
  const z = dir.clone().normalize();
  const up = new Vector3(0, 1, 0);
  const x = new Vector3().crossVectors(up, z);
  if (x.lengthSq() < 1e-12) {
    z.z += 0.0001;
    z.normalize();
    x.crossVectors(up, z);
  }
  x.normalize();
  const y = new Vector3().crossVectors(z, x);
  // The camera at C = a x + b y + s z (the origin of these coordinates is the world's); a point
  // P = (px, py, pz) in them is at depth s − pz, and inside the right side when
  // (px − a) ≤ xr (s − pz) − r kr, i.e. a + xr s ≥ px + xr pz + r kr; and so on for each side.
  let rightMax = -Infinity;
  let leftMin = Infinity;
  let topMax = -Infinity;
  let bottomMin = Infinity;
  let depthMin = Infinity;
  let depthMax = -Infinity;
  const p = new Vector3();
  for (let i = 0; i + 3 < spheres.length; i += 4) {
    p.set(spheres[i], spheres[i + 1], spheres[i + 2]);
    const r = Math.max(0, spheres[i + 3]);
    if (!Number.isFinite(p.x + p.y + p.z + r)) continue;
    const px = p.dot(x);
    const py = p.dot(y);
    const pz = p.dot(z);
    rightMax = Math.max(rightMax, px + xr * pz + r * kr);
    leftMin = Math.min(leftMin, px + xl * pz - r * kl);
    topMax = Math.max(topMax, py + yt * pz + r * kt);
    bottomMin = Math.min(bottomMin, py + yb * pz - r * kb);
    depthMin = Math.min(depthMin, pz - r);
    depthMax = Math.max(depthMax, pz + r);
  }
  if (!(rightMax > -Infinity)) {
    rightMax = topMax = 1;
    leftMin = bottomMin = -1;
    depthMin = depthMax = 0;
  }
  // a + xr s ≥ rightMax and a + xl s ≤ leftMin: possible once s (xr − xl) ≥ rightMax − leftMin.
  const sh = (rightMax - leftMin) / Math.max(xr - xl, 1e-9);
  const sv = (topMax - bottomMin) / Math.max(yt - yb, 1e-9);
  const s = Math.max(sh, sv, minDistance + (depthMin + depthMax) / 2, depthMax + 1e-3);
  // Centred between the two sides: the middle of the range each pair of sides leaves.
  const a = ((rightMax - xr * s) + (leftMin - xl * s)) / 2;
  const b = ((topMax - yt * s) + (bottomMin - yb * s)) / 2;
  const position = new Vector3().addScaledVector(x, a).addScaledVector(y, b).addScaledVector(z, s);
  const distance = Math.max(s - (depthMin + depthMax) / 2, 1e-3);
  const target = position.clone().addScaledVector(z, -distance);
  return { position, target, distance };
}

/** Share of the way to where an axis leaves the framed content at which it is labelled. */
const AXIS_LABEL_SHARE = 0.9;

/**
 * Where each world axis is labelled (math units from the origin along it), for content framed as
 * `spheres` (flat x, y, z, radius, three.js coordinates; `root` maps math to three.js): 90 % of
 * the way to where the axis leaves the sphere around that content — so x, y, z sit near the edge
 * of the picture — but not beyond where the axis is still `inside` the view (a three.js point is
 * in view, for the camera just placed), and at least 0.6 units out where the axis stays in view that far.
 */
export function axisLabelPlaces(spheres: ArrayLike<number>, root: Matrix4, unit: number, inside: (p: Vector3) => boolean): number[] {
  const p = new Vector3();
  const sphere = boundingSphere(spheres);
  const least = 0.6 * unit;
  return [0, 1, 2].map((i) => {
    const e = new Vector3().setComponent(i, 1).transformDirection(root);
    const ec = e.dot(sphere.center);
    const exit = ec + Math.sqrt(Math.max(0, ec * ec - sphere.center.lengthSq() + sphere.radius * sphere.radius));
    const far = Math.max(least, AXIS_LABEL_SHARE * exit);
    if (inside(p.copy(e).multiplyScalar(far)) || !inside(p.set(0, 0, 0))) return far;
    // The origin is in view and `far` is not: the last point of the axis in view, by bisection.
    let lo = 0;
    let hi = far;
    for (let k = 0; k < 30; k++) {
      const mid = (lo + hi) / 2;
      if (inside(p.copy(e).multiplyScalar(mid))) lo = mid;
      else hi = mid;
    }
    // Not nearer the origin than `least`, unless the axis leaves the view before that.
    return inside(p.copy(e).multiplyScalar(least)) ? Math.max(least, lo) : lo;
  });
}

/** The sphere around the box of `spheres` (flat x, y, z, radius; the first `length` numbers), as the framing has always measured content. */
function boundingSphere(spheres: ArrayLike<number>, length = spheres.length): Sphere {
  const box = new Box3();
  const p = new Vector3();
  for (let i = 0; i + 3 < length; i += 4) {
    const r = spheres[i + 3];
    box.expandByPoint(p.set(spheres[i] - r, spheres[i + 1] - r, spheres[i + 2] - r));
    box.expandByPoint(p.set(spheres[i] + r, spheres[i + 1] + r, spheres[i + 2] + r));
  }
  return box.isEmpty() ? new Sphere(new Vector3(), 0) : box.getBoundingSphere(new Sphere());
}

/** The radius of the sphere around the box of `spheres` (flat x, y, z, radius; the first `length` numbers); 0 for none. */
export function boundingRadius(spheres: ArrayLike<number>, length = spheres.length): number {
  return boundingSphere(spheres, length).radius;
}

/**
 * Whether the sphere at `p` (three.js coordinates) of radius `r` is in front of `camera` (its
 * matrices current) and projects inside `free` shrunk by `inset` px (grown, when negative) on a
 * `width × height` canvas; the sphere's outline is taken as its radius at its centre's depth.
 */
export function sphereInView(p: Vector3, r: number, camera: PerspectiveCamera, width: number, height: number, free: ScreenRect, inset: number): boolean {
  const depth = -p.clone().applyMatrix4(camera.matrixWorldInverse).z;
  const v = p.clone().project(camera);
  if (!(depth > 0 && v.z > -1 && v.z < 1)) return false;
  const rp = r > 0 ? (r * height) / (2 * Math.tan((camera.fov * Math.PI) / 360) * depth) : 0;
  const x = ((v.x + 1) / 2) * width;
  const y = ((1 - v.y) / 2) * height;
  const m = inset + rp;
  return x >= free.x + m && x <= free.x + free.w - m && y >= free.y + m && y <= free.y + free.h - m;
}
