// Shared helpers for the tests of the Part III applications demos (not a test file itself).
import type { Drawable } from '../../src/scene/drawables';
import type { DemoDefinition, DemoState, FormulaView, Readout } from '../../src/demos/types';

export interface Run {
  readonly state: DemoState;
  readonly drawables: readonly Drawable[];
  readonly formula: FormulaView;
  readonly readouts: Readonly<Record<string, Readout>>;
  /** Every TeX string of the formula panel, joined (for "does it show X" checks). */
  readonly tex: string;
  readonly keys: readonly string[];
}

export function defaultsOf(demo: DemoDefinition<any>): Record<string, unknown> {
  return Object.fromEntries(demo.inputs.map((i) => [i.name, i.default]));
}

/** Runs the demo on its defaults with `overrides` merged over them. */
export function run(demo: DemoDefinition<any>, overrides: Record<string, unknown> = {}): Run {
  const state = { ...defaultsOf(demo), ...overrides } as DemoState;
  const result = demo.compute(state);
  const drawables = demo.draw(state, result);
  const formula = demo.formula(state, result);
  const readouts = demo.readouts(state, result);
  const tex = formula.lines.map((l) => [l.symbolic, l.substituted ?? '', l.result ?? ''].join(' ')).join('\n');
  return { state, drawables, formula, readouts, tex, keys: drawables.map((d) => d.key ?? '') };
}

/** Runs the demo's preset. */
export function runPreset(demo: DemoDefinition<any>): Run {
  if (!demo.preset) throw new Error(`${demo.id} has no preset`);
  return run(demo, demo.preset.state);
}

export function drawable(r: Run, key: string): Drawable | undefined {
  return r.drawables.find((d) => d.key === key);
}
