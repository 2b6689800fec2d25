/**
 * Bench section "size": the core alone (src/core/index.ts), bundled by esbuild as a library
 * (ESM, every export kept, tree-shaken, minified), then gzipped with node:zlib. Goal: < 8 KB.
 */
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import type { BenchSection } from './harness';

export const GZIP_GOAL_BYTES = 8 * 1024;

export const sizeSection: BenchSection = {
  name: 'size',
  title: 'Size: the core alone (esbuild --bundle --minify --format=esm, all exports; gzip -9)',
  async run({ root }) {
    const result = await build({
      entryPoints: [join(root, 'src', 'core', 'index.ts')],
      bundle: true,
      minify: true,
      format: 'esm',
      treeShaking: true,
      target: 'es2022',
      write: false,
      logLevel: 'warning',
    });
    const code = result.outputFiles[0].contents;
    const gz = gzipSync(code, { level: 9 });
    const kb = (n: number) => `${(n / 1024).toFixed(2)} KB (${n} B)`;
    console.log(`minified: ${kb(code.length)}`);
    console.log(`minified + gzipped: ${kb(gz.length)} — goal < 8 KB: ${gz.length < GZIP_GOAL_BYTES ? 'met' : 'NOT MET'}`);
  },
};
