// The copied folder inside an ordinary Node project. `npm init -y` (npm 11) writes
// `"type": "commonjs"`, under which Node reads every .js file of the project as CommonJS —
// the copied folder's lib/*.js too, unless lib/ says otherwise: the lib build ships
// lib/package.json with `"type": "module"`. In such a project (outside this repository, the
// build copied in as vector-lab/), the README's "Honest about cheating" recipe runs as printed
// and prints what its comment says; without lib/package.json it fails as users saw it fail.
import { execFile } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { outDir } from '../e2e/global-setup';

const run = promisify(execFile);
const repo = resolve(import.meta.dirname, '..', '..');
const readme = readFileSync(join(repo, 'README.md'), 'utf8');

/** The README's recipe: the ```js block that imports checkTask from the copied folder's lib/. */
function recipe(): { code: string; args: string[]; prints: string } {
  const blocks = [...readme.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]).filter((b) => b.includes("from './vector-lab/lib/tasks.js'") && b.includes('checkTask'));
  expect(blocks, 'one README block with the recipe').toHaveLength(1);
  const code = blocks[0];
  // Its first line names the command: `// check.mjs — node check.mjs '{"v":[0,-2,0]}'`.
  const command = /^\/\/ check\.mjs — node check\.mjs '([^']*)'$/m.exec(code);
  expect(command, 'the recipe names its command').not.toBeNull();
  // The line after the console.log says what it prints.
  const prints = /console\.log\([^\n]*\n\/\/ (.*)$/m.exec(code);
  expect(prints, 'the recipe says what it prints').not.toBeNull();
  return { code, args: [command![1]], prints: prints![1] };
}

/** `node check.mjs …` in `dir`: its output, or the error it failed with. */
async function node(dir: string, args: string[]): Promise<{ ok: boolean; out: string }> {
  try {
    const { stdout } = await run(process.execPath, ['check.mjs', ...args], { cwd: dir, encoding: 'utf8' });
    return { ok: true, out: stdout.trimEnd() };
  } catch (e) {
    const x = e as { stdout?: string; stderr?: string };
    return { ok: false, out: `${x.stdout ?? ''}${x.stderr ?? ''}` };
  }
}

let tmp = '';
let project = '';

beforeAll(async () => {
  tmp = mkdtempSync(join(tmpdir(), 'vgl-commonjs-'));
  project = join(tmp, 'course-server');
  cpSync(outDir, join(project, 'vector-lab'), { recursive: true });
  // An ordinary project, as `npm init -y` makes it.
  await run('npm', ['init', '-y'], { cwd: project, encoding: 'utf8' });
  const pkg = JSON.parse(readFileSync(join(project, 'package.json'), 'utf8')) as { type?: string };
  // npm 11 writes `"type": "commonjs"`; an older npm writes no type, which Node 20 also reads as CommonJS.
  if (pkg.type === undefined) writeFileSync(join(project, 'package.json'), JSON.stringify({ ...pkg, type: 'commonjs' }, null, 2));
  expect(JSON.parse(readFileSync(join(project, 'package.json'), 'utf8')).type).toBe('commonjs');
});

afterAll(() => {
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

describe('the copied folder in a "type": "commonjs" project', () => {
  it('runs the README\'s recipe as printed, and prints what its comment says', async () => {
    const { code, args, prints } = recipe();
    writeFileSync(join(project, 'check.mjs'), code);
    const res = await node(project, args);
    expect(res.ok, res.out).toBe(true);
    expect(res.out).toBe(prints);
  });

  it('fails without lib/package.json, as the recipe failed before it shipped', async () => {
    const { code, args } = recipe();
    const bare = join(tmp, 'bare');
    cpSync(project, bare, { recursive: true });
    rmSync(join(bare, 'vector-lab', 'lib', 'package.json'));
    writeFileSync(join(bare, 'check.mjs'), code);
    const res = await node(bare, args);
    expect(res.ok).toBe(false);
    expect(res.out).toMatch(/CommonJS module|Cannot use import statement outside a module/);
  });
});
