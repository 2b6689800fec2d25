/**
 * Reads a Chrome trace (the JSON trace event format that CDP Tracing reports, categories
 * `toplevel` and `devtools.timeline`) of a scripted drag, and gives each drag frame's
 * main-thread CPU time: the thread time (`tdur`) of the renderer main thread's top-level tasks
 * inside that frame, as the trace itself marks frames. Pure: events in, figures out (the unit
 * test runs it on a trimmed recorded trace, tests/bench/fixtures/drag-trace.json).
 *
 * What it relies on, as Chromium 156 writes it (names change between versions; check a fresh
 * trace when Chromium moves on — tests/bench/trace-frames.test.ts fails when one is missing):
 * - the metadata event `thread_name` (ph `M`) whose args.name is `CrRendererMain`: the renderer
 *   main thread; with several renderers, the one whose events name the page's frame id
 *   (args.data.frame, CDP Page.getFrameTree's frame id);
 * - `AnimationFrame` (cat devtools.timeline, async ph `b` / `e`, id2.local): the long animation
 *   frame instrumentation marks every animation frame, from the first task after the previous
 *   frame's rendering to the end of this one's (its children `AnimationFrame::FirstUIEvent`,
 *   `::Script::Execute`, `::Render`, `::StyleAndLayout` are its phases; not needed here);
 * - top-level tasks: complete events (ph `X`) of cat `toplevel` not inside another one —
 *   `ThreadControllerImpl::RunTask`, and `BlinkScheduler_PerformMicrotaskCheckpoint` between
 *   tasks; a task's `tdur` is its thread (CPU) time in µs (Chromium leaves it out of a few
 *   1 µs tasks: 0 then), `dur` its wall time;
 * - `EventDispatch` (ph `X`, args.data.type): `pointerdown` starts the drag, each `pointermove`
 *   drives a frame (touch input dispatches pointermove too, beside touchmove), `pointerup` ends it;
 * - `TimeStamp` (ph `I`, args.data.message, with `tts`; console.timeStamp): a drag made of
 *   setState steps marks each step `vgl-bench:step` … `vgl-bench:step-end`, and its end `vgl-bench:end`.
 */

/** One trace event, as far as this module reads it. */
export interface TraceEvent {
  readonly name: string;
  readonly cat: string;
  readonly ph: string;
  readonly pid: number;
  readonly tid: number;
  /** µs, trace clock. */
  readonly ts: number;
  readonly dur?: number;
  readonly tdur?: number;
  readonly tts?: number;
  readonly id?: string | number;
  readonly id2?: { readonly local?: string; readonly global?: string };
  readonly args?: {
    readonly name?: string;
    /** A task's origin (ThreadControllerImpl::RunTask): the function that posted it. */
    readonly src_func?: string;
    readonly data?: { readonly type?: string; readonly frame?: string; readonly message?: string };
  };
}

/** One drag frame: an animation frame with a pointer move (or a step) in it, and the frames without one that follow it. */
export interface FrameCpu {
  /** µs, trace clock: the frame's start and the end of its last merged frame. */
  readonly start: number;
  readonly end: number;
  /** Σ tdur (ms) of the top-level tasks that start in it: the main thread's own work for the frame. */
  readonly cpuMs: number;
  /** Σ dur (ms) of the same tasks: their wall time (longer when the thread waits or is descheduled). */
  readonly wallMs: number;
  /** Σ tdur (ms) of its input dispatches (pointermove, touchmove, mousemove) or its steps: the update, the scene and the panels. */
  readonly inputCpuMs: number;
  /** The animation frames merged into it (1 + those without a move). */
  readonly frames: number;
}

/**
 * Where a drag's frame time goes: an event name and its self time (its tdur less its children's),
 * and total tdur, summed over the drag frames (ms). A task (ThreadControllerImpl::RunTask) is
 * named with the function that posted it, e.g. `RunTask ScheduledActionSendBeginMainFrame` (the
 * rendering update: its self time is what no devtools.timeline event inside it covers — the
 * commit to the compositor, among others).
 */
export interface NameTime {
  readonly name: string;
  readonly selfMs: number;
  readonly totalMs: number;
}

export interface DragCpu {
  readonly thread: { readonly pid: number; readonly tid: number };
  readonly frames: readonly FrameCpu[];
  /** Every event name inside the drag frames, by self time (largest first). */
  readonly names: readonly NameTime[];
  /** Σ tdur (ms) of the top-level tasks of the drag that started outside every animation frame. */
  readonly outsideFramesCpuMs: number;
}

