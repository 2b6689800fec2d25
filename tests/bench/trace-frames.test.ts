// The bench's trace parser (tests/bench/trace-frames.ts): on a small hand-made trace whose
// answer is known by construction (two renderers, nested tasks, a frame without a move, a task
// between frames, tasks before the pointerdown and after the pointerup, step marks), and on a
// recorded one — a touch drag of cross-product at 390 × 844, CPU throttled 4×, in Chromium 156,
// trimmed to its first four drag frames (tests/bench/fixtures/drag-trace.json) — so that a
// Chromium that renames what the parser relies on fails here.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { animationFrames, dragCpu, END_MARK, rendererMainThread, shortFunction, STEP_END_MARK, STEP_MARK, topLevelTasks, type TraceEvent } from './trace-frames';

const MAIN = { pid: 10, tid: 10 };
const OTHER = { pid: 20, tid: 20 };

/** A complete event (µs). */
const x = (name: string, ts: number, dur: number, tdur: number | undefined, at = MAIN, cat = 'devtools.timeline', args?: TraceEvent['args']): TraceEvent =>
  ({ name, cat, ph: 'X', ...at, ts, dur, ...(tdur === undefined ? {} : { tdur }), ...(args ? { args } : {}) });
const task = (ts: number, dur: number, tdur: number | undefined, at = MAIN) => x('ThreadControllerImpl::RunTask', ts, dur, tdur, at, 'toplevel', { src_func: 'F' });
const dispatch = (type: string, ts: number, dur: number, tdur: number) => x('EventDispatch', ts, dur, tdur, MAIN, 'devtools.timeline', { data: { type } });
const frame = (ts: number, end: number, id: string, at = MAIN): TraceEvent[] => [
  { name: 'AnimationFrame', cat: 'devtools.timeline', ph: 'b', ...at, ts, id2: { local: id } },
  { name: 'AnimationFrame', cat: 'devtools.timeline', ph: 'e', ...at, ts: end, id2: { local: id } },
];
const meta = (at: { pid: number; tid: number }, name: string): TraceEvent => ({ name: 'thread_name', cat: '__metadata', ph: 'M', ...at, ts: 0, args: { name } });

/** Two drag frames: the first with a move and a move-less frame after it, the second with a move; around them, the drag's start and end. */
function handMade(): TraceEvent[] {
  return [
    meta(MAIN, 'CrRendererMain'), meta(OTHER, 'CrRendererMain'), meta({ pid: 10, tid: 11 }, 'Compositor'),
    x('FunctionCall', 50, 10, 10, MAIN, 'devtools.timeline', { data: { frame: 'PAGE' } }),
    task(100, 100, 90), dispatch('pointerdown', 110, 50, 50), // before the drag: not counted
    ...frame(1000, 3000, '0x1'),
    task(1000, 1000, 800), dispatch('pointermove', 1010, 500, 400), x('FunctionCall', 1020, 300, 250), x('Layout', 1600, 200, 200),
    x('BlinkScheduler_PerformMicrotaskCheckpoint', 2100, 50, 40, MAIN, 'toplevel'), // top-level between tasks
    task(2200, 800, 300), x('FireAnimationFrame', 2210, 700, 250), x('FunctionCall', 2220, 600, 200),
    task(3100, 100, 70), // between frames: outside
    ...frame(3200, 4000, '0x1'), task(3200, 500, 100), task(3800, 1, undefined), // a move-less frame: the first drag frame's
    ...frame(5000, 6000, '0x1'), task(5000, 900, 600), dispatch('pointermove', 5010, 300, 200),
    task(5050, 10, 10, { pid: 10, tid: 11 }), task(5000, 900, 900, OTHER), ...frame(5000, 6000, '0x1', OTHER), // other threads
    dispatch('pointerup', 6500, 100, 100), ...frame(6500, 7000, '0x1'), task(6500, 400, 300), // after the drag
  ];
}

