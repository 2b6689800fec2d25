/**
 * `npm run bench` (tests/bench/run.mjs bundles this file with esbuild and calls `main`).
 * Sections print in order; append new ones (e.g. browser figures) to `sections`.
 * `npm run bench -- speed size` runs only the named sections. `--json` prints the tables on
 * stderr and, on stdout, one JSON object of the sections' figures (e.g. `drag.throttled4x.frameP95Ms`).
 */
import { accuracySection } from './accuracy';
import { browserSection, bundleSection } from './browser';
import { speedSection } from './core';
import { exactSection } from './exact';
import { checksum, type BenchContext, type BenchSection } from './harness';
import { sizeSection } from './size';

export const sections: BenchSection[] = [speedSection, accuracySection, exactSection, sizeSection, bundleSection, browserSection];

export async function main({ root, only: args }: { root: string; only: readonly string[] }): Promise<void> {
  const json = args.includes('--json');
  const only = args.filter((a) => a !== '--json');
  const metrics: Record<string, unknown> = {};
  const log = console.log;
  if (json) console.log = (...xs: unknown[]) => console.error(...xs);
  try {
    await runSections({ root, metrics }, only);
  } finally {
    console.log = log;
  }
  if (json) process.stdout.write(`${JSON.stringify(metrics, null, 2)}\n`);
}

async function runSections(ctx: BenchContext, only: readonly string[]): Promise<void> {
  const unknown = only.filter((n) => !sections.some((s) => s.name === n));
  if (unknown.length > 0) throw new Error(`unknown bench section(s): ${unknown.join(', ')}; known: ${sections.map((s) => s.name).join(', ')}`);
  console.log(`Vector Geometry Lab bench — Node ${process.version}, ${process.arch}`);
  for (const s of sections) {
    if (only.length > 0 && !only.includes(s.name)) continue;
    console.log(`\n## ${s.title}\n`);
    await s.run(ctx);
  }
  console.log(`\n(checksum of every benchmarked result, so none is dead code: ${checksum().toPrecision(6)})`);
}
