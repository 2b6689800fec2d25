// Shared by the ray-intersection demo tests: run a demo on its defaults merged with overrides.
import type { DemoDefinition, StateValue } from '../../src/demos/types';
import type { Drawable } from '../../src/scene/drawables';

export function run<R>(demo: DemoDefinition<R>, over: Record<string, StateValue> = {}) {
  const state = { ...Object.fromEntries(demo.inputs.map((i) => [i.name, i.default])), ...over };
  const result = demo.compute(state);
  return {
    state,
    result,
    drawables: demo.draw(state, result),
    formula: demo.formula(state, result),
    readouts: demo.readouts(state, result),
  };
}

/** The drawable with this key, or undefined. */
export function byKey(drawables: readonly Drawable[], key: string): Drawable | undefined {
  return drawables.find((d) => d.key === key);
}

/** All the TeX of a formula view in one string. */
export function tex(view: { lines: readonly { symbolic: string; substituted?: string; result?: string }[] }): string {
  return view.lines.map((l) => [l.symbolic, l.substituted ?? '', l.result ?? ''].join(' | ')).join('\n');
}

/** Every point/vector of the drawables is finite (no arrow to nowhere). */
export function allFiniteDrawables(drawables: readonly Drawable[]): boolean {
  return JSON.stringify(drawables, (_k, v) => (typeof v === 'number' && !Number.isFinite(v) ? 'BAD' : v)).indexOf('"BAD"') < 0;
}
