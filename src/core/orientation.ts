/**
 * Handedness, signed areas and volumes from determinants (SPEC topics 1 and 3).
 *
 * Sign convention, written down first: `det [x; y; z] > 0` (the three axis vectors as rows) is
 * a right-handed frame, `< 0` a left-handed one; `det [u; v] > 0` means v is counter-clockwise
 * from u. "Zero" is judged relative to the product of the lengths (tolerance module).
 */
import type { Vec, Vec3, Degenerate } from './types';
import { assertVec, assertVec3 } from './validate';
import { isNegligible } from './tolerance';
import { crossSafe, lengthUnchecked, degenerate, productSafe } from './vectors';
import { detUnchecked } from './matrices';

/** The handedness of three axis vectors, with the determinant that decided it. */
export type Handedness =
  | { readonly kind: 'right-handed'; readonly det: number }
  | { readonly kind: 'left-handed'; readonly det: number }
  | Degenerate<'coplanar'>;

/**
 * Whether the axes x, y, z form a right- or left-handed system (SPEC topic 1): the sign of
 * `det [x; y; z]`. Rotations keep it; a mirror flips it. Coplanar axes (det ≈ 0 relative to
 * `|x| |y| |z|`, including a zero axis) span no space: `reason: 'coplanar'`.
 */
export function handedness(x: Vec3, y: Vec3, z: Vec3): Handedness {
  assertVec3('handedness', 'x', x);
  assertVec3('handedness', 'y', y);
  assertVec3('handedness', 'z', z);
  const lx = lengthUnchecked(x);
  const ly = lengthUnchecked(y);
  const lz = lengthUnchecked(z);
  if (lx === 0 || ly === 0 || lz === 0) {
    return degenerate('coplanar', 'the three axes lie in one plane (det [x; y; z] = 0), so they have no handedness');
  }
  // The decision is taken on the unit axes, not by comparing det [x; y; z] with |x| |y| |z|:
  // that product overflows to Infinity for long axes (every frame of axes 1e200 long would be
  // "coplanar") and underflows to 0 for short ones (axes 1e-200 long, likewise). The determinant
  // of the unit axes is the same ratio, and it is always in range.
  const du = detUnchecked([x.map((c) => c / lx), y.map((c) => c / ly), z.map((c) => c / lz)]);
  if (isNegligible(du, 1)) {
    return degenerate('coplanar', 'the three axes lie in one plane (det [x; y; z] = 0), so they have no handedness');
  }
  // The reported det is the plain one (exact for small integers) unless it under- or overflowed.
  const plain = detUnchecked([x, y, z]);
  const d = Number.isFinite(plain) && plain !== 0 && Math.sign(plain) === Math.sign(du) ? plain : productSafe(du, lx, ly, lz);
  return du > 0 ? { kind: 'right-handed', det: d } : { kind: 'left-handed', det: d };
}

/**
 * The signed area `det [u; v] = u₁v₂ − u₂v₁` of the parallelogram of 2D vectors u, v
 * (SPEC topic 3): positive when v is counter-clockwise from u.
 */
export function signedParallelogramArea(u: Vec, v: Vec): number {
  assertVec('signedParallelogramArea', 'u', u, 2);
  assertVec('signedParallelogramArea', 'v', v, 2);
  // Not the plain `u₁v₂ − u₂v₁`, which is NaN when both products overflow: detUnchecked falls
  // back to an overflow-safe evaluation (and is the same formula otherwise).
  return detUnchecked([u, v]);
}

/**
 * The area of the parallelogram spanned by u and v (SPEC topics 3, 7): `|det [u; v]|` in 2D,
 * `|u × v|` in 3D.
 */
export function parallelogramArea(u: Vec, v: Vec): number {
  assertVec('parallelogramArea', 'u', u);
  if (u.length !== 2 && u.length !== 3) {
    throw new TypeError(`parallelogramArea: u must have 2 or 3 components, got ${u.length}`);
  }
  assertVec('parallelogramArea', 'v', v, u.length);
  // Overflow-safe forms, because the plain ones give NaN when products overflow.
  if (u.length === 2) return Math.abs(detUnchecked([u, v]));
  return lengthUnchecked(crossSafe(u, v));
}

/**
 * The signed volume `det [u; v; w] = u • (v × w)` of the parallelepiped of u, v, w
 * (SPEC topic 3): positive when (u, v, w) is right-handed.
 */
export function signedParallelepipedVolume(u: Vec3, v: Vec3, w: Vec3): number {
  assertVec3('signedParallelepipedVolume', 'u', u);
  assertVec3('signedParallelepipedVolume', 'v', v);
  assertVec3('signedParallelepipedVolume', 'w', w);
  return detUnchecked([u, v, w]);
}

/** The volume `|det [u; v; w]|` of the parallelepiped spanned by u, v, w (SPEC topic 3). */
export function parallelepipedVolume(u: Vec3, v: Vec3, w: Vec3): number {
  // Validated here, not through signedParallelepipedVolume, so misuse names this function.
  assertVec3('parallelepipedVolume', 'u', u);
  assertVec3('parallelepipedVolume', 'v', v);
  assertVec3('parallelepipedVolume', 'w', w);
  return Math.abs(detUnchecked([u, v, w]));
}
