/**
 * A demo's state: the merged defaults plus the changes, as plain JSON. Every value that comes
 * from outside (the URL, the API, a text field) is checked against its input spec here.
 */
import type { Vec } from '../../core/types';
import type { DemoDefinition, DemoState, InputSpec } from '../../demos/types';
import type { MutableState, Rejection } from '../../demos/state';
import { isPlanar } from './inputs';

// The pure part (defaults and validation) lives with the demos, so that src/tasks can check
// states in Node without the shell; re-exported here for the shell's modules.
export {
  copyState, copyValue, defaultState, sameState, sameValue, tupleLength, validatePartial, validateValue, VALUE_LIMIT,
  type MutableState, type Rejection,
} from '../../demos/state';

/** Where a vector input starts: its `from` point input's value, a fixed point, or the origin. */
function vectorBase(demo: DemoDefinition<any>, input: InputSpec, state: DemoState): Vec {
  const zero = new Array(demo.dim).fill(0);
  if (input.kind !== 'vector' || input.from === undefined) return zero;
  if (typeof input.from === 'string') {
    const v = state[input.from];
    return Array.isArray(v) && v.length === demo.dim ? v : zero;
  }
  return input.from.length >= demo.dim ? input.from.slice(0, demo.dim) : zero;
}

/** The position of an input's handle: the point, or the vector's tip (from + vector). */
export function handlePosition(demo: DemoDefinition<any>, input: InputSpec, state: DemoState): Vec | null {
  if (input.kind !== 'point' && input.kind !== 'vector') return null;
  const v = state[input.name];
  if (!Array.isArray(v)) return null;
  if (input.kind === 'point') return v;
  const base = vectorBase(demo, input, state);
  return v.map((x: number, i: number) => x + (base[i] ?? 0));
}

/** The state value that puts the handle of `input` at `position` (math coordinates). */
export function valueForHandle(demo: DemoDefinition<any>, input: InputSpec, state: DemoState, position: Vec, tidy: (x: number) => number): number[] {
  const base = input.kind === 'vector' ? vectorBase(demo, input, state) : new Array(demo.dim).fill(0);
  const out: number[] = [];
  for (let i = 0; i < demo.dim; i++) out.push(tidy(position[i] - (base[i] ?? 0)));
  return out;
}

/** "an invalid value: r (expected a finite number)" — at most four, for a notice. */
export function describeRejections(rejected: readonly Rejection[], what = 'invalid value'): string {
  const parts = rejected.slice(0, 4).map((r) => `${r.name.slice(0, 40)} (${r.reason})`);
  if (rejected.length > 4) parts.push(`${rejected.length - 4} more`);
  return `${rejected.length === 1 ? `${/^[aeiou]/.test(what) ? 'an' : 'a'} ${what}` : `${rejected.length} ${what}s`}: ${parts.join(', ')}`;
}

/** `state` with the z of every planar input set to 0 (the same object when nothing had to change). */
export function enforcePlanar(demo: DemoDefinition<any>, state: MutableState): MutableState {
  let out = state;
  for (const input of demo.inputs) {
    const v = state[input.name];
    if (!Array.isArray(v) || v.length < 3 || v[2] === 0 || !isPlanar(demo, input, state)) continue;
    if (out === state) out = { ...state };
    out[input.name] = [v[0], v[1], 0, ...v.slice(3)];
  }
  return out;
}

