/**
 * The cmi5 runtime: fetches the authorization token (one POST to the fetch URL), reads
 * LMS.LaunchData and the course's own saved progress from the State API, sends "initialized";
 * after each check an "answered" statement and, once the course is completed, "passed" or
 * "failed" (against the mastery score) then "completed", each at most as often as the cmi5
 * ordering rules allow; "terminated" last. Statements go out one after another, in order, with
 * increasing timestamps. `fetch`, the clock and the id maker are given, so it runs in Node too.
 */
import type { CourseStanding } from '../progress';
import { readLaunchData, type Cmi5Launch, type Cmi5LaunchData } from './cmi5-launch';
import { buildStatement, type Cmi5Verb, type StatementInput } from './cmi5-statements';
import type { LmsCheck, LmsProblem, LmsReport, LmsSession } from './types';

/** The State API document the course keeps its progress in (beside the LMS's LMS.LaunchData). */
export const PROGRESS_STATE_ID = 'vector-geometry-lab.progress';

/** What the runtime needs from its surroundings. */
export interface Cmi5Deps {
  readonly fetch: typeof fetch;
  readonly now: () => Date;
  readonly uuid: () => string;
  readonly problem: LmsProblem;
}

/** The progress document: the progress text and what was sent in this registration. */
interface ProgressDoc {
  readonly progress: string;
  readonly completedSent: boolean;
  readonly passedSent: boolean;
}

function readProgressDoc(v: unknown): ProgressDoc | null {
  if (typeof v !== 'object' || v === null) return null;
  const d = v as Record<string, unknown>;
  return typeof d.progress === 'string'
    ? { progress: d.progress, completedSent: d.completedSent === true, passedSent: d.passedSent === true }
    : null;
}

/** The token fetch failed, or the LRS refused LMS.LaunchData: the course runs standalone then. */
export class Cmi5StartError extends Error {}

/** Starts a cmi5 session (see the module's doc); rejects with a {@link Cmi5StartError} when it cannot. */
export async function startCmi5(launch: Cmi5Launch, deps: Cmi5Deps): Promise<LmsSession> {
  const token = await fetchToken(launch, deps.fetch);
  const headers = { Authorization: `Basic ${token}`, 'X-Experience-API-Version': '1.0.3' };
  const stateUrl = (stateId: string): string => {
    const q = new URLSearchParams({ stateId, activityId: launch.activityId, agent: JSON.stringify(launch.actor), registration: launch.registration });
    return `${launch.endpoint}activities/state?${q}`;
  };
  const launchData = await getJson(deps.fetch, stateUrl('LMS.LaunchData'), headers).then(readLaunchData, () => null);
  if (!launchData) throw new Cmi5StartError('the LMS.LaunchData document could not be read');
  const saved = await getJson(deps.fetch, stateUrl(PROGRESS_STATE_ID), headers).then(readProgressDoc, () => null);
  return new Cmi5Session(launch, launchData, saved, headers, stateUrl(PROGRESS_STATE_ID), deps).start();
}

async function fetchToken(launch: Cmi5Launch, fetchFn: typeof fetch): Promise<string> {
  let body: unknown;
  try {
    const res = await fetchFn(launch.fetch, { method: 'POST' });
    body = await res.json();
  } catch (e) {
    throw new Cmi5StartError(`the cmi5 token could not be fetched (${e instanceof Error ? e.message : String(e)})`);
  }
  const token = typeof body === 'object' && body !== null ? (body as Record<string, unknown>)['auth-token'] : undefined;
  if (typeof token !== 'string' || !token) {
    const text = typeof body === 'object' && body !== null ? (body as Record<string, unknown>)['error-text'] : undefined;
    throw new Cmi5StartError(`the LMS gave no cmi5 token${typeof text === 'string' ? ` (${text.slice(0, 200)})` : ''}`);
  }
  return token;
}

async function getJson(fetchFn: typeof fetch, url: string, headers: Record<string, string>): Promise<unknown> {
  const res = await fetchFn(url, { method: 'GET', headers });
  if (res.status === 404) return null;
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  return res.json();
}

class Cmi5Session implements LmsSession {
  readonly kind = 'cmi5';
  readonly saved: string | null;
  readonly masteryScore: number | null;
  readonly suspendLimit = 64_000;
  readonly judges: boolean;
  private queue: Promise<void> = Promise.resolve();
  private started = 0;
  private lastTime = 0;
  private completedSent: boolean;
  private passedSent: boolean;
  /** Passed or failed was sent in this session (cmi5 allows one of them per session). */
  private judgedThisSession = false;
  private finished = false;

