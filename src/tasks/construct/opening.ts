/**
 * What the lab needs to pose a construction task: its rules for Construct mode (the given
 * objects, which stay; the locked ones, which do not move; the ops the student may use), the
 * construction to begin with (a kept or linked attempt when it still fits the task, else the
 * start), and the scene of a counterexample — the student's construction where it differs, with
 * the reference's answer beside it as a free object labelled "expected" (its value, not how the
 * reference builds it).
 */
import {
  freshId, isDerived, parseConstruction, serialize, type Construction, type ObjectResult, type ObjectType,
} from '../../construct';
import { asGiven, givenWords, resolveConstructTask, valueWords } from './check';
import type { ConstructCounterexample, ConstructTaskSpec } from './task';

/** What Construct mode keeps to while a construction task is open. */
export interface ConstructTaskRules {
  /** The task's given objects: they cannot be deleted or renamed. */
  readonly given: readonly string[];
  /** The locked given objects: they cannot be moved either. */
  readonly locked: readonly string[];
  /** The ops the student may build with (every free object can be made). */
  readonly tools: readonly string[];
  /** The type the answer must have. */
  readonly answerType: ObjectType;
}

/** The rules of a construction task (a spec or a built-in id). */
export function constructTaskRules(spec: ConstructTaskSpec | string): ConstructTaskRules {
  const task = resolveConstructTask('constructTaskRules', spec);
  return { given: task.start.objects.map((o) => o.id), locked: [...task.locked], tools: [...task.allowed], answerType: task.answerType };
}

/**
 * The construction a task opens with: `submitted` (a construction's JSON, e.g. a kept attempt or
 * a link's) with the locked given objects put back (their ids in `lockedKept`), when it keeps
 * every given object; otherwise the task's start, with the reason in `problems`. Nothing
 * submitted: the start.
 */
export function constructTaskOpening(spec: ConstructTaskSpec | string, submitted?: unknown): { construction: Construction; problems: string[]; lockedKept: string[] } {
  const task = resolveConstructTask('constructTaskOpening', spec);
  if (submitted === undefined || submitted === null) return { construction: task.start, problems: [], lockedKept: [] };
  const parsed = parseConstruction(submitted);
  if (parsed.kind === 'invalid') return { construction: task.start, problems: [`the construction could not be read (${parsed.errors[0].text}): the task starts afresh`], lockedKept: [] };
  const problems: string[] = [];
  const lockedKept: string[] = [];
  const given = asGiven(task, parsed.construction, problems, lockedKept);
  if ('refusal' in given) return { construction: task.start, problems: [`${given.refusal}: the task starts afresh`], lockedKept: [] };
  return { construction: given.construction, problems, lockedKept };
}

/** A counterexample as a scene: the construction to show, the expected object's id, and what differs in words. */
export interface DifferenceScene {
  readonly construction: Construction;
  /** The id of the free object that holds the reference's answer there (null where the reference is undefined). */
  readonly expected: string | null;
  /** "Moved position 3 of 24: u = ⟨…⟩, v = ⟨…⟩." (as submitted: "Your construction as you submitted it.") */
  readonly where: string;
  /** "Yours: v3 = ⟨…⟩. Expected: ⟨…⟩." */
  readonly values: string;
}

function said(r: ObjectResult): string {
  return r.kind === 'ok' ? valueWords(r) : `undefined (${r.message})`;
}

/**
 * The scene of a failed check's counterexample (see the file's header): the student's answer
 * `answer` is labelled "yours" and shown; the reference's answer is added next to it.
 */
export function differenceScene(spec: ConstructTaskSpec | string, c: ConstructCounterexample, answer: string): DifferenceScene {
  const task = resolveConstructTask('differenceScene', spec);
  const parsed = parseConstruction(c.construction);
  if (parsed.kind === 'invalid') throw new Error(`differenceScene: the counterexample's construction does not load: ${parsed.errors[0].text}`);
  const json = serialize(parsed.construction);
  const objects = (json.objects as Record<string, unknown>[]).map((o) => (o.id === answer ? { ...o, label: `${answer} (yours)`, hidden: false } : o));
  let expected: string | null = null;
  const r = c.reference;
  if (r.kind === 'ok') {
    expected = freshId(parsed.construction, 'expected');
    const mine = parsed.construction.objects.find((o) => o.id === answer);
    // A vector is drawn from the tail of the student's own, when that is a free vector's point.
    const tail = mine && !isDerived(mine) && mine.type === 'vector' ? mine.tail : undefined;
    objects.push({ id: expected, type: r.type, value: r.value, label: 'expected', color: 'hit', ...(r.type === 'scalar' ? {} : tail ? { tail } : {}) });
  }
  let out = parseConstruction({ ...json, objects });
  if (out.kind === 'invalid') {
    // A reference value the format cannot hold as a free object (it never should): the student's side alone.
    expected = null;
    out = parseConstruction({ ...json, objects: objects.filter((o) => o.label !== 'expected' || o.id === answer) });
  }
  if (out.kind === 'invalid') throw new Error(`differenceScene: ${out.errors[0].text}`);
  const where = c.position === 0
    ? 'Your construction as you submitted it.'
    : `Moved position ${c.position} of ${task.trials}: ${givenWords(c.given) || 'the given objects as they were'}.`;
  return { construction: out.construction, expected, where, values: `Yours: ${answer} = ${said(c.student)}. Expected: ${said(r)}.` };
}
