// afterNextFrameOr (src/shell/dom/after-frame.ts) in Node, with fake timers and a fake requestAnimationFrame:
// what waits for the first frame runs once, after the frame — or after the timeout when no
// frame comes (a hidden embed still connects to its page).
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { afterNextFrameOr } from '../../../src/shell/dom/after-frame';

let frames: (() => void)[] = [];

beforeEach(() => {
  vi.useFakeTimers();
  frames = [];
  vi.stubGlobal('requestAnimationFrame', (f: () => void) => frames.push(f));
});

afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

const drawFrame = () => {
  for (const f of frames.splice(0)) f();
};

describe('afterNextFrameOr', () => {
  it('runs once just after the next frame, not again at the timeout', () => {
    const f = vi.fn();
    afterNextFrameOr(1000, f);
    vi.advanceTimersByTime(10);
    expect(f).not.toHaveBeenCalled(); // no frame yet
    drawFrame();
    vi.advanceTimersByTime(0);
    expect(f).toHaveBeenCalledTimes(1);
    vi.advanceTimersByTime(2000);
    expect(f).toHaveBeenCalledTimes(1);
  });

  it('runs once at the timeout when no frame comes, not again when one does', () => {
    const f = vi.fn();
    afterNextFrameOr(1000, f);
    vi.advanceTimersByTime(999);
    expect(f).not.toHaveBeenCalled();
    vi.advanceTimersByTime(1);
    expect(f).toHaveBeenCalledTimes(1);
    drawFrame();
    vi.advanceTimersByTime(10);
    expect(f).toHaveBeenCalledTimes(1);
  });
});
