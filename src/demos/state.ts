/**
 * A demo's state as plain JSON, and the validation of every value that comes from outside (a
 * link, the API, a text field, a task spec) against the demo's input declarations. Pure: used
 * by the shell (src/shell/state/state.ts re-exports it) and by the tasks layer, which checks states in Node.
 */
import type { DemoDefinition, DemoState, InputSpec, StateValue } from './types';

/** A full state being built or edited (the shell's working copy). */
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

/** A copy of one state value (tuples are copied). */
export function copyValue(v: StateValue): StateValue {
  return Array.isArray(v) ? [...v] : v;
}

/** A deep copy of a state (values are numbers, strings, booleans or number tuples). */
export function copyState(s: DemoState): MutableState {
  const out: MutableState = {};
  for (const k of Object.keys(s)) out[k] = copyValue(s[k]);
  return out;
}

/** Two state values are equal (tuples entry by entry). */
export function sameValue(a: StateValue | undefined, b: StateValue | undefined): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => Object.is(x, b[i]) || x === b[i]);
  return a === b;
}

/** Two states have the same inputs with equal values. */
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

/** The limit while the precision lens is on (a toggle's `valueLimit`, src/demos/types.ts): far scenes are its point. */
export const LENS_VALUE_LIMIT = 1e15;

/**
 * The largest magnitude the numbers of `state` may have: ±{@link VALUE_LIMIT}, or the largest
 * `valueLimit` of the toggles that are on in it (the precision lens: ±{@link LENS_VALUE_LIMIT}).
 */
export function valueLimit(demo: DemoDefinition<any>, state: DemoState): number {
  let limit = VALUE_LIMIT;
  for (const input of demo.inputs) {
    if (input.kind === 'toggle' && input.valueLimit !== undefined && state[input.name] === true) limit = Math.max(limit, input.valueLimit);
  }
  return limit;
}

/** The names of the inputs of `state` holding a number beyond ±`limit`. */
export function namesBeyond(demo: DemoDefinition<any>, state: DemoState, limit: number): string[] {
  return demo.inputs.filter((input) => {
    const v = state[input.name];
    const xs = typeof v === 'number' ? [v] : Array.isArray(v) ? v : [];
    return xs.some((x) => Math.abs(x) > limit);
  }).map((input) => input.name);
}

/**
 * Checks one value against its input. Scalars outside [min, max] are clamped into the range
 * (`clamped` says so); everything else of the wrong type, length, with a non-finite number or
 * one beyond ±`limit` (default {@link VALUE_LIMIT}; see {@link valueLimit}) is refused.
 */
export function validateValue(demo: DemoDefinition<any>, input: InputSpec, value: unknown, limit = VALUE_LIMIT):
  { ok: true; value: StateValue; clamped?: boolean } | { ok: false; reason: string } {
  switch (input.kind) {
    case 'point':
    case 'vector': {
      const n = tupleLength(demo);
      if (!Array.isArray(value)) return { ok: false, reason: `expected ${n} numbers` };
      if (value.length !== n) return { ok: false, reason: `expected ${n} numbers, got ${value.length}` };
      if (!value.every((x) => typeof x === 'number' && Number.isFinite(x))) return { ok: false, reason: 'expected finite numbers' };
      if (!value.every((x: number) => Math.abs(x) <= limit)) return { ok: false, reason: `too large (beyond ±${limit})` };
      return { ok: true, value: value.map((x: number) => (x === 0 ? 0 : x)) };
    }
    case 'scalar': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return { ok: false, reason: 'expected a finite number' };
      if (Math.abs(value) > limit) return { ok: false, reason: `too large (beyond ±${limit})` };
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
 * values and the reasons for the refused ones; unknown names are refused too. Numbers are held
 * to the {@link valueLimit} of `current` (default: the defaults) with the partial's toggles over
 * it — a link with `lens: true` may carry far values — and a toggle that would narrow the limit
 * while `current` keeps a number beyond it is refused (so every state the lab holds opens again
 * from its link).
 */
export function validatePartial(demo: DemoDefinition<any>, partial: unknown, current?: DemoState):
  { values: MutableState; rejected: Rejection[]; clamped: Rejection[] } {
  const values: MutableState = {};
  const rejected: Rejection[] = [];
  const clamped: Rejection[] = [];
  if (partial === null || typeof partial !== 'object' || Array.isArray(partial)) {
    return { values, rejected: [{ name: '(state)', reason: 'expected an object of input values' }], clamped };
  }
  const entries = Object.entries(partial as Record<string, unknown>);
  const toggles: MutableState = {};
  for (const [name, value] of entries) {
    if (typeof value === 'boolean' && demo.inputs.some((i) => i.name === name && i.kind === 'toggle')) toggles[name] = value;
  }
  const limit = valueLimit(demo, { ...current, ...toggles });
  for (const [name, value] of entries) {
    const input = demo.inputs.find((i) => i.name === name);
    if (!input) {
      rejected.push({ name, reason: 'no such input' });
      continue;
    }
    const r = validateValue(demo, input, value, limit);
    if (r.ok) {
      values[name] = r.value;
      if (r.clamped && input.kind === 'scalar') clamped.push({ name, reason: `clamped to ${r.value}, its range is [${input.min}, ${input.max}]` });
    } else rejected.push({ name, reason: r.reason });
  }
  if (current && limit < valueLimit(demo, current)) {
    const far = namesBeyond(demo, { ...current, ...values }, limit);
    if (far.length) {
      for (const name of Object.keys(toggles)) {
        if (!(name in values) || values[name] !== false || current[name] !== true) continue;
        delete values[name];
        rejected.push({ name, reason: `stays on while ${far.join(', ')} ${far.length > 1 ? 'are' : 'is'} beyond ±${limit}: bring ${far.length > 1 ? 'them' : 'it'} nearer first` });
      }
    }
  }
  return { values, rejected, clamped };
}
