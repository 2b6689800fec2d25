// Every demo's formula panel typesets: each TeX string of every row (symbolic, substituted,
// result) goes through KaTeX with throwOnError, for the default state, the preset and seeded
// random states a user can drag into. A KaTeX error shows as raw red TeX in the panel.
import { beforeAll, describe, expect, it } from 'vitest';
import katex from 'katex';
import { demos } from '../../src/demos/registry';
import type { DemoDefinition, DemoState } from '../../src/demos/types';
import { defaults, presetOf, sampleStates } from './arbitraries';
import { loadDemoCodes } from '../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

/** Every TeX string of the demo's formula panel in `state`. */
function texOf(demo: DemoDefinition<unknown>, state: DemoState): string[] {
  const view = demo.formula(state, demo.compute(state));
  return view.lines.flatMap((l) => [l.symbolic, l.substituted, l.result]).filter((t): t is string => t !== undefined && t !== '');
}

/** The KaTeX error for `tex`, or null when it typesets. LaTeX-incompatible input (strict mode) counts as an error too. */
function katexError(tex: string): string | null {
  try {
    katex.renderToString(tex, {
      throwOnError: true,
      strict: (code: string, message: string) => {
        throw new Error(`strict ${code}: ${message}`);
      },
    });
    return null;
  } catch (e) {
    return (e as Error).message;
  }
}

function errorsIn(demo: DemoDefinition<unknown>, states: readonly DemoState[]): string[] {
  const out: string[] = [];
  for (const state of states) {
    for (const tex of texOf(demo, state)) {
      const err = katexError(tex);
      if (err) out.push(`${err}\n    in ${tex}\n    state ${JSON.stringify(state)}`);
    }
  }
  return out;
}

describe('KaTeX typesets every formula row', () => {
  it('catches the error of ≠ inside \\text (the old matrix-transform result line)', () => {
    expect(katexError('\\text{T1 T2 ≠ T2 T1: the order matters}')).not.toBeNull();
    expect(katexError('T_1 T_2 \\ne T_2 T_1:\\ \\text{the order matters}')).toBeNull();
  });

  for (const demo of demos) {
    it(`${demo.id}: default, preset and 30 random states`, () => {
      const states = [defaults(demo), presetOf(demo), ...sampleStates(demo, 30)];
      expect(errorsIn(demo, states)).toEqual([]);
    });
  }
});
