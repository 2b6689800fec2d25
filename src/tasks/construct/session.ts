/**
 * A construction task being worked on: the task session of session.ts (the same statuses,
 * checks, hints, solution and scores) for a construction task — its checks run
 * checkConstructionTask on the submitted construction, its solution is a construction.
 */
import type { Construction } from '../../construct';
import {
  checkOptions, recordCheck, refusedCheck, restoredSession, revealSolution, type SessionCheck, type TaskSession,
} from '../session';
import { checkConstructionTask, constructTaskSolution, resolveConstructTask } from './check';
import { CONSTRUCT_TASK_DEMO, type ConstructTaskResult, type ConstructTaskSpec } from './task';

/** A construction task's session. */
export type ConstructTaskSession = TaskSession<ConstructTaskSpec, ConstructTaskResult>;

/** A new session of a construction task (a spec, or a built-in task's id); misuse throws, naming the call. */
export function startConstructSession(spec: ConstructTaskSpec | string): ConstructTaskSession {
  const task = resolveConstructTask('startConstructSession', spec);
  return { demo: CONSTRUCT_TASK_DEMO, spec: task.spec, status: 'open', attempts: 0, hintsShown: 0, solutionShown: false, score: 0, last: null };
}

/** Check: counts the attempt and checks the submitted construction (refused, unchanged, when the session is not open). */
export function checkConstructSession(session: ConstructTaskSession, submitted: unknown): SessionCheck<ConstructTaskSession, ConstructTaskResult> {
  const refused = refusedCheck(session);
  if (refused) return refused;
  const result = checkConstructionTask(session.spec, submitted, checkOptions(session));
  return { kind: 'checked', session: recordCheck(session, result), result };
}

/** Show solution: the session revealed and the construction to show (the start and the solution, its answer marked); the same session and null without a solution. */
export function constructSessionSolution(session: ConstructTaskSession): { session: ConstructTaskSession; construction: Construction | null } {
  const construction = constructTaskSolution(session.spec);
  return construction ? { session: revealSolution(session), construction } : { session, construction: null };
}

/** A saved session (persist=) restored for this task, or a fresh one when it does not fit. Never throws for bad saved data. */
export function restoreConstructSession(saved: unknown, spec: ConstructTaskSpec | string): ConstructTaskSession {
  return restoredSession(saved, startConstructSession(spec));
}
