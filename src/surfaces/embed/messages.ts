/**
 * postMessage between embed.html and the page that frames it.
 *
 * The parent page sends
 *   { type: 'vector-lab:get-state', requestId? }
 *   { type: 'vector-lab:set-state', state: { r: 3 }, requestId? }
 *   { type: 'vector-lab:check', requestId? }                      check the task now (the host's Submit)
 *   { type: 'vector-lab:get-construction', requestId? }           Construct mode: the construction shown
 *   { type: 'vector-lab:set-construction', construction, requestId? }   open one (its JSON, as an object or
 *                                text, or a link's code: checked before anything runs)
 * and receives
 *   { type: 'vector-lab:ready',  demo, state, task }                             once, at start (embed.html:
 *                                just after its first frame; what the parent sent before is answered after it)
 *   { type: 'vector-lab:state',  reason: 'change', demo, state }                 after every change
 *   { type: 'vector-lab:state',  reason: 'get', demo, state, camera, requestId } the answer to get-state
 *   { type: 'vector-lab:state',  reason: 'set', demo, state, applied, rejected, requestId }
 *   { type: 'vector-lab:task',   reason: 'check' | 'request', ...result, xapi, requestId? }
 *                                after every check of the task, and in answer to vector-lab:check
 *   { type: 'vector-lab:construction', reason: 'get', construction, requestId }  the answer to get-construction
 *                                (construction: the JSON, or null when a demo is shown)
 *   { type: 'vector-lab:construction', reason: 'set', ok, errors, construction, requestId }
 *                                the answer to set-construction (errors: the problems, each naming its object)
 *   { type: 'vector-lab:error',  reason: 'webgl' | 'demo' | 'task' | 'construction', message }   the figure could not load
 *   { type: 'vector-lab:resize', height } and, with lti=1, { subject: 'lti.frameResize', height }
 *                                whenever the content's height changes (frame-size.ts)
 *
 * Only messages from the parent window are read (and, with `origin=` in the embed link, only from
 * that origin). Every message is checked field by field; anything else — another type, extra
 * junk, a non-plain object, a state that is not an object of values — is ignored without a word.
 * Nothing in a message is ever evaluated or inserted as HTML; state values are validated
 * against the demo's inputs like a link's.
 */
import type { ChangeDetail, DemoStateJSON, TaskInfoJSON, TaskResultJSON, VectorLabInstance } from '../types';
import type { XapiStatement } from '../../tasks/xapi';

export type RequestId = string | number;

export type ParentMessage =
  | { readonly type: 'vector-lab:get-state'; readonly requestId?: RequestId }
  | { readonly type: 'vector-lab:set-state'; readonly state: Record<string, unknown>; readonly requestId?: RequestId }
  | { readonly type: 'vector-lab:check'; readonly requestId?: RequestId }
  | { readonly type: 'vector-lab:get-construction'; readonly requestId?: RequestId }
  | { readonly type: 'vector-lab:set-construction'; readonly construction: Record<string, unknown> | string; readonly requestId?: RequestId };

const MAX_KEYS = 200;
/** The longest construction text a message may carry (the format's own limit). */
const MAX_CONSTRUCTION_TEXT = 500_000;

function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

function validRequestId(v: unknown): v is RequestId | undefined {
  return v === undefined || (typeof v === 'string' && v.length <= 200) || (typeof v === 'number' && Number.isFinite(v));
}

/** A message from the parent page, checked; null for anything malformed or unknown. Never throws. */
export function parseParentMessage(data: unknown): ParentMessage | null {
  try {
    if (!isPlainObject(data)) return null;
    const keys = Object.keys(data);
    if (keys.length > 4 || keys.some((k) => k !== 'type' && k !== 'state' && k !== 'requestId' && k !== 'construction')) return null;
    const { type, requestId } = data;
    if (!validRequestId(requestId)) return null;
    const id = requestId === undefined ? {} : { requestId };
    if (type === 'vector-lab:get-state' || type === 'vector-lab:check' || type === 'vector-lab:get-construction') {
      if ('state' in data || 'construction' in data) return null;
      return { type, ...id };
    }
    if (type === 'vector-lab:set-construction') {
      const c = data.construction;
      if ('state' in data) return null;
      if (typeof c === 'string' ? c.length > MAX_CONSTRUCTION_TEXT : !isPlainObject(c)) return null;
      return { type, construction: c as Record<string, unknown> | string, ...id };
    }
    if ('construction' in data) return null;
    if (type === 'vector-lab:set-state') {
      const state = data.state;
      if (!isPlainObject(state) || Object.keys(state).length > MAX_KEYS) return null;
      return { type, state, ...id };
    }
    return null;
  } catch {
    return null; // e.g. a getter that throws cannot arrive through structured clone, but be safe
  }
}

/** Why the figure could not load, for `vector-lab:error`. */
export interface FrameError {
  /** webgl: no 3D view; demo: no such demo (or none named); task: the task could not be read; construction: the link's construction could not. */
  readonly reason: 'webgl' | 'demo' | 'task' | 'construction';
  readonly message: string;
}

/** Something the frame did before its bridge was connected, to be posted after `ready` (see {@link EarlyStart}). */
export type EarlyEvent =
  | { readonly kind: 'change'; readonly detail: ChangeDetail }
  | { readonly kind: 'task'; readonly result: TaskResultJSON; readonly prompt?: string }
  /** A message of the frame's own (the resize messages, frame-size.ts), sent as it is. */
  | { readonly kind: 'post'; readonly send: () => void };

/**
 * A bridge connected after the demo was shown (embed.html connects it just after its first
 * frame, when this module is in): what the parent would have heard and said meanwhile, so that
 * it gets the same messages, in the same order, as from a bridge connected at once.
 */
