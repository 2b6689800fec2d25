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

/** The outcome of the trials: how many positions were compared, and the first that differs. */
export interface TrialsOutcome {
  readonly positions: number;
  readonly counterexample: ConstructCounterexample | null;
}

function moved(c: Construction, id: string, value: Value): Construction {
  const r = setValue(c, id, value);
  if (r.kind !== 'ok') throw new Error(`construction task: cannot move ${id}: ${r.errors[0]?.text}`);
  return r.construction;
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
  let ref = task.reference;
  for (const o of task.start.objects) {
    const mine = student.objects.find((s) => s.id === o.id);
    if (mine && !('op' in o) && 'value' in mine) ref = moved(ref, o.id, mine.value);
  }
  let cur = student;
  let es: Evaluation = evaluate(cur);
  let er: Evaluation = evaluate(ref);
  const random = seededRandom(task.seed);
  const ids = task.moving.map((m) => m.id);
  for (let position = 0; position <= task.trials; position++) {
    if (position > 0) {
      for (const m of task.moving) {
        const v = draw(m, random);
        cur = moved(cur, m.id, v);
        ref = moved(ref, m.id, v);
      }
      es = reevaluate(es, cur, ids);
      er = reevaluate(er, ref, ids);
    }
    const mine = es.get(answer), theirs = er.get(task.spec.answer)!;
    if (!agree(task, mine, theirs)) {
      const given: Record<string, Value> = {};
      for (const m of task.moving) given[m.id] = (es.get(m.id) as { value: Value }).value;
      return { positions: position + 1, counterexample: { position, given, student: mine!, reference: theirs, construction: serialize(cur) } };
    }
  }
  return { positions: task.trials + 1, counterexample: null };
}
