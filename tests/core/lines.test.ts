// src/core/lines.ts (SPEC topic 9): lines and rays P = origin + t · direction, any dimension.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { lineThrough, pointAt } from '../../src/core';
import type { Line, Vec } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, expectCloseVec, vecPairAnyDim, ordinary, norm,
  extreme, extremeVec3, expectNoNaN, expectAllFinite,
  uniform,
} from './helpers';

describe('lineThrough', () => {
  it('origin p, direction q − p (not normalized)', () => {
    expect(ok(lineThrough([2, 1, 3], [4, 0, 5]))).toEqual({ origin: [2, 1, 3], direction: [2, -1, 2] });
  });
  it('works in 2D and in 4D', () => {
    expect(ok(lineThrough([0, 0], [3, 4])).direction).toEqual([3, 4]);
    expect(ok(lineThrough([1, 1, 1, 1], [2, 3, 4, 5])).direction).toEqual([1, 2, 3, 4]);
  });
  it('lineThrough reports coincident points', () => {
    const r = lineThrough([1, 2, 3], [1, 2, 3]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/coincide/);
  });
  it('lineThrough reports coincident points written with 0 and −0', () => {
    expect(lineThrough([0, -0], [-0, 0])).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
  });
  it('points a hair apart still make a line (no tolerance: any non-zero direction is a line)', () => {
    expect(ok(lineThrough([1, 0, 0], [1 + 2 ** -52, 0, 0])).direction).toEqual([2 ** -52, 0, 0]);
    expect(lineThrough([1e-300, 0], [2e-300, 0]).kind).toBe('ok');
  });
});

describe('pointAt', () => {
  const line = ok(lineThrough([2, 1, 3], [4, 0, 5]));
  it('t = 0 gives the origin, t = 1 the second point', () => {
    expect(pointAt(line, 0)).toEqual([2, 1, 3]);
    expect(pointAt(line, 1)).toEqual([4, 0, 5]);
  });
  it('t = 2 gives <6, −1, 7> (the notes misprint <4, −1, 7>)', () => {
    expect(pointAt(line, 2)).toEqual([6, -1, 7]);
  });
  it('negative t walks backwards (a line; a ray would stop at t = 0)', () => {
    expect(pointAt(line, -1)).toEqual([0, 2, 1]);
  });
  it('does not need a unit direction: t counts multiples of v', () => {
    expect(pointAt({ origin: [0, 0], direction: [0, 10] }, 0.5)).toEqual([0, 5]);
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [
    ['lineThrough', 'q', () => lineThrough([1, 2, 3], [1, 2])],
    ['lineThrough', 'p', () => lineThrough([], [])],
    ['lineThrough', 'p', () => lineThrough(undefined as unknown as Vec, [1, 2])],
    ['pointAt', 'line.origin', () => pointAt(undefined as unknown as Line, 0)],
    ['pointAt', 'line.origin', () => pointAt({ origin: [], direction: [] }, 0)],
    ['pointAt', 'line.direction', () => pointAt({ origin: [1, 2, 3], direction: [1, 2] }, 0)],
    ['pointAt', 'line.direction', () => pointAt({ origin: [1, 2, 3] } as unknown as Line, 0)],
    ['pointAt', 't', () => pointAt({ origin: [1, 2], direction: [1, 2] }, '1' as unknown as number)],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['lineThrough', 'p', () => lineThrough([bad, 0], [1, 1])]);
    cases.push(['lineThrough', 'q', () => lineThrough([0, 0, 0], [1, 1, bad])]);
    cases.push(['pointAt', 'line.origin', () => pointAt({ origin: [0, bad], direction: [1, 1] }, 1)]);
    cases.push(['pointAt', 'line.direction', () => pointAt({ origin: [0, 0], direction: [bad, 1] }, 1)]);
    cases.push(['pointAt', 't', () => pointAt({ origin: [0, 0], direction: [1, 1] }, bad)]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('the line through p and q passes through p at t = 0 and q at t = 1, any dimension', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([p, q]) => p.some((x, i) => x !== q[i])), ([p, q]) => {
        const l = ok(lineThrough(p, q));
        expect(pointAt(l, 0).every((x, i) => x === p[i])).toBe(true);
        // p + (q − p) rounds relative to the larger of |p| and |q|.
        expectCloseVec(pointAt(l, 1), q, 1e-15, 2 * Math.max(1, norm(p), norm(q)));
      }),
      seeded(4001),
    );
  });
  it('pointAt is affine in t: P(a) + P(b) = P(a + b) + origin, and points lie on the line', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([, v]) => norm(v) > 1e-2), ordinary, ordinary, ([o, v], a, b) => {
        const l = { origin: o, direction: v };
        const lhs = pointAt(l, a).map((x, i) => x + pointAt(l, b)[i]);
        const rhs = pointAt(l, a + b).map((x, i) => x + o[i]);
        expectCloseVec(lhs, rhs, 1e-12, 1e4);
        // P(t) − origin is t v
        expectCloseVec(pointAt(l, a).map((x, i) => x - o[i]), v.map((x) => a * x), 1e-12, 1e4);
      }),
      seeded(4002),
    );
  });
  it('the point between p and q at t is p + t (q − p)', () => {
    fc.assert(
      fc.property(vecPairAnyDim.filter(([p, q]) => p.some((x, i) => x !== q[i])), uniform(0, 1), ([p, q], t) => {
        const m = pointAt(ok(lineThrough(p, q)), t);
        expectCloseVec(m, p.map((x, i) => x + t * (q[i] - x)), 1e-15, 1e3);
      }),
      seeded(4003),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('lineThrough and pointAt on inputs from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extreme, (p, q, t) => {
        const l = lineThrough(p, q);
        expectAllFinite('lineThrough', l); // |q − p| ≤ 2e300·√3: representable
        if (l.kind === 'ok') {
          expectNoNaN('pointAt', pointAt(l.value, t));
          expectAllFinite('pointAt', pointAt(l.value, 0.5));
        }
      }),
      seeded(4101),
    );
  });
});
