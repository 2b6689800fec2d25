/**
 * Waiting for the first frame without hanging on it: a hidden page or frame (display: none, a
 * background tab, an off-screen cross-origin iframe) draws no frame, and what waits for its
 * first one — embed.html's connection to its parent page — must still run. (Its own
 * module, not shell/dom/dom.ts: only embed.html needs it, and dom.ts is in the lab page's first bytes.)
 */
import { afterNextFrame } from './dom';

/** Runs `f` once, after the next frame has been drawn (like {@link afterNextFrame}) — or after `ms` when no frame comes first. */
export function afterNextFrameOr(ms: number, f: () => void): void {
  let done = false;
  const once = () => {
    if (done) return;
    done = true;
    f();
  };
  afterNextFrame(once);
  setTimeout(once, ms);
}
