// The README's "Use it in an LMS" section, run as printed: its course file example is written to
// course.json in a fresh folder where the package is installed (node_modules/vector-geometry-lab
// over global-setup's build, its `bin` linked as npm links it), and each of its three
// `npx vector-geometry-lab pack …` lines runs there in a shell; each zip then holds the course
// player's files, the course file and its format's manifest. And the command on bad input: a
// clear error, a non-zero exit, nothing written.
import { execFile } from 'node:child_process';
import { chmodSync, cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { strFromU8, unzipSync } from 'fflate';
import { beforeAll, describe, expect, it } from 'vitest';
import { outDir } from '../e2e/global-setup';
import { runCli } from '../e2e/course-harness';

const repo = resolve(import.meta.dirname, '..', '..');
const readme = readFileSync(join(repo, 'README.md'), 'utf8');
const section = readme.slice(readme.indexOf('## Use it in an LMS'));
const run = promisify(execFile);

/** The fenced blocks of `lang` in the section. */
function blocks(lang: string): string[] {
  return [...section.matchAll(new RegExp('```' + lang + '\\n([\\s\\S]*?)```', 'g'))].map((m) => m[1]);
}

let site = '';
beforeAll(() => {
  site = mkdtempSync(join(tmpdir(), 'vgl-lms-site-'));
  writeFileSync(join(site, 'package.json'), JSON.stringify({ name: 'lms-site', private: true }));
  const pkg = join(site, 'node_modules/vector-geometry-lab');
  mkdirSync(pkg, { recursive: true });
  cpSync(join(repo, 'package.json'), join(pkg, 'package.json'));
  symlinkSync(outDir, join(pkg, 'dist'), 'dir');
  const bin = JSON.parse(readFileSync(join(repo, 'package.json'), 'utf8')).bin['vector-geometry-lab'] as string;
  mkdirSync(join(site, 'node_modules/.bin'), { recursive: true });
  chmodSync(join(pkg, bin), 0o755); // npm makes a bin executable on install
  symlinkSync(join('..', 'vector-geometry-lab', bin), join(site, 'node_modules/.bin/vector-geometry-lab'));
});

describe('the README\'s "Use it in an LMS"', () => {
  it('has a course file example that is a valid course', async () => {
    const [json] = blocks('json');
    const { readCourseText } = await import('../../src/course/catalogue');
    const parsed = await readCourseText(json);
    expect(parsed.kind === 'invalid' ? parsed.errors : []).toEqual([]);
  });

  it('packs the example with each of its three commands, as printed', async () => {
    const [json] = blocks('json');
    writeFileSync(join(site, 'course.json'), json);
    const commands = blocks('sh')[0].trim().split('\n');
    expect(commands.map((c) => c.split(' --format ')[1]?.split(' ')[0])).toEqual(['scorm12', 'scorm2004', 'cmi5']);
    const files = JSON.parse(readFileSync(join(outDir, 'course-files.json'), 'utf8')).files as string[];
    for (const command of commands) {
      expect(command).toMatch(/^npx vector-geometry-lab pack course\.json --format \w+ -o [\w.-]+\.zip$/);
      const env = { ...process.env, npm_config_offline: 'true', npm_config_update_notifier: 'false', PATH: `${dirname(process.execPath)}:/usr/bin:/bin` };
      const { stdout } = await run('sh', ['-c', command], { cwd: site, env, encoding: 'utf8' });
      const out = command.split(' -o ')[1];
      expect(stdout).toContain(`Wrote ${join(site, out)}: “Dot products and spheres”, 5 steps, 3 tasks`);
      const zip = unzipSync(new Uint8Array(readFileSync(join(site, out))));
      const manifest = command.includes('cmi5') ? 'cmi5.xml' : 'imsmanifest.xml';
      expect(Object.keys(zip).sort()).toEqual([manifest, 'course.json', ...files].sort());
      expect(strFromU8(zip['course.json'])).toBe(json);
    }
  });
});

describe('the pack command on bad input', () => {
  const write = (name: string, text: string): string => {
    const file = join(site, name);
    writeFileSync(file, text);
    return file;
  };

  it('refuses a course with problems: every problem on stderr, exit 1, no zip', async () => {
    const file = write('bad.json', JSON.stringify({
      format: 'vector-geometry-lab-course', version: 1, id: '<script>', title: 'T',
      steps: [{ text: 'Unclosed $x', demo: 'dot-product' }, { text: 'x', demo: 'ray-sphere', task: 'grze' }],
    }));
    const r = await runCli(['pack', file, '--format', 'scorm12', '-o', 'bad.zip'], site);
    expect(r.code).toBe(1);
    expect(r.stderr.split('\n').filter(Boolean)).toEqual([
      `vector-geometry-lab: ${file} has problems; nothing was written:`,
      '  - id: expected letters, digits, ".", "_" or "-" (at most 64, starting with a letter or digit), got “<script>”',
      '  - step 1: text: a $ opens a formula that is never closed (write \\$ for a dollar sign)',
      '  - step 2: task: “grze” is not a task of ray-sphere (its tasks: graze, miss, inside)',
    ]);
    expect(existsSync(join(site, 'bad.zip'))).toBe(false);
  });

  it('refuses a huge file, a file that is not JSON, a missing file, and a wrong format', async () => {
    const huge = write('huge.json', `{"title": "${'x'.repeat(2_000_000)}"}`);
    expect(await runCli(['pack', huge, '--format', 'cmi5'], site)).toMatchObject({ code: 1, stderr: expect.stringContaining('is too large for a course file') });
    const notJson = write('notjson.json', '<manifest/>');
    expect(await runCli(['pack', notJson, '--format', 'cmi5'], site)).toMatchObject({ code: 1, stderr: expect.stringContaining('the course file is not JSON') });
    expect(await runCli(['pack', 'nowhere.json', '--format', 'cmi5'], site)).toMatchObject({ code: 1, stderr: expect.stringContaining('no course file at nowhere.json') });
    expect(await runCli(['pack', notJson, '--format', 'scorm3'], site)).toMatchObject({ code: 1, stderr: expect.stringContaining('unknown format “scorm3” (scorm12, scorm2004 or cmi5)') });
    expect(await runCli([], site)).toMatchObject({ code: 0, stdout: expect.stringContaining('Usage: vector-geometry-lab pack <course.json>') });
  });
});
