/**
 * The machinery of the demo-page sweep (demo-pages.test.ts): tabs offline except for the test
 * server that record their console problems and foreign requests, lanes that give a tab to one
 * pass at a time, and checks that record what they found instead of failing at once (so that a
 * demo's other checks still run, and a pass can run ahead of the test that reports it).
 */
import { inspect } from 'node:util';
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { EmbedEnv } from './embed-harness';
import { ConsoleCollector } from './harness';

/** A tab of the sweep, with what it logged and what it tried to load from elsewhere since the last check. */
export interface Tab {
  readonly page: Page;
  readonly console: ConsoleCollector;
  readonly foreign: string[];
}

/** A tab at `url`, offline except for the test server; a phone has touch and a mobile viewport. */
export async function openTab(env: EmbedEnv, url: string, viewport: { width: number; height: number }, touch = false): Promise<Tab> {
  const context = await env.browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: touch, isMobile: touch });
  const foreign: string[] = [];
  const origin = env.server.origin;
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith(origin + '/') || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    foreign.push(u);
    return route.abort();
  });
  const page = await context.newPage();
  // Generous: the machine may be shared, and WebGL runs on the CPU (SwiftShader).
  page.setDefaultTimeout(60_000);
  const collector = new ConsoleCollector(page);
  // Name the URL of a failed response (the console only says "Failed to load resource: 404").
  page.on('response', (r) => {
    if (r.status() >= 400) collector.entries.push({ type: 'http', text: `${r.status()} ${r.url()}` });
  });
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  return { page, console: collector, foreign };
}

/** A tab that runs one job at a time, in the order they were asked for. */
export class Lane {
  private last: Promise<unknown> = Promise.resolve();

  constructor(readonly tab: Tab) {}

  run<T>(job: (tab: Tab) => Promise<T>): Promise<T> {
    const next = this.last.then(() => job(this.tab));
    this.last = next.catch(() => undefined);
    return next;
  }
}

/** What one check found: its name (demo, viewport, state, check) and its problems (empty: passed). */
export interface Finding {
  readonly label: string;
  readonly problems: string[];
}

function errorText(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  const a = e as Error & { actual?: unknown; expected?: unknown };
  const values = 'actual' in a ? ` — actual ${inspect(a.actual, { depth: 4, breakLength: Infinity })}, expected ${inspect(a.expected, { depth: 4, breakLength: Infinity })}` : '';
  return `${e.message}${values}`.slice(0, 4000);
}

/**
 * Runs one check in `tab` and records in `out` what it found: the problems it returned, or the
 * assertion it failed, and the console problems and foreign requests of the tab meanwhile.
 * Never throws; true when it found nothing.
 */
export async function check(out: Finding[], tab: Tab, label: string, run: () => Promise<string[] | void>): Promise<boolean> {
  let problems: string[];
  try {
    problems = (await run()) ?? [];
  } catch (e) {
    problems = [`failed: ${errorText(e)}`];
  }
  problems.push(...tab.console.problems().map((p) => `console: ${p}`), ...tab.foreign.splice(0).map((u) => `requested from elsewhere: ${u}`));
  tab.console.clear();
  out.push({ label, problems });
  return problems.length === 0;
}

/** Reports every finding in the running test: a soft failure per check that found something. */
export function report(findings: readonly Finding[]): void {
  for (const f of findings) expect.soft(f.problems, f.label).toEqual([]);
}
