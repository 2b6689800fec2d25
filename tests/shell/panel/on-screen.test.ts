// The panel's on-screen watch (src/shell/panel/on-screen.ts): with the browser's observers faked in
// Node, the gate holds what is out of sight and catches it up; where there are none, nothing is
// ever known to be out of sight, so a drag rewrites every section. The
// browser behaviour (held while out of sight, caught up on scroll, resize and layout shift) is
// checked in tests/e2e/formula-live.test.ts, the headroom in every demo by
// tests/e2e/demo-pages.test.ts (tests/e2e/checks/formula.ts).
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { OnScreen, SectionGate } from '../../../src/shell/panel/on-screen';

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

describe('SectionGate, with the observers the browser gives (faked in Node)', () => {
  type Entry = { target: Element; isIntersecting: boolean };
  let io: ((entries: Entry[]) => void) | null = null;
  let ro: (() => void) | null = null;
  const listeners = new Map<string, () => void>();
  const g = globalThis as Record<string, unknown>;
  const saved = { IntersectionObserver: g.IntersectionObserver, ResizeObserver: g.ResizeObserver, document: g.document, window: g.window };

  beforeEach(() => {
    g.IntersectionObserver = class { constructor(cb: (e: Entry[]) => void) { io = cb; } observe(): void {} disconnect(): void {} };
    g.ResizeObserver = class { constructor(cb: () => void) { ro = cb; } observe(): void {} disconnect(): void {} };
    const target = { addEventListener: (type: string, f: () => void) => listeners.set(type, f), removeEventListener: (type: string) => listeners.delete(type) };
    g.document = target;
    g.window = { ...target, innerWidth: 1280, innerHeight: 800 };
  });
  afterEach(() => Object.assign(g, saved));

  /** A section: its element (with a box), and the snapshots it was shown. */
  function section(top: number): { element: HTMLElement & { top: number }; shown: number[]; show(s: { n: number }): void } {
    const element = { top, getBoundingClientRect: () => ({ top: element.top, bottom: element.top + 100, left: 900, right: 1260 }) } as unknown as HTMLElement & { top: number };
    const s = { element, shown: [] as number[], show(u: { n: number }) { s.shown.push(u.n); } };
    return s;
  }
  const snap = (n: number) => ({ n }) as never;

  it('holds a section out of sight during a drag, and shows it the last snapshot when it may come into view', () => {
    const out = section(2000);
    const inView = section(100);
    const panel = { children: [out.element, inView.element], getBoundingClientRect: () => ({ top: 0, bottom: 800, left: 880, right: 1280 }) } as unknown as HTMLElement;
    const gate = new SectionGate(panel, () => true);
    io!([{ target: out.element, isIntersecting: false }, { target: inView.element, isIntersecting: true }]);
    expect(gate.hold(out as never, snap(1), true)).toBe(true);
    expect(gate.hold(out as never, snap(2), true)).toBe(true);
    expect(gate.hold(inView as never, snap(2), true)).toBe(false); // in sight: shown by the caller
    expect(gate.hold(out as never, snap(3), false)).toBe(false); // no drag: never held
    expect(out.shown).toEqual([]);
    // A scroll brings nothing new unless a section comes into view; the observer says one did.
    expect(gate.hold(out as never, snap(4), true)).toBe(true);
    io!([{ target: out.element, isIntersecting: true }]);
    expect(out.shown).toEqual([4]);
    expect(gate.hold(out as never, snap(5), true)).toBe(false);
    gate.dispose();
  });

  it('a section moved into view by a size change above it is caught up in that layout (ResizeObserver)', () => {
    const out = section(2000);
    const panel = { children: [out.element], getBoundingClientRect: () => ({ top: 0, bottom: 800, left: 880, right: 1280 }) } as unknown as HTMLElement;
    const gate = new SectionGate(panel, () => true);
    io!([{ target: out.element, isIntersecting: false }]);
    expect(gate.hold(out as never, snap(7), true)).toBe(true);
    ro!(); // still below the fold: nothing
    expect(out.shown).toEqual([]);
    out.element.top = 300;
    ro!();
    expect(out.shown).toEqual([7]);
    gate.dispose();
  });

  it('catchUp() shows every held section its last snapshot once, and clear() forgets them', () => {
    const a = section(2000), b = section(3000);
    const panel = { children: [a.element, b.element], getBoundingClientRect: () => ({ top: 0, bottom: 800, left: 880, right: 1280 }) } as unknown as HTMLElement;
    const gate = new SectionGate(panel, (s) => s !== (b as never));
    io!([{ target: a.element, isIntersecting: false }, { target: b.element, isIntersecting: false }]);
    gate.hold(a as never, snap(1), true);
    gate.hold(b as never, snap(1), true);
    gate.catchUp();
    gate.catchUp();
    expect(a.shown).toEqual([1]);
    expect(b.shown, 'a section that no longer wants updates (hidden) is not shown').toEqual([]);
    gate.hold(a as never, snap(2), true);
    gate.clear();
    gate.catchUp();
    expect(a.shown).toEqual([1]);
    gate.dispose();
  });
});
