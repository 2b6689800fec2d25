import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import type { Plugin, UserConfig } from 'vite';
import { defineConfig, type ViteUserConfig } from 'vitest/config';

const root = import.meta.dirname;

/**
 * `npm run build` runs two builds into dist/, both with a relative base so that dist/ works from
 * any folder of any static host, and offline (every script, style and font is inside dist/):
 *
 * 1. the site (default mode): the lab (index.html) and the embed page (embed.html), plus public/
 *    (the sample course page in examples/);
 * 2. `--mode lib`: the library in dist/lib/ — index.js (mount, <vector-lab>), core.js (the math
 *    core and the task checker, no three.js: src/lib/core.ts), exact.js (the exact BigInt
 *    reference, src/core/exact), style.css (the shell's and KaTeX's CSS; index.js links it, and
 *    its fonts in lib/assets/ resolve next to it) and the .d.ts types (tsc, see libTypes()).
 */
export default defineConfig(({ mode }) => (mode === 'lib' ? libConfig() : appConfig));

const appConfig: ViteUserConfig = {
  base: './',
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1024,
    rolldownOptions: {
      input: { index: resolve(root, 'index.html'), embed: resolve(root, 'embed.html') },
    },
  },
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'core',
          include: ['tests/core/**/*.test.ts', 'tests/trace/**/*.test.ts', 'tests/demos/**/*.test.ts', 'tests/tasks/**/*.test.ts', 'tests/lens/**/*.test.ts', 'tests/architecture/**/*.test.ts'],
          environment: 'node',
        },
      },
      {
        extends: true,
        test: {
          // The shell's pure parts (drag math, display mapping, URL state, validation) in Node.
          name: 'shell',
          include: ['tests/scene/**/*.test.ts', 'tests/app/**/*.test.ts', 'tests/ui/**/*.test.ts'],
          environment: 'node',
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 120_000,
          hookTimeout: 180_000,
          fileParallelism: false,
        },
      },
    ],
  },
};

function libConfig(): UserConfig {
  return {
    base: './',
    publicDir: false,
    build: {
      target: 'es2022',
      outDir: 'dist/lib',
      emptyOutDir: true,
      minify: true,
      chunkSizeWarningLimit: 1024,
      // One stylesheet (shell + KaTeX, fonts as files next to it) that index.js links.
      cssCodeSplit: false,
      lib: {
        entry: { index: resolve(root, 'src/lib/index.ts'), core: resolve(root, 'src/lib/core.ts'), exact: resolve(root, 'src/core/exact/index.ts') },
        formats: ['es'],
        fileName: (_format: string, entry: string) => `${entry}.js`,
        cssFileName: 'style',
      },
      rolldownOptions: {
        output: {
          // Fully minified: this build is loaded as is by course pages, not re-bundled (vite's
          // library mode keeps the whitespace of ES output by default).
          minify: true,
          chunkFileNames: 'chunks/[name]-[hash].js',
          assetFileNames: (asset: { names: readonly string[] }) => (asset.names.some((n) => n.endsWith('.css')) ? '[name][extname]' : 'assets/[name]-[hash][extname]'),
        },
      },
    },
    plugins: [libKatexCss(), libTypes()],
  };
}

/**
 * KaTeX's stylesheet in the library: vite's library mode would inline its 60 font files into
 * style.css as base64 (1.5 MB, all fonts loaded at once). Instead katex.min.css and its fonts
 * are copied unchanged to lib/katex/ (the CSS's relative font URLs stay valid there) and
 * index.js links that file; the formula panel's own import of the CSS becomes a no-op module.
 */
function libKatexCss(): Plugin {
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
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: 'katex/katex.min.css', source: readFileSync(join(katexDist, 'katex.min.css')) });
      for (const font of readdirSync(join(katexDist, 'fonts'))) {
        this.emitFile({ type: 'asset', fileName: `katex/fonts/${font}`, source: readFileSync(join(katexDist, 'fonts', font)) });
      }
    },
  };
}

/**
 * Writes the library's .d.ts after the lib build: `tsc -p src/lib/tsconfig.json` (declarations
 * only) into <outDir>/types, keeps only the files reachable from the three entries (the public
 * types are self-contained: no three.js), and adds index.d.ts / core.d.ts / exact.d.ts next to the modules.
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
      const entries = [join(typesDir, 'lib/index.d.ts'), join(typesDir, 'lib/core.d.ts'), join(typesDir, 'core/exact/index.d.ts')];
      const keep = reachable(entries);
      for (const file of listFiles(typesDir)) if (!keep.has(file)) rmSync(file);
      removeEmptyDirs(typesDir);
      writeFileSync(join(outDir, 'index.d.ts'), "export * from './types/lib/index.js';\n");
      writeFileSync(join(outDir, 'core.d.ts'), "export * from './types/lib/core.js';\n");
      writeFileSync(join(outDir, 'exact.d.ts'), "export * from './types/core/exact/index.js';\n");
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

/** The .d.ts files reachable from `entries` through relative imports / exports. */
function reachable(entries: string[]): Set<string> {
  const seen = new Set<string>();
  const todo = [...entries];
  while (todo.length) {
    const file = todo.pop()!;
    if (seen.has(file) || !existsSync(file)) continue;
    seen.add(file);
    const text = readFileSync(file, 'utf8');
    for (const m of text.matchAll(/(?:from\s+|import\(\s*)['"](\.[^'"]+)['"]/g)) {
      const spec = m[1].replace(/\.js$/, '');
      const base = resolve(dirname(file), spec);
      for (const cand of [`${base}.d.ts`, join(base, 'index.d.ts')]) if (existsSync(cand)) todo.push(cand);
    }
  }
  if (seen.size < entries.length) throw new Error(`lib types: missing ${entries.filter((e) => !seen.has(e)).map((e) => relative(root, e))}`);
  return seen;
}
