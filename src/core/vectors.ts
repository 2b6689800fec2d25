/**
 * Vector operations (SPEC topics 2, 4, 5, 6, 7, 17). Pure functions on readonly tuples; every
 * one returns a new tuple and works in any dimension unless marked 3D. Inputs are checked
 * (see `validate.ts`); degenerate cases that are not misuse (a zero vector to normalize or
 * project onto) come back as a {@link Degenerate} value, never as NaN.
 */
import type { Vec, Vec3, Matrix, Built, Degenerate } from './types';
import { assertSameDim, assertVec, assertVec3, assertFinite, isFiniteVec3 } from './validate';
import { isNegligible } from './tolerance';

/** @internal Builds a degenerate result. */
export function degenerate<R extends string>(reason: R, message: string): Degenerate<R> {
  return { kind: 'degenerate', reason, message };
}

/** @internal Unchecked dot product (callers have validated). */
export function dotUnchecked(a: Vec, b: Vec): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * b[i];
  return s;
}

/** @internal Unchecked 3D cross product. */
export function crossUnchecked(a: Vec, b: Vec): Vec3 {
  // `+ 0` turns −0 into 0, so <0,1,0> × <1,0,1> prints as the notes' <1, 0, −1>, not <1, −0, −1>.
  return [a[1] * b[2] - a[2] * b[1] + 0, a[2] * b[0] - a[0] * b[2] + 0, a[0] * b[1] - a[1] * b[0] + 0];
}

/**
 * `x · f₁ · f₂ · …` without a spurious intermediate overflow or underflow: while the running
 * product is at least 1 it takes the smallest remaining factor, otherwise the largest, so a
 * partial product leaves the floating-point range only when the final one must.
 * @internal
 */
export function productSafe(x: number, ...factors: number[]): number {
  if (x === 0) return 0;
  const f = factors.slice().sort((p, q) => Math.abs(p) - Math.abs(q));
  let acc = x;
  let lo = 0;
  let hi = f.length - 1;
  while (lo <= hi) acc *= Math.abs(acc) >= 1 ? f[lo++] : f[hi--];
  return acc;
}

/** @internal The largest |component| of v. */
export function maxAbs(v: Vec): number {
  let m = 0;
  for (let i = 0; i < v.length; i++) m = Math.max(m, Math.abs(v[i]));
  return m;
}

/**
 * `a • b` that never returns NaN for finite inputs. The plain sum (exact for small integers)
 * whenever it is finite; when a product overflowed (`1e300 · 1e300 − 1e300 · 1e300` is
 * `Infinity − Infinity = NaN`, though the true value 0 is representable) it is recomputed from
 * a and b scaled to unit max-norm, and scaled back: finite when the true value is representable,
 * ±Infinity when it is not.
 * @internal
 */
export function dotSafe(a: Vec, b: Vec): number {
  const s = dotUnchecked(a, b);
  if (Number.isFinite(s)) return s;
  const ma = maxAbs(a);
  const mb = maxAbs(b);
  let t = 0;
  for (let i = 0; i < a.length; i++) t += (a[i] / ma) * (b[i] / mb);
  return productSafe(t, ma, mb);
}

/**
 * `a × b` that never returns NaN for finite inputs: the plain formula whenever all three
 * components are finite, otherwise the cross product of a and b scaled to unit max-norm,
 * scaled back component by component (a zero component stays 0 instead of `0 · Infinity`).
 * @internal
 */
export function crossSafe(a: Vec, b: Vec): Vec3 {
  const c = crossUnchecked(a, b);
  if (Number.isFinite(c[0]) && Number.isFinite(c[1]) && Number.isFinite(c[2])) return c;
  const ma = maxAbs(a);
  const mb = maxAbs(b);
  const s = crossUnchecked(a.map((x) => x / ma), b.map((x) => x / mb));
  return [productSafe(s[0], ma, mb) + 0, productSafe(s[1], ma, mb) + 0, productSafe(s[2], ma, mb) + 0];
}

