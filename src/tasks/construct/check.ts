/**
 * `checkConstructionTask(spec, submitted)`: the check of a construction task, pure and
 * Node-friendly — the lab's Check button and a server re-checking a submission agree. The
 * submission is read like any construction file; its given objects take the task's ranges
 * again, the locked ones their values too; the tools are checked; then the answer is compared
 * with the hidden reference at the submitted position and at the task's seeded positions
 * (trials.ts). A failure carries the position where they differ, for the UI to load
 * into the scene.
 */
import { isDerived, opRow, parseConstruction, serialize, type Construction, type ObjectResult, type Value } from '../../construct';
import { numText, vecText } from '../../demos/format';
import { checkBookkeeping, type CheckOptions } from '../check';
import { builtInConstructTask } from './builtins';
import { compiledConstructTask, parseConstructTaskSpec } from './spec';
import { CONSTRUCT_TASK_DEMO, type CompiledConstructTask, type ConstructCounterexample, type ConstructTaskResult, type ConstructTaskSpec } from './task';
import { runTrials } from './trials';
import type { GoalResult } from '../goals';

/** Specs checked before (built-in tasks, and any frozen spec object): compiled once. */
const resolved = new WeakMap<object, CompiledConstructTask>();

/** The compiled task for a spec, a validated spec or a built-in id; misuse throws, naming `fn`. */
export function resolveConstructTask(fn: string, spec: ConstructTaskSpec | string): CompiledConstructTask {
  const s = typeof spec === 'string' ? builtInConstructTask(spec) : spec;
  if (!s) throw new Error(`${fn}: ${JSON.stringify(String(spec)).slice(0, 60)} is not a built-in construction task`);
  const known = compiledConstructTask(s) ?? resolved.get(s);
  if (known) return known;
  const parsed = parseConstructTaskSpec(s);
  if (parsed.kind === 'invalid') throw new Error(`${fn}: invalid construction task: ${parsed.errors.join('; ')}`);
  const task = compiledConstructTask(parsed.spec)!;
  // Only a frozen spec stays as it was checked; a mutable one is checked again next time.
  if (Object.isFrozen(s)) resolved.set(s, task);
  return task;
}

/** A value in words: 2.5, ⟨1, 0, 2⟩, a plane… */
export function valueWords(r: ObjectResult): string {
  if (r.kind !== 'ok') return 'undefined';
  if (r.type === 'scalar') return numText(r.value as number);
  if (r.type === 'point' || r.type === 'vector') return vecText(r.value as readonly number[]);
  return `a ${r.type}`;
}

function readoutValue(r: ObjectResult | undefined): number | readonly number[] | null {
  if (!r || r.kind !== 'ok') return null;
  return r.type === 'scalar' || r.type === 'point' || r.type === 'vector' ? (r.value as number | readonly number[]) : null;
}

/** The moving given objects' values in words: "u = ⟨1, 2, 0⟩, v = ⟨0, 1, 3⟩". */
export function givenWords(given: Readonly<Record<string, Value>>): string {
  return Object.entries(given).map(([id, v]) => `${id} = ${typeof v === 'number' ? numText(v) : vecText(v as readonly number[])}`).join(', ');
}

/** Why the answer at a position differs, in words. */
function differs(answer: string, c: ConstructCounterexample): string {
  const where = c.position === 0 ? 'as you submitted it' : `at position ${c.position} (${givenWords(c.given)})`;
  const s = c.student, r = c.reference;
  if (s.kind === 'ok' && r.kind !== 'ok') return `${where}, ${answer} = ${valueWords(s)}, but there it should not exist: ${r.words}`;
  if (s.kind !== 'ok' && r.kind === 'ok') return `${where}, ${answer} is undefined (${s.message}), but it should be ${valueWords(r)}`;
  return `${where}, ${answer} = ${valueWords(s)}, but it should be ${valueWords(r)}`;
}

interface Verdict {
  /** Every goal was checked and holds: the tools, the answer's type, its value at every position. */
  readonly passed: boolean;
  readonly goals: GoalResult[];
  readonly problems: string[];
  readonly state: Construction | null;
  readonly positions: number;
  readonly counterexample: ConstructCounterexample | null;
}

