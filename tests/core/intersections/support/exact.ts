/**
 * Exact reference arithmetic for the intersection tests and the bench: every double is an exact
 * binary rational `m · 2^e`, so sums and products of inputs are exact BigInt integers, and the
 * one square root is taken on a BigInt with 256 guard bits. The answer is therefore the exact
 * ray–sphere / ray–plane parameter for the given floating-point inputs, rounded once (to within
 * an ulp) at the end. Independent of the core: no code is shared with src/core.
 */

/** Exact decomposition of a finite double: x = m · 2^e. */
export function decompose(x: number): { m: bigint; e: number } {
  if (!Number.isFinite(x)) throw new RangeError(`decompose: ${x} is not finite`);
  if (x === 0) return { m: 0n, e: 0 };
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const hi = view.getUint32(0);
  const lo = view.getUint32(4);
  const biased = (hi >>> 20) & 0x7ff;
  let mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let e: number;
  if (biased === 0) e = -1074; // subnormal
  else {
    mant |= 1n << 52n;
    e = biased - 1075;
  }
  return { m: hi >>> 31 ? -mant : mant, e };
}

/** Integers N_i with x_i = N_i · 2^E for one common exponent E (the smallest needed). */
export function toCommonScale(xs: readonly number[]): { ints: bigint[]; E: number } {
  const parts = xs.map(decompose);
  const E = Math.min(...parts.filter((p) => p.m !== 0n).map((p) => p.e), 0);
  return { ints: parts.map((p) => p.m << BigInt(p.e - E)), E };
}

function bitLength(n: bigint): number {
  return n === 0n ? 0 : (n < 0n ? -n : n).toString(2).length;
}

/** floor(sqrt(n)) for n ≥ 0, by Newton's method from a double-precision start. */
export function isqrt(n: bigint): bigint {
  if (n < 0n) throw new RangeError('isqrt of a negative number');
  if (n < 2n) return n;
  const shift = Math.max(0, bitLength(n) - 100) & ~1; // even, so the guess scales by 2^(shift/2)
  let x = (BigInt(Math.floor(Math.sqrt(Number(n >> BigInt(shift))))) + 1n) << BigInt(shift / 2);
  x = (x + n / x) >> 1n; // one Newton step from any x > 0 lands at or above floor(sqrt(n))
  for (;;) {
    const y = (x + n / x) >> 1n; // then the iterates decrease to floor(sqrt(n))
    if (y >= x) break;
    x = y;
  }
  while (x * x > n) x -= 1n; // (never more than a step or two)
  return x;
}

/** 2^k as a double for any integer k in the double range (split so no step overflows). */
function pow2(k: number): number {
  let r = 1;
  while (k > 1000) { r *= 2 ** 1000; k -= 1000; }
  while (k < -1000) { r *= 2 ** -1000; k += 1000; }
  return r * 2 ** k;
}

/** num / den rounded to a double (within one ulp; correctly rounded but for rare ties). */
export function ratioToNumber(num: bigint, den: bigint): number {
  if (den === 0n) throw new RangeError('ratioToNumber: zero denominator');
  if (num === 0n) return 0;
  const neg = (num < 0n) !== (den < 0n);
  const n = num < 0n ? -num : num;
  const d = den < 0n ? -den : den;
  const shift = 80 - (bitLength(n) - bitLength(d)); // keep ~80 significant bits in the quotient
  const q = shift >= 0 ? (n << BigInt(shift)) / d : n / (d << BigInt(-shift));
  const r = Number(q) * pow2(-shift);
  return neg ? -r : r;
}

/** An exact rational with a BigInt numerator and denominator. */
export interface Rational { readonly num: bigint; readonly den: bigint }

const GUARD = 256n; // extra fractional bits of the square root

/**
 * The exact roots (rounded once) of `|v|² t² − 2 (A • v) t + |A|² − r² = 0`, A = C − P0, for the
 * given doubles; null when the line misses the sphere. The near root comes from the product of
 * the roots, so there is no cancellation even in this exact-to-2^-256 arithmetic.
 */
export function exactSphereRoots(origin: readonly number[], direction: readonly number[], center: readonly number[], radius: number): [number, number] | null {
  const { ints } = toCommonScale([...origin, ...direction, ...center, radius]);
  const [ox, oy, oz, vx, vy, vz, cx, cy, cz, r] = ints;
  const ax = cx - ox, ay = cy - oy, az = cz - oz;
  const qa = vx * vx + vy * vy + vz * vz;
  const qb = ax * vx + ay * vy + az * vz;
  const qc = ax * ax + ay * ay + az * az - r * r;
  const disc = qb * qb - qa * qc;
  if (qa === 0n || disc < 0n) return null;
  const root = isqrt(disc << (2n * GUARD)); // sqrt(disc) · 2^GUARD
  const big = qb >= 0n ? (qb << GUARD) + root : (qb << GUARD) - root; // (qb ± sqrt(disc)) · 2^GUARD
  if (big === 0n) return [0, 0];
  const t1 = ratioToNumber(big, qa << GUARD);
  const t2 = ratioToNumber(qc << GUARD, big);
  return t1 <= t2 ? [t1, t2] : [t2, t1];
}

/** The smallest root ≥ 0 of {@link exactSphereRoots} (the far one when P0 is inside), or null. */
export function exactSphereT(origin: readonly number[], direction: readonly number[], center: readonly number[], radius: number): number | null {
  const roots = exactSphereRoots(origin, direction, center, radius);
  if (roots === null || roots[1] < 0) return null;
  return roots[0] >= 0 ? roots[0] : roots[1];
}

/**
 * How far the double point p lies from the sphere's surface, `|p − C| − r`, in world units,
 * computed exactly as `(|p − C|² − r²) / (|p − C| + r)` and rounded once.
 */
export function exactSurfaceDistance(p: readonly number[], center: readonly number[], radius: number): number {
  const { ints, E } = toCommonScale([...p, ...center, radius]);
  const [px, py, pz, cx, cy, cz, r] = ints;
  const dx = px - cx, dy = py - cy, dz = pz - cz;
  const d2 = dx * dx + dy * dy + dz * dz; // |p − C|² / 2^(2E)
  const dist = isqrt(d2 << (2n * GUARD)); // |p − C| · 2^GUARD / 2^E
  return ratioToNumber((d2 - r * r) << GUARD, dist + (r << GUARD)) * pow2(E);
}

/**
 * The exact t of ray–plane `N • P = d`: `(d − N • P0) / (N • v)`, rounded once; null when
 * N • v = 0. In common units (E ≤ 0): d = D · 2^E, N • P0 = NP · 2^(2E), N • v = NV · 2^(2E), so
 * t = (D · 2^(−E) − NP) / NV.
 */
export function exactPlaneT(origin: readonly number[], direction: readonly number[], normal: readonly number[], d: number): number | null {
  const { ints, E } = toCommonScale([...origin, ...direction, ...normal, d]);
  const [ox, oy, oz, vx, vy, vz, nx, ny, nz, dd] = ints;
  const nv = nx * vx + ny * vy + nz * vz;
  if (nv === 0n) return null;
  const np = nx * ox + ny * oy + nz * oz;
  return ratioToNumber((dd << BigInt(-E)) - np, nv);
}
