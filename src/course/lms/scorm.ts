/**
 * The SCORM runtimes (1.2 and 2004) over the LMS's API object (scorm-find.ts): initialize, read
 * back the saved progress and the LMS's passing score, report the score, the statuses, the
 * place and the progress after every change, each check as an interaction where the LMS keeps
 * them, commit, and terminate on leaving. The two versions differ only in names and formats,
 * kept in one table each ({@link SCORM12}, {@link SCORM2004}). Every call is guarded: an LMS
 * that throws or refuses never breaks the course.
 */
import type { CourseStanding } from '../progress';
import { isoDuration } from './duration';
import { findScormApi, type WindowLike } from './scorm-find';
import type { LmsCheck, LmsProblem, LmsReport, LmsSession } from './types';

/** The calls of either API, by their role. */
interface ScormCalls {
  initialize(): boolean;
  get(element: string): string;
  set(element: string, value: string): boolean;
  commit(): boolean;
  terminate(): boolean;
  lastError(): string;
}

/** What differs between SCORM 1.2 and 2004. */
export interface ScormDialect {
  readonly kind: 'scorm12' | 'scorm2004';
  readonly apiName: 'API' | 'API_1484_11';
  readonly methods: readonly string[];
  readonly suspendLimit: number;
  bind(api: Record<string, (...args: string[]) => unknown>): ScormCalls;
  /** The LMS's passing score as 0 to 1, or null. */
  masteryScore(calls: ScormCalls): number | null;
  /** The elements (name → value) that report `standing` at `location`. */
  report(standing: CourseStanding, location: string, progress: string): [string, string][];
  /** The elements of interaction `n` for `check`. */
  interaction(n: number, check: LmsCheck): [string, string][];
  /** The elements set on leaving: exit and session time. */
  exit(completed: boolean, seconds: number): [string, string][];
  readonly interactionsChildren: string;
  readonly interactionsCount: string;
  readonly suspendData: string;
}

const ok = (v: unknown): boolean => v === true || v === 'true';
const text = (v: unknown): string => (v === undefined || v === null ? '' : String(v));

function twoDigits(n: number): string {
  return String(n).padStart(2, '0');
}

/** Seconds as SCORM 1.2's CMITimespan, HH:MM:SS. */
function timespan12(seconds: number): string {
  const s = Math.max(0, Math.round(seconds));
  return `${twoDigits(Math.floor(s / 3600))}:${twoDigits(Math.floor(s / 60) % 60)}:${twoDigits(s % 60)}`;
}

/** SCORM 2004's time(second,10,0): YYYY-MM-DDThh:mm:ss, UTC. */
function timestamp2004(at: Date): string {
  return at.toISOString().slice(0, 19);
}

/** A response for SCORM 1.2's 255-character feedback field: the state if it fits, else nothing. */
function shortResponse(response: string, max: number): string | null {
  return response.length <= max ? response : null;
}

/** SCORM 1.2: the `API` object, cmi.core.*, lesson_status, 4096 characters of suspend_data. */
export const SCORM12: ScormDialect = {
  kind: 'scorm12',
  apiName: 'API',
  methods: ['LMSInitialize', 'LMSGetValue', 'LMSSetValue', 'LMSCommit', 'LMSFinish', 'LMSGetLastError'],
  suspendLimit: 4096,
  interactionsChildren: 'cmi.interactions._children',
  interactionsCount: 'cmi.interactions._count',
  suspendData: 'cmi.suspend_data',
  bind: (api) => ({
    initialize: () => ok(api.LMSInitialize('')),
    get: (e) => text(api.LMSGetValue(e)),
    set: (e, v) => ok(api.LMSSetValue(e, v)),
    commit: () => ok(api.LMSCommit('')),
    terminate: () => ok(api.LMSFinish('')),
    lastError: () => text(api.LMSGetLastError()),
  }),
  masteryScore(calls) {
    const v = calls.get('cmi.student_data.mastery_score');
    const n = v.trim() === '' ? NaN : Number(v);
    return Number.isFinite(n) && n >= 0 && n <= 100 ? n / 100 : null;
  },
  report(standing, location, progress) {
    const status = !standing.completed ? 'incomplete' : standing.success === 'unknown' ? 'completed' : standing.success;
    const out: [string, string][] = [['cmi.core.lesson_location', location], ['cmi.suspend_data', progress], ['cmi.core.lesson_status', status]];
    if (standing.tasksChecked > 0 || standing.completed) {
      out.push(['cmi.core.score.min', '0'], ['cmi.core.score.max', '100'], ['cmi.core.score.raw', String(standing.raw)]);
    }
    return out;
  },
  interaction(n, check) {
    const base = `cmi.interactions.${n}`;
    const out: [string, string][] = [
      [`${base}.id`, check.stepId],
      [`${base}.type`, 'performance'],
      [`${base}.time`, timespan12((check.at.getUTCHours() * 60 + check.at.getUTCMinutes()) * 60 + check.at.getUTCSeconds())],
      [`${base}.weighting`, '1'],
      [`${base}.result`, check.passed ? 'correct' : 'wrong'],
    ];
    const response = shortResponse(check.response, 255);
    if (response !== null) out.push([`${base}.student_response`, response]);
    return out;
  },
  exit: (completed, seconds) => [['cmi.core.exit', completed ? '' : 'suspend'], ['cmi.core.session_time', timespan12(seconds)]],
};

