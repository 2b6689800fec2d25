/**
 * A demo's preset button: it loads the notes' worked example — the defaults with the preset's
 * values —, whose readouts match the demo module and src/core, and, where the notes work the
 * example out, show the notes' numbers in the values and the formula panel.
 */
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { DemoDefinition } from '../../../src/demos/types';
import { expectIndependent } from './core-independent';
import { shot } from './picture';
import { defaults, expectReadouts, getReadouts, getState, idle, nodeReadouts, readoutClose, type Readouts, type State } from './readouts';

/** The notes' worked examples: what the preset must show (readouts, and text of formula rows). */
export const worked: Record<string, { readouts: Readouts; rows: string[]; message?: RegExp }> = {
  'points-vectors': { readouts: { '|v|': Math.sqrt(13), '|Q − P|': Math.sqrt(13), 'Q − P': [2, 3] }, rows: ['13≈3.606', '⟨2,3⟩'] },
  determinant: { readouts: { 'det[u;v]': 2, area: 2 }, rows: ['4⋅3-2⋅5', '2'] },
  'add-scale': { readouts: { 'A + kB': [7, 5, 5] }, rows: ['⟨7,5,5⟩'] },
  'dot-product': { readouts: { 'u•v': 32 }, rows: ['1⋅4+2⋅5+3⋅6', '32'] },
  'line-ray': { readouts: { p: [6, -1, 7], v: [2, -1, 2], tv: [4, -2, 4] }, rows: ['⟨6,-1,7⟩'], message: /misprint/ },
  plane: { readouts: { 'A, B, C, D': [1, 0, -1, 0], 'P2 − P1': [0, -1, 0], 'P3 − P1': [1, 0, 1] }, rows: ['x-z=0'] },
  'viewer-axes': {
    readouts: { 'unit Vx': [1, 0, 0], 'unit Vy': [0, 1, 0], 'unit Vz': [0, 0, -1], Vx: [1, 0, 0], Vy: [0, 1, 0], Vz: [0, 0, -1] },
    rows: ['⟨1,0,0⟩', '⟨0,1,0⟩', '⟨0,0,-1⟩'],
  },
};

/** The formula panel's visible rows as plain text (KaTeX's HTML rendering, whitespace dropped, − as -). */
export async function formulaRows(page: Page): Promise<string[]> {
  const rows = await page.$$eval('.vgl-formula .vgl-formula-row:not([hidden]) .vgl-formula-tex', (els) =>
    els.map((e) => ((e.querySelector('.katex-html') as HTMLElement | null)?.innerText ?? '')));
  return rows.map((t) => t.replace(/[\s\u200b]+/g, '').replace(/\u2212/g, '-'));
}

/** The formula panel's message when one is shown, else null. */
export async function formulaMessage(page: Page): Promise<string | null> {
  const m = page.locator('.vgl-formula-message');
  return (await m.isVisible()) ? (await m.textContent()) ?? '' : null;
}

/**
 * Clicks the preset button (a real click) and checks what it shows; the screenshot
 * `<id>-preset` is saved. Every demo has a preset.
 */
export async function checkPreset(page: Page, demo: DemoDefinition<any>): Promise<void> {
  expect(demo.preset, 'every demo has a preset').toBeDefined();
  const button = page.locator('[data-action="preset"]');
  expect(await button.textContent()).toBe(demo.preset!.label);
  await button.click();
  await idle(page);
  const expectedState = { ...defaults(demo), ...demo.preset!.state } as State;
  const state = await getState(page);
  expect(state).toEqual(expectedState);
  const readouts = await getReadouts(page);
  expectReadouts(readouts, nodeReadouts(demo, state), `${demo.id} preset`);
  expect(expectIndependent(demo.id, state, readouts), 'an independent check with a value').toBeGreaterThan(0);
  const w = worked[demo.id];
  if (w) {
    for (const [k, e] of Object.entries(w.readouts)) expect(readoutClose(readouts[k], e), `${k} = ${JSON.stringify(readouts[k])}, notes ${JSON.stringify(e)}`).toBe(true);
    const rows = await formulaRows(page);
    for (const text of w.rows) expect(rows.some((r) => r.includes(text)), `formula panel shows ${text}: ${JSON.stringify(rows)}`).toBe(true);
    if (w.message) expect(await formulaMessage(page)).toMatch(w.message);
  }
  expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
  await shot(page, `${demo.id}-preset`);
}
