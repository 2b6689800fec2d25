import { describe, expect, it } from 'vitest';
import { intersectRaySphere, type Vec3 } from '../../src/core';
import {
  bitsLost, exactRaySphere, exactSphereSurfaceDistance, FLOAT32, FLOAT64, relativeError, surdToDouble, ulpsBetween,
  type ExactRaySphereResult,
} from '../../src/core/exact';
import { lensReport } from '../../src/features/lens/lens-states';
import { sphereVerdict, textbookQuadratic } from '../../src/lens/ray-sphere';
import { F64 } from '../../src/lens/arith';
import { stateFor, unit } from './support';

/** The notes' quadratic verbatim in doubles (written again here, independently of the lens). */
function plainQuadratic(o: Vec3, v: Vec3, c: Vec3, r: number): number | null {
  const A = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
  const a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const b = A[0] * v[0] + A[1] * v[1] + A[2] * v[2];
  const cc = A[0] * A[0] + A[1] * A[1] + A[2] * A[2] - r * r;
  const disc = b * b - a * cc;
  if (disc < 0) return null;
  const t0 = (b - Math.sqrt(disc)) / a, t1 = (b + Math.sqrt(disc)) / a;
  return t0 >= 0 ? t0 : t1 >= 0 ? t1 : null;
}

/** The same in float32: every input and every operation through Math.fround. */
function plainQuadratic32(o: Vec3, v: Vec3, c: Vec3, r: number): number | null {
  const f = Math.fround;
  const [ox, oy, oz] = o.map(f), [vx, vy, vz] = v.map(f), [cx, cy, cz] = c.map(f), rr = f(r);
  const ax = f(cx - ox), ay = f(cy - oy), az = f(cz - oz);
  const a = f(f(f(vx * vx) + f(vy * vy)) + f(vz * vz));
  const b = f(f(f(ax * vx) + f(ay * vy)) + f(az * vz));
  const cc = f(f(f(f(ax * ax) + f(ay * ay)) + f(az * az)) - f(rr * rr));
  const disc = f(f(b * b) - f(a * cc));
  if (disc < 0) return null;
  const sq = f(Math.sqrt(disc));
  const t0 = f(f(b - sq) / a), t1 = f(f(b + sq) / a);
  return t0 >= 0 ? t0 : t1 >= 0 ? t1 : null;
}

/** A unit sphere `distance` away along a unit direction d, the ray's line passing `q` from its centre. */
function farSphere(dir: Vec3, distance: number, q: number) {
  const d = unit(dir);
  const w0: Vec3 = Math.abs(d[0]) < 0.9 ? [0, -d[2], d[1]] : [-d[2], 0, d[0]];
  const w = unit(w0);
  const C: Vec3 = [distance * d[0] + q * w[0], distance * d[1] + q * w[1], distance * d[2] + q * w[2]];
  return stateFor('ray-sphere', { P0: [0, 0, 0], v: d, C, r: 1, method: 'algebraic' });
}

describe('ray-sphere lens: the numbers are the exact module and the three formulas', () => {
  const states = [
    stateFor('ray-sphere'),
    stateFor('ray-sphere', { P0: [-4.3, 3.1, 0.7], v: [2.2, -0.3, 0.1], C: [1.1, 0.2, -0.3], r: 5.2 }),
    stateFor('ray-sphere', { P0: [0.5, 0.1, -0.2], v: [0.3, 0.7, 0.1], C: [0, 0, 0], r: 3 }), // P0 inside
    farSphere([1, 2, 3], 1e7, 0.3),
  ];
  for (const [i, state] of states.entries()) {
    it(`state ${i}: value, ulps (float64 and float32), bits lost, relative error, surface distance`, () => {
      const ray = { origin: state.P0 as Vec3, direction: state.v as Vec3 };
      const sphere = { center: state.C as Vec3, radius: state.r as number };
      const exact = exactRaySphere(ray, sphere);
      if (exact.kind !== 'hit') throw new Error('these states hit');
      const rep = lensReport('ray-sphere', state);
      const [tb, f32, st] = rep.methods;
      const core = intersectRaySphere(ray, sphere);
      expect(tb.value).toBe(plainQuadratic(ray.origin, ray.direction, sphere.center, sphere.radius));
      expect(f32.value).toBe(plainQuadratic32(ray.origin, ray.direction, sphere.center, sphere.radius));
      expect(st.value).toBe(core.kind === 'hit' ? core.t : null);
      expect(rep.exact.value).toBe(surdToDouble(exact.t));
      for (const m of rep.methods) {
        if (m.value === null) continue;
        const format = m.method === 'float32' ? FLOAT32 : FLOAT64;
        expect(m.ulps).toBe(ulpsBetween(m.value, exact.t, format));
        expect(m.ulps64).toBe(ulpsBetween(m.value, exact.t, FLOAT64));
        expect(m.bitsLost).toBe(bitsLost(m.ulps!));
        expect(m.relativeError).toBe(relativeError(m.value, exact.t));
        expect(m.pointDistance).toBe(surdToDouble(exactSphereSurfaceDistance(m.point!, sphere)));
      }
      expect(rep.readouts['ulps textbook']).toBe(tb.ulps);
      expect(rep.readouts['ulps float32']).toBe(f32.ulps);
      expect(rep.readouts['ulps stable']).toBe(st.ulps);
    });
  }
  it('the geometric method state uses the notes\' geometric formula (q² = |A|² − |R|²)', () => {
    const rep = lensReport('ray-sphere', { ...states[3], method: 'geometric' });
    expect(rep.methods[0].answer).toMatch(/hit|miss/);
    expect(rep.methods[2].ulps).toBeLessThanOrEqual(4);
  });
});