  constructor(
    private readonly launch: Cmi5Launch,
    private readonly data: Cmi5LaunchData,
    doc: ProgressDoc | null,
    private readonly headers: Record<string, string>,
    private readonly progressUrl: string,
    private readonly deps: Cmi5Deps,
  ) {
    this.saved = doc?.progress ?? null;
    this.completedSent = doc?.completedSent ?? false;
    this.passedSent = doc?.passedSent ?? false;
    this.masteryScore = data.masteryScore;
    this.judges = data.launchMode === 'Normal';
  }

  start(): this {
    this.started = this.deps.now().getTime();
    this.send('initialized');
    return this;
  }

  /** A timestamp after every earlier one (the spec orders statements by timestamp). */
  private stamp(): Date {
    const t = Math.max(this.deps.now().getTime(), this.lastTime + 1);
    this.lastTime = t;
    return new Date(t);
  }

  private send(verb: Cmi5Verb, extra: Partial<StatementInput> = {}, keepalive = false): Promise<void> {
    const timestamp = this.stamp();
    const input: StatementInput = {
      verb, id: this.deps.uuid(), timestamp, masteryScore: this.masteryScore,
      ...(verb === 'initialized' || verb === 'answered' ? {} : { durationSeconds: (timestamp.getTime() - this.started) / 1000 }),
      ...extra,
    };
    const statement = buildStatement(this.launch, this.data.contextTemplate, input);
    const post = async (): Promise<void> => {
      try {
        const res = await this.deps.fetch(`${this.launch.endpoint}statements`, {
          method: 'POST', keepalive, headers: { ...this.headers, 'Content-Type': 'application/json' }, body: JSON.stringify(statement),
        });
        if (!res.ok) this.deps.problem(`The LMS did not record the “${verb}” statement (HTTP ${res.status}).`);
      } catch {
        this.deps.problem(`The LMS could not be reached to record “${verb}”.`);
      }
    };
    // On leaving (keepalive) the request goes out at once: a page being hidden runs no more
    // promise callbacks, so a queued one would never leave. Its timestamp still orders it last,
    // which is the order cmi5 goes by.
    if (keepalive) return post();
    this.queue = this.queue.then(post);
    return this.queue;
  }

  private putProgress(progress: string, keepalive = false): void {
    const doc: ProgressDoc = { progress, completedSent: this.completedSent, passedSent: this.passedSent };
    const put = async (): Promise<void> => {
      try {
        const res = await this.deps.fetch(this.progressUrl, {
          method: 'PUT', keepalive, headers: { ...this.headers, 'Content-Type': 'application/json' }, body: JSON.stringify(doc),
        });
        if (!res.ok) this.deps.problem(`The LMS did not save the progress (HTTP ${res.status}).`);
      } catch {
        this.deps.problem('The LMS could not be reached to save the progress.');
      }
    };
    if (keepalive) void put();
    else this.queue = this.queue.then(put);
  }

  /** Passed / failed (once per session, never failed after passed, passed once per registration), then completed (once per registration). */
  private judge(standing: CourseStanding, checked: boolean): void {
    if (!this.judges || !standing.completed) return;
    const newlyCompleted = !this.completedSent;
    if (standing.success !== 'unknown' && !this.passedSent && !this.judgedThisSession && (checked || newlyCompleted)) {
      this.send(standing.success, { scaled: standing.scaled });
      this.judgedThisSession = true;
      if (standing.success === 'passed') this.passedSent = true;
    }
    if (newlyCompleted) {
      this.send('completed');
      this.completedSent = true;
    }
  }

  save(report: LmsReport, check?: LmsCheck): void {
    if (this.finished) return;
    if (check) {
      this.send('answered', { scaled: check.score, answer: { stepId: check.stepId, title: check.title, passed: check.passed, response: check.response } });
    }
    this.judge(report.standing, check !== undefined);
    this.putProgress(report.progress);
  }

  async finish(report: LmsReport): Promise<string | null> {
    if (this.finished) return null;
    this.judge(report.standing, false);
    this.putProgress(report.progress, true);
    this.finished = true;
    await this.send('terminated', {}, true);
    return this.data.returnURL;
  }
}