describe('dragCpu on a hand-made trace', () => {
  it('finds the page’s renderer main thread by its frame id, else by its animation frames', () => {
    expect(rendererMainThread(handMade(), 'PAGE')).toEqual(MAIN);
    expect(rendererMainThread(handMade())).toEqual(MAIN); // 4 animation frames against 1
    expect(() => rendererMainThread(handMade(), 'NONE')).toThrow(/no CrRendererMain thread has events of the frame NONE/);
    expect(() => rendererMainThread(handMade().filter((e) => e.ph !== 'M'))).toThrow(/no CrRendererMain thread/);
  });

  it('pairs animation frames and keeps the outermost top-level tasks', () => {
    expect(animationFrames(handMade(), MAIN)).toEqual([[1000, 3000], [3200, 4000], [5000, 6000], [6500, 7000]]);
    expect(topLevelTasks(handMade(), MAIN).map((t) => t.ts)).toEqual([100, 1000, 2100, 2200, 3100, 3200, 3800, 5000, 6500]);
  });

  it('sums each drag frame’s top-level thread time, a move-less frame with the frame before, and names where it goes', () => {
    const d = dragCpu(handMade(), 'PAGE');
    expect(d.thread).toEqual(MAIN);
    expect(d.frames).toEqual([
      { start: 1000, end: 4000, cpuMs: (800 + 40 + 300 + 100 + 0) / 1000, wallMs: (1000 + 50 + 800 + 500 + 1) / 1000, inputCpuMs: 0.4, frames: 2 },
      { start: 5000, end: 6000, cpuMs: 0.6, wallMs: 0.9, inputCpuMs: 0.2, frames: 1 },
    ]);
    expect(d.outsideFramesCpuMs).toBeCloseTo(0.07, 12);
    const byName = Object.fromEntries(d.names.map((n) => [n.name, n]));
    // The first frame's task: 800 µs, of which the dispatch 400 (its FunctionCall 250), Layout 200.
    expect(byName['RunTask F']).toEqual({ name: 'RunTask F', selfMs: (800 - 400 - 200 + 300 - 250 + 100 + 600 - 200) / 1000, totalMs: (800 + 300 + 100 + 600) / 1000 });
    expect(byName.EventDispatch).toEqual({ name: 'EventDispatch', selfMs: (400 - 250 + 200) / 1000, totalMs: 0.6 });
    expect(byName.FireAnimationFrame.selfMs).toBeCloseTo(0.05, 12);
    expect(byName.FunctionCall.totalMs).toBeCloseTo(0.45, 12);
    // Self times add up to the frames' CPU time.
    const self = d.names.reduce((s, n) => s + n.selfMs, 0);
    expect(self).toBeCloseTo(d.frames.reduce((s, f) => s + f.cpuMs, 0), 9);
  });

  it('a drag of setState steps: each step mark drives a frame, its CPU time from its marks’ thread times', () => {
    const mark = (message: string, ts: number, tts: number): TraceEvent =>
      ({ name: 'TimeStamp', cat: 'devtools.timeline', ph: 'I', ...MAIN, ts, tts, args: { data: { message } } });
    const events = [
      meta(MAIN, 'CrRendererMain'),
      ...frame(1000, 2000, '0x2'), task(1000, 800, 700), mark(STEP_MARK, 1100, 50_000), mark(STEP_END_MARK, 1500, 50_300),
      ...frame(2000, 3000, '0x2'), task(2000, 800, 500), mark(STEP_MARK, 2100, 51_000), mark(STEP_END_MARK, 2300, 51_150),
      mark(END_MARK, 2900, 52_000), ...frame(3000, 3500, '0x2'), task(3000, 100, 100),
    ];
    const d = dragCpu(events);
    expect(d.frames.map((f) => [f.cpuMs, f.inputCpuMs])).toEqual([[0.7, 0.3], [0.5, 0.15]]);
    expect(() => dragCpu(events.filter((e) => e.name !== 'TimeStamp'))).toThrow(/no pointermove \(or step mark\) in the drag/);
  });
});

it('names a task by the short name of the function that posted it', () => {
  expect(shortFunction('static Handle cppgc::internal::Sweeper::SweeperImpl::IncrementalSweepTask::Post(SweeperImpl &, const std::shared_ptr<cppgc::TaskRunner> &)')).toBe('IncrementalSweepTask::Post');
  expect(shortFunction('ScheduledActionSendBeginMainFrame')).toBe('ScheduledActionSendBeginMainFrame');
});

describe('dragCpu on a recorded trace (Chromium 156, touch drag, 4× throttled)', () => {
  const events = (JSON.parse(readFileSync(resolve(import.meta.dirname, 'fixtures', 'drag-trace.json'), 'utf8')) as { traceEvents: TraceEvent[] }).traceEvents;
  const FRAME = 'B4FD22C2D29ECABF04FDABFF2A80F50B';

  it('has what the parser relies on: the main thread, animation frames, top-level tasks, pointer dispatches', () => {
    const thread = rendererMainThread(events, FRAME);
    expect(events.filter((e) => e.ph === 'M' && e.args?.name === 'CrRendererMain').length).toBe(2);
    expect(animationFrames(events, thread).length).toBeGreaterThanOrEqual(8);
    expect(topLevelTasks(events, thread).every((t) => t.name === 'ThreadControllerImpl::RunTask' || t.name === 'BlinkScheduler_PerformMicrotaskCheckpoint')).toBe(true);
    const types = new Set(events.filter((e) => e.name === 'EventDispatch').map((e) => e.args?.data?.type));
    for (const t of ['pointerdown', 'touchstart', 'pointermove', 'pointerup']) expect(types, t).toContain(t);
  });

  it('gives its four drag frames, each with its move-less frame', () => {
    const d = dragCpu(events, FRAME);
    expect(d.frames.map((f) => f.frames)).toEqual([2, 2, 2, 2]);
    expect(d.frames.map((f) => f.cpuMs)).toEqual([32.918, 12.144, 12.878, 17.849]);
    expect(d.frames.map((f) => f.inputCpuMs)).toEqual([13.162, 1.013, 3.018, 3.805]);
    for (const f of d.frames) expect(f.wallMs, 'wall ≥ CPU').toBeGreaterThanOrEqual(f.cpuMs);
    expect(d.outsideFramesCpuMs).toBeCloseTo(1.225, 9);
    expect(d.names.slice(0, 2).map((n) => n.name)).toEqual(['FunctionCall', 'RunTask ScheduledActionSendBeginMainFrame']);
    expect(d.names.reduce((s, n) => s + n.selfMs, 0)).toBeCloseTo(d.frames.reduce((s, f) => s + f.cpuMs, 0), 6);
  });
});
