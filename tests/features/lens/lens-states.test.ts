// src/features/lens/lens-states.ts, where the precision lens meets the demos: each lens demo's state read as
// its lens input, and the lens's stable method (which calls src/core itself, since src/lens may
// not import the demos) giving exactly the demo's own answer for random states of every demo.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../../src/core';
import lineLineDemo from '../../../src/demos/line-line';
import pointInPolygonDemo from '../../../src/demos/point-in-polygon';
import rayPlaneDemo from '../../../src/demos/ray-plane';
import rayPolygonDemo from '../../../src/demos/ray-polygon';
import raySphereDemo from '../../../src/demos/ray-sphere';
import { demos } from '../../../src/demos/registry';
import type { DemoState, StateValue } from '../../../src/demos/types';
import { FARTHER_STEPS, fartherSeriesOf, LENS_DEMOS, lensReportOf, pointInPolygonUlpMapOf, type LensDemoId, type LensMethod } from '../../../src/lens';
import { fartherSeries, fartherState, lensInput, lensReport, pointInPolygonUlpMap } from '../../../src/features/lens/lens-states';
import { seeded } from '../../core/helpers';
import { stateFor } from '../../lens/support';

/** A random state: every input replaced (toggles and choices too), coordinates small integers (degenerate cases) or up to ±1e15. */
function randomState(id: string): fc.Arbitrary<DemoState> {
  const demo = demos.find((d) => d.id === id)!;
  const num = fc.oneof(fc.integer({ min: -2, max: 2 }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -1e15, max: 1e15, noNaN: true }));
  const parts: Record<string, fc.Arbitrary<StateValue>> = {};
  for (const input of demo.inputs) {
    if (input.kind === 'point' || input.kind === 'vector') parts[input.name] = fc.array(num, { minLength: input.default.length, maxLength: input.default.length });
    else if (input.kind === 'scalar') parts[input.name] = fc.double({ min: input.min, max: input.max, noNaN: true });
    else if (input.kind === 'toggle') parts[input.name] = fc.boolean();
    else parts[input.name] = fc.constantFrom(...input.options.map((o) => o.value));
  }
  return fc.record(parts).map((over) => stateFor(id, over));
}

/** What the stable method must report, from the demo's own compute: its t (or the inside decision), or null. */
function demoAnswer(id: LensDemoId, s: DemoState): { value: number | null; inside?: boolean } {
  switch (id) {
    case 'ray-sphere': {
      const r = raySphereDemo.compute(s).result;
      return { value: r.kind === 'hit' ? r.t : null };
    }
    case 'ray-plane': {
      const r = rayPlaneDemo.compute(s).result;
      return { value: r && (r.kind === 'hit' || r.reason === 'behind-origin') ? r.t : null };
    }
    case 'ray-polygon': {
      // The lens shows the core's hit with its plane step (none: the core's polygonNormal found no plane), or that step alone.
      const d = rayPolygonDemo.compute(s), p = d.plane;
      if (d.result.kind === 'hit' && (d.result.inPlane || p?.kind === 'hit')) return { value: d.result.t };
      return { value: p && (p.kind === 'hit' || p.reason === 'behind-origin') ? p.t : null };
    }
    case 'line-line': {
      const r = lineLineDemo.compute(s).result;
      return { value: r.kind === 'hit' || r.reason === 'behind-origin' ? r.t : null };
    }
    case 'point-in-polygon': {
      const d = pointInPolygonDemo.compute(s);
      return { value: null, inside: d.test.kind === 'degenerate' ? undefined : d.test.kind === 'inside' };
    }
  }
}

describe('lensInput: each demo state as its lens input', () => {
  it('reads the geometry as the demo computes it (the fourth corner, the flattening, the method choice)', () => {
    const sphere = stateFor('ray-sphere', { method: 'geometric' });
    expect(lensInput('ray-sphere', sphere)).toEqual({ ray: raySphereDemo.compute(sphere).ray, sphere: raySphereDemo.compute(sphere).sphere, method: 'geometric' });
    const plane = stateFor('ray-plane');
    expect(lensInput('ray-plane', plane)).toEqual({ ray: { origin: plane.P0, direction: plane.v }, point: plane.Q, normal: plane.N });
    const polygon = stateFor('ray-polygon', { reportInPlane: true });
    expect(lensInput('ray-polygon', polygon)).toEqual({ ray: rayPolygonDemo.compute(polygon).ray, vertices: rayPolygonDemo.compute(polygon).vertices, reportInPlane: true });
    expect(lensInput('ray-polygon', polygon).vertices).toHaveLength(4);
    const flat = stateFor('line-line', { space: 'z0', P0: [1, 2, 3], firstIsRay: true });
    expect(lensInput('line-line', flat).first.origin).toEqual([1, 2, 0]);
    expect(lensInput('line-line', flat).firstIsRay).toBe(true);
    const pip = stateFor('point-in-polygon', { N: 'fan' });
    expect(lensInput('point-in-polygon', pip)).toEqual({ p: pip.p, polygon: ['P0', 'P1', 'P2', 'P3', 'P4'].map((n) => pip[n] as Vec2), normal: 'fan' });
    expect(lensInput('point-in-polygon', stateFor('point-in-polygon')).normal).toBe('first-edges');
  });

  it('lensReport, pointInPolygonUlpMap and fartherSeries of a state are src/lens on its input', () => {
    for (const id of LENS_DEMOS) {
      const s = stateFor(id, {}, true);
      expect(lensReport(id, s)).toEqual(lensReportOf(id, lensInput(id, s)));
      const reports = FARTHER_STEPS.map((k) => lensReport(id, fartherState(id, s, k)));
      expect(fartherSeries(id, s)).toEqual(fartherSeriesOf(id, FARTHER_STEPS, reports));
    }
    const pip = stateFor('point-in-polygon');
    expect(pointInPolygonUlpMap(pip, { size: 16 })).toEqual(pointInPolygonUlpMapOf(lensInput('point-in-polygon', pip), { size: 16 }));
    expect(() => fartherSeriesOf('ray-sphere', [0, 1], [])).toThrow(/fartherSeriesOf: one report per k/);
  });
});

describe("the lens's stable method is the demo's own answer (random states, every input varied)", () => {
  for (const id of LENS_DEMOS) {
    it(id, () => {
      fc.assert(fc.property(randomState(id), (s) => {
        const stable: LensMethod = lensReport(id, s).methods[2];
        const want = demoAnswer(id, s);
        if (id === 'point-in-polygon') {
          if (want.inside === undefined) expect(stable.value).toBeNull();
          else expect(stable.answer.startsWith(want.inside ? 'inside' : 'outside')).toBe(true);
        } else {
          expect(stable.value).toBe(want.value);
        }
      }), { ...seeded(2024), numRuns: 300 });
    });
  }
});
