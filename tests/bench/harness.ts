/**
 * A small, fair micro-benchmark harness. Each case owns its loop (so every call site stays
 * monomorphic), runs over a pre-generated array of random inputs, and folds every result into a
 * number that is returned and accumulated into a global sink (so no call can be removed as dead
 * code). Warm-up first, then the iteration count is calibrated to a round of ~`roundMs`, and the
 * median of several rounds is reported.
 */

/** One benchmarked operation: runs `n` iterations and returns a checksum of their results. */
export interface BenchCase {
  readonly name: string;
  run(n: number): number;
}

export interface Measurement {
  readonly opsPerSec: number;
  /** Every round's ops/s, sorted. */
  readonly rounds: readonly number[];
}

export interface MeasureOptions {
  readonly warmupMs?: number;
  readonly roundMs?: number;
  readonly rounds?: number;
}

let sink = 0;

/** The accumulated checksum of every benchmarked result (printed so nothing is dead code). */
export function checksum(): number {
  return sink;
}

function now(): number {
  return performance.now();
}

function warmUpAndCalibrate(c: BenchCase, warmupMs: number, roundMs: number): number {
  // Warm-up: let the JIT tier up on this case's loop.
  let n = 256;
  const warmEnd = now() + warmupMs;
  while (now() < warmEnd) {
    sink += c.run(n);
    if (n < 1 << 20) n *= 2;
  }
  // Calibrate n to about one round.
  n = 1024;
  for (;;) {
    const t0 = now();
    sink += c.run(n);
    const dt = now() - t0;
    if (dt >= roundMs / 4 || n >= 1 << 26) return Math.max(1, Math.round((n * roundMs) / Math.max(dt, 1e-3)));
    n *= 4;
  }
}

function round(c: BenchCase, n: number): number {
  const t0 = now();
  sink += c.run(n);
  return (n / (now() - t0)) * 1000;
}

function summarize(results: number[]): Measurement {
  results.sort((a, b) => a - b);
  return { opsPerSec: results[Math.floor(results.length / 2)], rounds: results };
}

/** Measures ops/s of `c`: warm-up, calibration, then the median of `rounds` rounds. */
export function measure(c: BenchCase, options: MeasureOptions = {}): Measurement {
  const { warmupMs = 250, roundMs = 80, rounds = 7 } = options;
  const n = warmUpAndCalibrate(c, warmupMs, roundMs);
  const results: number[] = [];
  for (let r = 0; r < rounds; r++) results.push(round(c, n));
  return summarize(results);
}

/**
 * Measures two cases with their rounds interleaved (a, b, a, b, …), so that a burst of load on
 * the machine slows both alike and their ratio stays meaningful.
 */
export function measurePair(a: BenchCase, b: BenchCase, options: MeasureOptions = {}): [Measurement, Measurement] {
  const { warmupMs = 250, roundMs = 80, rounds = 7 } = options;
  const na = warmUpAndCalibrate(a, warmupMs, roundMs);
  const nb = warmUpAndCalibrate(b, warmupMs, roundMs);
  const ra: number[] = [], rb: number[] = [];
  for (let r = 0; r < rounds; r++) {
    ra.push(round(a, na));
    rb.push(round(b, nb));
  }
  return [summarize(ra), summarize(rb)];
}

/** A seeded PRNG (mulberry32), so every run benchmarks the same inputs. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Formats ops/s with thousands separators. */
export function formatOps(x: number): string {
  if (x >= 1e6) return `${(x / 1e6).toFixed(2)} M`;
  if (x >= 1e3) return `${(x / 1e3).toFixed(1)} k`;
  return x.toFixed(0);
}

/** Prints a plain-text table with a header row. */
export function printTable(header: readonly string[], rows: readonly (readonly string[])[]): void {
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (cells: readonly string[]) =>
    cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
  console.log(line(header));
  console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  for (const r of rows) console.log(line(r));
}

/** Context shared by every bench section. */
export interface BenchContext {
  /** The repository root. */
  readonly root: string;
}

/**
 * The figures a section measured, for `npm run bench -- --json` (nested by name, e.g.
 * `{ perCall: { sphere: { ratio } } }` is the figure `perCall.sphere.ratio`).
 */
export interface BenchFigures {
  readonly [key: string]: number | string | boolean | null | readonly number[] | BenchFigures;
}

/** One section of `npm run bench`; sections print in order. Append new ones in main.ts. */
export interface BenchSection {
  /** Short name, used to select sections: `npm run bench -- speed`. */
  readonly name: string;
  readonly title: string;
  /** Prints the readable report; returns the figures for `--json` (sections that have some). */
  run(ctx: BenchContext): void | BenchFigures | Promise<void | BenchFigures>;
}

/** Deep-merges b into a (sections may add to the same group, e.g. `tracer`). */
export function mergeFigures(a: BenchFigures, b: BenchFigures): BenchFigures {
  const out: Record<string, BenchFigures[string]> = { ...a };
  for (const [k, v] of Object.entries(b)) {
    const prev = out[k];
    out[k] = isGroup(prev) && isGroup(v) ? mergeFigures(prev, v) : v;
  }
  return out;
}

function isGroup(x: unknown): x is BenchFigures {
  return typeof x === 'object' && x !== null && !Array.isArray(x);
}

/** ops/s of ours and three's, and their ratio (the figures of one compared operation). */
export function pairFigures(ours: Measurement, three: Measurement): BenchFigures {
  return { oursPerSecond: Math.round(ours.opsPerSec), threePerSecond: Math.round(three.opsPerSec), ratio: round3(ours.opsPerSec / three.opsPerSec) };
}

/** x to 3 significant digits (for the JSON). */
export function round3(x: number): number {
  return Number(x.toPrecision(3));
}
