import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import type { Plugin, UserConfig } from 'vite';
import { defineConfig, type ViteUserConfig } from 'vitest/config';

const root = import.meta.dirname;

/**
 * `npm run build` runs three builds into dist/, all with a relative base so that dist/ works from
 * any folder of any static host, and offline (every script, style and font is inside dist/):
 *
 * 1. the site (default mode): the lab (index.html) and the embed page (embed.html), plus public/
 *    (the sample course page in examples/, LICENSE.txt);
 * 2. `--mode lib`: the self-contained library in dist/lib/ (the copied-folder way: three.js,
 *    lil-gui and KaTeX bundled) — index.js (mount, defineVectorLab; no side effect), element.js
 *    (defines <vector-lab> on import), core.js (the math core alone: src/lib/core.ts), tasks.js
 *    (the task checker, with every demo's declaration, no three.js: src/lib/tasks.ts), exact.js
 *    (the exact BigInt reference, src/core/exact), style.css (the shell's CSS, @importing
 *    KaTeX's katex/katex.min.css, its fonts in katex/fonts/; index.js links it), the .d.ts
 *    types (tsc, see libTypes()), which the npm package uses too, and a package.json saying
 *    `"type": "module"` (libModulePackage()), so that Node reads lib/*.js as ES modules inside
 *    any project, CommonJS ones included;
 * 3. `--mode npm`: the same six entries in dist/npm/ for the npm package's `exports` (see
 *    package.json): three.js, lil-gui and KaTeX stay imports, so that a site's bundler keeps one
 *    copy of each; not minified (the site's bundler minifies); no CSS (the package's
 *    `./style.css` is dist/lib/style.css);
 * 4. `--mode course`: the course player (course.html) into the same dist/, after the site — a
 *    build of its own, so that its modules (the library's mount, every demo, KaTeX) do not change
 *    how the lab's and the embed page's first chunks are split; it writes dist/course-files.json;
 * 5. `--mode cli`: the package's command (`npx vector-geometry-lab pack …`, package.json's
 *    `bin`) in dist/cli/, for Node 20: it packs a course with the site's files of dist/ (the
 *    course player, course.html, listed in dist/course-files.json by the site build).
 */
export default defineConfig(({ mode }) => {
  if (mode === 'lib' || mode === 'npm') return libConfig(mode);
  if (mode === 'course') return courseConfig();
  return mode === 'cli' ? cliConfig() : appConfig;
});

/**
 * Workers for the Node projects (core, shell): one per core. vitest's default leaves one core
 * free (cores − 1), which is a single worker on a 2-core machine: there most of those projects'
 * time is each file's module loading, one file after another (measured on 2 cores: ~160 s with
 * one worker, ~70 s with two). The e2e project stays one file at a time (fileParallelism), after
 * these two.
 */
const UNIT_WORKERS = Math.max(1, availableParallelism());

const appConfig: ViteUserConfig = {
  base: './',
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1024,
    // Every browser the lab supports preloads modules itself: no polyfill in the first chunk.
    modulePreload: { polyfill: false },
    rolldownOptions: {
      input: { index: resolve(root, 'index.html'), embed: resolve(root, 'embed.html') },
      output: {
        // The small modules every deep link loads (the lab and every demo use them) in one chunk
        // instead of five tiny ones: fewer requests, and each chunk's import / export lines and
        // gzip overhead once (issue 7: about 0.4 KB of a deep link's first frame).
        codeSplitting: {
          includeDependenciesRecursively: false,
          groups: [{ name: 'shared', test: /src[\\/](core[\\/]tolerance|demos[\\/](types|format|state|load)|tasks[\\/]demo-lookup)\.ts$/ }],
        },
      },
    },
  },
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'core',
          include: ['tests/util/**/*.test.ts', 'tests/core/**/*.test.ts', 'tests/trace/**/*.test.ts', 'tests/demos/**/*.test.ts', 'tests/tasks/**/*.test.ts', 'tests/construct/**/*.test.ts', 'tests/lens/**/*.test.ts', 'tests/course/**/*.test.ts', 'tests/architecture/**/*.test.ts', 'tests/bench/**/*.test.ts'],
          environment: 'node',
          maxWorkers: UNIT_WORKERS,
        },
      },
      {
        extends: true,
        test: {
          // The shell's pure parts (drag math, display mapping, URL state, validation) in Node.
          name: 'shell',
          include: ['tests/scene/**/*.test.ts', 'tests/shell/**/*.test.ts', 'tests/features/**/*.test.ts', 'tests/surfaces/**/*.test.ts'],
          environment: 'node',
          maxWorkers: UNIT_WORKERS,
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          exclude: ['**/*.release.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 120_000,
          hookTimeout: 180_000,
          fileParallelism: false,
        },
      },
      {
        extends: true,
        test: {
          // Slow release checks (npm run test:release, also run by .ci/run): the packed tarball
          // installed in a fresh project, the 40-cycle memory check.
          name: 'release',
          include: ['tests/e2e/**/*.release.test.ts', 'tests/package/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 300_000,
          hookTimeout: 300_000,
          fileParallelism: false,
        },
      },
    ],
  },
};

