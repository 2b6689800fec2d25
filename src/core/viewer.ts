/**
 * Viewer coordinate axes (SPEC topic 12). Conventions: the viewer frame is left-handed, with its
 * origin at the eye and z toward where the viewer looks.
 */
import type { Vec3, Built } from './types';
import { assertVec3 } from './validate';
import { isNegligible } from './tolerance';
import { crossSafe, crossUnchecked, degenerate, lengthUnchecked, productSafe } from './vectors';

/** The three viewer axes, as computed (not normalized) and as unit vectors. */
export interface ViewerAxes {
  readonly x: Vec3;
  readonly y: Vec3;
  readonly z: Vec3;
  readonly unit: { readonly x: Vec3; readonly y: Vec3; readonly z: Vec3 };
}

/**
 * The viewer's axes from eye, lookat and up (SPEC topic 12): `Vz = lookat − eye`,
 * `Vx = Vz × up`, `Vy = Vx × Vz`. In a right-handed world Vx points to the viewer's right and Vy
 * up, and `det [Vx; Vy; Vz] < 0` (the frame is left-handed). Vx is orthogonal to up; Vy leans with
 * the viewer. Check: eye 0, lookat (0, 0, −1), up (0, 1, 0) give `<1,0,0>`, `<0,1,0>`, `<0,0,−1>`.
 * Degenerate: lookat = eye (`'coincident'`), a zero up (`'zero-vector'`), up ∥ the view
 * direction (`'parallel'`).
 */
export function viewerAxes(eye: Vec3, lookat: Vec3, up: Vec3): Built<ViewerAxes, 'coincident' | 'zero-vector' | 'parallel'> {
  assertVec3('viewerAxes', 'eye', eye);
  assertVec3('viewerAxes', 'lookat', lookat);
  assertVec3('viewerAxes', 'up', up);
  const z: Vec3 = [lookat[0] - eye[0], lookat[1] - eye[1], lookat[2] - eye[2]];
  const lz = lengthUnchecked(z);
  const lu = lengthUnchecked(up);
  if (lz === 0) return degenerate('coincident', 'lookat equals eye, so there is no view direction');
  if (lu === 0) return degenerate('zero-vector', 'the up vector is zero');
  // Unit copies guard the products against overflow; the raw ones keep the notes' numbers.
  const uz: Vec3 = [z[0] / lz, z[1] / lz, z[2] / lz];
  const uup: Vec3 = [up[0] / lu, up[1] / lu, up[2] / lu];
  const ux0 = crossUnchecked(uz, uup);
  if (isNegligible(lengthUnchecked(ux0), 1)) {
    return degenerate('parallel', 'up is parallel to the view direction (lookat − eye), so the sideways axis Vx = Vz × up is zero');
  }
  const lx = lengthUnchecked(ux0);
  const ux: Vec3 = [ux0[0] / lx, ux0[1] / lx, ux0[2] / lx];
  const uy = crossUnchecked(ux, uz);
  // The raw products are not plain cross products, which are NaN (Infinity − Infinity) for long
  // inputs. crossSafe gives the plain value whenever it is finite, ±Infinity when |Vx| itself is
  // beyond the floating-point range; Vy is then built from its unit vector and its length
  // |Vx| |Vz| = sin θ |Vz|² |up|, component by component, so that no 0 · Infinity appears.
  const x = crossSafe(z, up);
  const y: Vec3 = x.every(Number.isFinite)
    ? crossSafe(x, z)
    : [0, 1, 2].map((i) => productSafe(uy[i], lx, lz, lz, lu) + 0) as unknown as Vec3;
  return { kind: 'ok', value: { x, y, z, unit: { x: ux, y: uy, z: uz } } };
}
