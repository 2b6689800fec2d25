/**
 * Shared fast-check generators and checks for the intersection tests. Every property runs with
 * {@link RUNS}: a fixed seed (reproducible) and at least 1,000 runs.
 */
import fc from 'fast-check';
import { expect } from 'vitest';
import type { Polyhedron, Ray, Vec, Vec3 } from '../../../../src/core';

/** Seed and run count of every property (fc.assert's parameters). */
export const RUNS = { seed: 0x5eed_2024, numRuns: 1000 } as const;

/** The relative tolerance the checks allow (the core's own is 1e-12; results are far better). */
export const TOL = 1e-12;

// ---------------------------------------------------------------------------------------------
// Ordinary inputs: uniform, unbiased doubles (fast-check's biased doubles land on 0, ±max and
// small integers, which makes rays run exactly along edges; the named tests cover those cases).

/** A uniform double in [min, max] with 30 random bits. */
export function uniform(min: number, max: number): fc.Arbitrary<number> {
  return fc.noBias(fc.integer({ min: 0, max: 2 ** 30 })).map((i) => min + ((max - min) * i) / 2 ** 30);
}

/** A uniform point in the cube [−s, s]³. */
export function point(s = 10): fc.Arbitrary<Vec3> {
  return fc.tuple(uniform(-s, s), uniform(-s, s), uniform(-s, s));
}

/** A direction of length in [0.05, 1] · 10^(−2…2), never tiny relative to its components. */
export function direction(): fc.Arbitrary<Vec3> {
  return fc
    .tuple(point(1), uniform(-2, 2))
    .filter(([v]) => norm(v) > 0.05)
    .map(([v, e]) => scaleV(v, 10 ** e));
}

/** A positive scale factor k in [1e-3, 1e3] (log-uniform). */
export const scaleFactor: fc.Arbitrary<number> = uniform(-3, 3).map((e) => 10 ** e);

/** A power of two 2^j, j in [−20, 20]: scaling by it is exact. */
export const powerOfTwo: fc.Arbitrary<number> = fc.integer({ min: -20, max: 20 }).map((j) => 2 ** j);

// ---------------------------------------------------------------------------------------------
// Extreme inputs: every magnitude from 1e-300 to 1e300, ±0, mixed within one tuple.

