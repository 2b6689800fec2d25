/**
 * How the task functions find a demo by its id. The task API takes demo ids, as a
 * server does (`checkTask('graze', 'ray-sphere', state)`), but the lab must not import the
 * registry of every demo just to look one up: a deep link loads only its own demo before its
 * first frame. So the demos are registered here — the public barrel (index.ts) registers the
 * whole registry; a lab registers the demos of its catalogue as they arrive.
 */
import type { DemoDefinition } from '../demos/types';

const known = new Map<string, DemoDefinition<any>>();

/** Makes `demos` findable by id (a demo with the same id replaces the earlier one). */
export function registerTaskDemos(demos: readonly DemoDefinition<any>[]): void {
  for (const d of demos) known.set(d.id, d);
}

/** The registered demo with this id, or undefined. */
export function lookupDemo(id: string): DemoDefinition<any> | undefined {
  return known.get(id);
}
