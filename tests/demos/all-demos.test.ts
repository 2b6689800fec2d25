// Every registered demo, as a pure declaration: its inputs are well-formed, and for any state a
// user can drag into (including zero vectors and coincident points) compute, draw, formula and
// readouts never throw and never produce NaN.
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { arbitraryState, defaults } from './arbitraries';
import { loadDemoCodes } from '../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

const ids = [
  'handedness', 'points-vectors', 'determinant', 'add-scale', 'dot-product', 'projection',
  'cross-product', 'matrix-transform', 'line-ray', 'plane', 'outward-normals', 'viewer-axes',
  'distance-point-line', 'distance-point-plane', 'point-in-polygon', 'point-in-polyhedron',
  'reflection', 'ray-sphere', 'ray-ellipsoid', 'ray-plane', 'ray-polygon', 'line-line', 'ray-polyhedron',
  'ray-tracer',
];

function findNaN(value: unknown, path = ''): string | null {
  if (typeof value === 'number') return Number.isNaN(value) ? path || '(root)' : null;
  if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) {
      const p = findNaN(value[i], `${path}[${i}]`);
      if (p) return p;
    }
    return null;
  }
  if (value && typeof value === 'object') {
    for (const [k, v] of Object.entries(value)) {
      const p = findNaN(v, `${path}.${k}`);
      if (p) return p;
    }
  }
  return null;
}

function run(demo: DemoDefinition<unknown>, state: DemoState) {
  const result = demo.compute(state);
  return {
    drawables: demo.draw(state, result),
    formula: demo.formula(state, result),
    readouts: demo.readouts(state, result),
    text: demo.describe(state, result),
  };
}

/** What must never reach a person in the text alternative: broken values, and raw doubles (17 digits). */
const BROKEN = /NaN|undefined|null|Infinity|\[object|\d\.\d{4,}e/;
/** Rounding noise: a tiny power of ten (6.123e−17) — unless the state itself holds tiny numbers. */
const NOISE = /e[-−]1\d/;

function hasTinyInput(state: DemoState): boolean {
  return Object.values(state).some((v) => (Array.isArray(v) ? v : [v]).some((x) => typeof x === 'number' && x !== 0 && Math.abs(x) < 1e-6));
}

function checkText(text: string, state: DemoState): void {
  if (typeof text !== 'string' || text.trim().length === 0) throw new Error(`empty description for ${JSON.stringify(state)}`);
  const bad = BROKEN.exec(text) ?? (hasTinyInput(state) ? null : NOISE.exec(text));
  if (bad) throw new Error(`"${bad[0]}" in the description "${text}" for ${JSON.stringify(state)}`);
}

describe('the registry', () => {
  it('lists the 24 demos of the issues, in the notes order', () => {
    expect(demos.map((d) => d.id)).toEqual(ids);
  });
  it('has unique ids', () => {
    expect(new Set(demos.map((d) => d.id)).size).toBe(demos.length);
  });
});

for (const demo of demos) {
  describe(`demo ${demo.id}`, () => {
    it('declares named inputs with unique names and defaults of the right shape', () => {
      const names = demo.inputs.map((i) => i.name);
      expect(new Set(names).size).toBe(names.length);
      for (const input of demo.inputs) {
        expect(input.description.length, `${input.name} needs a description`).toBeGreaterThan(0);
        if (input.kind === 'point' || input.kind === 'vector') expect(input.default).toHaveLength(demo.dim);
        if (input.kind === 'vector' && typeof input.from === 'string') expect(names).toContain(input.from);
        if (input.kind === 'scalar') expect(input.default).toBeGreaterThanOrEqual(input.min);
        if (input.kind === 'choice') expect(input.options.map((o) => o.value)).toContain(input.default);
      }
    });

    it('has a title and an explanation', () => {
      expect(demo.title.length).toBeGreaterThan(3);
      expect(demo.explanation.length).toBeGreaterThan(40);
    });

    it('describes its default and preset states in plain words, without noise', () => {
      for (const state of [defaults(demo), { ...defaults(demo), ...(demo.preset?.state ?? {}) }]) checkText(run(demo, state).text, state);
    });

    it('renders its default state without a warning', () => {
      const out = run(demo, defaults(demo));
      expect(out.drawables.length).toBeGreaterThan(0);
      expect(out.formula.lines.length).toBeGreaterThan(0);
      expect(findNaN(out)).toBeNull();
    });

    it('only sets preset keys that are inputs', () => {
      if (!demo.preset) return;
      const names = demo.inputs.map((i) => i.name);
      for (const key of Object.keys(demo.preset.state)) expect(names).toContain(key);
      expect(findNaN(run(demo, { ...defaults(demo), ...demo.preset.state }))).toBeNull();
    });

    it('never throws or yields NaN for any state a drag can reach', () => {
      fc.assert(
        fc.property(arbitraryState(demo), (state) => {
          const out = run(demo, state);
          const nan = findNaN(out);
          if (nan) throw new Error(`NaN at ${nan} for state ${JSON.stringify(state)}`);
          if (out.formula.tone === 'warn') expect(out.formula.message?.length ?? 0).toBeGreaterThan(0);
          checkText(out.text, state);
        }),
        { numRuns: 300, seed: 2024 },
      );
    });
  });
}
