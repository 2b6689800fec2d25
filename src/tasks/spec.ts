/**
 * `parseTaskSpec`: a task spec from outside (parsed JSON from a link, an attribute, `mount`
 * options, a server) checked against its demo before anything runs. Wrong types,
 * unknown or prototype keys, non-finite or huge numbers, too-long texts, too many goals or
 * hints, unknown readout or input names, and a solution that is not a valid state of the demo
 * (or does not solve the task) are refused with plain-text messages that name the place
 * ("goals[0].tol: expected a number ≥ 0"). Never throws.
 */
import { lookupDemo as findDemo } from './demo-lookup';
import { sameValue, validateValue, type MutableState } from '../demos/state';
import type { EqualsGoal, GoalFeedback, GoalOf, RangeGoal, TaskGoal, TaskSpec } from '../demos/task-spec';
import type { DemoDefinition, DemoState } from '../demos/types';
import { coordinateIndex, evaluateGoals } from './goals';
import {
  FORBIDDEN_KEYS, MAX_ATTEMPTS, MAX_ERRORS, MAX_GOALS, MAX_HINTS, MAX_NAME, MAX_PROMPT, MAX_TEXT, MAX_TUPLE, NUMBER_LIMIT,
} from './limits';
import { computeReadouts, overDefaults, readoutShapes, type ReadoutShape } from './readouts';
import { deepFreeze, describeValue, ID_PATTERN, isPlainObject, quote } from './spec-common';

/** The outcome of {@link parseTaskSpec}: a clean copy of the spec (deeply frozen), or every problem found. */
export type ParsedTaskSpec =
  | { readonly kind: 'ok'; readonly spec: TaskSpec }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

const TASK_KEYS = ['id', 'prompt', 'goals', 'lock', 'hints', 'solution', 'start', 'attempts'];
const GOAL_KEYS = ['readout', 'equals', 'tol', 'relTol', 'min', 'max', 'exists', 'of', 'feedback'];
const FEEDBACK_KEYS = ['low', 'high', 'off', 'missing', 'ok'];
const OF_VALUES: readonly GoalOf[] = ['length', 'x', 'y', 'z'];

/** Specs this module produced (deeply frozen, so they stay valid): checkTask trusts them without a second pass. */
const validated = new WeakSet<object>();

/** True for a spec returned by {@link parseTaskSpec} (or a built-in task once parsed). */
export function isValidatedSpec(spec: unknown): spec is TaskSpec {
  return typeof spec === 'object' && spec !== null && validated.has(spec);
}

const describe = (v: unknown): string => describeValue(v, 20);

/** Collects errors, each prefixed with the path of the value it is about. */
class Problems {
  readonly list: string[] = [];
  add(path: string, message: string): void {
    this.list.push(path ? `${path}: ${message}` : message);
  }
}

function own(obj: Record<string, unknown>, key: string): unknown {
  return Object.prototype.hasOwnProperty.call(obj, key) ? obj[key] : undefined;
}

/** An own key with a value (a script's `{ ...spec, attempts: undefined }` leaves the field out, as JSON would). */
function has(obj: Record<string, unknown>, key: string): boolean {
  return Object.prototype.hasOwnProperty.call(obj, key) && obj[key] !== undefined;
}

/** Refuses prototype keys and keys outside `allowed`; true when every key is fine. */
function checkKeys(obj: Record<string, unknown>, allowed: readonly string[], path: string, p: Problems): boolean {
  let ok = true;
  for (const key of Object.keys(obj)) {
    if (FORBIDDEN_KEYS.has(key)) {
      p.add(path, `the key ${quote(key)} is not allowed`);
      ok = false;
    } else if (!allowed.includes(key)) {
      p.add(path, `unknown key ${quote(key)} (expected ${allowed.join(', ')})`);
      ok = false;
    }
  }
  return ok;
}

function object(v: unknown, path: string, p: Problems): Record<string, unknown> | null {
  if (isPlainObject(v)) return v;
  p.add(path, `expected an object, got ${describe(v)}`);
  return null;
}

/** A finite number within ±{@link NUMBER_LIMIT} (and within [min, max] when given), or undefined with an error. */
function finite(v: unknown, path: string, p: Problems, range?: { min?: number; max?: number; integer?: boolean }): number | undefined {
  if (typeof v !== 'number') {
    p.add(path, `expected a number, got ${describe(v)}`);
    return undefined;
  }
  if (!Number.isFinite(v)) {
    p.add(path, `${v} is not allowed (expected a finite number)`);
    return undefined;
  }
  if (Math.abs(v) > NUMBER_LIMIT) {
    p.add(path, `${v} is too large (at most ±${NUMBER_LIMIT})`);
    return undefined;
  }
  if (range?.integer && !Number.isInteger(v)) {
    p.add(path, `expected a whole number, got ${v}`);
    return undefined;
  }
  if ((range?.min !== undefined && v < range.min) || (range?.max !== undefined && v > range.max)) {
    const lo = range.min !== undefined ? `${range.min}` : '−∞';
    const hi = range.max !== undefined ? `${range.max}` : '∞';
    p.add(path, `${v} is out of range (expected ${lo} to ${hi})`);
    return undefined;
  }
  return v === 0 ? 0 : v;
}