const goal = (readout: string, passed: boolean, message: string, value: number | readonly number[] | null = null): GoalResult => ({ readout, passed, value, message });

type Json = Record<string, unknown>;

/** The range fields a free given scalar takes from the task, never from the submission. */
const RANGE_KEYS = ['min', 'max', 'step'] as const;

/**
 * The submission with its free given objects rebuilt from the task's start — a scalar's range
 * (min, max, step) always, the value too when locked — or why it cannot be checked. The
 * trials move the given objects within the task's ranges, so a range the student narrowed
 * would refuse them; the student's display fields (label, colour, hidden, tail) stay. Each change
 * is a line of `problems`, except the locked objects put back when `lockedKept` is given: their
 * ids go there (the lab says them in one notice).
 */
export function asGiven(task: CompiledConstructTask, c: Construction, problems: string[], lockedKept?: string[]): { construction: Construction } | { refusal: string } {
  if (c.dimension !== task.start.dimension) return { refusal: `the construction is ${c.dimension}D, the task ${task.start.dimension}D` };
  const json = serialize(c);
  const objects = json.objects as Json[];
  const startObjects = serialize(task.start).objects as Json[];
  let changed = false;
  for (let g = 0; g < task.start.objects.length; g++) {
    const given = task.start.objects[g];
    const i = c.objects.findIndex((o) => o.id === given.id);
    if (i < 0) return { refusal: `the given object ${given.id} is missing` };
    const mine = c.objects[i];
    if (isDerived(given)) {
      if (!isDerived(mine) || mine.op !== given.op || mine.args.join() !== given.args.join()) return { refusal: `the given object ${given.id} was changed: it must stay ${given.op}(${given.args.join(', ')})` };
      continue;
    }
    if (isDerived(mine) || mine.type !== given.type) return { refusal: `the given object ${given.id} must stay a free ${given.type}` };
    const theirs = startObjects[g], out = objects[i];
    if (RANGE_KEYS.some((k) => out[k] !== theirs[k])) {
      for (const k of RANGE_KEYS) {
        if (theirs[k] === undefined) delete out[k];
        else out[k] = theirs[k];
      }
      changed = true;
      problems.push(`${given.id}: its slider range was changed, kept at the task's [${theirs.min ?? '−∞'}, ${theirs.max ?? '∞'}]${theirs.step === undefined ? '' : `, step ${theirs.step}`}`);
    }
    if (task.locked.has(given.id)) {
      if (JSON.stringify(out.value) !== JSON.stringify(theirs.value)) {
        out.value = theirs.value;
        changed = true;
        if (lockedKept) lockedKept.push(given.id);
        else problems.push(`${given.id}: locked, kept at its task value`);
      }
    } else if (given.type === 'scalar') {
      const x = out.value as number, { min, max } = theirs as { min?: number; max?: number };
      if ((min !== undefined && x < min) || (max !== undefined && x > max)) return { refusal: `the given object ${given.id} = ${numText(x)} is outside its range [${min ?? '−∞'}, ${max ?? '∞'}]` };
    }
  }
  if (!changed) return { construction: c };
  const r = parseConstruction(json);
  return r.kind === 'ok' ? { construction: r.construction } : { refusal: `the given objects cannot be put back: ${r.errors[0].text}` };
}

