/**
 * Matrices and transformations (SPEC topics 3 and 8). A matrix is an array of rows. Points are
 * **row vectors**: a transform T applies as `x T`, and "first T1, then T2" is
 * `x T1 T2 = x (T1 T2)` — compose once, apply to every point.
 */
import type { Matrix, Vec, Vec3 } from './types';
import { assertMatrix, assertSquare, assertVec, assertVec3, assertFinite } from './validate';
import { dotSafe, maxAbs, productSafe } from './vectors';

/**
 * The determinant of an n × n matrix (SPEC topic 3): `det [[a, b], [c, d]] = ad − bc`, larger
 * ones by cofactor expansion along the top row, as in the notes (exact for small integer
 * matrices). Above 4 × 4 it switches to Gaussian elimination with partial pivoting, O(n³).
 */
export function det(m: Matrix): number {
  assertSquare('det', 'm', m);
  return detUnchecked(m);
}

/**
 * @internal The determinant of a validated square matrix. The cofactor and elimination
 * formulas alone return NaN when products overflow (`det [[1e300, 1e300], [1e300, 1e300]]` is
 * `Infinity − Infinity` for them, though the true 0 is representable). When the plain value is not finite,
 * the determinant is recomputed from the rows scaled to unit max-norm (finite, by Hadamard's
 * bound) and scaled back by the product of the row scales: finite when the true value is
 * representable, ±Infinity when it is not. Ordinary matrices take the plain formulas unchanged.
 */
export function detUnchecked(m: Matrix): number {
  const d = detPlain(m);
  if (Number.isFinite(d)) return d;
  const scales = m.map((row) => maxAbs(row));
  if (scales.some((s) => s === 0)) return 0;
  const ds = detPlain(m.map((row, i) => row.map((x) => x / scales[i])));
  return productSafe(ds, ...scales);
}

function detPlain(m: Matrix): number {
  const n = m.length;
  if (n === 1) return m[0][0];
  if (n === 2) return m[0][0] * m[1][1] - m[0][1] * m[1][0];
  if (n === 3) {
    return (
      m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    );
  }
  if (n === 4) {
    let sum = 0;
    for (let j = 0; j < 4; j++) {
      const minor = [1, 2, 3].map((i) => m[i].filter((_, k) => k !== j));
      sum += (j % 2 === 0 ? 1 : -1) * m[0][j] * detPlain(minor);
    }
    return sum;
  }
  return detByElimination(m);
}

function detByElimination(m: Matrix): number {
  const n = m.length;
  const a = m.map((row) => row.slice());
  let result = 1;
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(a[r][col]) > Math.abs(a[pivot][col])) pivot = r;
    if (a[pivot][col] === 0) return 0;
    if (pivot !== col) {
      [a[pivot], a[col]] = [a[col], a[pivot]];
      result = -result;
    }
    result *= a[col][col];
    for (let r = col + 1; r < n; r++) {
      const f = a[r][col] / a[col][col];
      for (let c = col; c < n; c++) a[r][c] -= f * a[col][c];
    }
  }
  return result;
}

/**
 * The product `a b` of an (n × m) and an (m × p) matrix: (n × p), entry (i, j) = row i of a •
 * column j of b (SPEC topic 8). Not commutative. Throws when the inner sizes differ.
 */
export function matMul(a: Matrix, b: Matrix): Matrix {
  // Performance: two 4 × 4 matrices of finite numbers (the homogeneous transforms) take an
  // unrolled product with one check of the 32 entries; the same sums in the same order as
  // `multiply`, so the same doubles. Anything else (or an overflow) goes the general way.
  if (is4x4(a) && is4x4(b)) {
    const out = product4x4(a, b);
    if (out !== null) return out;
  }
  return multiply('matMul', 'a', a, 'b', b);
}

/** True when m is 4 rows of 4 finite numbers (`x − x` is 0 only for a finite x). */
function is4x4(m: unknown): m is Matrix {
  if (!Array.isArray(m) || m.length !== 4) return false;
  let s = 0;
  for (let i = 0; i < 4; i++) {
    const r: unknown = m[i];
    if (!Array.isArray(r) || r.length !== 4) return false;
    const x = r[0], y = r[1], z = r[2], w = r[3];
    if (typeof x !== 'number' || typeof y !== 'number' || typeof z !== 'number' || typeof w !== 'number') return false;
    s += x - x + (y - y) + (z - z) + (w - w);
  }
  return s === 0;
}

