/**
 * What an input's declaration says about it in a given state — whether it is shown (`inactive`)
 * and whether it stays in the plane z = 0 (`planar`) — with every call guarded: a throwing
 * predicate keeps the input shown and free.
 */
import type { DemoDefinition, DemoState, InputSpec } from '../../demos/types';

/** Whether `input` is held in the plane z = 0 in `state` (3D demos' point / vector inputs only). */
export function isPlanar(demo: DemoDefinition<any>, input: InputSpec, state: DemoState): boolean {
  if (demo.dim !== 3 || (input.kind !== 'point' && input.kind !== 'vector') || !input.planar) return false;
  try {
    return input.planar(state) === true;
  } catch {
    return false;
  }
}

/** Whether an input matters in this state (its `inactive` declaration). */
export function isActive(input: InputSpec, state: DemoState): boolean {
  try {
    return input.inactive?.(state) !== true;
  } catch {
    return true;
  }
}

/** The point and vector inputs that have a handle in `state`: active, and not locked by a task. */
export function handleInputs(demo: DemoDefinition<any>, state: DemoState, locked: ReadonlySet<string>): InputSpec[] {
  return demo.inputs.filter((i) => (i.kind === 'point' || i.kind === 'vector') && !locked.has(i.name) && isActive(i, state));
}
