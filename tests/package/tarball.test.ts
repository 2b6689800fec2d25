// The npm package, used the way a course site uses it. `npm pack` of package.json, README.md and
// the build (global-setup's dist/, the same three builds as `npm run build`), then
// `npm install <tarball>` into a fresh project in the OS's temp folder — outside this repository,
// with no path back to its sources (three.js, lil-gui and KaTeX come from the npm cache or the
// registry, as for any user) — and there:
// 1. the tarball holds dist/ (lab, embed page, copied-folder lib/, the npm build npm/,
//    LICENSE.txt), package.json and README.md, nothing else; every `exports` target exists; the
//    built `./core`, `./tasks` and `./exact` import no package at all, `.` imports three.js,
//    lil-gui and KaTeX without bundling them;
// 2. Node 20 runs the README's "Using the core from Node" snippet verbatim (both `./core` and
//    `./tasks`) and prints what its comments say; the library and the element entries import in
//    Node (server-side rendering); the package's command (`bin`) packs the shipped example course;
// 3. tsc --noEmit type-checks a site's code (mount, the element, the core, the tasks;
//    "bundler") and a Node file (the core and the tasks, "nodenext", no DOM types);
// 4. a Vite app whose main.js is the README's bundler snippet builds (the repo's vite, invoked
//    by path, the temp project as root) with one copy of three.js shared with the site's own
//    code, and the package's static folder (embed.html and all it loads) copied into it by the
//    README's script; a build that imports `cross` from `./core` holds the core's two modules
//    and nothing else;
// 5. served and opened in Chromium: mount's demo (readouts as the core computes them, KaTeX
//    typeset in its fonts) and a <vector-lab> tag, no console error; a page that imports the
//    library without defineVectorLab() has no <vector-lab>. (embed.html itself is the build's,
//    which tests/e2e/embed*.test.ts open in Chromium.)
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { VectorLabElementApi } from '../../src/surfaces/element';
import { defaultState } from '../../src/shell/state/state';
import { demos } from '../../src/demos/registry';
import type { DemoState } from '../../src/demos/types';
import type { VectorLabElement } from '../../src/surfaces/types';
import { formatReadout } from '../../src/shell/panel/format';
import { idleAll, openPage, type EmbedEnv, type OpenPage } from '../e2e/embed-harness';
import { outDir } from '../e2e/global-setup';
import { launch } from '../e2e/harness';
import { moduleGraph } from '../e2e/module-graph';
import { decodePng, pixelStats } from '../e2e/png';
import { serveStatic, type StaticServer } from '../e2e/static-server';

// Compile time (npm run typecheck): the element class's methods are the public element type's.
const elementApiIsPublic = (api: VectorLabElementApi): Omit<VectorLabElement, keyof HTMLElement> => api;
void elementApiIsPublic;

const repo = resolve(import.meta.dirname, '..', '..');
const readme = readFileSync(join(repo, 'README.md'), 'utf8');
const pkg = JSON.parse(readFileSync(join(repo, 'package.json'), 'utf8')) as {
  name: string; version: string; exports: Record<string, string | Record<string, string>>; dependencies: Record<string, string>;
};
const run = promisify(execFile);
const BACKGROUND = [0xf8, 0xfa, 0xfc] as const;
const timings: string[] = [];

/**
 * The environment of a user's shell: none of the variables `npm test` sets for this package
 * (its lifecycle, its package.json, its folder) nor vitest's, no PATH into this repository.
 * npm's own settings (npm_config_cache, _registry…) stay, as a CI may set them.
 */
function userEnv(extra: Record<string, string> = {}): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) {
    if (/^(npm_(lifecycle_|package_|command$|execpath$|node_execpath$|config_local_prefix$)|vitest|init_cwd$|node_env$|test$)/i.test(k)) continue;
    env[k] = v;
  }
  env.PATH = (process.env.PATH ?? '').split(delimiter).filter((p) => p && !resolve(p).startsWith(repo)).join(delimiter);
  return { ...env, ...extra };
}