/** console.timeStamp messages of a drag made of setState steps: before a step, after it, and the drag's end. */
export const STEP_MARK = 'vgl-bench:step';
export const STEP_END_MARK = 'vgl-bench:step-end';
export const END_MARK = 'vgl-bench:end';
const INPUT_TYPES = new Set(['pointermove', 'touchmove', 'mousemove']);

const isTopLevel = (e: TraceEvent) => e.ph === 'X' && e.cat.split(',').includes('toplevel');
const byTs = (a: TraceEvent, b: TraceEvent) => a.ts - b.ts || (b.dur ?? 0) - (a.dur ?? 0);

/**
 * The renderer main thread: the `CrRendererMain` thread whose events name `frameId` (when
 * given), else the only one, else the one with the most animation frames.
 */
export function rendererMainThread(events: readonly TraceEvent[], frameId?: string): { pid: number; tid: number } {
  const mains = events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  if (mains.length === 0) throw new Error('trace-frames: the trace has no CrRendererMain thread (thread_name metadata)');
  const count = (m: TraceEvent, f: (e: TraceEvent) => boolean) => events.reduce((n, e) => n + (e.pid === m.pid && e.tid === m.tid && f(e) ? 1 : 0), 0);
  let pick = mains;
  if (frameId !== undefined) {
    pick = mains.filter((m) => count(m, (e) => e.args?.data?.frame === frameId) > 0);
    if (pick.length === 0) throw new Error(`trace-frames: no CrRendererMain thread has events of the frame ${frameId}`);
  }
  const best = pick.reduce((a, b) => (count(b, (e) => e.name === 'AnimationFrame') > count(a, (e) => e.name === 'AnimationFrame') ? b : a));
  return { pid: best.pid, tid: best.tid };
}

/** The `AnimationFrame` spans of a thread, [start, end] in µs, in order (begin and end paired by id). */
export function animationFrames(events: readonly TraceEvent[], thread: { pid: number; tid: number }): [number, number][] {
  const open = new Map<string, number>();
  const out: [number, number][] = [];
  for (const e of events.filter((x) => x.name === 'AnimationFrame' && x.pid === thread.pid && x.tid === thread.tid && (x.ph === 'b' || x.ph === 'e')).sort(byTs)) {
    const key = String(e.id2?.local ?? e.id2?.global ?? e.id ?? '');
    if (e.ph === 'b') open.set(key, e.ts);
    else if (open.has(key)) {
      out.push([open.get(key)!, e.ts]);
      open.delete(key);
    }
  }
  return out.sort((a, b) => a[0] - b[0]);
}

/** The thread's top-level tasks (outermost `toplevel` complete events), in order. */
export function topLevelTasks(events: readonly TraceEvent[], thread: { pid: number; tid: number }): TraceEvent[] {
  const out: TraceEvent[] = [];
  let end = -Infinity;
  for (const e of events.filter((x) => x.pid === thread.pid && x.tid === thread.tid && isTopLevel(x)).sort(byTs)) {
    if (e.ts < end) continue; // nested in the task before
    out.push(e);
    end = e.ts + (e.dur ?? 0);
  }
  return out;
}