/** A finite double from 1e-300 to 1e300 in magnitude, or ±0, or an ordinary value. */
export const extremeNumber: fc.Arbitrary<number> = fc.oneof(
  { weight: 1, arbitrary: fc.constantFrom(0, -0) },
  {
    weight: 8,
    arbitrary: fc
      .tuple(fc.double({ min: 1, max: 9.999, noNaN: true }), fc.integer({ min: -300, max: 299 }), fc.boolean())
      .map(([m, e, neg]) => (neg ? -1 : 1) * m * 10 ** e),
  },
  { weight: 2, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
  { weight: 1, arbitrary: fc.integer({ min: -3, max: 3 }) },
);

/** A 3-tuple of {@link extremeNumber}s, sometimes all of one magnitude, sometimes mixed. */
export const extremeVec3: fc.Arbitrary<Vec3> = fc.oneof(
  fc.tuple(extremeNumber, extremeNumber, extremeNumber),
  fc
    .tuple(fc.integer({ min: -300, max: 299 }), point(1))
    .map(([e, v]) => scaleV(v, 10 ** e)),
);

/** A non-negative extreme number (radii, half-axes); includes 0 and −0. */
export const extremeNonNegative: fc.Arbitrary<number> = extremeNumber.map((x) => (x < 0 ? -x : x));

/** A value at most a few ulps from `x` (to make differences of extreme inputs tiny or subnormal). */
export function nearby(x: number, ulps: number): number {
  return x + ulps * Number.EPSILON * x;
}

// ---------------------------------------------------------------------------------------------
// Vector helpers (plain arithmetic, independent of the core).

export const norm = (v: Vec): number => Math.hypot(...v);
export const subV = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const addV = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const scaleV = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
export const dotV = (a: Vec, b: Vec): number => a.reduce((s, x, i) => s + x * b[i], 0);
export const crossV = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const at = (ray: Ray, t: number): Vec3 => addV(ray.origin, scaleV(ray.direction, t));

/** Expects |a − b| ≤ tol · scale in the Euclidean norm (vitest's expect only runs on failure: fast). */
export function expectNear(a: Vec, b: Vec, scale: number, tol = TOL, what = 'point'): void {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += (a[i] - b[i]) ** 2;
  const d = Math.sqrt(s);
  if (!(d <= tol * scale)) {
    expect(d, `${what}: |[${a.join(', ')}] − [${b.join(', ')}]| = ${d} > ${tol} · ${scale}`).toBeLessThanOrEqual(tol * scale);
  }
}

/** Expects |a − b| ≤ tol · scale for numbers. */
export function expectClose(a: number, b: number, scale: number, tol = TOL, what = 'value'): void {
  if (!(Math.abs(a - b) <= tol * scale)) {
    expect(Math.abs(a - b), `${what}: |${a} − ${b}| > ${tol} · ${scale}`).toBeLessThanOrEqual(tol * scale);
  }
}

/** Throws (through vitest's expect, for a readable message) unless `ok`. */
export function check(ok: boolean, message: string): void {
  if (!ok) expect.fail(message);
}

/** Every number anywhere inside `value` (deep), with its path. */
export function numbersIn(value: unknown, path = 'result'): [string, number][] {
  if (typeof value === 'number') return [[path, value]];
  if (Array.isArray(value)) return value.flatMap((x, i) => numbersIn(x, `${path}[${i}]`));
  if (value && typeof value === 'object') return Object.entries(value).flatMap(([k, x]) => numbersIn(x, `${path}.${k}`));
  return [];
}

/**
 * The extreme-value contract: never NaN anywhere; a miss or degenerate result has a reason and a
 * message; a hit has a finite t ≥ 0 (for rays) and a finite point, and so do the extra points it
 * names (`other`, `s`).
 */
export function expectSane(result: unknown, { ray = true }: { ray?: boolean } = {}): void {
  const r = result as { kind: string; reason?: string; message?: string; t?: number; point?: Vec; other?: { t: number; point: Vec }; s?: number };
  const show = () => JSON.stringify(result, (_, x) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x));
  for (const [path, x] of numbersIn(result)) check(!Number.isNaN(x), `${path} is NaN in ${show()}`);
  check(r.kind === 'hit' || r.kind === 'miss' || r.kind === 'degenerate', `unexpected kind in ${show()}`);
  if (r.kind === 'hit') {
    check(Number.isFinite(r.t) && (!ray || r.t! >= 0), `a hit needs a finite t ≥ 0: ${show()}`);
    check(r.point!.every(Number.isFinite), `a hit needs a finite point: ${show()}`);
    if (r.other) check(Number.isFinite(r.other.t) && r.other.point.every(Number.isFinite), `other must be finite: ${show()}`);
    if (r.s !== undefined) check(Number.isFinite(r.s), `s must be finite: ${show()}`);
  } else {
    check(typeof r.reason === 'string' && r.reason.length > 0, `a miss needs a reason: ${show()}`);
    check(typeof r.message === 'string' && r.message.length > 0, `a miss needs a message: ${show()}`);
  }
}

// ---------------------------------------------------------------------------------------------
// Convex polyhedra: a box, a tetrahedron and an octahedron, faces counter-clockwise from outside,
// under random affine maps x ↦ x M + b with det M > 0 (which keeps the faces' orientation).

/** The unit cube [0, 1]³; vertex index = x + 2y + 4z. */
export const CUBE: Polyhedron = {
  vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]],
  faces: [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]],
};

/** The corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1). */
export const TETRAHEDRON: Polyhedron = {
  vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
  faces: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
};