export interface EarlyStart {
  /** The instance as it was shown: what `ready` says. */
  readonly ready: { readonly demo: string | null; readonly state: DemoStateJSON | null; readonly task: TaskInfoJSON | null };
  /** What it did since, in order: posted after `ready` and the errors. */
  readonly events: readonly EarlyEvent[];
  /** The parent's messages meanwhile (from its window; the origin is checked here): answered after those, in order. */
  readonly inbox: readonly MessageEvent[];
}

export interface ParentBridgeOptions {
  /** The frame's window (embed.html's `window`). */
  readonly window: Window;
  /** Accept messages only from this origin and post only to it; default any origin ('*'). */
  readonly origin?: string;
  /** What went wrong while loading: posted as `vector-lab:error` messages right after `ready`. */
  readonly errors?: readonly FrameError[];
  /** What happened before this call, when the bridge is connected after the demo was shown. */
  readonly early?: EarlyStart;
}

/**
 * The `vector-lab:task` message for a check's result: the result, its xAPI statement, and why it
 * was sent. The statement's builder loads with the first result (a frame without a task never
 * needs it before its first frame).
 */
export async function taskMessage(result: TaskResultJSON, reason: 'check' | 'request', prompt?: string): Promise<Record<string, unknown> & { xapi: XapiStatement }> {
  const { buildXapiStatement } = await import('../../tasks/xapi');
  return { type: 'vector-lab:task', reason, ...result, xapi: buildXapiStatement(result, prompt ? { prompt } : {}) };
}

/**
 * Connects an embedded instance to its parent window. Returns the disconnect function (no-op
 * when the page is not framed).
 */
export function connectParent(instance: VectorLabInstance, opts: ParentBridgeOptions): () => void {
  const win = opts.window;
  const parent = win.parent;
  if (!parent || parent === win) return () => undefined;
  const allowed = opts.origin;
  const send = (msg: Record<string, unknown>, to: string) => {
    try {
      parent.postMessage(msg, to);
    } catch {
      /* the parent went away */
    }
  };
  // Messages leave in the order they were made: behind a task message still being built, the others wait.
  let queue: Promise<void> | null = null;
  const post = (msg: Record<string, unknown> | Promise<Record<string, unknown>>, to: string = allowed ?? '*') => {
    if (!queue && !(msg instanceof Promise)) {
      send(msg, to);
      return;
    }
    const next: Promise<void> = (queue ?? Promise.resolve()).then(() => msg).then((m) => send(m, to), (e: unknown) => {
      console.error('vector-lab: a message to the page could not be made', e);
    }).finally(() => {
      if (queue === next) queue = null;
    });
    queue = next;
  };
  const onMessage = (e: MessageEvent) => {
    if (e.source !== parent) return;
    if (allowed && e.origin !== allowed) return;
    const m = parseParentMessage(e.data);
    if (!m) return;
    const to = allowed ?? (e.origin && e.origin !== 'null' ? e.origin : '*');
    const id = m.requestId === undefined ? {} : { requestId: m.requestId };
    if (m.type === 'vector-lab:get-state') {
      post({ type: 'vector-lab:state', reason: 'get', demo: instance.demo, state: instance.getState(), camera: instance.getCamera(), ...id }, to);
    } else if (m.type === 'vector-lab:check') {
      requesting = true;
      let result: TaskResultJSON | null;
      try {
        result = instance.check();
      } finally {
        requesting = false;
      }
      if (result) post(taskMessage(result, 'request', instance.getTask()?.prompt).then((m) => ({ ...m, ...id })), to);
      else post({ type: 'vector-lab:error', reason: 'task', message: instance.taskError() ?? 'There is no task to check (the embed link has no task=).', ...id }, to);
    } else if (m.type === 'vector-lab:get-construction') {
      post({ type: 'vector-lab:construction', reason: 'get', construction: instance.getConstruction(), ...id }, to);
    } else if (m.type === 'vector-lab:set-construction') {
      post(instance.setConstruction(m.construction).then((r) => ({
        type: 'vector-lab:construction', reason: 'set', ok: r.ok, errors: [...r.errors], construction: instance.getConstruction(), ...id,
      })), to);
    } else {
      const r = instance.setState(m.state);
      post({
        type: 'vector-lab:state', reason: 'set', demo: instance.demo, state: instance.getState(),
        applied: [...r.applied], rejected: r.rejected.map((x) => ({ name: x.name, reason: x.reason })), ...id,
      }, to);
    }
  };
  /** True while answering a vector-lab:check (its answer is the request's, not a second message). */
  let requesting = false;
  win.addEventListener('message', onMessage);
  const changed = (d: ChangeDetail) => post({ type: 'vector-lab:state', reason: 'change', demo: d.demo, state: d.state });
  const checked = (r: TaskResultJSON, prompt = instance.getTask()?.prompt) => {
    if (!requesting) post(taskMessage(r, 'check', prompt));
  };
  const off = instance.on('change', changed);
  const offTask = instance.on('task', (r) => checked(r));
  const early = opts.early;
  const shown = early?.ready ?? { demo: instance.demo, state: instance.getState(), task: instance.getTask() };
  const task = shown.task;
  post({ type: 'vector-lab:ready', demo: shown.demo, state: shown.state, task: task ? { id: task.id, prompt: task.prompt } : null });
  for (const e of opts.errors ?? []) post({ type: 'vector-lab:error', reason: e.reason, message: e.message });
  for (const e of early?.events ?? []) {
    if (e.kind === 'change') changed(e.detail);
    else if (e.kind === 'task') checked(e.result, e.prompt);
    else e.send();
  }
  for (const e of early?.inbox ?? []) onMessage(e);
  return () => {
    win.removeEventListener('message', onMessage);
    off();
    offTask();
  };
}