function text(v: unknown, path: string, p: Problems, max: number): string | undefined {
  if (typeof v !== 'string') {
    p.add(path, `expected text, got ${describe(v)}`);
    return undefined;
  }
  if (v.trim() === '') {
    p.add(path, 'is empty');
    return undefined;
  }
  if (v.length > max) {
    p.add(path, `is too long (${v.length} characters, at most ${max})`);
    return undefined;
  }
  return v;
}

function list(v: unknown, path: string, p: Problems, max: number, min = 0): readonly unknown[] | undefined {
  if (!Array.isArray(v)) {
    p.add(path, `expected a list, got ${describe(v)}`);
    return undefined;
  }
  if (v.length > max) {
    p.add(path, `too many entries (${v.length}, at most ${max})`);
    return undefined;
  }
  if (v.length < min) {
    p.add(path, `expected at least ${min} ${min === 1 ? 'entry' : 'entries'}`);
    return undefined;
  }
  return v;
}

function parseFeedback(v: unknown, path: string, p: Problems): GoalFeedback | undefined {
  const obj = object(v, path, p);
  if (!obj || !checkKeys(obj, FEEDBACK_KEYS, path, p)) return undefined;
  const out: Record<string, string> = {};
  for (const key of FEEDBACK_KEYS) {
    if (!has(obj, key)) continue;
    const t = text(obj[key], `${path}.${key}`, p, MAX_TEXT);
    if (t !== undefined) out[key] = t;
  }
  return out;
}

/** The structure of one goal (readout names are checked later, against the demo). */
function parseGoal(v: unknown, path: string, p: Problems): TaskGoal | undefined {
  const obj = object(v, path, p);
  if (!obj) return undefined;
  const before = p.list.length;
  checkKeys(obj, GOAL_KEYS, path, p);
  const readout = text(own(obj, 'readout'), `${path}.readout`, p, MAX_NAME);
  const feedback = has(obj, 'feedback') ? parseFeedback(obj.feedback, `${path}.feedback`, p) : undefined;
  const forms = [has(obj, 'equals') && 'equals', (has(obj, 'min') || has(obj, 'max')) && 'min / max', has(obj, 'exists') && 'exists'].filter(Boolean);
  if (forms.length === 0) {
    p.add(path, 'say what the readout must do: "equals" (with "tol" or "relTol"), "min" / "max", or "exists"');
    return undefined;
  }
  if (forms.length > 1) {
    p.add(path, `use one of "equals", "min" / "max" and "exists", not ${forms.join(' and ')}`);
    return undefined;
  }
  const withFeedback = <G extends object>(g: G): G => (feedback ? { ...g, feedback } : g);
  if (has(obj, 'exists')) {
    for (const k of ['of', 'tol', 'relTol']) if (has(obj, k)) p.add(`${path}.${k}`, 'does not go with "exists"');
    if (typeof obj.exists !== 'boolean') p.add(`${path}.exists`, `expected true or false, got ${describe(obj.exists)}`);
    if (p.list.length > before || readout === undefined) return undefined;
    return withFeedback({ readout, exists: obj.exists as boolean });
  }
  let of: GoalOf | undefined;
  if (has(obj, 'of')) {
    if (OF_VALUES.includes(obj.of as GoalOf)) of = obj.of as GoalOf;
    else p.add(`${path}.of`, `expected "length", "x", "y" or "z", got ${describe(obj.of)}`);
  }
  if (has(obj, 'equals')) {
    let equals: number | number[] | undefined;
    if (Array.isArray(obj.equals)) {
      const entries = list(obj.equals, `${path}.equals`, p, MAX_TUPLE, 1);
      if (entries && of) p.add(`${path}.equals`, `a tuple does not go with "of": "${of}" (which compares one number)`);
      else if (entries) {
        const nums = entries.map((x, i) => finite(x, `${path}.equals[${i}]`, p));
        if (nums.every((x) => x !== undefined)) equals = nums as number[];
      }
    } else equals = finite(obj.equals, `${path}.equals`, p);
    const tol = has(obj, 'tol') ? finite(obj.tol, `${path}.tol`, p, { min: 0 }) : undefined;
    const relTol = has(obj, 'relTol') ? finite(obj.relTol, `${path}.relTol`, p, { min: 0, max: 1 }) : undefined;
    if (p.list.length > before || readout === undefined || equals === undefined) return undefined;
    const goal: EqualsGoal = { readout, equals, ...(of ? { of } : {}), ...(tol !== undefined ? { tol } : {}), ...(relTol !== undefined ? { relTol } : {}) };
    return withFeedback(goal);
  }
  for (const k of ['tol', 'relTol']) if (has(obj, k)) p.add(`${path}.${k}`, 'goes with "equals" only');
  const min = has(obj, 'min') ? finite(obj.min, `${path}.min`, p) : undefined;
  const max = has(obj, 'max') ? finite(obj.max, `${path}.max`, p) : undefined;
  if (min !== undefined && max !== undefined && min > max) p.add(path, `min ${min} is above max ${max}`);
  if (p.list.length > before || readout === undefined) return undefined;
  const goal: RangeGoal = { readout, ...(of ? { of } : {}), ...(min !== undefined ? { min } : {}), ...(max !== undefined ? { max } : {}) };
  return withFeedback(goal);
}

