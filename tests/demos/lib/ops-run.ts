// Test helpers for the "operations" demos (handedness … matrix-transform): build a state over
// the defaults, run the four pure functions, and find drawables by key.
import type { DemoDefinition, DemoState, StateValue } from '../../../src/demos/types';
import type { Drawable } from '../../../src/scene/drawables';

export function stateOf(demo: DemoDefinition<any>, over: Record<string, StateValue> = {}): DemoState {
  return { ...Object.fromEntries(demo.inputs.map((i) => [i.name, i.default])), ...over };
}

export function presetState(demo: DemoDefinition<any>): DemoState {
  if (!demo.preset) throw new Error(`${demo.id} has no preset`);
  return stateOf(demo, demo.preset.state as Record<string, StateValue>);
}

export function run(demo: DemoDefinition<any>, state: DemoState) {
  const result = demo.compute(state);
  const drawables = demo.draw(state, result);
  return {
    result,
    drawables,
    formula: demo.formula(state, result),
    readouts: demo.readouts(state, result),
    byKey: (key: string): Drawable | undefined => drawables.find((d) => d.key === key),
    keys: drawables.map((d) => d.key),
  };
}

/** All TeX of the formula panel in one string (for "contains" checks). */
export function allTex(f: { lines: readonly { symbolic: string; substituted?: string; result?: string }[] }): string {
  return f.lines.map((l) => [l.symbolic, l.substituted ?? '', l.result ?? ''].join(' | ')).join('\n');
}

/** Arrows whose tip equals their tail (an "arrow to nowhere"). */
export function zeroArrows(drawables: readonly Drawable[]): Drawable[] {
  return drawables.filter((d) => d.kind === 'arrow' && d.from.every((x, i) => x === d.to[i]));
}