/** Row `ai` (4 entries) times the 4 × 4 matrix b, unrolled: `0 + a₀ b₀ⱼ + a₁ b₁ⱼ + a₂ b₂ⱼ + a₃ b₃ⱼ`. */
function row4(ai: readonly number[], b: Matrix): number[] {
  const b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3];
  const x0 = ai[0], x1 = ai[1], x2 = ai[2], x3 = ai[3];
  return [
    0 + x0 * b0[0] + x1 * b1[0] + x2 * b2[0] + x3 * b3[0],
    0 + x0 * b0[1] + x1 * b1[1] + x2 * b2[1] + x3 * b3[1],
    0 + x0 * b0[2] + x1 * b1[2] + x2 * b2[2] + x3 * b3[2],
    0 + x0 * b0[3] + x1 * b1[3] + x2 * b2[3] + x3 * b3[3],
  ];
}

/** The 4 × 4 product row by row (as `multiply` sums it), or null when an entry is not finite. */
function product4x4(a: Matrix, b: Matrix): Matrix | null {
  const out = [row4(a[0], b), row4(a[1], b), row4(a[2], b), row4(a[3], b)];
  let s = 0;
  for (const r of out) s += r[0] - r[0] + (r[1] - r[1]) + (r[2] - r[2]) + (r[3] - r[3]);
  return s === 0 ? out : null;
}

/**
 * `a b`, validated under the caller's function and argument names (so that `compose` reports
 * misuse as `compose: t1 …`, not as `matMul: a …`).
 */
function multiply(fn: string, nameA: string, a: Matrix, nameB: string, b: Matrix): Matrix {
  assertMatrix(fn, nameA, a);
  assertMatrix(fn, nameB, b);
  const n = a.length;
  const m = b.length;
  const p = b[0].length;
  if (a[0].length !== m) {
    throw new TypeError(
      `${fn}: cannot multiply a ${n} × ${a[0].length} matrix by a ${m} × ${p} matrix: ` +
        `${nameA} needs as many columns (${a[0].length}) as ${nameB} has rows (${m})`,
    );
  }
  const out: number[][] = [];
  // Performance: every entry is summed in the same order as before (0 + a[i][0] b[0][j] +
  // a[i][1] b[1][j] + …), so the results are bit-for-bit the same, but the rows are built whole
  // (`new Array(p).fill(0)` then `+=` re-allocated each row on its first double), and a product by
  // a 4 × 4 matrix (the homogeneous transforms) is unrolled.
  const by4 = m === 4 && p === 4;
  for (let i = 0; i < n; i++) {
    const ai = a[i];
    let row: number[];
    if (by4) {
      row = row4(ai, b);
    } else {
      row = [];
      for (let j = 0; j < p; j++) {
        let sum = 0;
        for (let k = 0; k < m; k++) sum += ai[k] * b[k][j];
        row.push(sum);
      }
    }
    // An entry whose products overflowed (possibly to Infinity − Infinity = NaN) is
    // recomputed as an overflow-safe dot product of row i and column j.
    for (let j = 0; j < p; j++) {
      const x = row[j];
      if (x - x !== 0) row[j] = dotSafe(ai, b.map((r) => r[j])); // x − x ≠ 0: x is ±Infinity or NaN
    }
    out.push(row);
  }
  return out;
}

/** The transpose: rows become columns. */
export function transpose(m: Matrix): Matrix {
  assertMatrix('transpose', 'm', m);
  return m[0].map((_, j) => m.map((row) => row[j]));
}

/** The n × n identity matrix. */
export function identity(n: number): Matrix {
  if (!Number.isInteger(n) || n < 1) throw new TypeError(`identity: n must be a positive integer, got ${n}`);
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)));
}

/**
 * Applies T to the row vector x: `x T` (SPEC topic 8). When x has one entry fewer than T has
 * rows, x is a point in homogeneous form: it is extended with w = 1, multiplied, and divided by
 * the resulting w (1 for every affine preset here). Throws when the sizes do not fit, or when a
 * projective T sends the point to infinity (w = 0).
 */
export function applyTransform<V extends Vec>(x: V, t: Matrix): V {
  assertVec('applyTransform', 'x', x);
  assertMatrix('applyTransform', 'T', t);
  const rows = t.length;
  if (x.length === rows) return multiply('applyTransform', 'x', [x], 'T', t)[0] as unknown as V;
  if (x.length + 1 === rows && t[0].length === rows) {
    const h = [...x, 1];
    const y = multiply('applyTransform', 'x', [h], 'T', t)[0];
    const w = y[rows - 1];
    if (w === 0) throw new RangeError('applyTransform: T sends x to infinity (homogeneous w = 0)');
    const out = y.slice(0, -1).map((c) => (w === 1 ? c : c / w));
    // `c / w` is `Infinity / Infinity = NaN` when both homogeneous products overflow, though
    // their ratio may well be representable. Such an entry is recomputed from x and from
    // its column and the w column of T, each scaled to unit max-norm (the ratio is unchanged
    // by scaling the point, and is rescaled by the ratio of the column scales).
    for (let i = 0; i < out.length; i++) {
      if (!Number.isNaN(out[i])) continue;
      const ci = t.map((r) => r[i]);
      const cw = t.map((r) => r[rows - 1]);
      const mi = maxAbs(ci);
      const mw = maxAbs(cw);
      const hu = h.map((c) => c / maxAbs(h));
      const yi = dotSafe(hu, ci.map((c) => c / mi));
      const wi = dotSafe(hu, cw.map((c) => c / mw));
      out[i] = productSafe(yi / wi, mi, 1 / mw);
    }
    return out as unknown as V;
  }
  throw new TypeError(
    `applyTransform: x has ${x.length} entries but T is ${rows} × ${t[0].length}; ` +
      `x needs ${rows} entries (or ${rows - 1} for a homogeneous point)`,
  );
}

