/**
 * Which LMS launched the course, and a session with it: a cmi5 launch (its parameters in the
 * URL) first, then a SCORM 2004 API object, then a SCORM 1.2 one, else standalone. A launch
 * that fails (no token, no LMS.LaunchData, an API that refuses to initialize) runs standalone
 * with a notice, so that the student can still work.
 */
import { readCmi5Launch } from './cmi5-launch';
import { startCmi5 } from './cmi5';
import { SCORM12, SCORM2004, startScorm } from './scorm';
import type { WindowLike } from './scorm-find';
import { startStandalone, type StorageLike } from './standalone';
import type { LmsProblem, LmsSession } from './types';

/** What the detection reads and the runtimes use. */
export interface LmsEnvironment {
  readonly window: WindowLike;
  /** The page's query string (`location.search`): cmi5's launch parameters. */
  readonly search: string;
  readonly fetch: typeof fetch;
  readonly storage: StorageLike | null;
  readonly now: () => Date;
  readonly uuid: () => string;
  readonly problem: LmsProblem;
}

/** Connects to the LMS that launched the course (see the module's doc). Never rejects. */
export async function connectLms(courseId: string, env: LmsEnvironment): Promise<LmsSession> {
  const launch = readCmi5Launch(env.search);
  if (launch.kind === 'invalid') env.problem(`This course was launched for cmi5, but ${launch.message}: your progress is kept in this browser only.`);
  if (launch.kind === 'ok') {
    try {
      return await startCmi5(launch.launch, env);
    } catch (e) {
      env.problem(`The LMS could not be reached (${e instanceof Error ? e.message : String(e)}): your progress is kept in this browser only.`);
    }
  }
  const clock = () => env.now().getTime();
  for (const dialect of [SCORM2004, SCORM12]) {
    const session = startScorm(dialect, env.window, clock, env.problem);
    if (session) return session;
  }
  return startStandalone(courseId, env.storage);
}
