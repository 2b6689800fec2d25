// connectParent (src/surfaces/embed/messages.ts) in Node, over a fake frame and instance: a bridge connected
// after the demo was shown (embed.html connects it just after its first frame) posts what a
// bridge connected at once would have — ready as the demo was shown, the errors, what the demo
// did meanwhile, then the answers to the parent's messages that waited — in that order.
import { describe, expect, it } from 'vitest';
import { connectParent, type EarlyStart } from '../../../src/surfaces/embed/messages';
import type { ChangeDetail, VectorLabInstance } from '../../../src/surfaces/types';

/** A frame whose parent records what is posted to it, and an instance with a state `r`. */
function fixture() {
  const posted: Record<string, unknown>[] = [];
  const parent = { postMessage: (m: Record<string, unknown>) => void posted.push(m) };
  const listeners: ((e: MessageEvent) => void)[] = [];
  const win = {
    parent,
    addEventListener: (_: string, fn: (e: MessageEvent) => void) => void listeners.push(fn),
    removeEventListener: (_: string, fn: (e: MessageEvent) => void) => void listeners.splice(listeners.indexOf(fn), 1),
  } as unknown as Window;
  let state = { r: 5 };
  const changeListeners = new Set<(d: ChangeDetail) => void>();
  const instance = {
    demo: 'ray-sphere',
    getState: () => ({ ...state }),
    getCamera: () => null,
    getTask: () => null,
    taskError: () => null,
    check: () => null,
    setState: (partial: Record<string, unknown>) => {
      state = { ...state, ...(partial as { r: number }) };
      for (const fn of changeListeners) fn({ demo: 'ray-sphere', state: { ...state } });
      return { applied: Object.keys(partial), rejected: [] };
    },
    on: (event: string, fn: (d: ChangeDetail) => void) => {
      if (event !== 'change') return () => undefined;
      changeListeners.add(fn);
      return () => void changeListeners.delete(fn);
    },
  } as unknown as VectorLabInstance;
  const fromParent = (data: unknown) => ({ source: parent, origin: 'https://course.example.org', data }) as unknown as MessageEvent;
  return { posted, win, instance, listeners, fromParent, changeListeners };
}

describe('connectParent', () => {
  it('connected at once: ready with the current state, then the errors; it answers messages and reports changes', () => {
    const f = fixture();
    const off = connectParent(f.instance, { window: f.win, errors: [{ reason: 'webgl', message: 'No WebGL.' }] });
    expect(f.posted).toEqual([
      { type: 'vector-lab:ready', demo: 'ray-sphere', state: { r: 5 }, task: null },
      { type: 'vector-lab:error', reason: 'webgl', message: 'No WebGL.' },
    ]);
    f.listeners[0](f.fromParent({ type: 'vector-lab:get-state', requestId: 1 }));
    expect(f.posted[2]).toMatchObject({ type: 'vector-lab:state', reason: 'get', state: { r: 5 }, requestId: 1 });
    off();
    expect(f.listeners).toHaveLength(0);
    expect(f.changeListeners.size).toBe(0);
  });

  it('connected later: ready as the demo was shown, the errors, what it did meanwhile, then the waiting messages, in order', () => {
    const f = fixture();
    const sent: string[] = [];
    const early: EarlyStart = {
      ready: { demo: 'ray-sphere', state: { r: 4 }, task: null },
      events: [
        { kind: 'post', send: () => sent.push(`resize after ${f.posted.length} messages`) },
        { kind: 'change', detail: { demo: 'ray-sphere', state: { r: 5 } } },
      ],
      inbox: [
        f.fromParent({ type: 'vector-lab:set-state', state: { r: 3 }, requestId: 'a' }),
        f.fromParent({ type: 'nonsense' }),
        { ...f.fromParent({ type: 'vector-lab:get-state', requestId: 'foreign' }), source: {} } as unknown as MessageEvent,
        f.fromParent({ type: 'vector-lab:get-state', requestId: 'b' }),
      ],
    };
    connectParent(f.instance, { window: f.win, errors: [{ reason: 'demo', message: 'No such demo.' }], early });
    expect(sent).toEqual(['resize after 2 messages']); // after ready and the error, before the change
    expect(f.posted.map((m) => [m.type, m.reason ?? null, m.requestId ?? null, (m.state as { r?: number } | undefined)?.r ?? null])).toEqual([
      ['vector-lab:ready', null, null, 4],
      ['vector-lab:error', 'demo', null, null],
      ['vector-lab:state', 'change', null, 5],
      ['vector-lab:state', 'change', null, 3],
      ['vector-lab:state', 'set', 'a', 3],
      ['vector-lab:state', 'get', 'b', 3],
    ]);
    // From then on it answers like a bridge connected at once.
    f.listeners[0](f.fromParent({ type: 'vector-lab:get-state', requestId: 'c' }));
    expect(f.posted.at(-1)).toMatchObject({ reason: 'get', requestId: 'c', state: { r: 3 } });
  });

  it('connected later with an origin: the waiting messages from another origin are ignored, like live ones', () => {
    const f = fixture();
    const other = { ...f.fromParent({ type: 'vector-lab:get-state', requestId: 'x' }), origin: 'https://elsewhere.example' } as unknown as MessageEvent;
    connectParent(f.instance, {
      window: f.win, origin: 'https://course.example.org',
      early: { ready: { demo: 'ray-sphere', state: { r: 5 }, task: null }, events: [], inbox: [other, f.fromParent({ type: 'vector-lab:get-state', requestId: 'y' })] },
    });
    expect(f.posted.map((m) => m.requestId ?? m.type)).toEqual(['vector-lab:ready', 'y']);
  });
});