/** SCORM 2004 (4th edition): the `API_1484_11` object, completion and success statuses, a scaled score. */
export const SCORM2004: ScormDialect = {
  kind: 'scorm2004',
  apiName: 'API_1484_11',
  methods: ['Initialize', 'GetValue', 'SetValue', 'Commit', 'Terminate', 'GetLastError'],
  suspendLimit: 64_000,
  interactionsChildren: 'cmi.interactions._children',
  interactionsCount: 'cmi.interactions._count',
  suspendData: 'cmi.suspend_data',
  bind: (api) => ({
    initialize: () => ok(api.Initialize('')),
    get: (e) => text(api.GetValue(e)),
    set: (e, v) => ok(api.SetValue(e, v)),
    commit: () => ok(api.Commit('')),
    terminate: () => ok(api.Terminate('')),
    lastError: () => text(api.GetLastError()),
  }),
  masteryScore(calls) {
    const v = calls.get('cmi.scaled_passing_score');
    const n = v.trim() === '' ? NaN : Number(v);
    return Number.isFinite(n) && n >= 0 && n <= 1 ? n : null;
  },
  report(standing, location, progress) {
    const out: [string, string][] = [
      ['cmi.location', location],
      ['cmi.suspend_data', progress],
      ['cmi.progress_measure', String(standing.completed ? 1 : standing.progressMeasure)],
      ['cmi.completion_status', standing.completed ? 'completed' : 'incomplete'],
      ['cmi.success_status', standing.success],
    ];
    if (standing.tasksChecked > 0 || standing.completed) {
      out.push(['cmi.score.min', '0'], ['cmi.score.max', '100'], ['cmi.score.raw', String(standing.raw)], ['cmi.score.scaled', String(standing.scaled)]);
    }
    return out;
  },
  interaction(n, check) {
    const base = `cmi.interactions.${n}`;
    return [
      [`${base}.id`, check.stepId],
      [`${base}.type`, 'other'],
      [`${base}.timestamp`, timestamp2004(check.at)],
      [`${base}.weighting`, '1'],
      [`${base}.learner_response`, check.response.slice(0, 4000)],
      [`${base}.result`, check.passed ? 'correct' : 'incorrect'],
      [`${base}.description`, check.title.slice(0, 250)],
    ];
  },
  exit: (completed, seconds) => [['cmi.exit', completed ? 'normal' : 'suspend'], ['cmi.session_time', isoDuration(seconds)]],
};

/**
 * Starts a SCORM session: finds the dialect's API object from `win`, initializes it and reads
 * what the LMS kept. Null when there is no API object or it refuses to initialize.
 */
export function startScorm(dialect: ScormDialect, win: WindowLike, now: () => number, problem: LmsProblem): LmsSession | null {
  const api = findScormApi(win, dialect.apiName, dialect.methods) as Record<string, (...args: string[]) => unknown> | undefined;
  if (!api) return null;
  const raw = dialect.bind(api);
  const guard = <T>(f: () => T, fallback: T): T => {
    try {
      return f();
    } catch {
      return fallback;
    }
  };
  const calls: ScormCalls = {
    initialize: () => guard(raw.initialize, false),
    get: (e) => guard(() => raw.get(e), ''),
    set: (e, v) => guard(() => raw.set(e, v), false),
    commit: () => guard(raw.commit, false),
    terminate: () => guard(raw.terminate, false),
    lastError: () => guard(raw.lastError, ''),
  };
  if (!calls.initialize()) return null;
  const started = now();
  const saved = calls.get(dialect.suspendData) || null;
  const masteryScore = dialect.masteryScore(calls);
  const interactions = calls.get(dialect.interactionsChildren) !== '';
  let finished = false;
  const setAll = (pairs: [string, string][]): void => {
    for (const [element, value] of pairs) {
      if (!calls.set(element, value)) problem(`The LMS refused ${element} (error ${calls.lastError() || 'unknown'}).`);
    }
  };
  const record = (report: LmsReport, check?: LmsCheck): void => {
    setAll(dialect.report(report.standing, report.location, report.progress));
    if (check && interactions) {
      const n = Number(calls.get(dialect.interactionsCount));
      if (Number.isInteger(n) && n >= 0) setAll(dialect.interaction(n, check));
    }
  };
  return {
    kind: dialect.kind,
    saved,
    masteryScore,
    suspendLimit: dialect.suspendLimit,
    judges: true,
    save(report, check) {
      if (finished) return;
      record(report, check);
      if (!calls.commit()) problem('The LMS did not save the progress (commit failed).');
    },
    finish(report) {
      if (finished) return Promise.resolve(null);
      record(report);
      setAll(dialect.exit(report.standing.completed, (now() - started) / 1000));
      calls.commit();
      finished = true;
      calls.terminate();
      return Promise.resolve(null);
    },
  };
}
