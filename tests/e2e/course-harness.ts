/**
 * Shared helpers of the course tests: pack a course file with the built CLI (global-setup's
 * <dist>/cli), unzip the package into a temp folder (fflate) to serve it as an LMS would, and
 * wait for the player inside a frame.
 */
import { execFile } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { unzipSync } from 'fflate';
import type { Frame, Page } from 'playwright-core';
import { outDir } from './global-setup';

const run = promisify(execFile);

/** The built CLI. */
export const CLI = resolve(outDir, 'cli/vector-geometry-lab.js');

/** The test course: two tasks (dot-product perpendicular, ray-sphere graze) and a step without one; passing score 0.7. */
export const TWO_TASKS_FILE = resolve(import.meta.dirname, 'fixtures/course-two-tasks.json');

/** Runs the CLI with `args` in `cwd`: its exit code and both streams (no throw on a failure). */
export async function runCli(args: string[], cwd: string): Promise<{ code: number; stdout: string; stderr: string }> {
  try {
    const { stdout, stderr } = await run(process.execPath, [CLI, ...args], { cwd, encoding: 'utf8' });
    return { code: 0, stdout, stderr };
  } catch (e) {
    const x = e as { code?: number; stdout?: string; stderr?: string };
    return { code: typeof x.code === 'number' ? x.code : 1, stdout: x.stdout ?? '', stderr: x.stderr ?? '' };
  }
}

/** Packs `courseFile` in `format` and unzips it: the folder holding the package's files. */
export async function packAndUnzip(courseFile: string, format: 'scorm12' | 'scorm2004' | 'cmi5'): Promise<{ dir: string; zip: Uint8Array }> {
  const work = mkdtempSync(join(tmpdir(), `vgl-course-${format}-`));
  const zipPath = join(work, 'course.zip');
  const r = await runCli(['pack', courseFile, '--format', format, '-o', zipPath], work);
  if (r.code !== 0) throw new Error(`pack failed (${r.code}): ${r.stderr}`);
  const zip = new Uint8Array(readFileSync(zipPath));
  const dir = join(work, 'package');
  for (const [name, bytes] of Object.entries(unzipSync(zip))) {
    const file = join(dir, name);
    mkdirSync(dirname(file), { recursive: true });
    writeFileSync(file, bytes);
  }
  return { dir, zip };
}

/** The player's frame in `page` (the first child frame), once the course is ready. */
export async function playerFrame(page: Page): Promise<Frame> {
  const handle = await page.waitForSelector('iframe');
  const frame = (await handle.contentFrame())!;
  await frame.waitForFunction(() => document.getElementById('course')?.dataset.state === 'ready' && typeof window.vectorCourse === 'object', null, { timeout: 60_000 });
  return frame;
}

/** In the player: sets the current demo's state and checks its task, as a student's drag and Check would. */
export async function solveWith(frame: Frame, state: Record<string, unknown> | null): Promise<void> {
  await frame.evaluate(async (s) => {
    const lab = window.vectorCourse!.lab()!;
    await lab.idle();
    if (s) lab.setState(s);
    lab.check();
  }, state);
}

/** Clicks the player's Next button and waits for the step to be shown. */
export async function next(frame: Frame): Promise<void> {
  const before = await frame.evaluate(() => window.vectorCourse!.progress().current);
  await frame.click('.vgc-next');
  await frame.waitForFunction((b) => window.vectorCourse!.progress().current === b + 1, before);
}
