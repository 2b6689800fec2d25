// Every demo ships at least two built-in tasks, each a valid spec for its demo, with
// ids unique per demo, at least one hint and a solution; the task's start (the defaults) does
// not already pass, and the solution state passes — checked with checkTask, as a server would.
import { describe, expect, it } from 'vitest';
import { demos } from '../../src/demos/registry';
import { defaultState } from '../../src/demos/state';
import { builtInTasks, checkTask, parseTaskSpec, taskSolutionState, taskStartState } from '../../src/tasks';

describe('built-in tasks', () => {
  it('every demo has at least two, with ids unique per demo', () => {
    const tooFew = demos.filter((d) => (d.tasks?.length ?? 0) < 2).map((d) => d.id);
    expect(tooFew, 'demos without two built-in tasks').toEqual([]);
    for (const d of demos) {
      const ids = (d.tasks ?? []).map((t) => t.id);
      expect(new Set(ids).size, `${d.id}: ${ids.join(', ')}`).toBe(ids.length);
    }
  });

  for (const demo of demos) {
    describe(demo.id, () => {
      for (const task of demo.tasks ?? []) {
        it(`${task.id}: valid, with a hint and a solution; the defaults fail, the solution passes`, () => {
          const parsed = parseTaskSpec(task, demo);
          expect(parsed.kind === 'invalid' ? parsed.errors : [], `${demo.id}/${task.id}`).toEqual([]);
          expect(task.hints?.length ?? 0).toBeGreaterThan(0);
          expect(task.solution).toBeDefined();
          const atDefaults = checkTask(task.id, demo.id, defaultState(demo));
          expect(atDefaults.passed, atDefaults.goals.map((g) => g.message).join('; ')).toBe(false);
          expect(atDefaults.score).toBe(0);
          const atStart = checkTask(task.id, demo.id, taskStartState(task, demo));
          expect(atStart.passed).toBe(false);
          const solved = checkTask(task.id, demo.id, taskSolutionState(task, demo));
          expect(solved.passed, solved.goals.map((g) => g.message).join('; ')).toBe(true);
          expect(solved.score).toBe(1);
          expect(solved.problems).toEqual([]);
          // Feedback is words, not "undefined" or a bare NaN.
          for (const g of [...atDefaults.goals, ...solved.goals]) expect(g.message).not.toMatch(/undefined|NaN|\[object/);
        });
      }
    });
  }

  it('builtInTasks gives the validated (frozen) specs, none for an unknown demo', () => {
    const tasks = builtInTasks('ray-sphere');
    expect(tasks.map((t) => t.id)).toEqual(['graze', 'miss', 'inside']);
    expect(Object.isFrozen(tasks[0])).toBe(true);
    expect(builtInTasks('no-such-demo')).toEqual([]);
  });
});
