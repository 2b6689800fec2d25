// The given objects of a submission are rebuilt from the task's start before the check: a
// scalar's range (min, max, step) always, its value too when locked — so a range the student
// narrowed cannot make the trials refuse a move (and the check throw), and a locked value
// outside the student's own range is still put back. A refused move in the trials is a verdict.
import { describe, expect, it } from 'vitest';
import { parseConstruction, serialize } from '../../../src/construct';
import {
  builtInConstructTask, checkConstructionTask, constructTaskOpening, constructTaskSolution, type ConstructTaskSpec,
} from '../../../src/tasks';
import { resolveConstructTask } from '../../../src/tasks/construct/check';
import { runTrials } from '../../../src/tasks/construct/trials';

type Obj = Record<string, unknown>;

/** The task's solution as JSON, with the object `id` edited. */
function solutionWith(task: string | ConstructTaskSpec, id: string, edit: (o: Obj) => Obj): Obj {
  const json = serialize(constructTaskSolution(task)!);
  return { ...json, objects: (json.objects as Obj[]).map((o) => (o.id === id ? edit({ ...o }) : o)) };
}

const objectOf = (state: Readonly<Obj> | null, id: string) => ((state!.objects as Obj[]).find((o) => o.id === id))!;

/** ray-sphere-t with its radius r locked too. */
const LOCKED_R: ConstructTaskSpec = { ...builtInConstructTask('ray-sphere-t')!, id: 'ray-sphere-t-locked-r', locked: ['ray', 'S', 'r'] };

describe('a given scalar whose range the student changed', () => {
  it('a narrowed max is put back: the check does not throw, and the solution passes', () => {
    const submitted = solutionWith('ray-sphere-t', 'r', (o) => ({ ...o, max: 2.05 }));
    const r = checkConstructionTask('ray-sphere-t', submitted);
    expect(r.passed).toBe(true);
    expect(r.positions).toBe(25);
    expect(r.problems).toEqual(['r: its slider range was changed, kept at the task\'s [0.5, 4], step 0.1']);
    expect(objectOf(r.state, 'r')).toMatchObject({ value: 2, min: 0.5, max: 4, step: 0.1 });
  });

  it('a changed min and step, a removed max: all the task\'s again', () => {
    const submitted = solutionWith('ray-sphere-t', 'r', (o) => {
      delete o.max;
      return { ...o, min: 1.5, step: 0.5 };
    });
    const r = checkConstructionTask('ray-sphere-t', submitted);
    expect(r.passed).toBe(true);
    expect(objectOf(r.state, 'r')).toMatchObject({ min: 0.5, max: 4, step: 0.1 });
  });

  it('an unlocked value outside the task\'s range (the student widened it) is refused, not thrown', () => {
    const submitted = solutionWith('ray-sphere-t', 'r', (o) => ({ ...o, max: 10, value: 8 }));
    const r = checkConstructionTask('ray-sphere-t', submitted);
    expect(r.passed).toBe(false);
    expect(r.positions).toBe(0);
    expect(r.message).toBe('Not yet: the given object r = 8 is outside its range [0.5, 4].');
  });

  it('the student\'s display fields stay', () => {
    const submitted = solutionWith('ray-sphere-t', 'r', (o) => ({ ...o, max: 2.05, label: 'radius', color: 'result' }));
    const r = checkConstructionTask('ray-sphere-t', submitted);
    expect(objectOf(r.state, 'r')).toMatchObject({ label: 'radius', color: 'result', max: 4 });
  });

  it('the opening of a kept attempt gets the task\'s range too', () => {
    const opened = constructTaskOpening('ray-sphere-t', solutionWith('ray-sphere-t', 'r', (o) => ({ ...o, max: 2.05 })));
    expect(opened.construction.objects.find((o) => o.id === 'r')).toMatchObject({ max: 4 });
    expect(opened.problems).toHaveLength(1);
  });
});

describe('a locked given scalar', () => {
  it('is put back to its task value even when that is outside the student\'s own range', () => {
    const submitted = solutionWith(LOCKED_R, 'r', (o) => ({ ...o, value: 1, max: 1.5 }));
    const r = checkConstructionTask(LOCKED_R, submitted);
    expect(r.passed).toBe(true);
    expect(objectOf(r.state, 'r')).toMatchObject({ value: 2, min: 0.5, max: 4 });
    expect(r.problems).toEqual(['r: its slider range was changed, kept at the task\'s [0.5, 4], step 0.1', 'r: locked, kept at its task value']);
  });

  it('moved within its range: put back, with the problem named once', () => {
    const r = checkConstructionTask(LOCKED_R, solutionWith(LOCKED_R, 'r', (o) => ({ ...o, value: 3 })));
    expect(objectOf(r.state, 'r')).toMatchObject({ value: 2 });
    expect(r.problems).toEqual(['r: locked, kept at its task value']);
  });
});

describe('runTrials', () => {
  it('a move the construction refuses comes back as a refusal, with the position, never a throw', () => {
    const task = resolveConstructTask('test', 'ray-sphere-t');
    const parsed = parseConstruction({ ...solutionWith('ray-sphere-t', 'r', (o) => ({ ...o, max: 2.05 })) });
    if (parsed.kind !== 'ok') throw new Error('the submission does not parse');
    const t = runTrials(task, parsed.construction, 't');
    expect(t).toMatchObject({ kind: 'refused' });
    if (t.kind !== 'refused') return;
    expect(t.position).toBeGreaterThan(0);
    expect(t.positions).toBe(t.position);
    expect(t.message).toMatch(/^r cannot be moved: [\d.]+ is outside its range \[0\.5, 2\.05\]$/);
  });
});
