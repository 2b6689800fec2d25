// The address bar during a gesture (src/shell/links/address-bar.ts): written when the gesture ends
// or pauses for GESTURE_PAUSE_MS, never while it moves — with one timer per pause, not one per move.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { AddressBar, GESTURE_PAUSE_MS } from '../../../src/shell/links/address-bar';
import { defineDemo } from '../../../src/demos/types';

const demo = defineDemo({
  id: 'probe', title: 'Probe', part: 'I', dim: 3, explanation: '',
  inputs: [{ kind: 'scalar', name: 'k', description: 'a number', default: 1, min: 0, max: 10, step: 0.1 }],
  compute: () => ({}),
  draw: () => [],
  formula: () => ({ lines: [] }),
  readouts: () => ({}),
} as never);

describe('the address bar during a gesture', () => {
  let writes: string[];
  let state: { k: number };
  let sync: AddressBar;
  /** window.setTimeout calls. */
  let started = 0;

  beforeEach(() => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'performance', 'Date'] });
    writes = [];
    state = { k: 1 };
    const g = globalThis as Record<string, unknown>;
    started = 0;
    g.window = {
      addEventListener: () => undefined,
      setTimeout: (f: () => void, ms: number) => {
        started++;
        return setTimeout(f, ms);
      },
      clearTimeout,
    };
    g.location = { hash: '', pathname: '/', search: '' };
    g.history = { replaceState: (_: unknown, __: string, url: string) => writes.push(url), pushState: (_: unknown, __: string, url: string) => writes.push(url) };
    sync = new AddressBar({ currentDemo: demo as never, getState: () => state, view: { world: { handedness: 'right', up: 'y' } } as never, taskLink: null, followAddress: () => undefined }, true, new AbortController().signal);
  });

  afterEach(() => {
    vi.useRealTimers();
    const g = globalThis as Record<string, unknown>;
    delete g.window;
    delete g.location;
    delete g.history;
  });

  it('writes nothing while the gesture keeps moving, then once it has paused for GESTURE_PAUSE_MS', () => {
    for (let i = 0; i < 30; i++) {
      state = { k: 1 + i / 10 };
      sync.schedule(true);
      vi.advanceTimersByTime(100);
    }
    expect(writes).toEqual([]);
    vi.advanceTimersByTime(GESTURE_PAUSE_MS - 150);
    expect(writes).toEqual([]);
    vi.advanceTimersByTime(100);
    expect(writes).toHaveLength(1);
    expect(writes[0]).toContain('demo=probe');
  });

  it('keeps one timer for the whole gesture (a move does not start a new one)', () => {
    for (let i = 0; i < 10; i++) sync.schedule(true);
    expect(started).toBe(1);
    expect(vi.getTimerCount()).toBe(1);
  });

  it('the gesture\'s end (flush) writes at once and the pause timer writes nothing more', () => {
    sync.schedule(true);
    vi.advanceTimersByTime(300);
    state = { k: 4 };
    sync.flush();
    expect(writes).toHaveLength(1);
    vi.advanceTimersByTime(5 * GESTURE_PAUSE_MS);
    expect(writes).toHaveLength(1);
  });
});
