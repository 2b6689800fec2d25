// The course as a cmi5 package, launched as a cmi5 LMS launches an AU: the five launch
// parameters in the URL, a one-time token fetch, LMS.LaunchData in the State API of a small LRS
// (lrs.ts, another origin). The student solves the first task, gets the second wrong and sees
// the last step, then leaves; the LRS's statements are checked against the cmi5 specification:
// initialized first and terminated last, failed (scaled 0.5 < masteryScore 0.7) before
// completed, the actor, the AU's activityId, the registration, the publisher's context template
// kept, the cmi5 and moveon categories where they belong, the score only on passed / failed,
// durations, increasing timestamps. A second launch of the same registration resumes, and
// solving the second task then sends passed — and no second completed.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ConsoleCollector, launch } from './harness';
import { next, packAndUnzip, playerFrame, solveWith, TWO_TASKS_FILE } from './course-harness';
import { startLrs, type Received, type TestLrs } from './lrs';
import { serveStatic, type StaticServer } from './static-server';

const CMI5 = 'https://w3id.org/xapi/cmi5/context/categories/cmi5';
const MOVEON = 'https://w3id.org/xapi/cmi5/context/categories/moveon';
const SESSION = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';
const MASTERY = 'https://w3id.org/xapi/cmi5/context/extensions/masteryscore';
const PUBLISHER_ID = 'urn:x-vector-geometry-lab:course:two-tasks/au';
const ACTIVITY_ID = 'https://lms.example.org/activities/two-tasks-au-7';
const REGISTRATION = '6d1e3f5a-2b7c-4d8e-9f01-23456789abcd';
const ACTOR = { objectType: 'Agent', name: 'A. Student', account: { homePage: 'https://lms.example.org', name: 'student-42' } };
const VERB = (s: Received): string => String(s.statement.verb.id).split('/').pop()!;

let browser: Browser;
let lrs: TestLrs;
let server: StaticServer;
let cmi5Xml = '';

beforeAll(async () => {
  const { dir } = await packAndUnzip(TWO_TASKS_FILE, 'cmi5');
  const { readFileSync } = await import('node:fs');
  cmi5Xml = readFileSync(`${dir}/cmi5.xml`, 'utf8');
  server = await serveStatic(dir, '/au/');
  lrs = await startLrs();
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
  await lrs?.close();
});

/** Launches the AU for a new session (its own session id and token), as the LMS would. */
async function launchAu(session: string, returnURL?: string): Promise<{ page: Page; console: ConsoleCollector; close: () => Promise<void> }> {
  lrs.launchData = {
    contextTemplate: {
      contextActivities: { grouping: [{ id: PUBLISHER_ID }] },
      extensions: { [SESSION]: session },
    },
    launchMode: 'Normal',
    masteryScore: 0.7,
    moveOn: 'CompletedAndPassed',
    ...(returnURL ? { returnURL } : {}),
  };
  const q = new URLSearchParams({
    endpoint: `${lrs.origin}/xapi/`, fetch: lrs.fetchUrl(session, Buffer.from(`au:${session}`).toString('base64')),
    actor: JSON.stringify(ACTOR), registration: REGISTRATION, activityId: ACTIVITY_ID,
  });
  const context = await browser.newContext({ viewport: { width: 1024, height: 760 } });
  const page = await context.newPage();
  const collector = new ConsoleCollector(page);
  // The LMS's page frames the AU (launchMethod AnyWindow).
  server.pages.set('/lms/launch.html', `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>LMS</title><link rel="icon" href="data:,"></head>
<body style="margin:0"><iframe title="Course" src="/au/course.html?${q.toString().replace(/&/g, '&amp;')}" style="width:1024px;height:760px;border:0"></iframe></body></html>`);
  await page.goto(`${server.origin}/lms/launch.html`);
  return { page, console: collector, close: () => context.close() };
}

async function until(what: string, f: () => boolean): Promise<void> {
  for (let i = 0; i < 100 && !f(); i++) await new Promise((ok) => setTimeout(ok, 100));
  if (!f()) throw new Error(`timed out waiting for ${what}`);
}

