/**
 * A demo's readouts for a state, computed through the demo's own `compute` and `readouts`, and
 * the readout names (with their shapes) a demo can produce, gathered from a few sample states.
 */
import { isDemoCodeLoaded } from '../demos/load';
import { defaultState, validatePartial, type MutableState } from '../demos/state';
import type { DemoDefinition, DemoState, Readout } from '../demos/types';

/** A demo's named readouts (its `readouts()` result). */
export type Readouts = Readonly<Record<string, Readout>>;

/**
 * The demo's readouts in `state` (a full, valid state), or null when the demo fails on it.
 * Throws when the demo's deferred code has not loaded (DemoDefinition.load): its readouts would
 * not be complete yet, so a check or a spec's validation would be wrong — `await loadDemoCode(demo)`
 * first (the lab does before it opens a task; the library's core entry before its first call).
 */
export function computeReadouts(demo: DemoDefinition<any>, state: DemoState): Readouts | null {
  if (!isDemoCodeLoaded(demo)) throw new Error(`${demo.id}: its code is still loading (await loadDemoCode(demo) before its tasks are checked)`);
  try {
    return demo.readouts(state, demo.compute(state));
  } catch {
    // A demo must not throw on a valid state (tests/demos/all-demos.test.ts); if one ever does,
    // the check reports it instead of breaking the page.
    return null;
  }
}

/** What a readout has been seen as: a number, and/or tuples of these lengths (null values say nothing). */
export interface ReadoutShape {
  readonly number: boolean;
  readonly lengths: ReadonlySet<number>;
}

/** `partial` (validated; refused values are dropped) merged over the demo's defaults. */
export function overDefaults(demo: DemoDefinition<any>, partial: DemoState | undefined): MutableState {
  const base = defaultState(demo);
  return partial ? { ...base, ...validatePartial(demo, partial).values } : base;
}

/**
 * The demo's sample states: the defaults, the preset, each option of every choice and the other
 * value of every toggle (one at a time, over the defaults), and each built-in task's start and
 * solution. Readout names can depend on the state (a tetrahedron has 4 faces, a cube 6).
 */
function sampleStates(demo: DemoDefinition<any>): MutableState[] {
  const base = defaultState(demo);
  const out: MutableState[] = [base];
  if (demo.preset) out.push(overDefaults(demo, demo.preset.state));
  for (const input of demo.inputs) {
    if (input.kind === 'choice') for (const o of input.options) out.push({ ...base, [input.name]: o.value });
    if (input.kind === 'toggle') out.push({ ...base, [input.name]: !input.default });
  }
  for (const task of demo.tasks ?? []) {
    const start = overDefaults(demo, task.start);
    out.push(start);
    if (task.solution) out.push({ ...start, ...validatePartial(demo, task.solution).values });
  }
  return out;
}

function addShapes(shapes: Map<string, { number: boolean; lengths: Set<number> }>, readouts: Readouts | null): void {
  if (!readouts) return;
  for (const [name, value] of Object.entries(readouts)) {
    let s = shapes.get(name);
    if (!s) shapes.set(name, (s = { number: false, lengths: new Set() }));
    if (typeof value === 'number') s.number = true;
    else if (Array.isArray(value)) s.lengths.add(value.length);
  }
}

const cache = new WeakMap<DemoDefinition<any>, ReadonlyMap<string, ReadoutShape>>();

/** Every readout name the demo's sample states produce, with its shapes (cached per demo). */
export function demoReadoutShapes(demo: DemoDefinition<any>): ReadonlyMap<string, ReadoutShape> {
  let shapes = cache.get(demo);
  if (!shapes) {
    const m = new Map<string, { number: boolean; lengths: Set<number> }>();
    for (const s of sampleStates(demo)) addShapes(m, computeReadouts(demo, s));
    cache.set(demo, (shapes = m));
  }
  return shapes;
}

/** {@link demoReadoutShapes} plus the readouts of `extra` states (a spec's own start and solution). */
export function readoutShapes(demo: DemoDefinition<any>, extra: readonly DemoState[]): ReadonlyMap<string, ReadoutShape> {
  if (extra.length === 0) return demoReadoutShapes(demo);
  const m = new Map<string, { number: boolean; lengths: Set<number> }>();
  for (const [k, v] of demoReadoutShapes(demo)) m.set(k, { number: v.number, lengths: new Set(v.lengths) });
  for (const s of extra) addShapes(m, computeReadouts(demo, s));
  return m;
}
