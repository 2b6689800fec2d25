/**
 * Bench section "construct": the construction model's incremental update during a drag. A
 * 200-object construction in which 100 objects depend on one free point P (translates, planes,
 * distances, feet) and 99 do not; each frame moves P (setValue) and re-evaluates
 * (reevaluate), as the lab's drag does on every pointer move. Wall time per frame, p50 / p95
 * over 2000 frames after 500 of warm-up; the goal is p95 ≤ 1 ms.
 */
import { evaluate, parseConstruction, reevaluate, setValue, type Construction } from '../../src/construct';
import { rng, type BenchFigures, type BenchSection } from './harness';

const GROUPS = 25;

function buildConstruction(): Construction {
  const r = rng(2024);
  const objects: object[] = [{ id: 'P', type: 'point', value: [0.5, 0.25, 1] }, { id: 'k', type: 'scalar', value: 2 }];
  const w = Array.from({ length: GROUPS - 1 }, (_, i) => `w${i}`);
  for (const id of w) objects.push({ id, type: 'vector', value: [r() * 4 - 2, r() * 4 - 2, r() * 4 - 2] });
  for (let i = 0; i < w.length; i++) {
    const next = w[(i + 1) % w.length];
    objects.push({ id: `c${i}`, op: 'cross', args: [w[i], next] }, { id: `n${i}`, op: 'normalize', args: [`c${i}`] }, { id: `l${i}`, op: 'length', args: [`c${i}`] });
  }
  objects.push({ id: 'd01', op: 'dot', args: ['w0', 'w1'] }, { id: 'θ01', op: 'angle', args: ['w0', 'w1'] });
  for (let i = 0; i < GROUPS; i++) {
    const wi = w[i % w.length], ci = `c${i % w.length}`;
    objects.push(
      { id: `a${i}`, op: 'translate', args: ['P', wi] },
      { id: `s${i}`, op: 'plane', args: [`a${i}`, ci] },
      { id: `e${i}`, op: 'distance-point-plane', args: ['P', `s${i}`] },
      { id: `f${i}`, op: 'foot-on-plane', args: ['P', `s${i}`] },
    );
  }
  const parsed = parseConstruction({ version: 1, dimension: 3, objects });
  if (parsed.kind !== 'ok') throw new Error(parsed.errors.map((e) => e.text).join('\n'));
  if (parsed.construction.objects.length !== 200) throw new Error(`bench construction: ${parsed.construction.objects.length} objects, not 200`);
  return parsed.construction;
}

function percentile(sorted: readonly number[], p: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

export const constructSection: BenchSection = {
  name: 'construct',
  title: 'Construction model: re-evaluating a 200-object construction while P is dragged (100 dependents)',
  run(): BenchFigures {
    let c = buildConstruction();
    let e = evaluate(c);
    const times: number[] = [];
    let reevaluated = 0;
    for (let frame = 0; frame < 2500; frame++) {
      const a = frame * 0.01;
      const t0 = performance.now();
      const moved = setValue(c, 'P', [Math.cos(a), Math.sin(a), 1 + 0.5 * Math.sin(3 * a)]);
      if (moved.kind !== 'ok') throw new Error(moved.errors[0].text);
      c = moved.construction;
      e = reevaluate(e, c, ['P']);
      const dt = performance.now() - t0;
      if (frame >= 500) times.push(dt);
      reevaluated = e.reevaluated;
    }
    times.sort((x, y) => x - y);
    const p50 = percentile(times, 0.5), p95 = percentile(times, 0.95);
    console.log(`objects 200, re-evaluated per move: ${reevaluated}`);
    console.log(`setValue + reevaluate per move: p50 ${p50.toFixed(4)} ms, p95 ${p95.toFixed(4)} ms (goal: p95 ≤ 1 ms), over ${times.length} moves`);
    return { construct: { update200P95Ms: Number(p95.toPrecision(3)), update200P50Ms: Number(p50.toPrecision(3)), reevaluated } };
  },
};
