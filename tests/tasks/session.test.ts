// The task session: checks count and run out, hints come one at a time, the
// solution can be shown, try again / reset, H5P's scores, and saving / restoring.
import { describe, expect, it } from 'vitest';
import {
  attemptsLeft, attemptsText, canCheck, checkSession, getMaxScore, getScore, hasMoreHints, resetTaskSession, restoreTaskSession,
  saveTaskSession, sessionStartState, showNextHint, showSolution, shownHints, startTaskSession, tryAgain, type TaskSession, type TaskSpec,
} from '../../src/tasks';

const spec: TaskSpec = {
  id: 'graze', prompt: 'Drag v until the ray just grazes the sphere.',
  goals: [{ readout: 'Δ', equals: 0, tol: 0.5 }, { readout: 't', min: 0 }],
  lock: ['P0', 'C', 'r'], hints: ['first', 'second'], solution: { v: [0, -2, 0] }, attempts: 2,
};
const wrong = { v: [2, 0, 0] };
const right = { v: [0, -2, 0] };

function checked(s: TaskSession, state: unknown): TaskSession {
  const r = checkSession(s, state);
  expect(r.kind).toBe('checked');
  return r.session;
}

describe('task session', () => {
  it('starts open, with the task\u2019s start state', () => {
    const s = startTaskSession(spec, 'ray-sphere');
    expect(s).toMatchObject({ demo: 'ray-sphere', status: 'open', attempts: 0, hintsShown: 0, solutionShown: false, score: 0, last: null });
    expect(canCheck(s)).toBe(true);
    expect(attemptsLeft(s)).toBe(2);
    expect(attemptsText(s)).toBe('2 of 2 checks left');
    expect(sessionStartState(s).v).toEqual([2, 0, 0]);
    expect(getScore(s)).toBe(0);
    expect(getMaxScore(s)).toBe(1);
  });
  it('a wrong check counts; when the checks run out, further checks are refused', () => {
    const s0 = startTaskSession(spec, 'ray-sphere');
    const r1 = checkSession(s0, wrong);
    expect(r1.kind === 'checked' && r1.result).toMatchObject({ passed: false, score: 0, attempts: 1, attemptsLeft: 1 });
    expect(r1.session.status).toBe('open');
    expect(s0.attempts).toBe(0); // transitions return new sessions
    const s2 = checked(r1.session, wrong);
    expect(s2).toMatchObject({ status: 'out-of-attempts', attempts: 2 });
    expect(attemptsText(s2)).toBe('0 of 2 checks left');
    const r3 = checkSession(s2, right);
    expect(r3).toMatchObject({ kind: 'refused', reason: 'no-attempts-left', message: 'No checks left (all 2 used).' });
    expect(r3.session).toBe(s2);
    expect(tryAgain(s2)).toBe(s2);
    // Only a full reset gives the checks back.
    const fresh = resetTaskSession(s2);
    expect(fresh).toMatchObject({ status: 'open', attempts: 0, last: null, score: 0 });
    expect(checkSession(fresh, right).kind).toBe('checked');
  });
  it('a right check solves it (score 1); checking again is refused until Try again, which keeps the count', () => {
    const s = checked(startTaskSession(spec, 'ray-sphere'), right);
    expect(s).toMatchObject({ status: 'solved', attempts: 1, score: 1 });
    expect(s.last?.passed).toBe(true);
    expect(getScore(s)).toBe(1);
    expect(checkSession(s, right)).toMatchObject({ kind: 'refused', reason: 'solved' });
    const again = tryAgain(s);
    expect(again).toMatchObject({ status: 'open', attempts: 1, score: 1 });
    const after = checked(again, wrong);
    expect(after).toMatchObject({ status: 'out-of-attempts', attempts: 2, score: 0 });
  });
  it('unlimited checks when the task gives no attempts', () => {
    let s = startTaskSession({ ...spec, attempts: undefined }, 'ray-sphere');
    for (let i = 0; i < 20; i++) s = checked(s, wrong);
    expect(s).toMatchObject({ status: 'open', attempts: 20 });
    expect(attemptsLeft(s)).toBeNull();
    expect(attemptsText(s)).toBe('unlimited checks');
  });
  it('hints one at a time, then no more; in any status', () => {
    const s0 = startTaskSession(spec, 'ray-sphere');
    expect(shownHints(s0)).toEqual([]);
    const s1 = showNextHint(s0);
    expect(shownHints(s1)).toEqual(['first']);
    expect(hasMoreHints(s1)).toBe(true);
    const s2 = showNextHint(s1);
    expect(shownHints(s2)).toEqual(['first', 'second']);
    expect(hasMoreHints(s2)).toBe(false);
    expect(showNextHint(s2)).toBe(s2);
    const r = checkSession(s2, wrong);
    expect(r.kind === 'checked' && r.result.hintsShown).toBe(2);
    expect(shownHints(showNextHint(startTaskSession({ ...spec, hints: undefined }, 'ray-sphere')))).toEqual([]);
  });
  it('show solution: the full state to move to; checks refused until Try again; the fact is kept', () => {
    const { session, state } = showSolution(startTaskSession(spec, 'ray-sphere'));
    expect(state).toMatchObject({ v: [0, -2, 0], P0: [-4, 3, 0], C: [1, 0, 0], r: 5 });
    expect(session).toMatchObject({ status: 'revealed', solutionShown: true });
    expect(checkSession(session, state)).toMatchObject({ kind: 'refused', reason: 'solution-shown' });
    const again = tryAgain(session);
    expect(again).toMatchObject({ status: 'open', solutionShown: true });
    const r = checkSession(again, right);
    expect(r.kind === 'checked' && r.result).toMatchObject({ passed: true, solutionShown: true });
    expect(resetTaskSession(again).solutionShown).toBe(false);
    // No solution: nothing happens.
    const none = startTaskSession({ ...spec, solution: undefined }, 'ray-sphere');
    expect(showSolution(none)).toEqual({ session: none, state: null });
    // Looking at the solution after running out keeps the session out of attempts.
    const out = checked(checked(startTaskSession(spec, 'ray-sphere'), wrong), wrong);
    expect(showSolution(out).session).toMatchObject({ status: 'out-of-attempts', solutionShown: true });
  });
  it('built-in tasks by id; misuse throws', () => {
    expect(startTaskSession('graze', 'ray-sphere').spec.attempts).toBe(3);
    expect(() => startTaskSession('graze', 'nowhere')).toThrow(/^startTaskSession: demoId "nowhere"/);
    expect(() => startTaskSession('nope', 'ray-sphere')).toThrow(/^startTaskSession: "nope" is not a task of ray-sphere/);
  });
  it('saves as plain JSON and restores; implausible saved data starts fresh', () => {
    const s = showNextHint(checked(startTaskSession(spec, 'ray-sphere'), right));
    const saved = JSON.parse(JSON.stringify(saveTaskSession(s)));
    expect(saved).toEqual({ demo: 'ray-sphere', taskId: 'graze', status: 'solved', attempts: 1, hintsShown: 1, solutionShown: false, score: 1 });
    const back = restoreTaskSession(saved, spec, 'ray-sphere');
    expect(back).toMatchObject({ status: 'solved', attempts: 1, hintsShown: 1, score: 1, last: null });
    const fresh = startTaskSession(spec, 'ray-sphere');
    for (const bad of [null, 'x', { ...saved, taskId: 'other' }, { ...saved, demo: 'plane' }, { ...saved, attempts: 3 }, { ...saved, attempts: -1 },
      { ...saved, hintsShown: 5 }, { ...saved, status: 'won' }, { ...saved, solutionShown: 'no' }, { ...saved, status: 'out-of-attempts' },
      { ...saved, status: 'revealed' }, { ...saved, status: 'solved', attempts: 0 }]) {
      expect(restoreTaskSession(bad, spec, 'ray-sphere'), JSON.stringify(bad)).toEqual(fresh);
    }
    // Used up all checks while open: restored as out of attempts.
    expect(restoreTaskSession({ ...saved, status: 'open', attempts: 2, score: 0 }, spec, 'ray-sphere').status).toBe('out-of-attempts');
    // A score of 1 only goes with solved.
    expect(restoreTaskSession({ ...saved, status: 'open', score: 1 }, spec, 'ray-sphere').score).toBe(0);
  });
});
