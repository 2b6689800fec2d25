// Values as a person writes them: rounding noise (6.123e−17 for cos 90°, 7.1e−15° for parallel
// vectors, 1e−9 left over from inputs in the thousands) never reaches the formula panel, the
// scene's labels or the description — for the states that produce it: every demo's defaults
// and preset scaled up (lengths × 10⁴), and a few states chosen for their noise.
import { beforeAll, describe, expect, it } from 'vitest';
import { demos, findDemo } from '../../src/demos/registry';
import type { DemoDefinition, DemoState, StateValue } from '../../src/demos/types';
import { defaults, presetOf } from './arbitraries';
import { loadDemoCodes } from '../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

const K = 1e4;
/** Scalar inputs that are lengths (scaled with the points); the rest are counts, angles, parameters. */
const LENGTHS: Readonly<Record<string, readonly string[]>> = {
  'ray-sphere': ['r'],
  'ray-ellipsoid': ['a', 'b', 'c'],
  'ray-polyhedron': ['size'],
  'point-in-polyhedron': ['s'],
};

function scaled(demo: DemoDefinition<unknown>, state: Record<string, StateValue>): DemoState {
  const out: Record<string, StateValue> = { ...state };
  for (const input of demo.inputs) {
    const v = state[input.name];
    if ((input.kind === 'point' || input.kind === 'vector') && Array.isArray(v)) out[input.name] = v.map((x) => x * K);
    if (input.kind === 'scalar' && (LENGTHS[demo.id] ?? []).includes(input.name)) out[input.name] = (v as number) * K;
  }
  return out;
}

/** Everything the demo shows a person for `state`: TeX rows, the message, the labels, the description. */
function shown(demo: DemoDefinition<unknown>, state: DemoState): { tex: string[]; text: string[] } {
  const r = demo.compute(state);
  const f = demo.formula(state, r);
  const labels = demo.draw(state, r).flatMap((d) => [d.label ?? '', d.kind === 'label' ? d.text : '']);
  return {
    tex: f.lines.flatMap((l) => [l.symbolic, l.substituted ?? '', l.result ?? '']),
    text: [...labels, f.message ?? '', demo.describe(state, r)],
  };
}

/** Tiny powers of ten (10⁻⁷ and below): noise in scenes whose smallest true values are far larger. */
const TEX_NOISE = /\\times10\^\{-([7-9]|\d\d+)\}/;
const TEXT_NOISE = /e[-−]([7-9]|\d\d+)\b/;

function noiseIn(demo: DemoDefinition<unknown>, state: DemoState): string[] {
  const { tex, text } = shown(demo, state);
  return [...tex.filter((t) => TEX_NOISE.test(t)), ...text.filter((t) => TEXT_NOISE.test(t))];
}

describe('no rounding noise in what a person reads', () => {
  for (const demo of demos) {
    it(`${demo.id}: defaults and preset, scaled up ×10⁴`, () => {
      expect(noiseIn(demo, scaled(demo, defaults(demo)))).toEqual([]);
      expect(noiseIn(demo, scaled(demo, presetOf(demo)))).toEqual([]);
    });
  }

  const cases: readonly [string, Record<string, StateValue>][] = [
    ['dot-product', { u: [3, 1, 0], v: [-1, 3, 7] }], // perpendicular
    ['dot-product', { u: [0.1, 0.2, 0.3], v: [0.3, 0.6, 0.9] }], // parallel: θ = 7.1e−15°
    ['cross-product', { a: [1e3, 2e3, 3e3], b: [-2e3, 1e3, 0] }],
    ['handedness', { "x'": [Math.cos(Math.PI / 2), 0, -1], "y'": [0, 1, Math.sin(Math.PI)] }], // 90° turns
    ['matrix-transform', { T1: 'rotateX', a1: 1, T2: 'rotateZ', a2: -3, x: [1e3, 2e3, 3e3] }],
    ['projection', { A: [3e3, 0, 4e3], B: [-4e3, 5e3, 3e3] }], // B ⟂ A: p = 0
    ['reflection', { L: [2e3, 0.1 + 0.2, 1e3], N: [0, 3e3, 0] }], // L nearly in the surface
    ['distance-point-line', { P1: [1e3, 1e3, 1e3], v: [0.1, 0.2, 0.3], p: [1e3 + 0.3, 1e3 + 0.6, 1e3 + 0.9] }], // p on the line
    ['ray-plane', { P0: [1e3, 2e3, 3e3], v: [0.3, -0.1, 0.7], Q: [0.1, 0.2, 0.3], N: [1, 2, 3] }],
  ];
  for (const [id, over] of cases) {
    it(`${id}: ${JSON.stringify(over)}`, () => {
      const demo = findDemo(id)!;
      expect(noiseIn(demo, { ...defaults(demo), ...over })).toEqual([]);
    });
  }
});
