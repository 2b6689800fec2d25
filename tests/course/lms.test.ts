import { describe, expect, it } from 'vitest';
import { readCmi5Launch, readLaunchData } from '../../src/course/lms/cmi5-launch';
import { startCmi5 } from '../../src/course/lms/cmi5';
import { findScormApi, type WindowLike } from '../../src/course/lms/scorm-find';
import { SCORM12, SCORM2004, startScorm } from '../../src/course/lms/scorm';
import { startStandalone } from '../../src/course/lms/standalone';
import type { CourseStanding } from '../../src/course/progress';

(globalThis as { window?: unknown }).window ??= globalThis;
// The ES modules export the classes by name (their .d.ts says default): read them as they are.
const { Scorm12API } = (await import('scorm-again/scorm12')) as unknown as { Scorm12API: typeof import('scorm-again/scorm12').default };
const { Scorm2004API } = (await import('scorm-again/scorm2004')) as unknown as { Scorm2004API: typeof import('scorm-again/scorm2004').default };

const METHODS12 = SCORM12.methods;
const fakeApi = () => Object.fromEntries(METHODS12.map((m) => [m, () => 'true']));

describe('findScormApi', () => {
  it('walks up the parents (at most 7 levels), then the opener\'s, and passes over windows it cannot read', () => {
    const api = fakeApi();
    const top: WindowLike = { API: api };
    const chain = (depth: number, root: WindowLike): WindowLike => {
      let w = root;
      for (let i = 0; i < depth; i++) w = { parent: w };
      return w;
    };
    expect(findScormApi(chain(3, top), 'API', METHODS12)).toBe(api);
    expect(findScormApi(chain(7, { API: api }), 'API', METHODS12)).toBe(api);
    expect(findScormApi(chain(9, { API: api }), 'API', METHODS12)).toBeUndefined();
    expect(findScormApi({ parent: null, opener: chain(2, { API: api }) }, 'API', METHODS12)).toBe(api);
    const crossOrigin = new Proxy({}, { get: () => { throw new DOMException('Blocked a frame', 'SecurityError'); } });
    expect(findScormApi({ parent: crossOrigin as WindowLike }, 'API', METHODS12)).toBeUndefined();
    expect(findScormApi({ API: { LMSInitialize: 'not a function' } }, 'API', METHODS12)).toBeUndefined();
    const self: WindowLike & { parent?: WindowLike } = {};
    (self as { parent?: WindowLike }).parent = self;
    expect(findScormApi(self, 'API', METHODS12)).toBeUndefined();
  });
});

const standing = (over: Partial<CourseStanding> = {}): CourseStanding => ({
  tasks: 2, tasksChecked: 2, tasksPassed: 1, scaled: 0.5, raw: 50, completed: true, progressMeasure: 1, success: 'failed', ...over,
});
const check = { stepId: 'perp', stepIndex: 0, title: 'Perpendicular', passed: true, score: 1, response: '{"v":[-1,3,2]}', at: new Date(Date.UTC(2024, 4, 6, 7, 8, 9)) };

describe('the SCORM runtimes against scorm-again (Node)', () => {
  it('SCORM 1.2: status, score, interaction, suspend_data, the LMS\'s mastery score, exit', async () => {
    const api = new Scorm12API({ autocommit: false, logLevel: 5 });
    api.loadFromJSON({ student_data: { mastery_score: '60' }, suspend_data: 'kept' });
    const problems: string[] = [];
    const session = startScorm(SCORM12, { API: api }, () => 0, (m) => problems.push(m))!;
    expect([session.kind, session.saved, session.masteryScore, session.suspendLimit]).toEqual(['scorm12', 'kept', 0.6, 4096]);
    session.save({ progress: 'p1', location: '2', standing: standing() }, check);
    const cmi = JSON.parse(api.renderCMIToJSONString()).cmi;
    expect([cmi.core.lesson_status, cmi.core.score.raw, cmi.core.score.min, cmi.core.score.max, cmi.core.lesson_location, cmi.suspend_data]).toEqual(['failed', '50', '0', '100', '2', 'p1']);
    expect(cmi.interactions['0']).toMatchObject({ id: 'perp', type: 'performance', result: 'correct', time: '07:08:09', student_response: '{"v":[-1,3,2]}' });
    session.save({ progress: 'p2', location: '0', standing: standing({ completed: false, success: 'unknown', tasksChecked: 0 }) });
    expect(JSON.parse(api.renderCMIToJSONString()).cmi.core.lesson_status).toBe('incomplete');
    await session.finish({ progress: 'p3', location: '0', standing: standing({ completed: false, success: 'unknown' }) });
    expect(JSON.parse(api.renderCMIToJSONString()).cmi.core.exit).toBe('suspend');
    expect(api.isTerminated()).toBe(true);
    expect(problems).toEqual([]);
  });

  it('SCORM 2004: completion and success, scaled score, interaction, exit normal once completed', async () => {
    const api = new Scorm2004API({ autocommit: false, logLevel: 5 });
    api.loadFromJSON({ scaled_passing_score: '0.4' });
    const problems: string[] = [];
    const session = startScorm(SCORM2004, { API_1484_11: api, API: fakeApi() }, () => 0, (m) => problems.push(m))!;
    expect([session.kind, session.saved, session.masteryScore, session.suspendLimit]).toEqual(['scorm2004', null, 0.4, 64_000]);
    session.save({ progress: 'p', location: '1', standing: standing({ success: 'passed' }) }, { ...check, passed: false, score: 0 });
    const cmi = JSON.parse(api.renderCMIToJSONString()).cmi;
    expect([cmi.completion_status, cmi.success_status, cmi.score.scaled, cmi.score.raw, cmi.location, cmi.progress_measure]).toEqual(['completed', 'passed', '0.5', '50', '1', '1']);
    expect(cmi.interactions['0']).toMatchObject({ id: 'perp', type: 'other', result: 'incorrect', timestamp: '2024-05-06T07:08:09' });
    await session.finish({ progress: 'p', location: '1', standing: standing({ success: 'passed' }) });
    expect(JSON.parse(api.renderCMIToJSONString()).cmi.exit).toBe('normal');
    expect(problems).toEqual([]);
  });

  it('runs standalone when there is no API, or it refuses to initialize; an API that throws breaks nothing', () => {
    expect(startScorm(SCORM12, {}, () => 0, () => {})).toBeNull();
    expect(startScorm(SCORM12, { API: { ...fakeApi(), LMSInitialize: () => 'false' } }, () => 0, () => {})).toBeNull();
    const problems: string[] = [];
    const throwing = { ...fakeApi(), LMSSetValue: () => { throw new Error('boom'); } };
    const session = startScorm(SCORM12, { API: throwing }, () => 0, (m) => problems.push(m))!;
    expect(() => session.save({ progress: '', location: '0', standing: standing() }, check)).not.toThrow();
    expect(problems[0]).toMatch(/^The LMS refused cmi\.core\.lesson_location/);
    const store = new Map<string, string>();
    const standalone = startStandalone('c', { getItem: (k) => store.get(k) ?? null, setItem: (k, v) => void store.set(k, v) });
    standalone.save({ progress: 'abc', location: '0', standing: standing() });
    expect(startStandalone('c', { getItem: (k) => store.get(k) ?? null, setItem: () => {} }).saved).toBe('abc');
    expect(startStandalone('c', { getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('denied'); } }).saved).toBeNull();
  });
});

