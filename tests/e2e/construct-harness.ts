/**
 * Helpers of the Construct mode browser test (construct.test.ts; not a test file): what the page
 * shows (objects, readouts, handles, the tool's prompt), places on the canvas, Tab navigation,
 * the axe audit, and the check that a cross product follows in the readouts, the formula's TeX
 * and the typeset panel.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Frame, Page } from 'playwright-core';
import { expect } from 'vitest';
import type { ConsoleCollector } from './harness';
import { cross, texNumbers } from './construct-fixtures';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** A page or a frame with the lab's API. */
export type Target = Page | Frame;

export const idle = (t: Target) => t.evaluate(() => window.vectorLab.idle());
export const ids = (t: Target) => t.evaluate(() => (window.vectorLab.construction()?.objects as { id: string }[] | undefined)?.map((o) => o.id) ?? null);
export const readouts = (t: Target) => t.evaluate(() => window.vectorLab.readouts()!);
export const handle = async (t: Target, name: string) => (await t.evaluate(() => window.vectorLab.handles())).find((h) => h.name === name)!;
export const said = (t: Target) => t.evaluate(() => `${document.querySelector('.vgl-construct-prompt')?.textContent} | ${document.querySelector('.vgl-construct-said')?.textContent}`);

/** A place on the canvas, as fractions of its size. */
export async function spot(t: Target, fx: number, fy: number): Promise<{ x: number; y: number }> {
  return t.evaluate(([a, b]) => {
    const r = document.querySelector('.vgl-canvas')!.getBoundingClientRect();
    return { x: r.left + r.width * a, y: r.top + r.height * b };
  }, [fx, fy] as const);
}

/** Presses Tab until the focused element matches `selector` (it must be reachable by Tab). */
export async function tabTo(page: Page, selector: string, max = 120): Promise<void> {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => !!document.activeElement?.matches(s), selector)) return;
  }
  throw new Error(`Tab never reached ${selector}`);
}

/** axe-core's violations in `t` (WCAG 2 A/AA and best practices), one line each. */
export async function audit(t: Target): Promise<string[]> {
  if (!(await t.evaluate(() => 'axe' in window))) await t.addScriptTag({ content: AXE });
  return t.evaluate(async () => {
    const axe = (window as unknown as { axe: typeof import('axe-core') }).axe;
    const r = await axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'] }, resultTypes: ['violations'], iframes: false });
    return r.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${n.target.join(' ')} — ${n.html.slice(0, 120)}`));
  });
}

/** v2 = cross(v, v1) in the readouts, and the formula's result shows the same numbers (3 decimals) in TeX and in the typeset panel. */
export async function expectCrossFollows(t: Target, u: string, v: string, n: string): Promise<void> {
  const r = await readouts(t);
  const want = cross(r[u] as number[], r[v] as number[]);
  (r[n] as number[]).forEach((x, i) => expect(x).toBeCloseTo(want[i], 9));
  const line = await t.evaluate((id) => window.vectorLab.formula()!.lines.find((l) => l.symbolic.startsWith(`${id} =`) || l.symbolic.startsWith(`${id.replace(/(\d+)$/, '_{$1}')} =`))!, n);
  const shown = texNumbers(line.result!);
  expect(shown).toHaveLength(3);
  shown.forEach((x, i) => expect(Math.abs(x - (r[n] as number[])[i])).toBeLessThanOrEqual(5e-4 + 1e-9));
  const typeset = await t.evaluate(() => [...document.querySelectorAll('.vgl-formula-row:not([hidden])')].map((e) => e.textContent ?? '').join(' '));
  for (const x of shown) expect(typeset.replace(/−/g, '-')).toContain(String(x));
}

export function expectClean(o: { console: ConsoleCollector; foreign?: string[] }): void {
  expect(o.console.problems()).toEqual([]);
  expect(o.foreign ?? []).toEqual([]);
}
