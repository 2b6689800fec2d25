/**
 * `npm run bench` (tests/bench/run.mjs bundles this file with esbuild and calls `main`).
 * Sections print in order; append new ones (e.g. browser figures) to `sections`.
 * Plain `npm run bench` runs every section but the browser ones ("browser", "cpu",
 * "tracer-browser": Chromium, 10 minutes or more), and says so first; `npm run bench -- speed
 * size` runs only the named sections (`-- browser` the browser one).
 * `npm run bench -- --json` prints one JSON object (the readable report goes to stderr): the figures of
 * the Node sections (speed, batch, tracer, accuracy, size, construct; name others to add them), measured in
 * the same run, with the machine's load average before and after.
 */
import { cpus, loadavg } from 'node:os';
import { accuracySection } from './accuracy';
import { batchSection } from './batch';
import { browserSection, bundleSection } from './browser';
import { constructSection } from './construct';
import { speedSection } from './core';
import { exactSection } from './exact';
import { checksum, mergeFigures, type BenchContext, type BenchFigures, type BenchSection } from './harness';
import { sizeSection } from './size';
import { tracerSection } from './tracer';
import { tracerBrowserSection } from './browser-tracer';
import { cpuSection } from './browser-cpu';

export const sections: BenchSection[] = [speedSection, batchSection, tracerSection, accuracySection, exactSection, sizeSection, constructSection, bundleSection, browserSection, cpuSection, tracerBrowserSection];

/** The sections a plain `npm run bench` leaves out: named, they run (`npm run bench -- browser`). */
const OPT_IN = ['browser', 'cpu', 'tracer-browser'];

/**
 * The sections `--json` runs when none is named: the ones that need no build and no browser,
 * and the browser's drag frames (`drag.throttled4x.frameP95Ms`, `drag.unthrottled.updateP95Ms`, and
 * the CPU time per frame: `drag.cpu.*`).
 */
const JSON_DEFAULT = ['speed', 'batch', 'tracer', 'accuracy', 'size', 'construct', 'browser'];

export async function main({ root, only: args }: BenchContext & { only: readonly string[] }): Promise<void> {
  const json = args.includes('--json');
  const named = args.filter((a) => a !== '--json');
  const unknown = named.filter((n) => !sections.some((s) => s.name === n));
  if (unknown.length > 0) throw new Error(`unknown bench section(s): ${unknown.join(', ')}; known: ${sections.map((s) => s.name).join(', ')}`);
  const only = named.length > 0 ? named : json ? JSON_DEFAULT : sections.map((s) => s.name).filter((n) => !OPT_IN.includes(n));
  const load = () => loadavg().map((x) => Number(x.toFixed(2)));
  let figures: BenchFigures = { node: process.version, cpus: cpus().length, loadAverageBefore: load() };
  const log = console.log;
  // With --json the readable report goes to stderr, so stdout is the JSON alone.
  if (json) console.log = (...a: unknown[]) => console.error(...a);
  try {
    console.log(`Vector Geometry Lab bench — Node ${process.version}, ${process.arch}`);
    console.log(`Sections: ${only.join(', ')}.`);
    if (named.length === 0 && !json) {
      console.log('(The browser sections — drags in every demo in Chromium, 10 minutes or more — run only when named: npm run bench -- browser, cpu or tracer-browser.)');
    }
    const start = performance.now();
    const seconds = (from: number) => `${((performance.now() - from) / 1000).toFixed(0)} s`;
    for (const s of sections) {
      if (only.length > 0 && !only.includes(s.name)) continue;
      console.log(`\n## ${s.title}\n`);
      const t0 = performance.now();
      const f = await s.run({ root });
      if (f) figures = mergeFigures(figures, f);
      console.log(`\n(section "${s.name}": ${seconds(t0)})`);
    }
    console.log(`\n(checksum of every benchmarked result, so none is dead code: ${checksum().toPrecision(6)}; all sections: ${seconds(start)})`);
  } finally {
    console.log = log;
  }
  if (json) console.log(JSON.stringify({ ...figures, loadAverageAfter: load(), checksum: checksum() }, null, 2));
}
