// The panel's on-screen watch (src/shell/panel/on-screen.ts) where there is no layout (Node): nothing is
// ever known to be out of sight, so a drag rewrites every section, as before issue 12. The
// browser behaviour (held while out of sight, caught up on scroll, resize and layout shift, the
// headroom in every demo) is checked in tests/e2e/formula-live.test.ts.
import { describe, expect, it } from 'vitest';
import { OnScreen } from '../../../src/shell/panel/on-screen';

describe('OnScreen without IntersectionObserver', () => {
  it('counts every element as on screen and never calls back', () => {
    let calls = 0;
    const screen = new OnScreen(() => calls++, {} as Element);
    const element = {} as Element;
    screen.observe(element);
    expect(screen.onScreen(element)).toBe(true);
    screen.dispose();
    expect(calls).toBe(0);
  });
});