/** Runs a command (timed, for the report); its output, or an error with both streams. */
async function sh(what: string, cmd: string, args: string[], cwd: string, env = userEnv()): Promise<string> {
  const t0 = performance.now();
  try {
    const { stdout } = await run(cmd, args, { cwd, env, encoding: 'utf8', maxBuffer: 64 << 20 });
    return stdout;
  } catch (e) {
    const x = e as { stdout?: string; stderr?: string; message: string };
    throw new Error(`${what}: ${cmd} ${args.join(' ')} (in ${cwd}) failed: ${x.message}\n${x.stdout ?? ''}\n${x.stderr ?? ''}`);
  } finally {
    timings.push(`${what} ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  }
}

/** The ```lang blocks of the README section titled `title` (up to the next "## "). */
function readmeBlocks(title: string, lang: string): string[] {
  const start = readme.indexOf(`\n## ${title}`);
  expect(start, `README section "${title}"`).toBeGreaterThan(0);
  const end = readme.indexOf('\n## ', start + 1);
  const section = readme.slice(start, end < 0 ? undefined : end);
  return [...section.matchAll(new RegExp('```' + lang + '\\n([\\s\\S]*?)```', 'g'))].map((m) => m[1]);
}

function onlyBlock(blocks: string[], marker: string): string {
  const found = blocks.filter((b) => b.includes(marker));
  expect(found, `one README block with ${marker}`).toHaveLength(1);
  return found[0];
}

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? files(p) : [p];
  });
}

const node = process.execPath;
const vite = join(repo, 'node_modules/vite/bin/vite.js');
const tsc = join(repo, 'node_modules/typescript/bin/tsc');

let tmp = '';
let site = '';
let installed = '';
let packed: { filename: string; size: number; unpackedSize: number; files: { path: string }[] };

beforeAll(async () => {
  const t0 = performance.now();
  tmp = mkdtempSync(join(tmpdir(), 'vgl-package-'));
  // The package folder as `npm publish` sees it after `prepack` (npm run build): the build is
  // global-setup's, made by the same vite.config.ts.
  const stage = join(tmp, 'stage');
  mkdirSync(stage);
  for (const f of ['package.json', 'README.md']) cpSync(join(repo, f), join(stage, f));
  cpSync(outDir, join(stage, 'dist'), { recursive: true });
  // Decoys: what a clone also has, which `files` must leave out.
  for (const f of ['src/lib', 'tests/package', 'index.html', 'tsconfig.json', 'vite.config.ts']) cpSync(join(repo, f), join(stage, f), { recursive: true });
  const out = await sh('npm pack', 'npm', ['pack', '--ignore-scripts', '--json', '--pack-destination', tmp], stage);
  packed = JSON.parse(out)[0];
  rmSync(stage, { recursive: true });

  site = join(tmp, 'site');
  mkdirSync(site);
  writeFileSync(join(site, 'package.json'), JSON.stringify({ name: 'course-site', private: true, type: 'module' }, null, 2));
  await sh('npm install', 'npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--loglevel=error', join(tmp, packed.filename)], site);
  installed = join(site, 'node_modules', pkg.name);
  timings.push(`set-up (pack + install) ${((performance.now() - t0) / 1000).toFixed(1)} s`);
});