/** The octahedron with vertices ±x, ±y, ±z; one face per octant. */
export const OCTAHEDRON: Polyhedron = (() => {
  const vertices: Vec3[] = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  const faces: number[][] = [];
  for (const sx of [1, -1]) for (const sy of [1, -1]) for (const sz of [1, -1]) {
    const f = [sx > 0 ? 0 : 1, sy > 0 ? 2 : 3, sz > 0 ? 4 : 5];
    faces.push(sx * sy * sz > 0 ? f : f.reverse());
  }
  return { vertices, faces };
})();

export const SHAPES = [CUBE, TETRAHEDRON, OCTAHEDRON] as const;

/** det of a 3 × 3 matrix given as 9 numbers, row-major. */
export function det9(m: readonly number[]): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/** x M + b for a row vector x, M row-major. */
export function affine(x: Vec3, m: readonly number[], b: Vec3): Vec3 {
  return [
    x[0] * m[0] + x[1] * m[3] + x[2] * m[6] + b[0],
    x[0] * m[1] + x[1] * m[4] + x[2] * m[7] + b[1],
    x[0] * m[2] + x[1] * m[5] + x[2] * m[8] + b[2],
  ];
}

/** A random convex polyhedron: one of {@link SHAPES} under a random affine map with det ≥ 0.3. */
export const convexPolyhedron: fc.Arbitrary<Polyhedron> = fc
  .tuple(fc.constantFrom(...SHAPES), fc.array(uniform(-2, 2), { minLength: 9, maxLength: 9 }), point(5))
  .filter(([, m]) => Math.abs(det9(m)) >= 0.3)
  .map(([shape, m, b]) => {
    // A negative determinant would turn the faces inside out: negate a row to make it positive.
    const mm = det9(m) > 0 ? m : [-m[0], -m[1], -m[2], ...m.slice(3)];
    return { vertices: shape.vertices.map((v) => affine(v, mm, b)), faces: shape.faces };
  });

/** The centroid of the vertices (inside a convex polyhedron). */
export function centroid(points: readonly Vec3[]): Vec3 {
  const s = points.reduce((acc, p) => addV(acc, p), [0, 0, 0] as Vec3);
  return scaleV(s, 1 / points.length);
}

/** The largest |vertex| of a polyhedron or polygon. */
export function extent(points: readonly Vec3[]): number {
  return Math.max(...points.map(norm));
}

/**
 * A convex polygon: `n` points at sorted random angles on an ellipse `c + cos θ U + sin θ W`
 * (any U, W that are not parallel), so it is strictly convex, counter-clockwise about U × W.
 */
export const convexPolygon: fc.Arbitrary<Vec3[]> = fc
  .tuple(fc.integer({ min: 3, max: 8 }), point(5), point(3), point(3), fc.array(uniform(0, 1), { minLength: 8, maxLength: 8 }))
  .filter(([, , u, w]) => norm(crossV(u, w)) > 0.5)
  .map(([n, c, u, w, fractions]) => {
    // Sorted angles at least 0.1 rad apart: cumulative positive gaps scaled to just under 2π.
    const gaps = fractions.slice(0, n).map((f) => 0.1 + f);
    const total = gaps.reduce((a, b) => a + b, 0);
    let theta = 0;
    return gaps.map((g) => {
      const p = addV(c, addV(scaleV(u, Math.cos(theta)), scaleV(w, Math.sin(theta))));
      theta += (g / total) * (2 * Math.PI - 0.05);
      return p;
    });
  });

/** A random point inside a polygon or polyhedron: a convex combination of its vertices. */
export function convexCombination(points: readonly Vec3[], weights: readonly number[]): Vec3 {
  const w = points.map((_, i) => 0.01 + Math.abs(weights[i % weights.length]));
  const total = w.reduce((a, b) => a + b, 0);
  return points.reduce((acc, p, i) => addV(acc, scaleV(p, w[i] / total)), [0, 0, 0] as Vec3);
}