/**
 * True when a length is 0 or comfortably inside the floating-point range, so that the notes'
 * formulas (`(a • b) / |a|²`, `|v × w| / |v|`, …) on vectors of such lengths neither overflow nor
 * lose digits to underflow.
 * @internal
 */
export function inSafeRange(len: number): boolean {
  return len === 0 || (len > 1e-140 && len < 1e140);
}

/**
 * `a × b` for edges of lengths `la`, `lb`: the plain cross product whenever `la · lb` is
 * comfortably inside the floating-point range (exact for small integers), otherwise the cross
 * product of the unit edges, so that a normal never overflows to Infinity or underflows to 0.
 * @internal
 */
export function crossOfEdges(a: Vec, b: Vec, la: number, lb: number): Vec3 {
  const p = la * lb;
  if (p > 1e-280 && p < 1e280) return crossUnchecked(a, b);
  return crossUnchecked(a.map((x) => x / la), b.map((x) => x / lb));
}

/** The magnitude `crossOfEdges` would have for perpendicular edges (1 when it used unit edges). @internal */
export function normalScale(la: number, lb: number): number {
  const p = la * lb;
  return p > 1e-280 && p < 1e280 ? p : 1;
}

/**
 * Overflow-safe Euclidean length: scales by the largest component first, so
 * `length([1e200, 1e200])` is `≈ 1.414e200`, not Infinity, and `length([1e-200, 0])` is not 0.
 * @internal
 */
export function lengthUnchecked(v: Vec): number {
  let max = 0;
  for (let i = 0; i < v.length; i++) max = Math.max(max, Math.abs(v[i]));
  if (max === 0) return 0;
  // An overflowed intermediate (crossSafe's ±Infinity) has length Infinity, not ∞/∞ = NaN.
  if (max === Infinity) return Infinity;
  if (max > 1e150 || max < 1e-150) {
    let s = 0;
    for (let i = 0; i < v.length; i++) {
      const x = v[i] / max;
      s += x * x;
    }
    return max * Math.sqrt(s);
  }
  return Math.sqrt(dotUnchecked(v, v));
}

/** `a + b`, coordinate by coordinate (SPEC topic 4): `<2, 4, −1> + <5, 1, 6> = <7, 5, 5>`. */
export function add<V extends Vec>(a: V, b: V): V {
  assertSameDim('add', 'a', a, 'b', b);
  return a.map((x, i) => x + b[i]) as unknown as V;
}

/** `a − b`, coordinate by coordinate (SPEC topic 4). */
export function sub<V extends Vec>(a: V, b: V): V {
  assertSameDim('sub', 'a', a, 'b', b);
  return a.map((x, i) => x - b[i]) as unknown as V;
}

/** `k · v` (SPEC topic 4): `<2, 5, 1> * 3 = <6, 15, 3>`. */
export function scale<V extends Vec>(v: V, k: number): V {
  assertVec('scale', 'v', v);
  assertFinite('scale', 'k', k);
  return v.map((x) => x * k) as unknown as V;
}

/**
 * The vector from point `p` to point `q`: `q − p` (SPEC topic 2). From `(x1, y1)` to
 * `(x2, y2)` it is `<x2 − x1, y2 − y1>`.
 */
export function vectorBetween<V extends Vec>(p: V, q: V): V {
  assertSameDim('vectorBetween', 'p', p, 'q', q);
  return q.map((x, i) => x - p[i]) as unknown as V;
}

/** `a • b = Σ aᵢ bᵢ` (SPEC topic 5): `<1, 2, 3> • <4, 5, 6> = 32`. */
export function dot(a: Vec, b: Vec): number {
  assertSameDim('dot', 'a', a, 'b', b);
  // dotSafe, not dotUnchecked, which returns NaN when products of opposite signs overflow.
  return dotSafe(a, b);
}

/** `|v| = sqrt(v₁² + … + vₙ²)` (SPEC topic 2): `|<2, 3>| = sqrt(13)`. Overflow-safe. */
export function length(v: Vec): number {
  assertVec('length', 'v', v);
  return lengthUnchecked(v);
}

