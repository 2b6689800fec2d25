/**
 * The browser's state and readouts against what the demo module computes in Node: the shared
 * vocabulary of the checks that compare a demo page with src/demos and src/core.
 */
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import type { DemoDefinition, DemoState, Readout, StateValue } from '../../../src/demos/types';

/** A demo's full state as window.vectorLab reports it. */
export type State = Record<string, StateValue>;
/** A demo's readouts as window.vectorLab reports them. */
export type Readouts = Record<string, Readout>;

/** The page's current state (the demo must be shown). */
export async function getState(page: Page): Promise<State> {
  return (await page.evaluate(() => window.vectorLab.getState()))! as State;
}

/** The page's current readouts (the demo must be shown). */
export async function getReadouts(page: Page): Promise<Readouts> {
  return (await page.evaluate(() => window.vectorLab.readouts()))! as Readouts;
}

/** Waits until the page's scene is drawn and its formula typeset. */
export function idle(page: Page): Promise<void> {
  return page.evaluate(() => window.vectorLab.idle());
}

/** The demo's default state, from its input declarations. */
export function defaults(demo: DemoDefinition<any>): State {
  return Object.fromEntries(demo.inputs.map((i) => [i.name, i.default as StateValue]));
}

/** What the demo module computes in Node for a state. */
export function nodeReadouts(demo: DemoDefinition<any>, state: State): Readouts {
  return { ...demo.readouts(state as DemoState, demo.compute(state as DemoState)) };
}

function close(a: number, b: number): boolean {
  return Object.is(a, b) || a === b || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Two readouts agree: numbers within 1e-9 relative, tuples entry by entry, null equal to null. */
export function readoutClose(a: Readout | undefined, e: Readout | undefined): boolean {
  if (e === null || e === undefined) return a === null || a === undefined;
  if (a === null || a === undefined) return false;
  if (typeof e === 'number') return typeof a === 'number' && close(a, e);
  return Array.isArray(a) && a.length === e.length && e.every((x, i) => close(a[i], x));
}

/** Browser readouts equal the expected ones: same keys, numbers within 1e-9 relative, null equal. */
export function expectReadouts(actual: Readouts, expected: Readouts, what: string): void {
  expect(Object.keys(actual), what).toEqual(Object.keys(expected));
  const wrong = Object.keys(expected).filter((k) => !readoutClose(actual[k], expected[k]));
  expect(wrong.map((k) => `${k}: browser ${JSON.stringify(actual[k])}, expected ${JSON.stringify(expected[k])}`), what).toEqual([]);
}

/** The keys whose values differ between two states. */
export function changedKeys(a: State, b: State): string[] {
  return Object.keys(b).filter((k) => JSON.stringify(a[k]) !== JSON.stringify(b[k]));
}