describe('a unit sphere 1e7 away (the issue\'s headline)', () => {
  const dirs: Vec3[] = [[1, 2, 3], [-0.3, 0.8, 0.52], [0.9, -0.1, 0.4], [0.2, 0.2, -1]];
  for (const dir of dirs) {
    it(`direction <${dir.join(', ')}>: stable ≤ 4 ulps, textbook ≥ 10^4 ulps`, () => {
      const rep = lensReport('ray-sphere', farSphere(dir, 1e7, 0.4));
      expect(rep.readouts['ulps stable']).toBeLessThanOrEqual(4);
      expect(rep.readouts['ulps textbook']).toBeGreaterThanOrEqual(1e4);
      // The hit point of the stable form is within a few ulps of 1e7 (1.9e-9) of the surface; the textbook's is not.
      expect(Math.abs(rep.methods[2].pointDistance!)).toBeLessThan(1e-8);
      expect(Math.abs(rep.methods[0].pointDistance!)).toBeGreaterThan(Math.abs(rep.methods[2].pointDistance!));
    });
  }
});

describe('verdicts', () => {
  it('a grazing ray 1e7 away: the textbook formula misses it (false miss), the core hits', () => {
    // Scan offsets q just below r = 1: somewhere the textbook discriminant rounds below 0.
    let found = null;
    for (let i = 0; i < 200 && !found; i++) {
      const rep = lensReport('ray-sphere', farSphere([1, 2, 3], 1e7, 0.9999 + i * 4e-7));
      if (rep.methods[0].verdict?.kind === 'false-miss' && rep.exact.value !== null) found = rep;
    }
    expect(found).not.toBeNull();
    const v = found!.methods[0].verdict!;
    expect(v).toMatchObject({ method: 'textbook', cause: 'rounding' });
    expect(v.message).toMatch(/reports no hit .*discriminant .* < 0.*exactly the ray hits the sphere/);
    expect(found!.methods[0].value).toBeNull();
    expect(found!.methods[0].ulps).toBeNull();
    expect(found!.methods[2].verdict).toBeNull();
    // Near tangency t is ill-conditioned: dt/dq = q / √(r² − q²) ≈ 70 here amplifies the ε·|A|
    // (≈ 2e-9) rounding of the line's offset q into ~1e-7 of t, tens of ulps of 1e7, for every
    // float method that finds q (the core's kernels measure 2–28 ulps over this scan); the
    // textbook's error is millions of ulps or, as here, no hit at all.
    expect(found!.methods[2].ulps).toBeLessThanOrEqual(64);
  });

  const exactOf = (state: ReturnType<typeof stateFor>): ExactRaySphereResult =>
    exactRaySphere({ origin: state.P0 as Vec3, direction: state.v as Vec3 }, { center: state.C as Vec3, radius: state.r as number });
  const outside = exactOf(stateFor('ray-sphere')); // hits the near root, P0 outside
  const inside = exactOf(stateFor('ray-sphere', { P0: [0.5, 0, 0] })); // P0 inside: the far root
  const behind = exactOf(stateFor('ray-sphere', { v: [-2, 0, 0], P0: [-7, 0, 0] }));
  const missing = exactOf(stateFor('ray-sphere', { P0: [-7, 6, 0] }));
  it('each wrong answer gets its kind: false hit, behind the origin, wrong root, wrong side', () => {
    expect(sphereVerdict('textbook', { kind: 'hit', t: 1, root: 'near', point: [0, 0, 0] }, missing)?.kind).toBe('false-hit');
    expect(sphereVerdict('textbook', { kind: 'hit', t: 1e-17, root: 'near', point: [0, 0, 0] }, behind)?.kind).toBe('behind-origin');
    expect(sphereVerdict('float32', { kind: 'hit', t: 9, root: 'far', point: [0, 0, 0] }, outside)?.kind).toBe('wrong-side');
    expect(sphereVerdict('stable', { kind: 'hit', t: 1e-17, root: 'near', point: [0, 0, 0] }, inside)?.kind).toBe('behind-origin');
    expect(sphereVerdict('textbook', { kind: 'miss', reason: 'no-real-roots', why: 'Δ < 0' }, outside)?.kind).toBe('false-miss');
    expect(sphereVerdict('textbook', { kind: 'miss', reason: 'no-real-roots', why: 'Δ < 0' }, missing)).toBeNull();
    expect(sphereVerdict('textbook', { kind: 'hit', t: 0.5, root: 'near', point: [0, 0, 0] }, outside)).toBeNull();
  });
  it('the textbook formula is the same function in float64 as the plain doubles', () => {
    const s = farSphere([1, 2, 3], 1e5, 0.2);
    const m = textbookQuadratic(F64, { origin: s.P0 as Vec3, direction: s.v as Vec3 }, { center: s.C as Vec3, radius: 1 });
    expect(m.kind === 'hit' && m.t).toBe(plainQuadratic(s.P0 as Vec3, s.v as Vec3, s.C as Vec3, 1));
  });
});
