// Two lines (SPEC topic 23): N = v0 × v1, n1 = v1 × N, t = (n1 • P1 − n1 • P0) / (n1 • v0).
// Every branch by name (2D and 3D), misuse, and properties (the point lies on both lines, skew
// distance, rays vs lines, |v| independence, extreme inputs).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { intersectLines, type Line, type LinesResult, type Vec, type Vec2, type Vec3 } from '../../../src/core';
import {
  RUNS, TOL, addV, crossV, direction, dotV, expectClose, expectNear, expectSane, extremeNumber, extremeVec3, norm,
  point, powerOfTwo, scaleFactor, scaleV, subV, uniform,
} from './support/arbitraries';

const line = <V extends Vec>(origin: V, direction: V): Line<V> => ({ origin, direction });
const on = (l: Line<Vec>, t: number): number[] => l.origin.map((x, i) => x + t * l.direction[i]);

describe('intersectLines: every branch', () => {
  it('3D lines that cross: t on the first, s on the second, the point', () => {
    expect(intersectLines(line<Vec3>([0, 0, 0], [1, 0, 0]), line<Vec3>([2, -1, 0], [0, 2, 0]))).toEqual({ kind: 'hit', t: 2, s: 0.5, point: [2, 0, 0] });
  });
  it('2D lines: read in z = 0, the point is 2D', () => {
    expect(intersectLines(line<Vec2>([0, 0], [1, 1]), line<Vec2>([0, 2], [1, -1]))).toEqual({ kind: 'hit', t: 1, s: 1, point: [1, 1] });
  });
  it('parallel: N = v0 × v1 = 0 and the lines are distinct (2D and 3D)', () => {
    expect(intersectLines(line<Vec2>([0, 0], [1, 1]), line<Vec2>([0, 1], [-2, -2]))).toMatchObject({ kind: 'miss', reason: 'parallel' });
    expect(intersectLines(line<Vec3>([0, 0, 0], [1, 2, 3]), line<Vec3>([0, 0, 1], [2, 4, 6]))).toMatchObject({ kind: 'miss', reason: 'parallel' });
  });
  it('coincident: the same line, parametrized differently', () => {
    expect(intersectLines(line<Vec3>([0, 0, 0], [1, 2, 3]), line<Vec3>([2, 4, 6], [-0.5, -1, -1.5]))).toMatchObject({ kind: 'miss', reason: 'coincident' });
    expect(intersectLines(line<Vec2>([1, 1], [1, 0]), line<Vec2>([5, 1], [3, 0]))).toMatchObject({ kind: 'miss', reason: 'coincident' });
  });
  it('skew (3D only): not coplanar, with their distance', () => {
    expect(intersectLines(line<Vec3>([0, 0, 0], [1, 0, 0]), line<Vec3>([0, 0, 3], [0, 1, 0]))).toMatchObject({ kind: 'miss', reason: 'skew', distance: 3 });
    // x = y in z = 0 against a line that crosses z = 0 at (1, −4, 0): skew, distance 2·sqrt(2)·… > 0.
    const r = intersectLines(line<Vec3>([0, 0, 0], [1, 1, 0]), line<Vec3>([1, 0, 2], [0, 1, 0.5]));
    expect(r).toMatchObject({ kind: 'miss', reason: 'skew' });
    expect((r as { distance: number }).distance).toBeGreaterThan(0);
  });
  it('behind-origin for the first ray: the lines cross at t < 0 (with t and s)', () => {
    const a = line<Vec3>([0, 0, 0], [1, 0, 0]);
    const b = line<Vec3>([-2, -1, 0], [0, 1, 0]);
    expect(intersectLines(a, b, { firstIsRay: true })).toMatchObject({ kind: 'miss', reason: 'behind-origin', t: -2, s: 1 });
    expect(intersectLines(a, b)).toMatchObject({ kind: 'hit', t: -2, s: 1 }); // as lines they meet
    expect(intersectLines(a, b, { secondIsRay: true })).toMatchObject({ kind: 'hit', t: -2, s: 1 }); // s ≥ 0
  });
  it('behind-origin for the second ray: s < 0', () => {
    const a = line<Vec3>([0, 0, 0], [1, 0, 0]);
    const b = line<Vec3>([2, 1, 0], [0, 1, 0]);
    expect(intersectLines(a, b, { secondIsRay: true })).toMatchObject({ kind: 'miss', reason: 'behind-origin', t: 2, s: -1 });
    expect(intersectLines(a, b, { firstIsRay: true })).toMatchObject({ kind: 'hit', t: 2, s: -1 });
  });
  it('a ray against a line (the notes: "works for a ray against a line too, then t ≥ 0")', () => {
    expect(intersectLines(line<Vec2>([0, 0], [2, 0]), line<Vec2>([3, -5], [0, 1]), { firstIsRay: true })).toEqual({ kind: 'hit', t: 1.5, s: 5, point: [3, 0] });
  });
  it('zero direction: degenerate, naming which', () => {
    const r0 = intersectLines(line<Vec3>([0, 0, 0], [0, 0, 0]), line<Vec3>([1, 0, 0], [0, 1, 0]));
    expect(r0).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    expect((r0 as { message: string }).message).toMatch(/v0/);
    const r1 = intersectLines(line<Vec2>([0, 0], [1, 0]), line<Vec2>([1, 0], [-0, 0]));
    expect(r1).toMatchObject({ kind: 'miss', reason: 'degenerate' });
    expect((r1 as { message: string }).message).toMatch(/v1/);
  });
  it('nearly parallel within the tolerance counts as parallel; a visible angle does not', () => {
    expect(intersectLines(line<Vec2>([0, 0], [1, 0]), line<Vec2>([0, 1], [1, 1e-14]))).toMatchObject({ reason: 'parallel' });
    expect(intersectLines(line<Vec2>([0, 0], [1, 0]), line<Vec2>([0, 1], [1, 1e-6]))).toMatchObject({ kind: 'hit' });
  });
  it('a crossing beyond the floating-point range: degenerate, not Infinity', () => {
    const r = intersectLines(line<Vec2>([0, 0], [1, 0]), line<Vec2>([0, 1e300], [1, -1e-10]));
    expectSane(r, { ray: false });
    expect(r).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
  it('a finite t whose point overflows: degenerate, not a point at Infinity', () => {
    // The x axis from (1e308, 0) against a line crossing it at x = 2.5e308: t = 1.5e308 and s are
    // finite, but the point P0 + t v0 is beyond the range.
    const r = intersectLines(line<Vec2>([1e308, 0], [1, 0]), line<Vec2>([1.5e308, -1e302], [1, 1e-6]));
    expectSane(r, { ray: false });
    expect(r).toMatchObject({ kind: 'miss', reason: 'degenerate' });
  });
});

describe('misuse throws, naming the argument', () => {
  const call = (a: unknown, b: unknown) => () => intersectLines(a as Line<Vec>, b as Line<Vec>);
  it('wrong tuple length: mixed 2D/3D, or 4D', () => {
    expect(call(line([0, 0], [1, 0]), line([0, 0, 0], [1, 0, 0]))).toThrow(/intersectLines: second\.origin must have 2 components/);
    expect(call(line([0, 0, 0], [1, 0]), line([0, 0, 0], [1, 0, 0]))).toThrow(/intersectLines: first\.direction must have 3 components/);
    expect(call(line([0, 0, 0, 0], [1, 0, 0, 0]), line([0, 0, 0, 0], [0, 1, 0, 0]))).toThrow(/intersectLines: lines must be 2D or 3D, got 4 components/);
  });
  it('NaN', () => {
    expect(call(line([0, NaN], [1, 0]), line([0, 0], [0, 1]))).toThrow(/intersectLines: first\.origin\[1\] must be a finite number, got NaN/);
  });
  it('±Infinity', () => {
    expect(call(line([0, 0], [1, 0]), line([0, 0], [Infinity, 1]))).toThrow(/second\.direction\[0\] must be a finite number, got Infinity/);
    expect(call(line([0, 0], [1, 0]), line([-Infinity, 0], [0, 1]))).toThrow(/second\.origin\[0\] must be a finite number, got -Infinity/);
  });
  it('not a line', () => {
    expect(call(undefined, line([0, 0], [0, 1]))).toThrow(/intersectLines: first\.origin must be a tuple of numbers/);
    expect(call(line([0, 0], [0, 1]), null)).toThrow(/intersectLines: second\.origin must be a tuple of numbers/);
  });
});

// ---------------------------------------------------------------------------------------------

/** Two 3D lines through a common point X (directions toward or away from X, any length). */
const crossingCase = fc
  .record({ x: point(10), p0: point(10), p1: point(10), a: uniform(-3, 3), b: uniform(-3, 3) })
  .filter(({ x, p0, p1, a, b }) => Math.abs(a) > 0.05 && Math.abs(b) > 0.05 && norm(subV(x, p0)) > 0.1 && norm(subV(x, p1)) > 0.1)
  .map(({ x, p0, p1, a, b }) => ({ x, first: line<Vec3>(p0, scaleV(subV(x, p0), a)), second: line<Vec3>(p1, scaleV(subV(x, p1), b)) }))
  .filter(({ first, second }) => norm(crossV(first.direction, second.direction)) > 1e-3 * norm(first.direction) * norm(second.direction));

const scaleOf = (a: Line<Vec>, b: Line<Vec>, t = 0, s = 0) =>
  norm(a.origin) + norm(b.origin) + Math.abs(t) * norm(a.direction) + Math.abs(s) * norm(b.direction);

function expectOnBoth(r: LinesResult<Vec>, a: Line<Vec>, b: Line<Vec>, tol = TOL): void {
  if (r.kind !== 'hit') throw new Error(`expected a hit, got ${r.reason}`);
  const scale = scaleOf(a, b, r.t, r.s);
  expect(r.point.length).toBe(a.origin.length);
  expectNear(r.point, on(a, r.t), scale, 1e-15, 'the point is P0 + t v0');
  expectNear(r.point, on(b, r.s), scale, tol, 'the point is P1 + s v1');
}

describe('properties (seeded, 1,000 runs each)', () => {
  it('3D lines through a common point: a hit, at that point, on both lines', () => {
    fc.assert(
      fc.property(crossingCase, ({ x, first, second }) => {
        const r = intersectLines(first, second);
        expectOnBoth(r, first, second);
        expectNear((r as { point: Vec3 }).point, x, scaleOf(first, second) + norm(x), 1e-11, 'the common point');
      }),
      RUNS,
    );
  });

  it('random 2D lines: a hit on both lines, or parallel', () => {
    const p2 = fc.tuple(uniform(-10, 10), uniform(-10, 10));
    fc.assert(
      fc.property(p2, p2, p2, p2, (o0, d0, o1, d1) => {
        fc.pre(Math.hypot(...d0) > 0.05 && Math.hypot(...d1) > 0.05);
        const a = line<Vec2>(o0, d0), b = line<Vec2>(o1, d1);
        const sin = Math.abs(d0[0] * d1[1] - d0[1] * d1[0]) / (Math.hypot(...d0) * Math.hypot(...d1));
        const r = intersectLines(a, b);
        if (sin < 1e-9) return void expect(['parallel', 'coincident', undefined]).toContain((r as { reason?: string }).reason);
        expectOnBoth(r, a, b, TOL / sin);
      }),
      RUNS,
    );
  });

  it('random 3D lines: skew with the right distance, or a hit on both lines', () => {
    fc.assert(
      fc.property(point(10), direction(), point(10), direction(), (p0, v0, p1, v1) => {
        const n = crossV(v0, v1);
        const sin = norm(n) / (norm(v0) * norm(v1));
        fc.pre(sin > 1e-6);
        const a = line<Vec3>(p0, v0), b = line<Vec3>(p1, v1);
        const r = intersectLines(a, b);
        const distance = Math.abs(dotV(subV(p1, p0), n)) / norm(n);
        if (r.kind === 'hit') {
          expect(distance).toBeLessThanOrEqual(1e-9 * scaleOf(a, b));
          expectOnBoth(r, a, b, TOL / sin);
        } else {
          expect(r).toMatchObject({ reason: 'skew' });
          expectClose((r as { distance: number }).distance, distance, scaleOf(a, b), TOL, 'skew distance');
        }
      }),
      RUNS,
    );
  });

  it('rays: firstIsRay / secondIsRay give the line result, or behind-origin exactly when t < 0 / s < 0', () => {
    fc.assert(
      fc.property(crossingCase, fc.boolean(), fc.boolean(), ({ first, second }, r0, r1) => {
        const asLines = intersectLines(first, second);
        if (asLines.kind !== 'hit') throw new Error('crossing lines must meet');
        const asRays = intersectLines(first, second, { firstIsRay: r0, secondIsRay: r1 });
        if ((r0 && asLines.t < 0) || (r1 && asLines.s < 0)) {
          expect(asRays).toMatchObject({ kind: 'miss', reason: 'behind-origin', t: asLines.t, s: asLines.s });
        } else {
          expect(asRays).toEqual(asLines);
        }
      }),
      RUNS,
    );
  });

  it('t is independent of |v0| (and s of |v1|): scaling by k > 0 divides it by k; by a power of two, exactly', () => {
    fc.assert(
      fc.property(crossingCase, scaleFactor, powerOfTwo, ({ first, second }, k, p2) => {
        const base = intersectLines(first, second);
        if (base.kind !== 'hit') throw new Error('crossing lines must meet');
        const k0 = intersectLines(line(first.origin, scaleV(first.direction, k)), second);
        const k1 = intersectLines(first, line(second.origin, scaleV(second.direction, k)));
        const scale = scaleOf(first, second, base.t, base.s);
        if (k0.kind !== 'hit' || k1.kind !== 'hit') throw new Error('scaled crossing lines must meet');
        expectClose(k0.t * k * norm(first.direction), base.t * norm(first.direction), scale, TOL, 't · k');
        expectClose(k0.s * norm(second.direction), base.s * norm(second.direction), scale, TOL, 's unchanged');
        expectClose(k1.s * k * norm(second.direction), base.s * norm(second.direction), scale, TOL, 's · k');
        const e0 = intersectLines(line(first.origin, scaleV(first.direction, p2)), second);
        const e1 = intersectLines(first, line(second.origin, scaleV(second.direction, p2)));
        expect(e0).toMatchObject({ kind: 'hit', t: base.t / p2, s: base.s });
        expect(e1).toMatchObject({ kind: 'hit', t: base.t, s: base.s / p2 });
      }),
      RUNS,
    );
  });
});

describe('extreme values (1e-300 … 1e300, ±0, mixed magnitudes)', () => {
  it('3D: every result is a miss/degenerate with a reason or a hit with finite t, s and point — never NaN', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, extremeVec3, fc.boolean(), (p0, v0, p1, v1, asRays) => {
        const r = intersectLines(line(p0, v0), line(p1, v1), { firstIsRay: asRays, secondIsRay: asRays });
        expectSane(r, { ray: asRays });
      }),
      RUNS,
    );
  });
  it('2D: likewise', () => {
    const e2 = fc.tuple(extremeNumber, extremeNumber);
    fc.assert(
      fc.property(e2, e2, e2, e2, (p0, v0, p1, v1) => {
        expectSane(intersectLines(line<Vec2>(p0, v0), line<Vec2>(p1, v1)), { ray: false });
      }),
      RUNS,
    );
  });
  it('crossing lines built from extreme points: the point, when reported, is finite', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, (x, p0, p1) => {
        const v0 = subV(x, p0), v1 = subV(x, p1);
        fc.pre([...v0, ...v1].every(Number.isFinite));
        const r = intersectLines(line(p0, v0), line(p1, addV(v1, [0, 0, 0])));
        expectSane(r, { ray: false });
      }),
      RUNS,
    );
  });
});
