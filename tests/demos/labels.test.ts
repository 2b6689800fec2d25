// The labels a demo asks the scene for: short, and never piled up at one spot in its default
// and preset pictures (the scene's layout moves labels that collide on screen, but it cannot
// untangle four labels anchored at one place). Anchors are where src/scene puts them.
import { beforeAll, describe, expect, it } from 'vitest';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { defaults, presetOf, sampleStates } from './arbitraries';
import { labelAnchors, type Anchor } from './label-anchors';
import { loadDemoCodes } from '../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

/** At most this many labels within PILE_RADIUS of any one label. */
const MAX_TOGETHER = 3;
/** A fraction of the picture's extent (the largest side of the anchors' bounding box). */
const PILE_RADIUS = 0.12;
const MAX_LENGTH = 40;

function anchorsOf(demo: DemoDefinition<unknown>, state: DemoState): Anchor[] {
  return labelAnchors(demo.draw(state, demo.compute(state)));
}

/** The biggest group of labels within PILE_RADIUS × extent of one of them. */
function biggestPile(anchors: readonly Anchor[]): string[] {
  const extent = Math.max(...[0, 1, 2].map((k) => Math.max(...anchors.map((a) => a.at[k])) - Math.min(...anchors.map((a) => a.at[k]))));
  const radius = PILE_RADIUS * extent;
  let pile: string[] = [];
  for (const a of anchors) {
    const near = anchors.filter((b) => Math.hypot(a.at[0] - b.at[0], a.at[1] - b.at[1], a.at[2] - b.at[2]) <= radius).map((b) => b.text);
    if (near.length > pile.length) pile = near;
  }
  return pile;
}

describe('labels the demos ask for', () => {
  for (const demo of demos) {
    it(`${demo.id}: no pile of labels in the default or preset picture; every label short`, () => {
      for (const state of [defaults(demo), presetOf(demo)]) {
        const pile = biggestPile(anchorsOf(demo, state));
        expect(pile.length, `labels piled up: ${JSON.stringify(pile)}`).toBeLessThanOrEqual(MAX_TOGETHER);
      }
      for (const state of [defaults(demo), presetOf(demo), ...sampleStates(demo, 30)]) {
        for (const a of anchorsOf(demo, state)) expect(a.text.length, a.text).toBeLessThanOrEqual(MAX_LENGTH);
      }
    });
  }
});
