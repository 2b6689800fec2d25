// The course as a SCORM package in a real LMS-side runtime: scorm-again (SCORM 1.2's `API`,
// SCORM 2004's `API_1484_11`) in a host page that frames the unzipped package, as an LMS does.
// The student solves the first task, gets the second wrong and sees the last step; then the
// LMS holds the score (50 of 100, scaled 0.5), the statuses (failed against the passing score
// 0.7; 2004: completed and failed), one interaction per check (correct, wrong / incorrect), and
// suspend_data — which, after a reload of the host (the LMS keeping what was committed, as a
// real one does in its database), brings the student back to the step they were on.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launch, ConsoleCollector } from './harness';
import { next, packAndUnzip, playerFrame, solveWith, TWO_TASKS_FILE } from './course-harness';
import { serveStatic, type StaticServer } from './static-server';

const require = createRequire(import.meta.url);
const scormAgain = (file: string): string => readFileSync(require.resolve(`scorm-again/${file}`), 'utf8').replace(/<\/script/gi, '<\\/script');

/**
 * The LMS: scorm-again's API object for `version`, what the LMS kept of the last session loaded
 * into it (from localStorage, keyed by version), and every commit kept there again.
 */
function hostPage(version: '1.2' | '2004'): string {
  const v12 = version === '1.2';
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>LMS</title><link rel="icon" href="data:,">
<script>${scormAgain(v12 ? 'scorm12/min' : 'scorm2004/min')}</script>
<script>
  var KEY = 'lms-kept-${version}';
  var kept = JSON.parse(localStorage.getItem(KEY) || 'null');
  var api = new ${v12 ? 'Scorm12API' : 'Scorm2004API'}({ autocommit: false, logLevel: 5 });
  if (kept) api.loadFromJSON(kept);
  window.${v12 ? 'API' : 'API_1484_11'} = api;
  window.lmsCalls = [];
  function keep() {
    var c = api.cmi;
    localStorage.setItem(KEY, JSON.stringify(${v12
    ? "{ suspend_data: c.suspend_data, core: { lesson_location: c.core.lesson_location, lesson_status: c.core.lesson_status, entry: 'resume' } }"
    : "{ suspend_data: c.suspend_data, location: c.location, completion_status: c.completion_status, entry: 'resume' }"}));
  }
  ['${v12 ? 'LMSCommit' : 'Commit'}', '${v12 ? 'LMSFinish' : 'Terminate'}', '${v12 ? 'LMSInitialize' : 'Initialize'}'].forEach(function (name) {
    api.on(name, function () {
      window.lmsCalls.push(name);
      if (name !== '${v12 ? 'LMSInitialize' : 'Initialize'}') keep();
      if (name === '${v12 ? 'LMSFinish' : 'Terminate'}') {
        // cmi.exit is write-only to the content: read as the LMS stores it.
        var stored = JSON.parse(api.renderCMIToJSONString()).cmi;
        localStorage.setItem(KEY + '-finished', ${v12 ? 'stored.core.exit' : 'stored.exit'} || '(empty)');
      }
    });
  });
</script></head><body style="margin:0">
<iframe src="pkg/course.html" title="Course" style="width:1024px;height:760px;border:0"></iframe>
</body></html>`;
}

/** What the LMS holds now, read from scorm-again's data model. */
async function lmsData(page: Page, version: '1.2' | '2004'): Promise<Record<string, unknown>> {
  return page.evaluate((v) => {
    const w = window as unknown as { API: { cmi: any }; API_1484_11: { cmi: any }; lmsCalls: string[] };
    if (v === '1.2') {
      const c = w.API.cmi;
      // SCORM 1.2's interactions are write-only to the content; the LMS reads them as it stores them.
      const stored = JSON.parse((w.API as unknown as { renderCMIToJSONString(): string }).renderCMIToJSONString());
      const list = Object.values(stored.cmi?.interactions ?? {}) as any[];
      return {
        status: c.core.lesson_status, raw: c.core.score.raw, min: c.core.score.min, max: c.core.score.max, location: c.core.lesson_location,
        suspend: c.suspend_data, interactions: list.map((i) => ({ id: i.id, result: i.result, type: i.type })), calls: w.lmsCalls,
      };
    }
    const c = w.API_1484_11.cmi;
    return {
      completion: c.completion_status, success: c.success_status, scaled: c.score.scaled, raw: c.score.raw, min: c.score.min, max: c.score.max,
      location: c.location, suspend: c.suspend_data, interactions: c.interactions.childArray.map((i: any) => ({ id: i.id, result: i.result, type: i.type })), calls: w.lmsCalls,
    };
  }, version);
}

let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

for (const version of ['1.2', '2004'] as const) {
  describe(`SCORM ${version}`, () => {
    let server: StaticServer;
    beforeAll(async () => {
      const { dir } = await packAndUnzip(TWO_TASKS_FILE, version === '1.2' ? 'scorm12' : 'scorm2004');
      server = await serveStatic(dir, '/lms/pkg/');
      server.pages.set('/lms/host.html', hostPage(version));
    });
    afterAll(async () => {
      await server?.close();
    });

    it('reports the score, the statuses and each check to the LMS, and resumes from suspend_data after a reload', async () => {
      const context = await browser.newContext({ viewport: { width: 1024, height: 760 } });
      const page = await context.newPage();
      const problems = new ConsoleCollector(page);
      await page.goto(`${server.origin}/lms/host.html`);
      let frame = await playerFrame(page);
      expect(await frame.evaluate(() => document.getElementById('course')!.dataset.lms)).toBe(version === '1.2' ? 'scorm12' : 'scorm2004');

      await solveWith(frame, { v: [-1, 3, 2] }); // right: u = <3, 1, 0>… · v = 0
      await next(frame);
      await solveWith(frame, null); // wrong: the default ray cuts the sphere twice
      let data = await lmsData(page, version);
      if (version === '1.2') expect(data.status).toBe('incomplete');
      else expect([data.completion, data.success]).toEqual(['incomplete', 'unknown']);
      await next(frame);
      data = await lmsData(page, version);
      expect(data.raw).toBe('50');
      expect([data.min, data.max]).toEqual(['0', '100']);
      if (version === '1.2') {
        expect(data.status).toBe('failed');
        expect(data.interactions).toEqual([{ id: 'perp', result: 'correct', type: 'performance' }, { id: 'graze', result: 'wrong', type: 'performance' }]);
      } else {
        expect([data.completion, data.success, data.scaled]).toEqual(['completed', 'failed', '0.5']);
        expect(data.interactions).toEqual([{ id: 'perp', result: 'correct', type: 'other' }, { id: 'graze', result: 'incorrect', type: 'other' }]);
      }
      expect(String(data.suspend).length).toBeGreaterThan(0);
      expect(String(data.suspend).length).toBeLessThanOrEqual(version === '1.2' ? 4096 : 64_000);

      // Back to the second step, then the LMS page is reloaded: the frame's pagehide finishes
      // the session, and the new session starts from what the LMS kept.
      await frame.click('.vgc-step-dot[data-step="1"]');
      await frame.waitForFunction(() => window.vectorCourse!.progress().current === 1);
      await page.reload();
      frame = await playerFrame(page);
      const resumed = await frame.evaluate(() => {
        const p = window.vectorCourse!.progress();
        return { current: p.current, steps: p.steps.map((s) => [s.visited, s.passed, s.checks]) };
      });
      expect(resumed).toEqual({ current: 1, steps: [[true, true, 1], [true, false, 1], [true, false, 0]] });
      expect(await frame.textContent('.vgc-step-title')).toBe('Graze');
      data = await lmsData(page, version);
      expect(data.location).toBe('1');
      // The first session was terminated on pagehide; completed, so a normal exit, not a suspend.
      expect(await page.evaluate((k) => localStorage.getItem(k), `lms-kept-${version}-finished`)).toBe(version === '1.2' ? '(empty)' : 'normal');
      expect(problems.problems()).toEqual([]);
      await context.close();
    });
  });
}