/**
 * Writes dist/course-files.json after the site build (its shape: src/course/package/site-files.ts):
 * course.html and every file it loads, which the CLI and the player's "Download for your LMS"
 * zip with a course.
 */
function courseFileList(): Plugin {
  let outDir = '';
  return {
    name: 'vector-lab-course-files',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      const all = listFiles(outDir).map((f) => relative(outDir, f).split('\\').join('/'));
      const read = (p: string) => (existsSync(join(outDir, p)) ? readFileSync(join(outDir, p), 'utf8') : null);
      const files = siteClosure(['course.html', 'favicon.svg', 'LICENSE.txt'], all, read);
      if (!files.includes('course.html')) throw new Error('course files: the build has no course.html');
      writeFileSync(join(outDir, 'course-files.json'), `${JSON.stringify({ format: 'vector-geometry-lab-course-files', version: 1, files }, null, 1)}\n`);
    },
  };
}

/** The course player's build: the site's settings, course.html as the only page, added to dist/ (see the top). */
function courseConfig(): UserConfig {
  const build = appConfig.build!;
  return {
    base: './',
    publicDir: false,
    build: {
      ...build,
      emptyOutDir: false,
      rolldownOptions: { ...build.rolldownOptions, input: { course: resolve(root, 'course.html') } },
    },
    plugins: [courseFileList()],
  };
}

/**
 * The files reachable from `roots` (paths relative to the site's folder): each HTML, JS, CSS or
 * SVG file's mentions of an asset's file name (assets/ holds the build's hashed files: scripts,
 * lazy chunks, workers, styles, KaTeX's fonts) add that asset. Roots first, then in order found.
 */
function siteClosure(roots: readonly string[], all: readonly string[], read: (path: string) => string | null): string[] {
  const assets = new Map(all.filter((p) => /^assets\/[^/]+$/.test(p)).map((p) => [p.slice('assets/'.length), p] as const));
  const found = new Set(roots.filter((r) => all.includes(r)));
  const todo = [...found];
  while (todo.length) {
    const path = todo.shift()!;
    const text = /\.(html|js|mjs|css|svg)$/.test(path) ? read(path) : null;
    for (const m of text?.matchAll(/[\w.-]+\.(?:js|mjs|css|woff2?|ttf|otf|svg|png|jpe?g|gif|webp|wasm|json)\b/g) ?? []) {
      const hit = assets.get(m[0]);
      if (hit && !found.has(hit)) {
        found.add(hit);
        todo.push(hit);
      }
    }
  }
  return [...found];
}

/**
 * The CLI (src/course/cli/main.ts → dist/cli/vector-geometry-lab.js): an ES module for Node 20
 * with a shebang; Node's modules and KaTeX (a dependency of the package) stay imports, the rest
 * (the course parser, the demos' declarations, the task checker, fflate) is bundled.
 */
function cliConfig(): UserConfig {
  return {
    publicDir: false,
    build: {
      target: 'node20',
      outDir: 'dist/cli',
      emptyOutDir: true,
      minify: false,
      ssr: resolve(root, 'src/course/cli/main.ts'),
      rolldownOptions: {
        external: (id: string) => id.startsWith('node:') || /^katex(\/|$)/.test(id),
        output: {
          entryFileNames: 'vector-geometry-lab.js',
          chunkFileNames: 'chunks/[name]-[hash].js',
          banner: '#!/usr/bin/env node',
          format: 'es',
        },
      },
    },
    ssr: { noExternal: true, external: ['katex'] },
  };
}

/** The library's entries (the npm package's `.`, `./element`, `./core`, `./tasks`, `./exact`, `./construct`). */
const LIB_ENTRIES = {
  index: resolve(root, 'src/lib/index.ts'),
  element: resolve(root, 'src/lib/element.ts'),
  core: resolve(root, 'src/lib/core.ts'),
  tasks: resolve(root, 'src/lib/tasks.ts'),
  exact: resolve(root, 'src/core/exact/index.ts'),
  construct: resolve(root, 'src/lib/construct.ts'),
};

/**
 * The copied folder's entries built together (their shared modules in shared chunks): all but
 * core.js, which libCoreAlone() builds on its own.
 */
const { core: CORE_ENTRY, ...LIB_SHARED_ENTRIES } = LIB_ENTRIES;