/** A partial state (start or solution): known input names, values valid for their inputs (a scalar out of range is refused, not clamped). */
function parseState(v: unknown, path: string, demo: DemoDefinition<any>, p: Problems): MutableState | undefined {
  const obj = object(v, path, p);
  if (!obj) return undefined;
  const before = p.list.length;
  const out: MutableState = {};
  const names = demo.inputs.map((i) => i.name);
  for (const key of Object.keys(obj)) {
    if (FORBIDDEN_KEYS.has(key)) {
      p.add(path, `the key ${quote(key)} is not allowed`);
      continue;
    }
    const input = demo.inputs.find((i) => i.name === key);
    if (!input) {
      p.add(path, `${quote(key)} is not an input of ${demo.id} (its inputs: ${names.join(', ')})`);
      continue;
    }
    const r = validateValue(demo, input, obj[key]);
    if (!r.ok) p.add(`${path}.${key}`, r.reason);
    else if (r.clamped && input.kind === 'scalar') p.add(`${path}.${key}`, `${describe(obj[key])} is outside its range [${input.min}, ${input.max}]`);
    else out[key] = r.value;
  }
  if (Object.keys(obj).length === 0) p.add(path, 'names no input');
  return p.list.length > before ? undefined : out;
}

/** Readout names and shapes: each goal's readout must exist for this demo, and compare like it. */
function checkReadouts(goals: readonly TaskGoal[], shapes: ReadonlyMap<string, ReadoutShape>, demo: DemoDefinition<any>, p: Problems): void {
  goals.forEach((g, i) => {
    const path = `goals[${i}].readout`;
    const shape = shapes.get(g.readout);
    if (!shape) {
      const names = [...shapes.keys()];
      const shown = names.slice(0, 16).join(', ') + (names.length > 16 ? ', …' : '');
      p.add(path, `${quote(g.readout)} is not a readout of ${demo.id} (its readouts: ${shown})`);
      return;
    }
    if ('exists' in g) return;
    const tupleOnly = !shape.number && shape.lengths.size > 0;
    const numberOnly = shape.number && shape.lengths.size === 0;
    if (g.of && numberOnly) p.add(`goals[${i}].of`, `${g.readout} is a number, not a tuple`);
    const index = g.of ? coordinateIndex(g.of) : -1;
    if (tupleOnly && index >= 0 && [...shape.lengths].every((n) => n <= index)) {
      p.add(`goals[${i}].of`, `${g.readout} has no ${g.of} (it has ${[...shape.lengths].join(' or ')} entries)`);
    }
    const equals = 'equals' in g ? (g as EqualsGoal).equals : undefined;
    if (!g.of && tupleOnly && (equals === undefined || typeof equals === 'number')) {
      p.add(`goals[${i}]`, `${g.readout} is a tuple: compare it with a tuple ("equals": [...]) or add "of": "length" (or "x", "y", "z")`);
    }
    if (Array.isArray(equals) && numberOnly) p.add(`goals[${i}].equals`, `${g.readout} is a number, not a tuple`);
    if (Array.isArray(equals) && tupleOnly && !shape.lengths.has(equals.length)) {
      p.add(`goals[${i}].equals`, `${g.readout} has ${[...shape.lengths].join(' or ')} entries, not ${equals.length}`);
    }
  });
}

