/**
 * Bench section "exact": the cost of the exact reference and of the precision lens, next to the
 * float computation they check (ratios in the same run): an exact ray–sphere (256-bit root), an
 * exact orientation sign (filtered and forced through BigInts), one lens evaluation per demo, one
 * 256 × 256 ulp map, and the farther series (10 lens evaluations).
 */
import { intersectRaySphere, type Vec2, type Vec3 } from '../../src/core';
import { exactRaySphere, orient2dExact, orient2dSign, qSign, surdToDouble } from '../../src/core/exact';
import { demos } from '../../src/demos/registry';
import type { DemoState, StateValue } from '../../src/demos/types';
import { LENS_DEMOS, ulpMap } from '../../src/lens';
import { fartherSeries, lensReport } from '../../src/features/lens/lens-states';
import { formatOps, measure, printTable, rng, type BenchCase, type BenchSection } from './harness';

const N = 1024;
const MASK = N - 1;

function stateOf(id: string, over: Record<string, StateValue> = {}): DemoState {
  const base: Record<string, StateValue> = {};
  for (const input of demos.find((d) => d.id === id)!.inputs) base[input.name] = input.default;
  return { ...base, ...over };
}

function sphereInputs() {
  const r = rng(21);
  return Array.from({ length: N }, () => {
    const d: Vec3 = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    const c: Vec3 = [d[0] * 20 + r() - 0.5, d[1] * 20 + r() - 0.5, d[2] * 20 + r() - 0.5];
    return { ray: { origin: [0, 0, 0] as Vec3, direction: d }, sphere: { center: c, radius: 1 + r() } };
  });
}

function nearCollinear(): [Vec2, Vec2, Vec2][] {
  const r = rng(22);
  return Array.from({ length: N }, () => {
    const x = r() * 10;
    return [[0.5, 0.5], [12, 12], [x, x + (r() - 0.5) * 1e-14]] as [Vec2, Vec2, Vec2];
  });
}

/** Mean ms per call of f, after as many warm-up calls (so the JIT has tiered up). */
const time = (f: () => unknown, n: number): number => {
  for (let i = 0; i < n; i++) f();
  const t0 = performance.now();
  for (let i = 0; i < n; i++) f();
  return (performance.now() - t0) / n;
};

export const exactSection: BenchSection = {
  name: 'exact',
  title: 'Exact reference and precision lens (src/core/exact, src/lens)',
  run() {
    const spheres = sphereInputs();
    const tri = nearCollinear();
    const cases: BenchCase[] = [
      { name: 'intersectRaySphere (core, float)', run: (n) => { let s = 0; for (let i = 0; i < n; i++) { const k = spheres[i & MASK]; const h = intersectRaySphere(k.ray, k.sphere); s += h.kind === 'hit' ? h.t : 0; } return s; } },
      { name: 'exactRaySphere + t to a double', run: (n) => { let s = 0; for (let i = 0; i < n; i++) { const k = spheres[i & MASK]; const h = exactRaySphere(k.ray, k.sphere); s += h.kind === 'hit' ? surdToDouble(h.t) : 0; } return s; } },
      { name: 'orient2dSign (filtered), near-collinear', run: (n) => { let s = 0; for (let i = 0; i < n; i++) { const [a, b, c] = tri[i & MASK]; s += orient2dSign(a, b, c); } return s; } },
      { name: 'orient2dExact sign (BigInt always)', run: (n) => { let s = 0; for (let i = 0; i < n; i++) { const [a, b, c] = tri[i & MASK]; s += qSign(orient2dExact(a, b, c)); } return s; } },
    ];
    const rows = cases.map((c) => {
      const m = measure(c, { rounds: 5 });
      return [c.name, formatOps(m.opsPerSec), `${(1e6 / m.opsPerSec).toFixed(2)} µs`];
    });
    printTable(['operation', 'ops/s', 'per call'], rows);

    const lensRows = LENS_DEMOS.map((id) => [`lensReport('${id}', defaults)`, `${time(() => lensReport(id, stateOf(id)), 300).toFixed(3)} ms`]);
    const far = stateOf('ray-sphere', { P0: [-4.3, 3.1, 0.7], v: [2.2, -0.3, 0.1], C: [1.1, 0.2, -0.3], r: 5.2 });
    lensRows.push(["fartherSeries('ray-sphere', oblique): 10 evaluations", `${time(() => fartherSeries('ray-sphere', far), 30).toFixed(2)} ms`]);
    const cold = performance.now();
    ulpMap({ test: 'orientation', q: [12, 12], r: [24, 24], centre: [0.5, 0.5], offset: 0 });
    const coldMs = performance.now() - cold;
    lensRows.push(['ulpMap 256 × 256 (orientation), first call', `${coldMs.toFixed(1)} ms`]);
    lensRows.push(['ulpMap 256 × 256 (orientation), warm', `${time(() => ulpMap({ test: 'orientation', q: [12, 12], r: [24, 24], centre: [0.5, 0.5], offset: 0 }), 10).toFixed(1)} ms`]);
    console.log('');
    printTable(['lens', 'time'], lensRows);
  },
};