/** The packages the npm build leaves as imports (and the package lists as dependencies). */
const NPM_EXTERNAL = /^(three|lil-gui|katex)(\/|$)/;

function libConfig(flavour: 'lib' | 'npm'): UserConfig {
  const selfContained = flavour === 'lib';
  return {
    base: './',
    publicDir: false,
    build: {
      target: 'es2022',
      outDir: selfContained ? 'dist/lib' : 'dist/npm',
      emptyOutDir: true,
      minify: selfContained,
      chunkSizeWarningLimit: 1024,
      // One stylesheet (shell + KaTeX, fonts as files next to it) that index.js links.
      cssCodeSplit: false,
      lib: {
        entry: selfContained ? LIB_SHARED_ENTRIES : LIB_ENTRIES,
        formats: ['es'],
        fileName: (_format: string, entry: string) => `${entry}.js`,
        cssFileName: 'style',
      },
      rolldownOptions: {
        // KaTeX's CSS import is the no-op module of libKatexCss(), never an import left to the site.
        external: selfContained ? [] : (id: string) => NPM_EXTERNAL.test(id) && !id.endsWith('.css'),
        output: {
          // The copied folder is fully minified: it is loaded as is by course pages, not
          // re-bundled (vite's library mode keeps the whitespace of ES output by default).
          minify: selfContained,
          // The npm build keeps one file per source module, so that a site's bundler drops every
          // module it does not use (package.json's sideEffects lists the few that have one).
          preserveModules: !selfContained,
          preserveModulesRoot: resolve(root, 'src'),
          // Every JS file of the copied folder sits next to style.css: the library links it
          // relative to its own module (import.meta.url), whichever chunk that code lands in.
          chunkFileNames: selfContained ? '[name]-[hash].js' : 'chunks/[name]-[hash].js',
          assetFileNames: (asset: { names: readonly string[] }) => (asset.names.some((n) => n.endsWith('.css')) ? '[name][extname]' : 'assets/[name]-[hash][extname]'),
        },
      },
    },
    plugins: selfContained ? [libKatexCss(true), libTypes(), libModulePackage(), libCoreAlone()] : [libKatexCss(false)],
  };
}

/**
 * KaTeX's stylesheet in the library: vite's library mode would inline its 60 font files into
 * style.css as base64 (1.5 MB, all fonts loaded at once). Instead katex.min.css and its fonts
 * are copied unchanged to lib/katex/ (the CSS's relative font URLs stay valid there) and
 * style.css starts with `@import "./katex/katex.min.css"` — so the one file index.js links, or a
 * bundler imports (`vector-geometry-lab/style.css`), brings both; the formula panel's own import
 * of the CSS becomes a no-op module. The npm build (`emit` false) writes no CSS at all.
 */
function libKatexCss(emit: boolean): Plugin {
  const id = '\0vector-lab:katex-css';
  const katexDist = resolve(root, 'node_modules/katex/dist');
  return {
    name: 'vector-lab-lib-katex-css',
    apply: 'build',
    enforce: 'pre',
    resolveId(source) {
      return source === 'katex/dist/katex.min.css' ? id : null;
    },
    load(source) {
      return source === id ? 'export {};' : null;
    },
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const css = Object.values(bundle).filter((f) => f.type === 'asset' && f.fileName.endsWith('.css'));
        if (!emit) {
          for (const f of css) delete bundle[f.fileName];
          return;
        }
        const style = css.find((f) => f.fileName === 'style.css');
        if (!style || style.type !== 'asset') throw new Error('lib build: no style.css to add KaTeX\'s stylesheet to');
        style.source = `@import "./katex/katex.min.css";\n${String(style.source)}`;
        this.emitFile({ type: 'asset', fileName: 'katex/katex.min.css', source: readFileSync(join(katexDist, 'katex.min.css')) });
        for (const font of readdirSync(join(katexDist, 'fonts'))) {
          this.emitFile({ type: 'asset', fileName: `katex/fonts/${font}`, source: readFileSync(join(katexDist, 'fonts', font)) });
        }
      },
    },
  };
}

/**
 * dist/lib/core.js as one file, with no chunk shared with the other entries: a page (or a
 * server) that imports the math loads the math and nothing else — every module of src/core it
 * exports, in one request, gzipped once (a chunk boundary costs its import and export lists).
 * A second build, of that entry alone, into the same folder after the lib build.
 */
function libCoreAlone(): Plugin {
  let outDir = '';
  return {
    name: 'vector-lab-lib-core-alone',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      const { build } = await import('vite');
      await build({
        configFile: false,
        root,
        logLevel: 'warn',
        publicDir: false,
        build: {
          target: 'es2022',
          outDir,
          emptyOutDir: false,
          minify: true,
          lib: { entry: CORE_ENTRY, formats: ['es'], fileName: () => 'core.js' },
          rolldownOptions: { output: { minify: true } },
        },
      });
    },
  };
}