describe('cmi5', () => {
  const actor = { objectType: 'Agent', account: { homePage: 'https://lms.example', name: 's1' } };
  const launchQuery = (over: Record<string, string> = {}) => `?${new URLSearchParams({
    endpoint: 'https://lrs.example/xapi', fetch: 'https://lms.example/token?k=1', actor: JSON.stringify(actor),
    registration: '6d1e3f5a-2b7c-4d8e-9f01-23456789abcd', activityId: 'https://lms.example/au/1', ...over,
  })}`;

  it('reads the five launch parameters, and refuses broken ones with a reason', () => {
    expect(readCmi5Launch('?src=course.json')).toEqual({ kind: 'none' });
    const ok = readCmi5Launch(launchQuery());
    expect(ok.kind === 'ok' && ok.launch.endpoint).toBe('https://lrs.example/xapi/');
    expect(readCmi5Launch('?endpoint=https://x/')).toEqual({ kind: 'invalid', message: 'the cmi5 launch lacks fetch, actor, registration, activityId' });
    expect(readCmi5Launch(launchQuery({ endpoint: 'javascript:alert(1)' }))).toMatchObject({ kind: 'invalid', message: 'the cmi5 endpoint is not an http(s) URL' });
    expect(readCmi5Launch(launchQuery({ actor: '{"mbox":"mailto:a@b"}' }))).toMatchObject({ message: 'the cmi5 actor is not an Agent with an account' });
    expect(readCmi5Launch(launchQuery({ registration: '1; drop' }))).toMatchObject({ message: 'the cmi5 registration is not a UUID' });
    expect(readLaunchData({ launchMode: 'Normal' })).toBeNull();
    expect(readLaunchData({ contextTemplate: {}, launchMode: 'Browse', masteryScore: 2, returnURL: 'javascript:x' })).toEqual({
      contextTemplate: {}, launchMode: 'Browse', masteryScore: null, moveOn: null, returnURL: null,
    });
  });

  it('in Browse mode sends only initialized and terminated', async () => {
    const launch = readCmi5Launch(launchQuery());
    if (launch.kind !== 'ok') throw new Error('launch');
    const sent: string[] = [];
    let fetches = 0;
    const fetchFn = (async (url: string, init?: RequestInit) => {
      if (url.startsWith('https://lms.example/token')) {
        fetches++;
        return Response.json({ 'auth-token': 'dG9r' });
      }
      if (url.includes('stateId=LMS.LaunchData')) return Response.json({ contextTemplate: { extensions: { 'https://w3id.org/xapi/cmi5/context/extensions/sessionid': 's' } }, launchMode: 'Browse' });
      if (url.includes('activities/state')) return new Response(null, { status: init?.method === 'PUT' ? 204 : 404 });
      sent.push(JSON.parse(String(init?.body)).verb.display['en-US']);
      return Response.json(['id']);
    }) as typeof fetch;
    let n = 0;
    const session = await startCmi5(launch.launch, { fetch: fetchFn, now: () => new Date(Date.UTC(2024, 0, 1)), uuid: () => `00000000-0000-4000-8000-${String(++n).padStart(12, '0')}`, problem: () => {} });
    expect(session.judges).toBe(false);
    session.save({ progress: 'p', location: '2', standing: standing({ success: 'passed' }) });
    await session.finish({ progress: 'p', location: '2', standing: standing({ success: 'passed' }) });
    expect(sent).toEqual(['initialized', 'terminated']);
    expect(fetches).toBe(1);
  });

  it('refuses to start without a token', async () => {
    const launch = readCmi5Launch(launchQuery());
    if (launch.kind !== 'ok') throw new Error('launch');
    const fetchFn = (async () => Response.json({ 'error-code': '1', 'error-text': 'already used' })) as typeof fetch;
    await expect(startCmi5(launch.launch, { fetch: fetchFn, now: () => new Date(), uuid: () => 'x', problem: () => {} })).rejects.toThrow('the LMS gave no cmi5 token (already used)');
  });
});