function parseWith(input: unknown, demo: DemoDefinition<any>, p: Problems): TaskSpec | undefined {
  const obj = object(input, '', p);
  if (!obj) return undefined;
  checkKeys(obj, TASK_KEYS, '', p);
  const id = text(own(obj, 'id'), 'id', p, MAX_NAME);
  if (id !== undefined && !ID_PATTERN.test(id)) p.add('id', `${quote(id)}: use letters, digits, "-", "_" and "." (starting with a letter or digit)`);
  const prompt = text(own(obj, 'prompt'), 'prompt', p, MAX_PROMPT);
  const goalList = has(obj, 'goals') ? list(obj.goals, 'goals', p, MAX_GOALS, 1) : (p.add('goals', 'missing: a task needs at least one goal'), undefined);
  const goals = goalList?.map((g, i) => parseGoal(g, `goals[${i}]`, p));
  const names = demo.inputs.map((i) => i.name);
  let lock: string[] | undefined;
  if (has(obj, 'lock')) {
    const entries = list(obj.lock, 'lock', p, names.length);
    lock = [];
    entries?.forEach((x, i) => {
      const name = text(x, `lock[${i}]`, p, MAX_NAME);
      if (name === undefined) return;
      if (!names.includes(name)) p.add(`lock[${i}]`, `${quote(name)} is not an input of ${demo.id} (its inputs: ${names.join(', ')})`);
      else if (lock!.includes(name)) p.add(`lock[${i}]`, `${name} is listed twice`);
      else lock!.push(name);
    });
    if (lock.length === names.length && names.length > 0) p.add('lock', 'every input is locked: the student could change nothing');
  }
  let hints: string[] | undefined;
  if (has(obj, 'hints')) {
    const entries = list(obj.hints, 'hints', p, MAX_HINTS);
    hints = entries?.map((h, i) => text(h, `hints[${i}]`, p, MAX_TEXT)).filter((h): h is string => h !== undefined);
  }
  const start = has(obj, 'start') ? parseState(obj.start, 'start', demo, p) : undefined;
  const solution = has(obj, 'solution') ? parseState(obj.solution, 'solution', demo, p) : undefined;
  const attempts = has(obj, 'attempts') ? finite(obj.attempts, 'attempts', p, { min: 1, max: MAX_ATTEMPTS, integer: true }) : undefined;
  if (p.list.length > 0 || id === undefined || prompt === undefined || !goals) return undefined;

  // The structure is sound: only now does the demo run, on its own states and on the validated start and solution.
  const startState = overDefaults(demo, start);
  const solutionState: DemoState | undefined = solution ? { ...startState, ...solution } : undefined;
  if (solution && lock) {
    for (const name of lock) {
      if (has(solution, name) && !sameValue(solution[name], startState[name])) p.add(`solution.${name}`, `${name} is locked: the solution cannot change it`);
    }
  }
  const okGoals = goals as TaskGoal[];
  checkReadouts(okGoals, readoutShapes(demo, solutionState ? [startState, solutionState] : [startState]), demo, p);
  if (p.list.length > 0) return undefined;
  if (solutionState) {
    const readouts = computeReadouts(demo, solutionState);
    const verdict = readouts ? evaluateGoals({ goals: okGoals }, readouts) : null;
    if (!verdict) p.add('solution', `${demo.id} cannot compute this state`);
    else if (!verdict.passed) p.add('solution', `does not solve the task: ${verdict.goals.filter((g) => !g.passed).map((g) => g.message).join('; ')}`);
    if (p.list.length > 0) return undefined;
  }
  return {
    id, prompt, goals: okGoals,
    ...(lock && lock.length ? { lock } : {}),
    ...(hints && hints.length ? { hints } : {}),
    ...(solution ? { solution } : {}),
    ...(start ? { start } : {}),
    ...(attempts !== undefined ? { attempts } : {}),
  };
}

/**
 * Checks a task spec (anything: parsed JSON, a script's object) against a demo (the definition
 * or its id) and returns a clean, deeply frozen copy — or every problem found, as plain-text lines.
 * The structure is checked first, without running anything; only a sound spec is then checked
 * against the demo's readouts (computed at the demo's own sample states and at the spec's
 * validated start and solution), and its solution must solve it. Never throws.
 */
export function parseTaskSpec(input: unknown, demo: DemoDefinition<any> | string): ParsedTaskSpec {
  const def = typeof demo === 'string' ? findDemo(demo) : demo;
  if (!def) return { kind: 'invalid', errors: [`${quote(String(demo))} is not a demo of the lab`] };
  const p = new Problems();
  let spec: TaskSpec | undefined;
  try {
    spec = parseWith(input, def, p);
  } catch {
    // A hostile object (a getter that throws, a proxy) from a script: refused as a whole.
    return { kind: 'invalid', errors: ['the task spec could not be read (expected plain JSON data)'] };
  }
  if (!spec) {
    const errors = p.list.slice(0, MAX_ERRORS);
    if (p.list.length > MAX_ERRORS) errors.push(`and ${p.list.length - MAX_ERRORS} more problems`);
    return { kind: 'invalid', errors: errors.length ? errors : ['the task spec is not valid'] };
  }
  validated.add(deepFreeze(spec));
  return { kind: 'ok', spec };
}
