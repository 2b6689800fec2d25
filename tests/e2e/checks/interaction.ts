/**
 * A demo under the user's hands: a real pointer drag of a handle (or of the first slider, for a
 * demo without handles) and a keyboard nudge change the state and the readouts — which equal
 * what the demo module and src/core compute in Node for the browser's new state.
 */
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { DemoDefinition } from '../../../src/demos/types';
import { formatTuple } from '../../../src/shell/panel/format';
import { expectIndependent } from './core-independent';
import { changedKeys, expectReadouts, getReadouts, getState, idle, nodeReadouts } from './readouts';

interface ScreenHandle { name: string; x: number; y: number; visible: boolean }

/** Whether the demo has point or vector inputs (handles in the picture). */
export function hasHandles(demo: DemoDefinition<any>): boolean {
  return demo.inputs.some((i) => i.kind === 'point' || i.kind === 'vector');
}

/** A visible handle away from the canvas edges and from the other handles, in input order. */
export async function pickHandle(page: Page): Promise<ScreenHandle | null> {
  const hs = (await page.evaluate(() => window.vectorLab.handles())) as ScreenHandle[];
  const box = (await page.locator('.vgl-canvas').boundingBox())!;
  return hs.find((h) => h.visible
    && h.x > box.x + 60 && h.x < box.x + box.width - 100 && h.y > box.y + 60 && h.y < box.y + box.height - 60
    && !hs.some((o) => o !== h && o.visible && Math.hypot(o.x - h.x, o.y - h.y) < 30)) ?? null;
}

/** A real drag: press at (x, y), move by (dx, dy) in steps, release. */
export async function drag(page: Page, x: number, y: number, dx: number, dy: number, steps = 4): Promise<void> {
  await page.mouse.move(x, y);
  await page.mouse.down();
  try {
    for (let i = 1; i <= steps; i++) await page.mouse.move(x + (dx * i) / steps, y + (dy * i) / steps);
  } finally {
    await page.mouse.up();
  }
  await idle(page);
}

/** Tab from the toolbar's last control (just before the handle buttons) until the button of `name` has the focus. */
async function tabToHandle(page: Page, name: string): Promise<void> {
  await page.evaluate(() => {
    // The toolbar's last control that is shown (the camera buttons are hidden on a desktop stage).
    const controls = [...document.querySelectorAll<HTMLElement>('.vgl-toolbar button:not([disabled]), .vgl-toolbar select')]
      .filter((c) => c.getClientRects().length > 0);
    controls[controls.length - 1].focus();
  });
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press('Tab');
    if ((await page.evaluate(() => document.activeElement?.getAttribute('data-handle'))) === name) return;
  }
  throw new Error(`Tab never reached the handle button of ${name}`);
}

/** A real pointer drag changes the state (the dragged input only) and the readouts, which match src/core for the new state. */
export async function checkDrag(page: Page, demo: DemoDefinition<any>): Promise<void> {
  const before = await getState(page);
  const readoutsBefore = await getReadouts(page);
  const tableBefore = await page.textContent('.vgl-readouts');
  let dragged: string;
  if (hasHandles(demo)) {
    const h = await pickHandle(page);
    expect(h, 'a visible handle to drag').not.toBeNull();
    dragged = h!.name;
    await drag(page, h!.x, h!.y, 40, -30);
  } else {
    // No point or vector inputs (handedness): drag the first slider of the panel instead.
    const scalar = demo.inputs.find((i) => i.kind === 'scalar')!;
    dragged = scalar.name;
    const slider = page.locator(`.lil-gui [data-input="${scalar.name}"] .lil-slider`);
    await slider.scrollIntoViewIfNeeded();
    const box = (await slider.boundingBox())!;
    await drag(page, box.x + box.width / 2, box.y + box.height / 2, box.width / 5, 0);
  }
  const after = await getState(page);
  expect(changedKeys(before, after), `dragging ${dragged}`).toEqual([dragged]);
  const readouts = await getReadouts(page);
  expect(readouts, 'the readouts changed').not.toEqual(readoutsBefore);
  expect(await page.textContent('.vgl-readouts'), 'the values table changed').not.toBe(tableBefore);
  expectReadouts(readouts, nodeReadouts(demo, after), `${demo.id} after dragging ${dragged}`);
  expectIndependent(demo.id, after, readouts);
  expect(await page.evaluate(() => window.vectorLab.error())).toBeNull();
}

/** A keyboard nudge moves the focused handle by one step (a slider's field: ↑), and the live region says so. */
export async function checkNudge(page: Page, demo: DemoDefinition<any>): Promise<void> {
  const before = await getState(page);
  if (!hasHandles(demo)) {
    // Its sliders' number fields take the arrow keys instead (lil-gui: ↑ = one step).
    const scalar = demo.inputs.find((i) => i.kind === 'scalar')!;
    if (scalar.kind !== 'scalar') throw new Error('no scalar');
    const field = page.locator(`.lil-gui [data-input="${scalar.name}"] input`);
    await field.focus();
    await page.keyboard.press('ArrowUp');
    await field.blur();
    const after = await getState(page);
    expect(after[scalar.name]).toBeCloseTo(Math.min(scalar.max, (before[scalar.name] as number) + scalar.step), 9);
    expect(changedKeys(before, after)).toEqual([scalar.name]);
    expectReadouts(await getReadouts(page), nodeReadouts(demo, after), `${demo.id} after the arrow key`);
    return;
  }
  const h = (await pickHandle(page)) ?? ((await page.evaluate(() => window.vectorLab.handles())) as ScreenHandle[])[0];
  await tabToHandle(page, h.name);
  await page.keyboard.press('ArrowRight');
  const after = await getState(page);
  expect(changedKeys(before, after)).toEqual([h.name]);
  const b = before[h.name] as number[], a = after[h.name] as number[];
  expect(a[0]).toBeCloseTo(b[0] + 0.1, 9);
  expect(a.slice(1)).toEqual(b.slice(1));
  const said = await page.evaluate(() => window.vectorLab.debug.announcement());
  expect(said).toContain(`${h.name} (`);
  expect(said).toContain(formatTuple(a)); // by the lab's one display rule
  expect(await page.textContent('.vgl-handle-key[data-handle="' + h.name + '"]')).toContain(h.name);
  await idle(page);
  const readouts = await getReadouts(page);
  expectReadouts(readouts, nodeReadouts(demo, after), `${demo.id} after nudging ${h.name}`);
  expectIndependent(demo.id, after, readouts);
}