/**
 * The copied folder's lib/package.json: `{ "type": "module" }`. Node decides whether a .js file
 * is an ES module by the nearest package.json; copied into a project whose own package.json
 * says `"type": "commonjs"` (what `npm init -y` writes), lib/*.js would otherwise be read as
 * CommonJS and `import { checkTask } from './vector-lab/lib/tasks.js'` fail. Browsers ignore it.
 */
function libModulePackage(): Plugin {
  return {
    name: 'vector-lab-lib-module-package',
    apply: 'build',
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: 'package.json', source: `${JSON.stringify({ type: 'module' }, null, 2)}\n` });
    },
  };
}

/**
 * Writes the library's .d.ts after the lib build: `tsc -p src/lib/tsconfig.json` (declarations
 * only) into <outDir>/types, keeps only the files reachable from the entries (the public
 * types are self-contained: no three.js), gives every relative import an explicit `.js` path
 * (so that `moduleResolution: "nodenext"` reads them, not only "bundler"), and adds index.d.ts /
 * element.d.ts / core.d.ts / tasks.d.ts / exact.d.ts next to the modules (the npm package's
 * `types` too), and style.css.d.ts.
 */
function libTypes(): Plugin {
  let outDir = '';
  return {
    name: 'vector-lab-lib-types',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      const typesDir = join(outDir, 'types');
      rmSync(typesDir, { recursive: true, force: true });
      const tsc = resolve(root, 'node_modules/typescript/bin/tsc');
      execFileSync(process.execPath, [tsc, '-p', resolve(root, 'src/lib/tsconfig.json'), '--outDir', typesDir], { stdio: 'inherit' });
      // Each entry's declaration file, by the entry's path under src/.
      const entries = Object.fromEntries(Object.entries(LIB_ENTRIES).map(([name, path]) => [name, relative(resolve(root, 'src'), path).replace(/\.ts$/, '').split('\\').join('/')]));
      const keep = reachable(Object.values(entries).map((e) => join(typesDir, `${e}.d.ts`)));
      for (const file of listFiles(typesDir)) if (!keep.has(file)) rmSync(file);
      removeEmptyDirs(typesDir);
      for (const [name, path] of Object.entries(entries)) writeFileSync(join(outDir, `${name}.d.ts`), `export * from './types/${path}.js';\n`);
      // `import 'vector-geometry-lab/style.css'` type-checks without a bundler's CSS typings
      // (TypeScript checks side-effect imports; the package's `types` condition names this file).
      writeFileSync(join(outDir, 'style.css.d.ts'), '/** The library\'s stylesheet (style.css), imported for its rules. */\nexport {};\n');
    },
  };
}

function listFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? listFiles(p) : [p];
  });
}

function removeEmptyDirs(dir: string): void {
  for (const n of readdirSync(dir)) {
    const p = join(dir, n);
    if (statSync(p).isDirectory()) {
      removeEmptyDirs(p);
      if (readdirSync(p).length === 0) rmSync(p, { recursive: true });
    }
  }
}

/** Relative module specifiers of a .d.ts: `from '…'`, `import('…')`, and a side-effect `import '…'` (element.d.ts's definition). */
const DTS_SPECIFIER = /((?:from\s+|import\(\s*|import\s+)['"])(\.[^'"]+)(['"])/g;

/**
 * The .d.ts files reachable from `entries` through relative imports / exports; each file's
 * specifiers are rewritten in place to the file they name, with `.js` (`../core/index` →
 * `../core/index.js`, `./intersections` → `./intersections/index.js`).
 */
function reachable(entries: string[]): Set<string> {
  const seen = new Set<string>();
  const todo = [...entries];
  while (todo.length) {
    const file = todo.pop()!;
    if (seen.has(file) || !existsSync(file)) continue;
    seen.add(file);
    const text = readFileSync(file, 'utf8');
    const explicit = text.replace(DTS_SPECIFIER, (all, open: string, spec: string, close: string) => {
      const base = resolve(dirname(file), spec.replace(/\.js$/, ''));
      const target = [`${base}.d.ts`, join(base, 'index.d.ts')].find((cand) => existsSync(cand));
      if (!target) return all;
      todo.push(target);
      const rel = relative(dirname(file), target).split('\\').join('/').replace(/\.d\.ts$/, '.js');
      return `${open}${rel.startsWith('.') ? rel : `./${rel}`}${close}`;
    });
    if (explicit !== text) writeFileSync(file, explicit);
  }
  if (seen.size < entries.length) throw new Error(`lib types: missing ${entries.filter((e) => !seen.has(e)).map((e) => relative(root, e))}`);
  return seen;
}