/** A C++ function's name without its return type, parameters and outer namespaces: `IncrementalSweepTask::Post`. */
export function shortFunction(f: string): string {
  const name = f.replace(/\(.*$/s, '').trim().split(/\s+/).pop() ?? f;
  return name.split('::').slice(-2).join('::');
}

/** Self and total thread time per event name of the thread's complete events that start in [t0, t1) (µs). */
function namesIn(events: readonly TraceEvent[], spans: readonly (readonly [number, number])[]): Map<string, { self: number; total: number }> {
  const out = new Map<string, { self: number; total: number }>();
  const stack: { e: TraceEvent; entry: { self: number } }[] = [];
  for (const e of events) {
    if (!spans.some(([a, b]) => e.ts >= a && e.ts < b)) continue;
    while (stack.length && stack[stack.length - 1].e.ts + (stack[stack.length - 1].e.dur ?? 0) <= e.ts) stack.pop();
    const t = e.tdur ?? 0;
    const name = e.name === 'ThreadControllerImpl::RunTask' && e.args?.src_func ? `RunTask ${shortFunction(e.args.src_func)}` : e.name;
    let entry = out.get(name);
    if (!entry) out.set(name, entry = { self: 0, total: 0 });
    entry.self += t;
    entry.total += t;
    if (stack.length) stack[stack.length - 1].entry.self -= t;
    stack.push({ e, entry });
  }
  return out;
}

/**
 * The drag frames of a trace (see the module comment): the animation frames from the first one
 * with a driver (a pointermove after the pointerdown, or a step mark) to the drag's end (the
 * pointerup, or the end mark); a frame without a driver (work a move left for later, a second
 * animation frame) counts with the drag frame before it, so no work between moves is lost and
 * no near-empty frame thins the percentiles.
 */
export function dragCpu(events: readonly TraceEvent[], frameId?: string): DragCpu {
  const thread = rendererMainThread(events, frameId);
  const mine = events.filter((e) => e.pid === thread.pid && e.tid === thread.tid).sort(byTs);
  const dispatch = (type: string) => mine.filter((e) => e.ph === 'X' && e.name === 'EventDispatch' && e.args?.data?.type === type);
  const marks = (m: string) => mine.filter((e) => e.name === 'TimeStamp' && e.args?.data?.message === m);
  const down = dispatch('pointerdown')[0];
  const ups = dispatch('pointerup');
  const start = down?.ts ?? -Infinity;
  const end = (ups.length ? ups[ups.length - 1].ts : undefined) ?? marks(END_MARK)[0]?.ts ?? Infinity;
  const inWindow = (e: TraceEvent) => e.ts >= start && e.ts < end;
  const steps = marks(STEP_MARK).filter(inWindow), stepEnds = marks(STEP_END_MARK).filter(inWindow);
  const inputs = mine.filter((e) => e.ph === 'X' && e.name === 'EventDispatch' && INPUT_TYPES.has(e.args?.data?.type ?? '') && inWindow(e));
  const drivers = [...inputs.filter((e) => e.args?.data?.type === 'pointermove'), ...steps].sort(byTs);
  if (drivers.length === 0) throw new Error('trace-frames: no pointermove (or step mark) in the drag');
  // A step's CPU time: from its mark to the next end mark, in thread time.
  const stepCpu = steps.map((s) => {
    const e = stepEnds.find((x) => x.ts >= s.ts);
    return { ts: s.ts, ms: e && e.tts !== undefined && s.tts !== undefined ? (e.tts - s.tts) / 1000 : 0 };
  });
  const tasks = topLevelTasks(events, thread);
  const all = animationFrames(events, thread).filter(([a, b]) => b > start && a < end);
  const frames: { start: number; end: number; spans: [number, number][] }[] = [];
  for (const f of all) {
    const driven = drivers.some((d) => d.ts >= f[0] && d.ts < f[1]);
    if (driven) frames.push({ start: f[0], end: f[1], spans: [f] });
    else if (frames.length) {
      const last = frames[frames.length - 1];
      last.end = f[1];
      last.spans.push(f);
    }
  }
  const inSpans = (spans: readonly (readonly [number, number])[], ts: number) => spans.some(([a, b]) => ts >= a && ts < b);
  const sum = (xs: readonly TraceEvent[], f: (e: TraceEvent) => number) => xs.reduce((s, e) => s + f(e), 0) / 1000;
  const out: FrameCpu[] = frames.map((f) => {
    const own = tasks.filter((t) => inSpans(f.spans, t.ts));
    const input = sum(inputs.filter((e) => inSpans(f.spans, e.ts)), (e) => e.tdur ?? 0) + stepCpu.filter((s) => inSpans(f.spans, s.ts)).reduce((a, s) => a + s.ms, 0);
    return { start: f.start, end: f.end, cpuMs: sum(own, (t) => t.tdur ?? 0), wallMs: sum(own, (t) => t.dur ?? 0), inputCpuMs: input, frames: f.spans.length };
  });
  const spans = frames.flatMap((f) => f.spans);
  const first = frames[0]?.start ?? start, last = frames[frames.length - 1]?.end ?? end;
  const outside = tasks.filter((t) => t.ts >= first && t.ts < last && !inSpans(spans, t.ts));
  const names = [...namesIn(mine.filter((e) => e.ph === 'X'), spans)].map(([name, v]) => ({ name, selfMs: Math.max(0, v.self) / 1000, totalMs: v.total / 1000 }))
    .sort((a, b) => b.selfMs - a.selfMs);
  return { thread, frames: out, names, outsideFramesCpuMs: sum(outside, (t) => t.tdur ?? 0) };
}
