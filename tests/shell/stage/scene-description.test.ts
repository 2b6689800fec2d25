// The scene's text alternative as the shell builds it (src/shell/stage/scene-description.ts): the demo's
// own describe() for the state, and a plain sentence (never an exception) when that fails.
import { beforeAll, describe, expect, it } from 'vitest';
import { NO_OUTPUTS, runDemo } from '../../../src/shell/state/run-demo';
import { sceneSentence } from '../../../src/shell/stage/scene-description';
import { demos } from '../../../src/demos/registry';
import type { DemoDefinition } from '../../../src/demos/types';
import { defaults } from '../../demos/arbitraries';
import { loadDemoCodes } from '../../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

describe('sceneSentence', () => {
  it("is every demo's describe() for its default state", () => {
    for (const demo of demos) {
      const state = defaults(demo);
      const out = runDemo(demo, state);
      expect(sceneSentence(demo, state, out), demo.id).toBe(demo.describe(state, out.result));
    }
  });

  const base = demos[0] as DemoDefinition<any>;
  it('says the view is there when describe throws, is missing or says nothing', () => {
    const state = defaults(base);
    const out = runDemo(base, state);
    const throwing = { ...base, describe: () => { throw new Error('boom'); } };
    expect(sceneSentence(throwing, state, out)).toBe(`The ${base.dim}D view of ${base.title}. (Its description failed: boom.)`);
    const missing = { ...base, describe: undefined } as unknown as DemoDefinition<any>;
    expect(sceneSentence(missing, state, out)).toBe(`The ${base.dim}D view of ${base.title}.`);
    expect(sceneSentence({ ...base, describe: () => '  ' }, state, out)).toBe(`The ${base.dim}D view of ${base.title}.`);
  });

  it('gives the error when compute failed', () => {
    const out = { ...NO_OUTPUTS, error: 'This demo failed to compute its result: no' };
    expect(sceneSentence(base, defaults(base), out)).toBe(`The ${base.dim}D view of ${base.title}. This demo failed to compute its result: no`);
  });
});
