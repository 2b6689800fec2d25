/**
 * The trials of a construction task: the student's construction and the reference, evaluated
 * side by side at the submitted position and at `trials` seeded positions of the moving given
 * objects (inside their ranges), until the answers differ — in type and value (within the
 * tolerance), or one undefined where the other is not.
 */
import {
  evaluate, reevaluate, sameValue, serialize, setValue, type Construction, type Evaluation, type ObjectResult, type Value,
} from '../../construct';
import type { CompiledConstructTask, ConstructCounterexample, MovingObject } from './task';
import { seededRandom } from './seeded';

/**
 * The outcome of the trials: how many positions were compared, and the first that differs — or
 * the position a given object could not be moved to (a value its construction refuses), with why.
 */
export type TrialsOutcome =
  | { readonly kind: 'compared'; readonly positions: number; readonly counterexample: ConstructCounterexample | null }
  | { readonly kind: 'refused'; readonly positions: number; readonly position: number; readonly message: string };

/** Moves the free objects of `c` to `values`; the first refused move, in words, instead. */
function moved(c: Construction, values: readonly (readonly [string, Value])[]): Construction | string {
  let cur = c;
  for (const [id, value] of values) {
    const r = setValue(cur, id, value);
    if (r.kind !== 'ok') return `${id} cannot be moved: ${r.errors[0]?.message ?? 'refused'}`;
    cur = r.construction;
  }
  return cur;
}

function draw(o: MovingObject, random: () => number): Value {
  const xs = o.min.map((lo, i) => lo + (o.max[i] - lo) * random());
  return o.type === 'scalar' ? xs[0] : (Object.freeze([xs[0], xs[1], xs[2]]) as unknown as Value);
}

function agree(task: CompiledConstructTask, a: ObjectResult | undefined, b: ObjectResult): boolean {
  if (!a) return false;
  if (a.kind !== 'ok' || b.kind !== 'ok') return a.kind === b.kind;
  return a.type === b.type && sameValue(b.type, a.value, b.value, task.tol, task.match);
}

/**
 * Compares the student's answer `answer` in `student` with the reference's at every position.
 * The reference takes the student's values of the free given objects first (the submitted
 * position), then both take the same seeded positions.
 */
export function runTrials(task: CompiledConstructTask, student: Construction, answer: string): TrialsOutcome {
  const submitted: [string, Value][] = [];
  for (const o of task.start.objects) {
    const mine = student.objects.find((s) => s.id === o.id);
    if (mine && !('op' in o) && 'value' in mine) submitted.push([o.id, mine.value]);
  }
  const first = moved(task.reference, submitted);
  if (typeof first === 'string') return { kind: 'refused', positions: 0, position: 0, message: first };
  let ref = first;
  let cur = student;
  let es: Evaluation = evaluate(cur);
  let er: Evaluation = evaluate(ref);
  const random = seededRandom(task.seed);
  const ids = task.moving.map((m) => m.id);
  for (let position = 0; position <= task.trials; position++) {
    if (position > 0) {
      const values = task.moving.map((m) => [m.id, draw(m, random)] as const);
      const mine = moved(cur, values), theirs = moved(ref, values);
      if (typeof mine === 'string' || typeof theirs === 'string') {
        return { kind: 'refused', positions: position, position, message: typeof mine === 'string' ? mine : theirs as string };
      }
      cur = mine;
      ref = theirs;
      es = reevaluate(es, cur, ids);
      er = reevaluate(er, ref, ids);
    }
    const mine = es.get(answer), theirs = er.get(task.spec.answer)!;
    if (!agree(task, mine, theirs)) {
      const given: Record<string, Value> = {};
      for (const m of task.moving) given[m.id] = (es.get(m.id) as { value: Value }).value;
      return { kind: 'compared', positions: position + 1, counterexample: { position, given, student: mine!, reference: theirs, construction: serialize(cur) } };
    }
  }
  return { kind: 'compared', positions: task.trials + 1, counterexample: null };
}
