/**
 * postMessage between embed.html and the page that frames it.
 *
 * The parent page sends
 *   { type: 'vector-lab:get-state', requestId? }
 *   { type: 'vector-lab:set-state', state: { r: 3 }, requestId? }
 * and receives
 *   { type: 'vector-lab:ready',  demo, state }                                   once, at start
 *   { type: 'vector-lab:state',  reason: 'change', demo, state }                 after every change
 *   { type: 'vector-lab:state',  reason: 'get', demo, state, camera, requestId } the answer to get-state
 *   { type: 'vector-lab:state',  reason: 'set', demo, state, applied, rejected, requestId }
 *
 * Only messages from the parent window are read (and, with `origin=` in the embed link, only from
 * that origin). Every message is checked field by field; anything else — another type, extra
 * junk, a non-plain object, a state that is not an object of values — is ignored without a word.
 * Nothing in a message is ever evaluated or inserted as HTML; state values are validated
 * against the demo's inputs like a link's.
 */
import type { VectorLabInstance } from '../lib/types';

export type RequestId = string | number;

export type ParentMessage =
  | { readonly type: 'vector-lab:get-state'; readonly requestId?: RequestId }
  | { readonly type: 'vector-lab:set-state'; readonly state: Record<string, unknown>; readonly requestId?: RequestId };

const MAX_KEYS = 200;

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
    if (keys.length > 4 || keys.some((k) => k !== 'type' && k !== 'state' && k !== 'requestId')) return null;
    const { type, requestId } = data;
    if (!validRequestId(requestId)) return null;
    const id = requestId === undefined ? {} : { requestId };
    if (type === 'vector-lab:get-state') {
      if ('state' in data) return null;
      return { type, ...id };
    }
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

export interface ParentBridgeOptions {
  /** The frame's window (embed.html's `window`). */
  readonly window: Window;
  /** Accept messages only from this origin and post only to it; default any origin ('*'). */
  readonly origin?: string;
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
  const post = (msg: Record<string, unknown>, to: string = allowed ?? '*') => {
    try {
      parent.postMessage(msg, to);
    } catch {
      /* the parent went away */
    }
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
    } else {
      const r = instance.setState(m.state);
      post({
        type: 'vector-lab:state', reason: 'set', demo: instance.demo, state: instance.getState(),
        applied: [...r.applied], rejected: r.rejected.map((x) => ({ name: x.name, reason: x.reason })), ...id,
      }, to);
    }
  };
  win.addEventListener('message', onMessage);
  const off = instance.on('change', (d) => post({ type: 'vector-lab:state', reason: 'change', demo: d.demo, state: d.state }));
  post({ type: 'vector-lab:ready', demo: instance.demo, state: instance.getState() });
  return () => {
    win.removeEventListener('message', onMessage);
    off();
  };
}