afterAll(() => {
  console.log(`tarball ${(packed?.size / 1024 / 1024).toFixed(2)} MB (${(packed?.unpackedSize / 1024 / 1024).toFixed(1)} MB unpacked, ${packed?.files.length} files); ${timings.join(', ')}`);
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

describe('the packed tarball', () => {
  it('holds dist/, package.json and README.md only (no sources, no tests); every export exists; licence texts', () => {
    const paths = packed.files.map((f) => f.path);
    expect(packed.filename).toBe(`${pkg.name}-${pkg.version}.tgz`);
    expect(paths.filter((p) => !p.startsWith('dist/')).sort()).toEqual(['README.md', 'package.json']);
    expect(paths).toEqual(expect.arrayContaining([
      'dist/index.html', 'dist/embed.html', 'dist/examples/course-page.html', 'dist/LICENSE.txt',
      'dist/lib/index.js', 'dist/lib/element.js', 'dist/lib/core.js', 'dist/lib/tasks.js', 'dist/lib/style.css', 'dist/lib/katex/katex.min.css',
      'dist/lib/package.json', 'dist/npm/index.js', 'dist/npm/element.js', 'dist/npm/core.js', 'dist/npm/tasks.js', 'dist/npm/exact.js',
      'dist/lib/index.d.ts', 'dist/lib/core.d.ts', 'dist/lib/tasks.d.ts',
    ]));
    expect(paths.filter((p) => /(^|\/)(src|tests)\/|\.ts$/.test(p) && !p.endsWith('.d.ts'))).toEqual([]);

    // Every target of the exports map, in the installed package.
    expect(Object.keys(pkg.exports)).toEqual(['.', './element', './core', './tasks', './exact', './construct', './style.css', './embed', './embed/*', './package.json']);
    const targets = Object.values(pkg.exports).flatMap((t) => (typeof t === 'string' ? [t] : Object.values(t)));
    for (const t of targets) {
      const path = join(installed, t.replace('/*', ''));
      expect(existsSync(path), t).toBe(true);
    }
    // The licence travels with the copied folder, with the texts of what lib/ and assets/ bundle.
    const license = readFileSync(join(installed, 'dist/LICENSE.txt'), 'utf8').replace(/\s+/g, ' ');
    expect(license).toContain('MIT License Copyright (c) 2026 the Vector Geometry Lab authors');
    for (const dep of Object.keys(pkg.dependencies)) {
      const file = readdirSync(join(repo, 'node_modules', dep)).find((f) => /^licen[cs]e/i.test(f))!;
      expect(license, `${dep}'s licence`).toContain(readFileSync(join(repo, 'node_modules', dep, file), 'utf8').replace(/\s+/g, ' ').trim());
    }
  });

  it('./core, ./tasks and ./exact import no package at all; `.` imports three.js, lil-gui and KaTeX, bundling none', () => {
    const npm = join(installed, 'dist/npm');
    for (const entry of ['core.js', 'tasks.js', 'exact.js']) {
      const graph = moduleGraph(join(npm, entry));
      expect(graph.packages, entry).toEqual([]);
      expect(graph.files.map((f) => relative(npm, f)).filter((f) => /^(scene|ui|app)\//.test(f)), entry).toEqual([]);
      const text = graph.files.map((f) => readFileSync(f, 'utf8')).join('\n');
      expect(text, entry).not.toMatch(/__THREE__|WebGL|\bdocument\.|\bwindow\./);
    }
    for (const entry of ['index.js', 'element.js']) {
      const graph = moduleGraph(join(npm, entry));
      expect(new Set(graph.packages.map((p) => p.split('/')[0])), entry).toEqual(new Set(['three', 'lil-gui', 'katex']));
      const text = graph.files.map((f) => readFileSync(f, 'utf8')).join('\n');
      expect(text, entry).not.toMatch(/__THREE__|Multiple instances of Three/);
    }
    // The markers are real: three.js carries them.
    expect(readFileSync(join(site, 'node_modules/three/build/three.core.js'), 'utf8')).toMatch(/__THREE__/);
  });
});

describe('in Node 20', () => {
  it('the README\'s core snippet (./core and ./tasks) runs verbatim and prints what its comments say', async () => {
    const snippet = onlyBlock(readmeBlocks('Using the core from Node', 'js'), `from '${pkg.name}/core'`);
    expect(snippet).toContain(`from '${pkg.name}/tasks'`);
    writeFileSync(join(site, 'geometry.mjs'), snippet);
    const printed = (await sh('node geometry.mjs', node, ['geometry.mjs'], site)).trimEnd().split('\n');
    const promised = [...snippet.matchAll(/^console\.log\(.*\);\s*\/\/ (.*)$/gm)].map((m) => m[1].trim());
    expect(promised.length).toBeGreaterThanOrEqual(4);
    expect(printed).toEqual(promised);
    expect(promised).toContain('hit 4.5 [ 0, 0, 9 ] { t: 5.5, point: [ 0, 0, 11 ] }');
  });

  it('the library and the element entry import on a server (SSR): nothing defined, nothing thrown', async () => {
    writeFileSync(join(site, 'ssr.mjs'), `
      const lib = await import('${pkg.name}');
      const el = await import('${pkg.name}/element');
      console.log(JSON.stringify({
        lib: Object.keys(lib).sort(), element: Object.keys(el).sort(),
        define: lib.defineVectorLab() ?? null, demos: lib.demos.length, same: lib.mount === el.mount,
      }));
    `);
    const r = JSON.parse(await sh('node ssr.mjs', node, ['ssr.mjs'], site));
    expect(r).toEqual({ lib: ['defineVectorLab', 'demos', 'mount'], element: ['defineVectorLab', 'demos', 'mount'], define: null, demos: demos.length, same: true });
  });

  it('the installed `bin` packs the shipped example course for an LMS (npx vector-geometry-lab pack)', async () => {
    const example = `node_modules/${pkg.name}/dist/courses/vector-geometry-basics.json`;
    const out = await sh('npx vector-geometry-lab pack', 'npx', ['--no-install', 'vector-geometry-lab', 'pack', example, '--format', 'cmi5', '-o', 'example-cmi5.zip'], site);
    expect(out).toContain('10 steps, 9 tasks, as a cmi5 package');
    expect(statSync(join(site, 'example-cmi5.zip')).size).toBeGreaterThan(100_000);
  });
});

describe('TypeScript', () => {
  it('tsc --noEmit type-checks a site\'s code (bundler) and a Node file (nodenext, no DOM)', async () => {
    writeFileSync(join(site, 'app.ts'), `
import { mount, defineVectorLab, demos, type MountOptions, type VectorLabInstance, type ChangeDetail, type VectorLabElement, type VectorLabChangeEvent } from '${pkg.name}';
import '${pkg.name}/element';
import { cross, intersectRaySphere, type Vec3, type RaySphereResult } from '${pkg.name}/core';
import { checkTask } from '${pkg.name}/tasks';
import '${pkg.name}/style.css';

const options: MountOptions = { demo: 'ray-sphere', state: { r: 2 }, panel: 'none', readonly: true };
const lab: VectorLabInstance = mount(document.getElementById('figure')!, options);
lab.on('change', (e: ChangeDetail) => void e.state?.r);
// @ts-expect-error: an unknown panel value is a type error
mount(document.body, { demo: 'x', panel: 'sometimes' });
const Element = defineVectorLab();
const made: VectorLabElement | undefined = Element ? new Element() : undefined;
const tag = document.querySelector('vector-lab');        // typed by HTMLElementTagNameMap
const created = document.createElement('vector-lab');
const state = tag?.getState() ?? created.instance?.getState();
tag?.addEventListener('change', (e) => console.log((e as VectorLabChangeEvent).detail.state));
const n: Vec3 = cross([1, 0, 0], [0, 1, 0]);
const hit: RaySphereResult = intersectRaySphere({ origin: [0, 0, 0], direction: [0, 0, 2] }, { center: [0, 0, 10], radius: 1 });
const t: number | null = hit.kind === 'hit' ? hit.t : null;
const passed: boolean = checkTask('graze', 'ray-sphere', { v: [0, -2, 0] }).passed;
const ids: string[] = demos.map((d) => d.id);
void made; void state; void n; void t; void passed; void ids;
`);
    writeFileSync(join(site, 'server.ts'), `
import { intersectRaySphere, type Vec3 } from '${pkg.name}/core';
import { checkTask, type TaskResult } from '${pkg.name}/tasks';
import { exactRaySphere } from '${pkg.name}/exact';

const origin: Vec3 = [0, 0, 0];
const hit = intersectRaySphere({ origin, direction: [0, 0, 2] }, { center: [0, 0, 10], radius: 1 });
export const t: number | string = hit.kind === 'hit' ? hit.t : \`\${hit.reason}: \${hit.message}\`;
const result: TaskResult = checkTask('graze', 'ray-sphere', { v: [0, -2, 0] });
export const feedback: string[] = result.goals.map((g) => g.message);
export const exact = exactRaySphere;
`);
    const common = { target: 'ES2022', strict: true, noEmit: true, skipLibCheck: false, types: [] };
    writeFileSync(join(site, 'tsconfig.app.json'), JSON.stringify({ compilerOptions: { ...common, module: 'ESNext', moduleResolution: 'bundler', lib: ['ES2022', 'DOM', 'DOM.Iterable'] }, files: ['app.ts'] }));
    writeFileSync(join(site, 'tsconfig.node.json'), JSON.stringify({ compilerOptions: { ...common, module: 'nodenext', moduleResolution: 'nodenext', lib: ['ES2022'] }, files: ['server.ts'] }));
    for (const config of ['tsconfig.app.json', 'tsconfig.node.json']) {
      expect(await sh(`tsc -p ${config}`, node, [tsc, '--noEmit', '-p', config], site), config).toBe('');
    }
  });
});

describe('a course site built with Vite', () => {
  let server: StaticServer;
  let browser: Browser;
  let env: EmbedEnv;
  const PREFIX = '/lesson/';

  beforeAll(async () => {
    // The README's script copies the package's static folder into public/ (served as vector-lab/).
    const copy = onlyBlock(readmeBlocks('Embed a demo in your course page', 'js'), `import.meta.resolve('${pkg.name}/embed')`);
    writeFileSync(join(site, 'copy-vector-lab.mjs'), copy);
    await sh('node copy-vector-lab.mjs', node, ['copy-vector-lab.mjs'], site);
    // main.js is the README's bundler snippet, verbatim; the site's own code uses three.js too.
    writeFileSync(join(site, 'main.js'), onlyBlock(readmeBlocks('Embed a demo in your course page', 'js'), `from '${pkg.name}'`));
    writeFileSync(join(site, 'site.js'), "import { REVISION } from 'three';\nwindow.siteThreeRevision = REVISION;\n");
    writeFileSync(join(site, 'bare.js'), `import { mount, demos } from '${pkg.name}';\nwindow.bare = { element: customElements.get('vector-lab') ?? null, demos: demos.length, mount: typeof mount, links: document.querySelectorAll('link[rel=stylesheet], style').length };\n`);
    const page = (body: string, script: string) => `<!doctype html>\n<html lang="en">\n<head><meta charset="utf-8"><title>Lesson 3</title><link rel="icon" href="data:,"></head>\n<body>\n${body}\n${script}\n</body>\n</html>\n`;
    writeFileSync(join(site, 'index.html'), page(`<h1>Rays and spheres</h1>
<div id="figure" style="height: 480px"></div>
<vector-lab id="element" demo="dot-product" panel="none" readonly></vector-lab>`,
    '<script type="module" src="./site.js"></script>\n<script type="module" src="./main.js"></script>'));
    writeFileSync(join(site, 'bare.html'), page('<p>mount only</p>', '<script type="module" src="./bare.js"></script>'));
    writeFileSync(join(site, 'vite.config.js'), `import { fileURLToPath } from 'node:url';
const at = (f) => fileURLToPath(new URL(f, import.meta.url));
export default { base: './', logLevel: 'warn', build: { chunkSizeWarningLimit: 2048, rolldownOptions: { input: { index: at('index.html'), bare: at('bare.html') } } } };
`);
    writeFileSync(join(site, 'core-only.js'), `import { cross } from '${pkg.name}/core';\nexport const z = cross([1, 0, 0], [0, 1, 0]);\n`);
    writeFileSync(join(site, 'core.config.js'), "export default { logLevel: 'warn', build: { outDir: 'dist-core', minify: false, lib: { entry: 'core-only.js', formats: ['es'], fileName: 'core-only' } } };\n");
    writeFileSync(join(site, 'tasks-only.js'), `import { checkTask } from '${pkg.name}/tasks';\nexport const passed = checkTask('graze', 'ray-sphere', { v: [0, -2, 0] }).passed;\n`);
    writeFileSync(join(site, 'tasks.config.js'), "export default { logLevel: 'warn', build: { outDir: 'dist-tasks', target: 'es2022', lib: { entry: 'tasks-only.js', formats: ['es'], fileName: 'tasks-only' } } };\n");
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('builds: one copy of three.js for the site and the lab; importing cross from ./core bundles the core\'s two modules only; ./tasks bundled checks tasks', async () => {
    const production = userEnv({ NODE_ENV: 'production' });
    await sh('vite build', node, [vite, 'build'], site, production);
    const assets = files(join(site, 'dist/assets'));
    const js = assets.filter((f) => f.endsWith('.js')).map((f) => readFileSync(f, 'utf8')).join('\n');
    expect(js.match(/Multiple instances of Three\.js/g)).toHaveLength(1);
    // KaTeX's fonts, named by the package's style.css, were emitted by the site's build.
    expect(assets.filter((f) => /KaTeX_Main-Regular.*\.woff2$/.test(f))).toHaveLength(1);
    // The static folder the README's script copied: embed.html and every file it loads.
    const embed = join(site, 'dist/vector-lab/embed.html');
    const refs = [...readFileSync(embed, 'utf8').matchAll(/\b(?:src|href)="(\.\/[^"#]+)"/g)].map((m) => m[1]);
    expect(refs.some((r) => r.endsWith('.js'))).toBe(true);
    for (const r of refs) {
      const file = resolve(join(site, 'dist/vector-lab'), r);
      expect(existsSync(file), r).toBe(true);
      if (r.endsWith('.js')) expect(moduleGraph(file).files.every((f) => existsSync(f)), r).toBe(true);
    }

    await sh('vite build (core only)', node, [vite, 'build', '--config', 'core.config.js'], site, production);
    const core = readFileSync(join(site, 'dist-core/core-only.js'), 'utf8');
    const modules = [...core.matchAll(/^\/\/ (node_modules\/\S+)$/gm)].map((m) => m[1]);
    expect(modules).toEqual([`node_modules/${pkg.name}/dist/npm/core/validate.js`, `node_modules/${pkg.name}/dist/npm/core/vectors.js`]);
    expect(core).toMatch(/function cross\(/);
    expect(core.length).toBeLessThan(8 * 1024);

    // ./tasks bundled by a site: its demos' registration and top-level await survive the
    // bundler's tree-shaking (package.json's sideEffects names it), so the bundle checks tasks.
    await sh('vite build (tasks only)', node, [vite, 'build', '--config', 'tasks.config.js'], site, production);
    const tasks = await import(pathToFileURL(join(site, 'dist-tasks/tasks-only.js')).href);
    expect(tasks.passed).toBe(true);
  });

  it('its page shows mount\'s demo and a <vector-lab>, with no console error; importing the library alone defines nothing', async () => {
    server = await serveStatic(join(site, 'dist'), PREFIX);
    browser = await launch();
    env = { browser, server, base: `${server.origin}${PREFIX}`, close: async () => undefined };
    const mark = (what: string) => timings.push(`${what} ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    const t0 = performance.now();
    const o: OpenPage = await openPage(env, `${env.base}index.html`);
    mark('page opened');
    const p: Page = o.page;
    await p.waitForFunction(() => document.querySelectorAll('#figure canvas.vgl-canvas, vector-lab canvas.vgl-canvas').length === 2);
    await idleAll(p);
    mark('demos drawn');
    await p.waitForFunction(() => document.querySelector('#figure .katex') !== null);
    await p.evaluate(() => document.fonts.ready);
    mark('page drawn');

    const demo = demos.find((d) => d.id === 'ray-sphere')!;
    const state = { ...defaultState(demo), r: 2 } as DemoState;
    const expected = demo.readouts(state, demo.compute(state));
    for (const name of ['t', 'Δ']) {
      expect(await p.$eval(`#figure .vgl-readouts tr[data-name="${name}"] td`, (td) => td.textContent), name).toBe(formatReadout(expected[name]));
    }
    const element = await p.$eval('#element', (e) => {
      const lab = e as HTMLElementTagNameMap['vector-lab'];
      return { demo: lab.instance?.demo, state: lab.getState(), height: lab.offsetHeight };
    });
    expect(element).toEqual({ demo: 'dot-product', state: JSON.parse(JSON.stringify(defaultState(demos.find((d) => d.id === 'dot-product')!))), height: 480 });
    for (const sel of ['#figure', '#element']) {
      // The canvas as shown (the lab keeps no drawing buffer to read back): a screenshot of it.
      const png = `data:image/png;base64,${(await p.locator(`${sel} canvas.vgl-canvas`).screenshot()).toString('base64')}`;
      const s = pixelStats(decodePng(Buffer.from(png.split(',')[1], 'base64')), BACKGROUND);
      expect(s.coloured, sel).toBeGreaterThan(800);
      expect(s.colours, sel).toBeGreaterThan(20);
    }
    // The stylesheet the site imported: the shell's rules, KaTeX's typeset in KaTeX's own fonts.
    expect(await p.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
    expect(server.requests.some((r) => r.startsWith(`${PREFIX}assets/KaTeX_`))).toBe(true);
    expect(await p.evaluate(() => (window as unknown as { siteThreeRevision: string }).siteThreeRevision)).toBe(readFileSync(join(site, 'node_modules/three/package.json'), 'utf8').match(/"version": "0\.(\d+)/)![1]);
    expect(o.console.problems()).toEqual([]);
    expect(o.foreign).toEqual([]);

    const bare = await openPage(env, `${env.base}bare.html`);
    await bare.page.waitForFunction(() => 'bare' in window);
    expect(await bare.page.evaluate(() => (window as unknown as { bare: unknown }).bare)).toEqual({ element: null, demos: demos.length, mount: 'function', links: 0 });
    expect(bare.console.problems()).toEqual([]);
  });
});