/** `T1 T2`: the single matrix that applies T1 first, then T2, to row vectors (SPEC topic 8). */
export function compose(t1: Matrix, t2: Matrix): Matrix {
  // Misuse names compose and t1 / t2, not the shared multiply's generic names.
  return multiply('compose', 't1', t1, 't2', t2);
}

/** Homogeneous 4 × 4 translation by `<tx, ty, tz>` (row-vector form: the offset is the last row). */
export function translation(tx: number, ty: number, tz: number): Matrix {
  [tx, ty, tz].forEach((v, i) => assertFinite('translation', ['tx', 'ty', 'tz'][i], v));
  return [
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [tx, ty, tz, 1],
  ];
}

/** Homogeneous 4 × 4 scaling by sx, sy, sz along the axes. */
export function scaling(sx: number, sy: number, sz: number): Matrix {
  [sx, sy, sz].forEach((v, i) => assertFinite('scaling', ['sx', 'sy', 'sz'][i], v));
  return [
    [sx, 0, 0, 0],
    [0, sy, 0, 0],
    [0, 0, sz, 0],
    [0, 0, 0, 1],
  ];
}

function rotation(fn: string, angle: number, a: number, b: number): Matrix {
  assertFinite(fn, 'angle', angle);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const m = [
    [1, 0, 0, 0],
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
  // Row-vector form of the rotation taking axis a toward axis b: x'_a = x_a c − x_b s, x'_b = x_a s + x_b c.
  m[a][a] = c;
  m[a][b] = s;
  m[b][a] = -s;
  m[b][b] = c;
  return m;
}

/**
 * Homogeneous rotation by `angle` radians about the x axis, counter-clockwise seen from +x in
 * a right-handed frame (y toward z). Row-vector form, so it is the transpose of the
 * column-vector matrix found in most books.
 */
export function rotationX(angle: number): Matrix {
  return rotation('rotationX', angle, 1, 2);
}

/** Homogeneous rotation by `angle` radians about the y axis (z toward x), row-vector form. */
export function rotationY(angle: number): Matrix {
  return rotation('rotationY', angle, 2, 0);
}

/** Homogeneous rotation by `angle` radians about the z axis (x toward y), row-vector form. */
export function rotationZ(angle: number): Matrix {
  return rotation('rotationZ', angle, 0, 1);
}

/** Shear factors: `xy` adds `xy · y` to x, and so on (x' = x + xy·y + xz·z, …). */
export interface ShearFactors {
  readonly xy?: number;
  readonly xz?: number;
  readonly yx?: number;
  readonly yz?: number;
  readonly zx?: number;
  readonly zy?: number;
}

/** Homogeneous 4 × 4 shear, row-vector form: `x' = x + xy·y + xz·z`, `y' = y + yx·x + yz·z`, `z' = z + zx·x + zy·y`. */
export function shear(f: ShearFactors): Matrix {
  // Checked before the destructuring, which would fail on shear(undefined) with a message naming
  // neither the function nor its argument.
  if (typeof f !== 'object' || f === null) throw new TypeError(`shear: f must be an object of shear factors, got ${f === null ? 'null' : typeof f}`);
  const { xy = 0, xz = 0, yx = 0, yz = 0, zx = 0, zy = 0 } = f;
  Object.entries({ xy, xz, yx, yz, zx, zy }).forEach(([k, v]) => assertFinite('shear', k, v));
  // Column j of the row-vector matrix holds the coefficients of output j.
  return [
    [1, yx, zx, 0],
    [xy, 1, zy, 0],
    [xz, yz, 1, 0],
    [0, 0, 0, 1],
  ];
}

/** `det [x; y; z]` with the three vectors as rows (the scalar triple product `x • (y × z)`). */
export function det3(x: Vec3, y: Vec3, z: Vec3): number {
  // det3 is public, so it validates: unchecked, det3([1, 2], …) would return NaN instead of throwing.
  assertVec3('det3', 'x', x);
  assertVec3('det3', 'y', y);
  assertVec3('det3', 'z', z);
  return detUnchecked([x, y, z]);
}
