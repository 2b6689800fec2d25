/**
 * Builds the app once (into tests/e2e/.artifacts/dist, git-ignored) and serves it with vite's
 * preview() on a free port of 127.0.0.1 for every e2e test file; `inject('baseUrl')` gives the URL.
 * Like `npm run build`, it then builds the course player (`--mode course`, course.html into the same
 * folder), the library into <dist>/lib (`--mode lib`: ES modules,
 * stylesheets, KaTeX fonts and .d.ts), for the embed tests, which serve the whole dist/ from a
 * sub-folder themselves (static-server.ts), and into <dist>/npm (`--mode npm`: the npm package's
 * entries, for tests/package), and the CLI into <dist>/cli (`--mode cli`: the course packer, for
 * tests/e2e/course-*.test.ts).
 * Set E2E_SKIP_BUILD=1 to reuse the last build while iterating on tests.
 */
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import type { TestProject } from 'vitest/node';

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}

const root = resolve(import.meta.dirname, '..', '..');
export const outDir = resolve(root, 'tests/e2e/.artifacts/dist');

function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.unref();
    s.on('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address() as { port: number };
      s.close(() => ok(port));
    });
  });
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const configFile = resolve(root, 'vite.config.ts');
  if (!(process.env.E2E_SKIP_BUILD && existsSync(resolve(outDir, 'index.html')) && existsSync(resolve(outDir, 'course.html')) && existsSync(resolve(outDir, 'lib/index.js')) && existsSync(resolve(outDir, 'npm/index.js')) && existsSync(resolve(outDir, 'cli/vector-geometry-lab.js')))) {
    // vitest sets NODE_ENV=test, which would make vite build a development bundle.
    const nodeEnv = process.env.NODE_ENV;
    process.env.NODE_ENV = 'production';
    try {
      await build({ root, configFile, mode: 'production', logLevel: 'warn', build: { outDir, emptyOutDir: true } });
      await build({ root, configFile, mode: 'course', logLevel: 'warn', build: { outDir, emptyOutDir: false } });
      await build({ root, configFile, mode: 'lib', logLevel: 'warn', build: { outDir: resolve(outDir, 'lib'), emptyOutDir: true } });
      await build({ root, configFile, mode: 'npm', logLevel: 'warn', build: { outDir: resolve(outDir, 'npm'), emptyOutDir: true } });
      await build({ root, configFile, mode: 'cli', logLevel: 'warn', build: { outDir: resolve(outDir, 'cli'), emptyOutDir: true } });
    } finally {
      process.env.NODE_ENV = nodeEnv;
    }
  }
  const port = await freePort();
  const server = await preview({
    root,
    configFile,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  project.provide('baseUrl', `http://127.0.0.1:${port}/`);
  return async () => {
    await server.close();
  };
}
