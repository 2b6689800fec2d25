/**
 * Work for the browser's idle time (after the frame's own work): requestIdleCallback where there
 * is one (not in Safari before 18), else a timer with a 10 ms budget.
 */
export function onIdle(f: (deadline: IdleDeadline) => void): number {
  if (typeof requestIdleCallback === 'function') return requestIdleCallback(f);
  return window.setTimeout(() => {
    const end = performance.now() + 10;
    f({ didTimeout: false, timeRemaining: () => Math.max(0, end - performance.now()) });
  }, 50);
}

/** Cancels work scheduled with {@link onIdle}. */
export function cancelIdle(id: number): void {
  if (typeof cancelIdleCallback === 'function') cancelIdleCallback(id);
  else window.clearTimeout(id);
}
