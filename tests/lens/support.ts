// Helpers for the lens suites. Not a test file itself.
import { demos } from '../../src/demos/registry';
import type { DemoState, StateValue } from '../../src/demos/types';

/** A demo's complete state: its defaults, then `over`, then (when asked) its preset. */
export function stateFor(id: string, over: Record<string, StateValue> = {}, preset = false): DemoState {
  const demo = demos.find((d) => d.id === id);
  if (!demo) throw new Error(`no demo ${id}`);
  const base: Record<string, StateValue> = {};
  for (const input of demo.inputs) base[input.name] = input.default;
  return { ...base, ...(preset ? demo.preset?.state ?? {} : {}), ...over };
}

/** A unit direction from any vector. */
export function unit(v: readonly number[]): [number, number, number] {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
}
