/**
 * Bench section "size": the copied folder's math and task entries as shipped — `vite build
 * --mode lib` (the lib build of `npm run build`) into node_modules/.cache, then dist/lib/core.js
 * and dist/lib/tasks.js, each with every chunk it loads (static imports and the dynamic ones,
 * followed to the end), gzip -9 of each file, summed: what a page or a server downloads for
 * it. Goal: core.js ≤ 12 KB. tests/e2e/embed-build.test.ts asserts the same figure, measured by
 * {@link entrySize}, on the e2e build.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { BenchFigures, BenchSection } from './harness';

/** The most core.js (with its chunks) may weigh, gzip -9. */
export const CORE_GZIP_GOAL_BYTES = 12 * 1024;

/** An entry of the copied folder's lib/ and every file it loads: sizes in bytes. */
export interface EntrySize {
  /** The entry and its chunks, relative to lib/. */
  readonly files: readonly string[];
  /** Minified bytes, summed. */
  readonly min: number;
  /** gzip -9 of each file, summed. */
  readonly gzip: number;
}

/** Relative JavaScript imports of an ES module: `from "./x.js"`, `import "./x.js"`, `import("./x.js")`. */
const IMPORT = /(?:\bfrom\s*|\bimport\s*\(?\s*)["'](\.{1,2}\/[^"']+\.js)["']/g;

/** `entry` (a file of `libDir`) and every chunk it imports, statically or dynamically: its {@link EntrySize}. */
export function entrySize(libDir: string, entry: string): EntrySize {
  const seen = new Set<string>();
  const todo = [resolve(libDir, entry)];
  while (todo.length > 0) {
    const f = todo.pop()!;
    if (seen.has(f)) continue;
    seen.add(f);
    for (const m of readFileSync(f, 'utf8').matchAll(IMPORT)) todo.push(resolve(dirname(f), m[1]));
  }
  let min = 0, gzip = 0;
  for (const f of seen) {
    const buf = readFileSync(f);
    min += buf.length;
    gzip += gzipSync(buf, { level: 9 }).length;
  }
  return { files: [...seen].map((f) => relative(libDir, f)), min, gzip };
}

/** Builds the copied folder's lib/ as `npm run build` does, into the bench's cache: the folder. */
async function buildLib(root: string): Promise<string> {
  const { build } = await import('vite');
  const outDir = join(root, 'node_modules', '.cache', 'vector-geometry-lab-bench', 'lib');
  const nodeEnv = process.env.NODE_ENV;
  process.env.NODE_ENV = 'production';
  try {
    await build({ root, configFile: join(root, 'vite.config.ts'), mode: 'lib', logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  } finally {
    process.env.NODE_ENV = nodeEnv;
  }
  if (!existsSync(join(outDir, 'core.js'))) throw new Error(`bench size: the lib build wrote no ${join(outDir, 'core.js')}`);
  return outDir;
}

const kb = (n: number) => `${(n / 1024).toFixed(2)} KB (${n} B)`;

export const sizeSection: BenchSection = {
  name: 'size',
  title: 'Size: dist/lib/core.js and dist/lib/tasks.js as shipped (vite build --mode lib), each with every chunk it loads; gzip -9 per file, summed',
  async run({ root }) {
    const lib = await buildLib(root);
    const figures: Record<string, BenchFigures> = {};
    for (const entry of ['core.js', 'tasks.js']) {
      const s = entrySize(lib, entry);
      const goal = entry === 'core.js' ? ` — goal ≤ 12 KB: ${s.gzip <= CORE_GZIP_GOAL_BYTES ? 'met' : 'NOT MET'}` : '';
      console.log(`${entry} + ${s.files.length - 1} chunk(s): ${kb(s.min)} minified, ${kb(s.gzip)} gzipped${goal}`);
      figures[entry.replace('.js', '')] = { files: s.files.length, minBytes: s.min, gzipBytes: s.gzip };
    }
    return { size: figures };
  },
};