describe('cmi5', () => {
  it('packs a cmi5.xml with the course, its AU, the mastery score and the launch page', () => {
    expect(cmi5Xml).toContain('<courseStructure xmlns="https://w3id.org/xapi/profiles/cmi5/v1/CourseStructure.xsd">');
    expect(cmi5Xml).toContain(`<au id="${PUBLISHER_ID}" moveOn="CompletedAndPassed" masteryScore="0.7" launchMethod="AnyWindow">`);
    expect(cmi5Xml).toContain('<url>course.html</url>');
    expect(cmi5Xml).toContain('<langstring lang="en-US">Two tasks &amp; a &lt;look&gt; at &quot;XML&quot;</langstring>');
  });

  it('sends the statements the cmi5 specification requires, in its order and with its fields', async () => {
    const au = await launchAu('session-1');
    const frame = await playerFrame(au.page);
    expect(await frame.evaluate(() => document.getElementById('course')!.dataset.lms)).toBe('cmi5');
    await solveWith(frame, { v: [-1, 3, 2] });
    await next(frame);
    await solveWith(frame, null);
    await next(frame);
    await until('completed', () => lrs.statements.some((s) => VERB(s) === 'completed'));
    await au.page.goto('about:blank'); // leaving: pagehide terminates the session
    await until('terminated', () => lrs.statements.some((s) => VERB(s) === 'terminated'));
    // The one 404 is the State API's answer for the course's progress document, which the first
    // session does not have yet (xAPI answers a missing document so); Chromium logs it.
    expect(au.console.problems()).toEqual(['error: Failed to load resource: the server responded with a status of 404 (Not Found)']);
    await au.close();

    expect(lrs.fetches.get('session-1')).toBe(1);
    const launchQuery = lrs.stateQueries.find((q) => q.get('stateId') === 'LMS.LaunchData')!;
    expect([launchQuery.get('activityId'), launchQuery.get('registration'), JSON.parse(launchQuery.get('agent')!)]).toEqual([ACTIVITY_ID, REGISTRATION, ACTOR]);

    const sent = lrs.statements;
    expect(sent.map(VERB)).toEqual(['initialized', 'answered', 'answered', 'failed', 'completed', 'terminated']);
    const times = sent.map((s) => Date.parse(s.statement.timestamp));
    expect(times.every((t, i) => i === 0 || t > times[i - 1])).toBe(true);
    expect(new Set(sent.map((s) => s.statement.id)).size).toBe(sent.length);
    for (const s of sent) {
      const st = s.statement;
      expect(s.authorization).toBe(`Basic ${Buffer.from('au:session-1').toString('base64')}`);
      expect(s.version).toBe('1.0.3');
      expect(st.id).toMatch(/^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$/);
      expect(st.actor).toEqual(ACTOR);
      expect(st.context.registration).toBe(REGISTRATION);
      expect(st.context.extensions[SESSION]).toBe('session-1');
      expect(st.context.contextActivities.grouping).toEqual([{ id: PUBLISHER_ID }]);
      expect(st.timestamp).toMatch(/Z$/);
      const categories = (st.context.contextActivities.category ?? []).map((c: { id: string }) => c.id);
      const verb = VERB(s);
      if (verb === 'answered') {
        expect(categories).toEqual([]);
        expect(st.object.id.startsWith(`${ACTIVITY_ID}/steps/`)).toBe(true);
        expect(st.context.contextActivities.parent).toEqual([{ id: ACTIVITY_ID, objectType: 'Activity' }]);
        continue;
      }
      expect(st.object.id).toBe(ACTIVITY_ID);
      expect(categories).toEqual(verb === 'failed' || verb === 'completed' ? [CMI5, MOVEON] : [CMI5]);
      if (verb === 'initialized') expect(st.result).toBeUndefined();
      else expect(st.result.duration).toMatch(/^PT(\d+H)?(\d+M)?\d+(\.\d+)?S$/);
    }
    const [answered1, answered2, failed, completed] = sent.slice(1, 5).map((s) => s.statement);
    expect([answered1.result.success, answered2.result.success]).toEqual([true, false]);
    expect(failed.result.score).toEqual({ scaled: 0.5, raw: 50, min: 0, max: 100 });
    expect(failed.result.success).toBe(false);
    expect(failed.context.extensions[MASTERY]).toBe(0.7);
    expect(completed.result.completion).toBe(true);
    expect(completed.result.score).toBeUndefined();
    expect(completed.result.success).toBeUndefined();
  });

  it('resumes in a new session of the same registration, sends passed but no second completed, and returns to the LMS on Finish', async () => {
    const before = lrs.statements.length;
    server.pages.set('/lms/returned.html', '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Back</title></head><body><p id="back">Back in the LMS</p></body></html>');
    const au = await launchAu('session-2', `${server.origin}/lms/returned.html`);
    const frame = await playerFrame(au.page);
    const resumed = await frame.evaluate(() => window.vectorCourse!.progress().steps.map((s) => [s.visited, s.passed, s.checks]));
    expect(resumed).toEqual([[true, true, 1], [true, false, 1], [true, false, 0]]);
    await frame.click('.vgc-step-dot[data-step="1"]');
    await frame.waitForFunction(() => window.vectorCourse!.progress().current === 1);
    await solveWith(frame, { v: [0, -2, 0] }); // the graze solution
    await until('passed', () => lrs.statements.slice(before).some((s) => VERB(s) === 'passed'));
    await frame.click('.vgc-step-sum');
    await frame.click('.vgc-finish');
    await frame.waitForURL(/\/lms\/returned\.html$/);
    expect(await frame.textContent('#back')).toBe('Back in the LMS');
    await until('terminated', () => lrs.statements.slice(before).some((s) => VERB(s) === 'terminated'));
    expect(au.console.problems()).toEqual([]);
    await au.close();
    const session = lrs.statements.slice(before);
    expect(session.map(VERB)).toEqual(['initialized', 'answered', 'passed', 'terminated']);
    const passed = session[2].statement;
    expect(passed.result).toMatchObject({ score: { scaled: 1, raw: 100, min: 0, max: 100 }, success: true });
    expect(passed.context.extensions[SESSION]).toBe('session-2');
    expect(lrs.fetches.get('session-2')).toBe(1);
  });
});
