// src/core/viewer.ts (SPEC topic 12): viewer axes Vz = lookat − eye, Vx = Vz × up, Vy = Vx × Vz.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { viewerAxes, det } from '../../src/core';
import type { Vec3 } from '../../src/core';
import {
  ok, expectMisuse, NON_FINITE, seeded, vec3, norm, dotOf, crossOf, subOf, expectCloseVec, close, det3Of,
  extremeVec3, expectNoNaN, expectAllFinite,
} from './helpers';

/** eye, lookat, up with a view direction and an up clearly not parallel to it. */
const viewInputs = fc.tuple(vec3, vec3, vec3).filter(([eye, lookat, up]) => {
  const z = subOf(lookat, eye);
  const lz = norm(z);
  const lu = norm(up);
  return lz > 1e-2 && lu > 1e-2 && norm(crossOf(z, up)) >= 1e-6 * lz * lu;
});

describe('viewerAxes', () => {
  it('the notes\' check, with the unit axes', () => {
    const a = ok(viewerAxes([0, 0, 0], [0, 0, -1], [0, 1, 0]));
    expect(a.unit).toEqual({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, -1] });
  });
  it('the raw axes are not normalized: Vx = Vz × up, Vy = Vx × Vz', () => {
    const a = ok(viewerAxes([0, 0, 0], [0, 0, -2], [0, 3, 0]));
    expect(a.z).toEqual([0, 0, -2]);
    expect(a.x).toEqual([6, 0, 0]);
    expect(a.y).toEqual([0, 12, 0]);
    expect(a.unit).toEqual({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, -1] });
  });
  it('the frame is left-handed: det [Vx; Vy; Vz] < 0', () => {
    const a = ok(viewerAxes([1, 2, 3], [4, -1, 0], [0, 0, 1]));
    expect(det([a.x, a.y, a.z])).toBeLessThan(0);
    expect(det([a.unit.x, a.unit.y, a.unit.z])).toBeCloseTo(-1, 14);
  });
  it('Vx is orthogonal to up; Vy leans with the viewer (not up itself when looking down)', () => {
    const a = ok(viewerAxes([0, 0, 0], [0, -1, -1], [0, 1, 0]));
    expect(dotOf(a.x, [0, 1, 0])).toBe(0);
    expectCloseVec(a.unit.y, [0, Math.SQRT1_2, -Math.SQRT1_2], 1e-15);
  });
  it('only the direction of up matters, not its length, as long as it is not parallel', () => {
    const a = ok(viewerAxes([0, 0, 0], [0, 0, -1], [0, 1e-6, 0]));
    expect(a.unit).toEqual({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, -1] });
  });
  it('viewerAxes reports lookat = eye', () => {
    const r = viewerAxes([1, 2, 3], [1, 2, 3], [0, 1, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'coincident' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/lookat equals eye/);
  });
  it('viewerAxes reports a zero up', () => {
    expect(viewerAxes([0, 0, 0], [0, 0, -1], [0, 0, 0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
    expect(viewerAxes([0, 0, 0], [0, 0, -1], [-0, 0, -0])).toMatchObject({ kind: 'degenerate', reason: 'zero-vector' });
  });
  it('viewerAxes reports up parallel to the view direction', () => {
    const r = viewerAxes([0, 0, 0], [0, 5, 0], [0, 1, 0]);
    expect(r).toMatchObject({ kind: 'degenerate', reason: 'parallel' });
    expect(r.kind === 'degenerate' && r.message).toMatch(/parallel/);
  });
  it('viewerAxes reports up antiparallel to the view direction', () => {
    expect(viewerAxes([0, 0, 0], [0, -5, 0], [0, 2, 0])).toMatchObject({ kind: 'degenerate', reason: 'parallel' });
  });
  it('viewerAxes reports up parallel within the tolerance, and accepts a visible tilt', () => {
    expect(viewerAxes([0, 0, 0], [0, 1, 0], [1e-14, 1, 0])).toMatchObject({ reason: 'parallel' });
    expect(viewerAxes([0, 0, 0], [0, 1, 0], [1e-9, 1, 0]).kind).toBe('ok');
  });
  it('lookat = eye is reported before a zero up', () => {
    expect(viewerAxes([1, 1, 1], [1, 1, 1], [0, 0, 0])).toMatchObject({ reason: 'coincident' });
  });
  it('very long inputs give unit axes, and raw axes without NaN (±Infinity where truly out of range)', () => {
    const a = ok(viewerAxes([0, 0, 0], [1e300, 1e300, 0], [0, 0, 1e300]));
    expectAllFinite('unit', a.unit);
    expectNoNaN('raw', a);
    expectCloseVec(a.unit.x, [Math.SQRT1_2, -Math.SQRT1_2, 0], 1e-15);
    expectCloseVec(a.unit.y, [0, 0, 1], 1e-15);
  });
});

describe('misuse throws, naming the function and the argument', () => {
  const cases: [string, string, () => unknown][] = [
    ['viewerAxes', 'eye', () => viewerAxes([0, 0] as unknown as Vec3, [0, 0, -1], [0, 1, 0])],
    ['viewerAxes', 'lookat', () => viewerAxes([0, 0, 0], [0, 0, -1, 0] as unknown as Vec3, [0, 1, 0])],
    ['viewerAxes', 'up', () => viewerAxes([0, 0, 0], [0, 0, -1], undefined as unknown as Vec3)],
  ];
  for (const bad of NON_FINITE) {
    cases.push(['viewerAxes', 'eye', () => viewerAxes([bad, 0, 0], [0, 0, -1], [0, 1, 0])]);
    cases.push(['viewerAxes', 'lookat', () => viewerAxes([0, 0, 0], [0, bad, -1], [0, 1, 0])]);
    cases.push(['viewerAxes', 'up', () => viewerAxes([0, 0, 0], [0, 0, -1], [0, 1, bad])]);
  }
  it.each(cases.map(([fn, arg, thunk], i) => ({ i, fn, arg, thunk })))('#$i $fn names $arg', ({ fn, arg, thunk }) => {
    expectMisuse(thunk, fn, arg);
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('the axes are mutually orthogonal and det [Vx; Vy; Vz] < 0 for random non-degenerate inputs', () => {
    fc.assert(
      fc.property(viewInputs, ([eye, lookat, up]) => {
        const a = ok(viewerAxes(eye, lookat, up));
        const pairs: [Vec3, Vec3][] = [[a.x, a.y], [a.y, a.z], [a.x, a.z]];
        for (const [u, v] of pairs) expect(Math.abs(dotOf(u, v))).toBeLessThanOrEqual(1e-12 * norm(u) * norm(v));
        expect(det([a.x, a.y, a.z])).toBeLessThan(0);
        expect(det3Of([a.unit.x, a.unit.y, a.unit.z])).toBeLessThan(0);
      }),
      seeded(8001),
    );
  });
  it('the unit axes are orthonormal, unit.z is the view direction, Vx ⟂ up, and Vy is on up\'s side', () => {
    fc.assert(
      fc.property(viewInputs, ([eye, lookat, up]) => {
        const a = ok(viewerAxes(eye, lookat, up));
        for (const u of [a.unit.x, a.unit.y, a.unit.z]) expect(close(norm(u), 1, 1e-14)).toBe(true);
        expect(Math.abs(dotOf(a.unit.x, a.unit.y))).toBeLessThanOrEqual(1e-14);
        expect(Math.abs(dotOf(a.unit.y, a.unit.z))).toBeLessThanOrEqual(1e-14);
        expect(Math.abs(dotOf(a.unit.x, a.unit.z))).toBeLessThanOrEqual(1e-14);
        const z = subOf(lookat, eye);
        expectCloseVec(a.unit.z, z.map((c) => c / norm(z)), 1e-14);
        expect(Math.abs(dotOf(a.x, up))).toBeLessThanOrEqual(1e-12 * norm(a.x) * norm(up));
        expect(dotOf(a.y, up)).toBeGreaterThan(0);
        // the raw axes point along the unit ones
        expectCloseVec(a.x.map((c) => c / norm(a.x)), a.unit.x, 1e-9);
        expectCloseVec(a.y.map((c) => c / norm(a.y)), a.unit.y, 1e-9);
      }),
      seeded(8002),
    );
  });
  it('moving eye and lookat together, or scaling up / the view distance, keeps the unit axes', () => {
    fc.assert(
      fc.property(viewInputs, vec3, fc.integer({ min: -250, max: 250 }), fc.integer({ min: -250, max: 250 }), ([eye, lookat, up], t, e1, e2) => {
        const a = ok(viewerAxes(eye, lookat, up)).unit;
        const moved = ok(viewerAxes(eye.map((c, i) => c + t[i]) as unknown as Vec3, lookat.map((c, i) => c + t[i]) as unknown as Vec3, up)).unit;
        expectCloseVec(moved.x, a.x, 1e-6);
        expectCloseVec(moved.y, a.y, 1e-6);
        const z = subOf(lookat, eye);
        const far = ok(viewerAxes([0, 0, 0], z.map((c) => c * 10 ** e1) as unknown as Vec3, up.map((c) => c * 10 ** e2) as unknown as Vec3)).unit;
        expectCloseVec(far.x, a.x, 1e-6);
        expectCloseVec(far.y, a.y, 1e-6);
        expectCloseVec(far.z, a.z, 1e-6);
      }),
      seeded(8003),
    );
  });
  it('matches three.js Matrix4.lookAt: its columns are unit.x, unit.y and −unit.z', () => {
    // three builds a right-handed camera whose z axis points BACK (eye − target): x = up × z,
    // y = z × x. With z₃ = −Vz/|Vz| that is x = Vz × up (our Vx) and y = Vx × Vz (our Vy).
    fc.assert(
      fc.property(viewInputs, ([eye, lookat, up]) => {
        const a = ok(viewerAxes(eye, lookat, up)).unit;
        const m = new THREE.Matrix4().lookAt(new THREE.Vector3(...eye), new THREE.Vector3(...lookat), new THREE.Vector3(...up));
        const e = m.elements; // column-major
        expectCloseVec([e[0], e[1], e[2]], a.x, 1e-9);
        expectCloseVec([e[4], e[5], e[6]], a.y, 1e-9);
        expectCloseVec([e[8], e[9], e[10]], a.z.map((c) => -c), 1e-12);
      }),
      seeded(8004),
    );
  });
});

describe('extreme values: no NaN anywhere, finite where the true result is representable', () => {
  it('viewerAxes on inputs from 1e-300 to 1e300, −0, mixed magnitudes', () => {
    fc.assert(
      fc.property(extremeVec3, extremeVec3, extremeVec3, (eye, lookat, up) => {
        const r = viewerAxes(eye, lookat, up);
        expectNoNaN('viewerAxes', r);
        if (r.kind === 'ok') {
          expectAllFinite('viewerAxes unit', r.value.unit); // unit vectors are always representable
          expectAllFinite('viewerAxes z', r.value.z); // lookat − eye, at most 2e300 · √3
          for (const u of [r.value.unit.x, r.value.unit.y, r.value.unit.z]) expect(close(norm(u), 1, 1e-12)).toBe(true);
        }
      }),
      seeded(8101),
    );
  });
});