/** `|v|²`, exact for integer inputs (no square root taken). */
export function lengthSquared(v: Vec): number {
  assertVec('lengthSquared', 'v', v);
  return dotUnchecked(v, v);
}

/**
 * The unit vector `v / |v|` (SPEC topic 2). The zero vector has no direction: reported as
 * `{ kind: 'degenerate', reason: 'zero-vector' }`.
 */
export function normalize<V extends Vec>(v: V): Built<V, 'zero-vector'> {
  assertVec('normalize', 'v', v);
  const len = lengthUnchecked(v);
  if (len === 0) return degenerate('zero-vector', 'the zero vector has no direction, so it has no unit vector');
  return { kind: 'ok', value: v.map((x) => x / len) as unknown as V };
}

/**
 * The angle θ in radians, `0 ≤ θ ≤ π`, between `a` and `b`, from `a • b = |a| |b| cos θ`
 * (SPEC topic 5). Computed as `atan2(|a × b|, a • b)` in 3D (and its n-D analogue), which stays
 * accurate for nearly parallel vectors where `acos` loses half the digits. A zero vector makes
 * no angle: `reason: 'zero-vector'`.
 */
export function angleBetween(a: Vec, b: Vec): Built<number, 'zero-vector'> {
  assertSameDim('angleBetween', 'a', a, 'b', b);
  const sc = unitSinCos(a, b);
  if (sc === null) return degenerate('zero-vector', 'a zero vector makes no angle with another vector');
  return { kind: 'ok', value: Math.atan2(sc.sin, sc.cos) };
}

/**
 * `sin θ` and `cos θ` of the angle between a and b, from their unit vectors, or null when
 * either is zero. `sin θ` is the length of the rejection of û from v̂, which (unlike
 * `sqrt(1 − cos²θ)`) keeps full relative accuracy for nearly parallel vectors.
 * @internal
 */
export function unitSinCos(a: Vec, b: Vec): { sin: number; cos: number } | null {
  const la = lengthUnchecked(a);
  const lb = lengthUnchecked(b);
  if (la === 0 || lb === 0) return null;
  const ua = a.map((x) => x / la);
  const ub = b.map((x) => x / lb);
  const cos = dotUnchecked(ua, ub);
  const sin = lengthUnchecked(ua.map((x, i) => x - cos * ub[i]));
  return { sin, cos };
}

/**
 * True when `a` and `b` are parallel: one is a scalar multiple of the other (SPEC topic 4),
 * up to the relative tolerance. The zero vector is `0 ·` any vector, so it is parallel to
 * every vector. Opposite directions count as parallel.
 */
export function isParallel(a: Vec, b: Vec): boolean {
  assertSameDim('isParallel', 'a', a, 'b', b);
  const sc = unitSinCos(a, b);
  return sc === null || isNegligible(sc.sin, 1);
}

/**
 * True when `a • b = 0` up to the relative tolerance (`|a • b| ≤ tol · |a| |b|`), SPEC topic 5.
 * The zero vector is perpendicular to every vector.
 */
export function isPerpendicular(a: Vec, b: Vec): boolean {
  assertSameDim('isPerpendicular', 'a', a, 'b', b);
  const sc = unitSinCos(a, b);
  return sc === null || isNegligible(sc.cos, 1);
}

/**
 * The cross product (3D only, SPEC topic 7):
 * `a × b = <a₂b₃ − a₃b₂, a₃b₁ − a₁b₃, a₁b₂ − a₂b₁>`. Orthogonal to a and b, length
 * `|a| |b| sin θ`, direction by the right-hand rule in a right-handed frame.
 */
export function cross(a: Vec3, b: Vec3): Vec3 {
  // Performance: the fast checks and the plain formula first (crossUnchecked's arithmetic, one
  // allocation); the naming checks only to explain a failure, the rescaled form only on overflow.
  if (isFiniteVec3(a) && isFiniteVec3(b)) {
    const x = a[1] * b[2] - a[2] * b[1] + 0, y = a[2] * b[0] - a[0] * b[2] + 0, z = a[0] * b[1] - a[1] * b[0] + 0;
    if (x - x + (y - y) + (z - z) === 0) return [x, y, z];
  }
  assertVec3('cross', 'a', a);
  assertVec3('cross', 'b', b);
  // crossSafe, not crossUnchecked, which returns NaN for e.g. a × a with a = <1e300, 1e300, 0>.
  return crossSafe(a, b);
}

