/**
 * A demo's state: the merged defaults plus the changes, as plain JSON. Every value that comes
 * from outside (the URL, the API, a text field) is checked against its input spec here.
 */
import type { Vec } from '../core/types';
import type { DemoDefinition, DemoState, InputSpec, StateValue } from '../demos/types';
import { isPlanar } from '../ui/inputs';

export type MutableState = Record<string, StateValue>;

/** Why a value was refused. */
export interface Rejection {
  readonly name: string;
  readonly reason: string;
}

/** The defaults of every input. */
export function defaultState(demo: DemoDefinition<any>): MutableState {
  const s: MutableState = {};
  for (const input of demo.inputs) s[input.name] = copyValue(input.default);
  return s;
}

export function copyValue(v: StateValue): StateValue {
  return Array.isArray(v) ? [...v] : v;
}

/** A deep copy of a state (values are numbers, strings, booleans or number tuples). */
export function copyState(s: DemoState): MutableState {
  const out: MutableState = {};
  for (const k of Object.keys(s)) out[k] = copyValue(s[k]);
  return out;
}

export function sameValue(a: StateValue | undefined, b: StateValue | undefined): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => Object.is(x, b[i]) || x === b[i]);
  return a === b;
}

export function sameState(a: DemoState, b: DemoState): boolean {
  const ka = Object.keys(a);
  if (ka.length !== Object.keys(b).length) return false;
  return ka.every((k) => sameValue(a[k], b[k]));
}

/** The number of entries a point / vector tuple has in this demo. */
export function tupleLength(demo: DemoDefinition<any>): number {
  return demo.dim;
}

/** The largest magnitude a number from outside may have: anything bigger is a broken or hostile link. */
export const VALUE_LIMIT = 1e6;

/**
 * Checks one value against its input. Scalars outside [min, max] are clamped into the range
 * (`clamped` says so); everything else of the wrong type, length, with a non-finite number or
 * one beyond ±{@link VALUE_LIMIT} is refused.
 */
export function validateValue(demo: DemoDefinition<any>, input: InputSpec, value: unknown):
  { ok: true; value: StateValue; clamped?: boolean } | { ok: false; reason: string } {
  switch (input.kind) {
    case 'point':
    case 'vector': {
      const n = tupleLength(demo);
      if (!Array.isArray(value)) return { ok: false, reason: `expected ${n} numbers` };
      if (value.length !== n) return { ok: false, reason: `expected ${n} numbers, got ${value.length}` };
      if (!value.every((x) => typeof x === 'number' && Number.isFinite(x))) return { ok: false, reason: 'expected finite numbers' };
      if (!value.every((x: number) => Math.abs(x) <= VALUE_LIMIT)) return { ok: false, reason: `too large (beyond ±${VALUE_LIMIT})` };
      return { ok: true, value: value.map((x: number) => (x === 0 ? 0 : x)) };
    }
    case 'scalar': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return { ok: false, reason: 'expected a finite number' };
      if (Math.abs(value) > VALUE_LIMIT) return { ok: false, reason: `too large (beyond ±${VALUE_LIMIT})` };
      const v = Math.min(input.max, Math.max(input.min, value));
      return v === value ? { ok: true, value: v } : { ok: true, value: v, clamped: true };
    }
    case 'choice': {
      if (typeof value !== 'string' || !input.options.some((o) => o.value === value)) {
        return { ok: false, reason: `expected one of ${input.options.map((o) => o.value).join(', ')}` };
      }
      return { ok: true, value };
    }
    case 'toggle':
      if (typeof value !== 'boolean') return { ok: false, reason: 'expected true or false' };
      return { ok: true, value };
    default:
      return { ok: false, reason: 'unknown input kind' };
  }
}

/**
 * Validates a partial state (anything: parsed JSON, an API argument). Returns the accepted
 * values and the reasons for the refused ones; unknown names are refused too.
 */
export function validatePartial(demo: DemoDefinition<any>, partial: unknown): { values: MutableState; rejected: Rejection[]; clamped: Rejection[] } {
  const values: MutableState = {};
  const rejected: Rejection[] = [];
  const clamped: Rejection[] = [];
  if (partial === null || typeof partial !== 'object' || Array.isArray(partial)) {
    return { values, rejected: [{ name: '(state)', reason: 'expected an object of input values' }], clamped };
  }
  for (const [name, value] of Object.entries(partial as Record<string, unknown>)) {
    const input = demo.inputs.find((i) => i.name === name);
    if (!input) {
      rejected.push({ name, reason: 'no such input' });
      continue;
    }
    const r = validateValue(demo, input, value);
    if (r.ok) {
      values[name] = r.value;
      if (r.clamped && input.kind === 'scalar') clamped.push({ name, reason: `clamped to ${r.value}, its range is [${input.min}, ${input.max}]` });
    } else rejected.push({ name, reason: r.reason });
  }
  return { values, rejected, clamped };
}

/** Where a vector input starts: its `from` point input's value, a fixed point, or the origin. */
export function vectorBase(demo: DemoDefinition<any>, input: InputSpec, state: DemoState): Vec {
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