function verdict(task: CompiledConstructTask, submitted: unknown): Verdict {
  const problems: string[] = [];
  const parsed = parseConstruction(submitted);
  const none = (readout: string, message: string, state: Construction | null = null): Verdict => ({
    passed: false, goals: [goal(readout, false, message)], problems, state, positions: 0, counterexample: null,
  });
  if (parsed.kind === 'invalid') {
    problems.push(...parsed.errors.map((e) => e.text));
    return none('construction', `the construction cannot be read: ${parsed.errors[0].text}`);
  }
  const given = asGiven(task, parsed.construction, problems);
  if ('refusal' in given) return none('construction', given.refusal, parsed.construction);
  const c = given.construction;
  const startIds = new Set(task.start.objects.map((o) => o.id));
  const banned = [...new Set(c.objects.filter((o) => isDerived(o) && !startIds.has(o.id) && !task.allowed.has(o.op)).map((o) => (o as { op: string }).op))];
  const tools = banned.length === 0
    ? goal('tools', true, 'every step uses a tool the task allows')
    : goal('tools', false, `${banned.join(', ')}: not allowed in this task (its tools: ${[...task.allowed].join(', ')})`);
  if (!tools.passed) return { passed: false, goals: [tools], problems, state: c, positions: 0, counterexample: null };
  const answer = c.answer ?? (c.objects.some((o) => o.id === task.spec.answer) ? task.spec.answer : null);
  if (answer === null) return { passed: false, goals: [tools, goal('answer', false, 'no object is marked as the answer')], problems, state: c, positions: 0, counterexample: null };
  const obj = c.objects.find((o) => o.id === answer)!;
  const answerType = isDerived(obj) ? opRow(obj.op)!.result : obj.type;
  if (answerType !== task.answerType) {
    return { passed: false, goals: [tools, goal('answer', false, `${answer} is a ${answerType}, but the task asks for a ${task.answerType}`)], problems, state: c, positions: 0, counterexample: null };
  }
  const answerGoal = goal('answer', true, `${answer} is a ${task.answerType}, as asked`);
  const trials = runTrials(task, c, answer);
  if (trials.kind === 'refused') {
    const where = trials.position === 0 ? 'as you submitted it' : `to position ${trials.position}`;
    return { passed: false, goals: [tools, answerGoal, goal(answer, false, `the given objects cannot be moved ${where}: ${trials.message}`)], problems, state: c, positions: trials.positions, counterexample: null };
  }
  const first = trials.counterexample;
  const total = task.trials + 1;
  const valueGoal = first === null
    ? goal(answer, true, `right at all ${total} positions: as submitted, and with the given objects moved ${task.trials} times`)
    : goal(answer, false, differs(answer, first), readoutValue(first.student));
  return { passed: first === null, goals: [tools, answerGoal, valueGoal], problems, state: c, positions: trials.positions, counterexample: first };
}

/**
 * Checks a construction a student submitted (JSON text or data, as parseConstruction reads it)
 * against a construction task (a spec, one from {@link parseConstructTaskSpec}, or a built-in
 * task's id). The student's answer is the construction's `answer`, else the object with the
 * reference answer's id. Pure and deterministic: the same seed gives the same verdict. Throws
 * only on misuse (an unknown task id, an invalid spec) — never because of the submission.
 */
export function checkConstructionTask(spec: ConstructTaskSpec | string, submitted: unknown, options: CheckOptions = {}): ConstructTaskResult {
  const task = resolveConstructTask('checkConstructionTask', spec);
  const v = verdict(task, submitted);
  const failing = v.goals.find((g) => !g.passed);
  return {
    demo: CONSTRUCT_TASK_DEMO,
    taskId: task.spec.id,
    ...checkBookkeeping(v.passed, task.spec.attempts, options),
    goals: v.goals,
    message: v.passed ? `Solved: ${v.goals[v.goals.length - 1].message}.` : `Not yet: ${failing?.message ?? 'the answer is not checked'}.`,
    state: v.state ? serialize(v.state) : null,
    problems: v.problems,
    positions: v.positions,
    counterexample: v.counterexample,
  };
}

/** The construction a task begins with (the given objects). */
export function constructTaskStart(spec: ConstructTaskSpec | string): Construction {
  return resolveConstructTask('constructTaskStart', spec).start;
}

/** The construction "Show solution" loads (the start and the solution, its answer marked), or null when the task has none. */
export function constructTaskSolution(spec: ConstructTaskSpec | string): Construction | null {
  const task = resolveConstructTask('constructTaskSolution', spec);
  if (!task.solution) return null;
  const r = parseConstruction({ ...serialize(task.solution), answer: task.spec.answer });
  return r.kind === 'ok' ? r.construction : null;
}