/**
 * The skew matrix of `a` (3D, SPEC topic 7): `[[0, −a₃, a₂], [a₃, 0, −a₁], [−a₂, a₁, 0]]`, so that
 * `a × b = crossMatrix(a) · b` with b as a column.
 */
export function crossMatrix(a: Vec3): Matrix {
  assertVec3('crossMatrix', 'a', a);
  // `+ 0` as in crossUnchecked: a zero component gives 0, not −0 (without it, crossMatrix(<1, 0, 0>)
  // would print a −0 entry).
  return [
    [0, -a[2] + 0, a[1] + 0],
    [a[2] + 0, 0, -a[0] + 0],
    [-a[1] + 0, a[0] + 0, 0],
  ];
}

/**
 * The projection of `b` onto `a`: `((a • b) / |a|²) a` (SPEC topic 6). Projecting onto the
 * zero vector is undefined: `reason: 'zero-vector'`.
 */
export function projectOnto<V extends Vec>(b: V, a: V): Built<V, 'zero-vector'> {
  assertSameDim('projectOnto', 'b', b, 'a', a);
  const la = lengthUnchecked(a);
  if (la === 0) return degenerate('zero-vector', 'cannot project onto the zero vector: A = 0 has no direction');
  return { kind: 'ok', value: projectUnchecked(b, a, la) as unknown as V };
}

/**
 * `((a • b) / |a|²) a` for a non-zero `a` of length `la`. In the ordinary range this is the
 * notes' formula, exact for small integers; near overflow or underflow it goes through the
 * unit vector instead, so `|a|²` cannot become Infinity or 0.
 * @internal
 */
export function projectUnchecked(b: Vec, a: Vec, la: number): number[] {
  // The plain formula needs both lengths in range, not only |a|: a • b overflows for a huge b
  // (NaN components) and underflows for a tiny one (a zero projection).
  if (la > 1e-140 && la < 1e140 && inSafeRange(lengthUnchecked(b))) {
    const k = dotUnchecked(a, b) / dotUnchecked(a, a);
    return a.map((x) => k * x);
  }
  const u = a.map((x) => x / la);
  const k = dotUnchecked(b, u);
  return u.map((x) => k * x);
}

/**
 * The projection of `b` onto the plane through the origin with normal `n`:
 * `b − ((b • n) / |n|²) n` (SPEC topic 6). With r the projection onto n, `p + r = b`.
 * A zero normal defines no plane: `reason: 'zero-vector'`.
 */
export function projectOntoPlane<V extends Vec>(b: V, n: V): Built<V, 'zero-vector'> {
  assertSameDim('projectOntoPlane', 'b', b, 'n', n);
  const r = projectOnto(b, n);
  if (r.kind !== 'ok') return degenerate('zero-vector', 'cannot project onto a plane whose normal N is the zero vector');
  return { kind: 'ok', value: b.map((x, i) => x - r.value[i]) as unknown as V };
}

/**
 * The reflection of `l` about the normal `n` (SPEC topic 17): `R = 2 ((n • l) / |n|²) n − l`.
 * `l` points from the surface toward the light; `|R| = |l|` and R makes the same angle with n
 * as l. n need not be a unit vector; a zero n is `reason: 'zero-vector'`.
 */
export function reflect<V extends Vec>(l: V, n: V): Built<V, 'zero-vector'> {
  assertSameDim('reflect', 'l', l, 'n', n);
  const p = projectOnto(l, n);
  if (p.kind !== 'ok') return degenerate('zero-vector', 'cannot reflect about a zero normal N');
  return { kind: 'ok', value: l.map((x, i) => 2 * p.value[i] - x) as unknown as V };
}
