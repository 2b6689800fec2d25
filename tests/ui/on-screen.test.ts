// The panel's on-screen watch (src/ui/on-screen.ts) where there is no layout (Node): nothing is
// ever known to be out of sight, so a drag rewrites every section, as before issue 12. The
// browser behaviour (deferred while out of sight, caught up on scroll, resize and layout shift)
// is checked in tests/e2e/formula-live.test.ts.
import { describe, expect, it } from 'vitest';
import { HEADROOM_PX, OnScreen } from '../../src/ui/on-screen';

describe('OnScreen without IntersectionObserver', () => {
  it('counts every element as on screen and never calls back', () => {
    let calls = 0;
    const screen = new OnScreen(() => calls++);
    const element = {} as Element;
    screen.observe(element);
    expect(screen.onScreen(element)).toBe(true);
    screen.unobserve(element);
    screen.dispose();
    expect(calls).toBe(0);
  });

  it('leaves less headroom than any section has above its first number (35 px formula, 25 px values)', () => {
    expect(HEADROOM_PX).toBeGreaterThan(0);
    expect(HEADROOM_PX).toBeLessThan(25);
  });
});
