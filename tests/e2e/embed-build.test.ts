// The built dist/ (global-setup builds it like `npm run build`): relative URLs only, everything
// inside dist/ (offline), the library's files and types, the math core's bundle alone (one
// file: no three.js, no demos) and the task checker's — each importable from Node on its own.
// Sizes are printed for the notes.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { outDir } from './global-setup';
import { moduleGraph } from './module-graph';
import { CORE_GZIP_GOAL_BYTES, entrySize } from '../bench/size';

const lib = join(outDir, 'lib');
const repo = resolve(import.meta.dirname, '..', '..');

function gz(files: string[]): { min: number; gzip: number } {
  const buf = Buffer.concat(files.map((f) => readFileSync(f)));
  return { min: buf.length, gzip: gzipSync(buf, { level: 9 }).length };
}

function allFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? allFiles(p) : [p];
  });
}

describe('the site build', () => {
  it('has the lab, the embed page and the sample course page, with relative URLs only', () => {
    for (const page of ['index.html', 'embed.html', 'course.html', 'examples/course-page.html', 'examples/course-tasks.html']) {
      const text = readFileSync(join(outDir, page), 'utf8');
      const urls = [...text.matchAll(/\b(?:src|href)\s*=\s*"([^"]+)"/g)].map((m) => m[1]);
      expect(urls.length, page).toBeGreaterThan(0);
      for (const u of urls) {
        expect(u, `${page}: ${u}`).not.toMatch(/^(\/|[a-z]+:\/\/)/i);
        const path = u.split('#')[0];
        if (path) expect(existsSync(resolve(dirname(join(outDir, page)), path)), `${page}: ${u} exists`).toBe(true);
      }
    }
    for (const f of allFiles(outDir).filter((x) => /\.(js|css|html)$/.test(x))) {
      const text = readFileSync(f, 'utf8');
      expect(text, relative(outDir, f)).not.toMatch(/https?:\/\/(?!www\.w3\.org|127\.0\.0\.1)[a-z0-9.-]+\.[a-z]{2,}\/[^\s"'`)]*\.(js|css|woff2?|ttf)\b/i);
    }
  });

  it('every url() of every stylesheet is relative and points into dist/', () => {
    const sheets = allFiles(outDir).filter((f) => f.endsWith('.css'));
    expect(sheets.map((f) => relative(outDir, f))).toEqual(expect.arrayContaining(['lib/style.css', 'lib/katex/katex.min.css']));
    const fonts: Record<string, number> = {};
    for (const sheet of sheets) {
      for (const m of readFileSync(sheet, 'utf8').matchAll(/url\(\s*["']?([^"')]+)["']?\s*\)/g)) {
        const u = m[1];
        if (u.startsWith('data:')) continue;
        expect(u, `${relative(outDir, sheet)}: ${u}`).not.toMatch(/^(\/|[a-z]+:)/i);
        expect(existsSync(resolve(dirname(sheet), u.split(/[?#]/)[0])), `${relative(outDir, sheet)}: ${u}`).toBe(true);
        if (/KaTeX_.*\.woff2$/.test(u)) fonts[relative(outDir, sheet)] = (fonts[relative(outDir, sheet)] ?? 0) + 1;
      }
    }
    // The library's KaTeX sheet names its 20 faces as files next to it (the site's build inlines the smallest).
    expect(fonts['lib/katex/katex.min.css']).toBe(20);
  });
});

describe('the library build (dist/lib)', () => {
  it('has the ES modules, the stylesheets and the types', () => {
    for (const f of ['index.js', 'element.js', 'core.js', 'tasks.js', 'exact.js', 'style.css', 'katex/katex.min.css', 'package.json', 'index.d.ts', 'element.d.ts', 'core.d.ts', 'tasks.d.ts', 'exact.d.ts']) {
      expect(existsSync(join(lib, f)), f).toBe(true);
    }
    expect(readFileSync(join(lib, 'index.js'), 'utf8')).toMatch(/export\s*\{[^}]*\bmount\b/);
    // One stylesheet to link or import: the shell's, starting with KaTeX's (fonts next to it).
    expect(readFileSync(join(lib, 'style.css'), 'utf8')).toMatch(/^@import "\.\/katex\/katex\.min\.css";\n\S/);
  });

  it('index.js defines nothing on import; element.js defines <vector-lab> and exports the same', () => {
    const index = readFileSync(join(lib, 'index.js'), 'utf8');
    const element = readFileSync(join(lib, 'element.js'), 'utf8');
    // index.js only re-exports the shared chunk, next to it (no statement runs); element.js calls
    // defineVectorLab once at its top level (the browser tests check what each does).
    expect(index).toMatch(/^export\s*\{[^}]*\bmount\b[^}]*\}\s*from\s*"\.\/[^"/]+\.js";?\s*$/);
    expect(element).toMatch(/export\s*\{[^}]*\bdefineVectorLab\b[^}]*\bmount\b/);
    expect(element.match(/(?:^|[;}])\s*\w+\(\);/g)).toHaveLength(1);
  });

  it('core.js is the math alone: one file, no three.js, no DOM, no demo, no top-level await; its size', () => {
    const graph = moduleGraph(join(lib, 'core.js')).files;
    // One file: no chunk shared with the other entries (vite.config.ts, libCoreAlone).
    expect(graph.map((f) => relative(lib, f))).toEqual(['core.js']);
    const text = readFileSync(join(lib, 'core.js'), 'utf8');
    // Markers of three.js (REVISION global, class names in its warnings), of the shell, of the
    // task checker and the demos (which tasks.js carries), and of a top-level await.
    expect(text).not.toMatch(/__THREE__|THREE\.|WebGL|three\.module|lil-gui|katex/i);
    expect(text).not.toMatch(/\bdocument\.|\bwindow\./);
    expect(text).not.toMatch(/\bawait\b|checkTask|builtInTasks|ray-sphere|readouts/);
    // The markers are real: the full library and tasks.js have them.
    const library = moduleGraph(join(lib, 'index.js'), false).files;
    expect(library.map((f) => readFileSync(f, 'utf8')).join('\n')).toMatch(/__THREE__/);
    const tasks = moduleGraph(join(lib, 'tasks.js')).files.map((f) => readFileSync(f, 'utf8')).join('\n');
    expect(tasks).toMatch(/\bawait\b/);
    expect(tasks).toMatch(/ray-sphere/);
    expect(tasks).not.toMatch(/__THREE__|WebGL|\bdocument\.|\bwindow\./);
    // The size the bench prints (npm run bench -- size), measured the same way.
    const core = entrySize(lib, 'core.js');
    const checker = entrySize(lib, 'tasks.js');
    const index = gz(library);
    console.log(`dist/lib/core.js: ${(core.min / 1024).toFixed(1)} kB min, ${(core.gzip / 1024).toFixed(1)} kB gzip; `
      + `dist/lib/tasks.js (+ ${checker.files.length - 1} chunks): ${(checker.min / 1024).toFixed(1)} kB min, ${(checker.gzip / 1024).toFixed(1)} kB gzip; `
      + `dist/lib/index.js (+ ${library.length - 1} chunks, KaTeX loaded later): ${(index.min / 1024).toFixed(0)} kB min, ${(index.gzip / 1024).toFixed(0)} kB gzip`);
    // The goal is 12 KB (CORE_GZIP_GOAL_BYTES), which `npm run bench -- size` reports as met or
    // not; the core is at 16.2 KB (every public function kept; its code alone is 13.5 KB, its
    // messages 3 KB), so this bound only catches growth.
    expect(core.gzip).toBeLessThanOrEqual(CORE_GZIP_GOAL_BYTES + 4.75 * 1024);
  });

  it('core.js and tasks.js run in Node on their own', async () => {
    const core = await import(pathToFileURL(join(lib, 'core.js')).href);
    expect(core.cross([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    const hit = core.intersectRaySphere({ origin: [0, 0, 0], direction: [0, 0, 2] }, { center: [0, 0, 10], radius: 1 });
    expect(hit.kind).toBe('hit');
    expect(hit.t).toBeCloseTo(4.5, 12);
    expect(core.checkTask).toBeUndefined();
    // The task checkers, for a server re-checking a submitted state or construction.
    const tasks = await import(pathToFileURL(join(lib, 'tasks.js')).href);
    expect(Object.keys(tasks).sort()).toEqual([
      'CONSTRUCT_TASKS', 'buildXapiStatement', 'builtInConstructTask', 'builtInTasks', 'checkConstructionTask', 'checkTask',
      'constructTaskSolution', 'constructTaskStart', 'parseConstructTaskSpec', 'parseTaskSpec',
    ]);
    expect(tasks.checkTask('graze', 'ray-sphere', { v: [0, -2, 0] })).toMatchObject({ passed: true, score: 1, maxScore: 1 });
    expect(tasks.checkTask('graze', 'ray-sphere', { v: [2, 0, 0] }).passed).toBe(false);
    expect(tasks.parseTaskSpec({ id: 'x', prompt: 'p', goals: [{ readout: 'nope', min: 0 }] }, 'ray-sphere').kind).toBe('invalid');
    // lib/ says it holds ES modules, whatever project it is copied into.
    expect(JSON.parse(readFileSync(join(lib, 'package.json'), 'utf8'))).toEqual({ type: 'module' });
  });

  it('the .d.ts are self-contained (no three.js types) and type-check a consumer', () => {
    const dts = allFiles(lib).filter((f) => f.endsWith('.d.ts'));
    expect(dts.map((f) => relative(lib, f))).toEqual(expect.arrayContaining(['index.d.ts', 'element.d.ts', 'core.d.ts', 'tasks.d.ts', 'types/lib/index.d.ts', 'types/lib/types.d.ts', 'types/core/index.d.ts', 'types/lib/tasks.d.ts', 'types/surfaces/define-element.d.ts']));
    for (const f of dts) {
      const text = readFileSync(f, 'utf8').replace(/\/\*\*[\s\S]*?\*\//g, ''); // not the TSDoc's examples
      expect(text, relative(lib, f)).not.toMatch(/from\s+['"](three|lil-gui|katex)/);
      // Every relative import names its file (.js), as "nodenext" resolution needs.
      for (const m of text.matchAll(/(?:from\s+|import\(\s*)['"](\.[^'"]+)['"]/g)) {
        expect(m[1], relative(lib, f)).toMatch(/\.js$/);
        expect(existsSync(resolve(dirname(f), m[1].replace(/\.js$/, '.d.ts'))), `${relative(lib, f)}: ${m[1]}`).toBe(true);
      }
    }
    const dir = join(outDir, '..', 'consumer');
    rmSync(dir, { recursive: true, force: true });
    mkdirSync(dir, { recursive: true });
    const libPath = relative(dir, lib).split('\\').join('/');
    writeFileSync(join(dir, 'consumer.ts'), `
import { mount, demos, defineVectorLab, type VectorLabInstance, type MountOptions, type ChangeDetail, type VectorLabElement } from '${libPath}/index.js';
import { cross, intersectRaySphere, type Vec3 } from '${libPath}/core.js';
import { checkTask, type TaskResult, type TaskSpec } from '${libPath}/tasks.js';
const options: MountOptions = { demo: 'ray-sphere', state: { r: 2 }, panel: 'none', controls: 'none', readonly: true, camera: '4,3,6,0,0,0' };
const lab: VectorLabInstance = mount(document.body, options);
const off: () => void = lab.on('change', (e: ChangeDetail) => { const s = e.state?.r; void s; });
off();
const r = lab.setState({ r: 3 });
const names: readonly string[] = r.applied;
const v: Vec3 = cross([1, 0, 0], [0, 1, 0]);
const hit = intersectRaySphere({ origin: [0, 0, 0], direction: [0, 0, 1] }, { center: [0, 0, 5], radius: 1 });
if (hit.kind === 'hit') { const t: number = hit.t; void t; }
const ids: string[] = demos.map((d) => d.id);
const Element = defineVectorLab('my-lab');
if (Element) { const made: VectorLabElement = new Element(); void made.instance; }
const tag: VectorLabElement | null = document.querySelector('vector-lab');
const shown: string | null = tag?.getState() ? 'demo' : null;
void shown;
// @ts-expect-error: unknown option values are type errors
mount(document.body, { demo: 'x', panel: 'sometimes' });
lab.destroy();
const spec: TaskSpec = { id: 'graze', prompt: 'Graze the sphere.', goals: [{ readout: 'Δ', equals: 0, tol: 0.5 }], lock: ['P0'] };
const checked: TaskResult = checkTask(spec, 'ray-sphere', { v: [0, -2, 0] });
const passed: boolean = checked.passed && checked.goals.every((g) => g.passed);
void names; void v; void ids; void passed;
`);
    writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({
      compilerOptions: {
        target: 'ES2022', module: 'ESNext', moduleResolution: 'bundler', lib: ['ES2022', 'DOM'], strict: true,
        noEmit: true, skipLibCheck: false, types: [],
      },
      files: ['consumer.ts'],
    }));
    const tsc = join(repo, 'node_modules/typescript/bin/tsc');
    let out = '';
    try {
      execFileSync(process.execPath, [tsc, '-p', join(dir, 'tsconfig.json')], { encoding: 'utf8', stdio: 'pipe' });
    } catch (e) {
      out = String((e as { stdout?: string }).stdout ?? e);
    }
    expect(out).toBe('');
  });
});
