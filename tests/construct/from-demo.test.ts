// The demos written as constructions: in the default and the preset state, every linked
// object's value equals the demo's own readout (computed as tests/demos do: compute, then
// readouts), and the conversions' defaults are the demos'.
import { describe, expect, it } from 'vitest';
import type { DemoDefinition, DemoState, Readout } from '../../src/demos/types';
import { demos } from '../../src/demos/registry';
import { constructionFromDemo, demoConversion, demosWithConstructions, evaluate } from '../../src/construct';

const byId = new Map(demos.map((d) => [d.id, d]));

function readoutsOf(demo: DemoDefinition<any>, state: DemoState): Readonly<Record<string, Readout>> {
  return demo.readouts(state, demo.compute(state));
}

function stateOf(demo: DemoDefinition<any>, over: DemoState = {}): DemoState {
  return { ...Object.fromEntries(demo.inputs.map((i) => [i.name, i.default])), ...over };
}

/** Equal to the last few ulps (the geometric method and the construction's quadratic may round apart). */
function expectClose(actual: unknown, expected: Readout, what: string): void {
  const a = typeof actual === 'number' ? [actual] : (actual as number[]);
  const e = typeof expected === 'number' ? [expected] : (expected as number[]);
  expect(a.length, what).toBe(e.length);
  a.forEach((x, i) => expect(Math.abs(x - e[i]), `${what}[${i}]: ${x} vs ${e[i]}`).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(e[i]))));
}

describe('constructionFromDemo', () => {
  it('covers at least the eight demos of the issue', () => {
    expect([...demosWithConstructions()].sort()).toEqual(
      ['cross-product', 'distance-point-plane', 'dot-product', 'plane', 'projection', 'ray-polygon', 'ray-sphere', 'reflection'],
    );
  });

  for (const id of demosWithConstructions()) {
    const demo = byId.get(id)!;
    const conv = demoConversion(id)!;

    it(`${id}: its defaults are the demo's`, () => {
      for (const [k, v] of Object.entries(conv.defaults)) expect(demo.inputs.find((i) => i.name === k)?.default, k).toEqual(v);
      for (const name of Object.keys(conv.readouts)) expect(Object.keys(readoutsOf(demo, stateOf(demo))), name).toContain(name);
    });

    const states: [string, DemoState][] = [['default', stateOf(demo)]];
    if (demo.preset) states.push(['preset', stateOf(demo, demo.preset.state)]);
    for (const [which, state] of states) {
      it(`${id}, ${which} state: the construction's values are the demo's readouts`, () => {
        const parsed = constructionFromDemo(id, state);
        if (parsed.kind !== 'ok') throw new Error(parsed.errors.map((e) => e.text).join('\n'));
        const e = evaluate(parsed.construction);
        const readouts = readoutsOf(demo, state);
        let compared = 0;
        for (const [name, link] of Object.entries(conv.readouts)) {
          const want = readouts[name];
          const got = e.get(link.id);
          if (want === null || want === undefined) {
            expect(got === undefined || got.kind === 'undefined', `${name} is null in the demo`).toBe(true);
            continue;
          }
          expect(got?.kind, `${name} (${link.id}): ${got?.kind === 'undefined' ? got.message : 'absent'}`).toBe('ok');
          if (got?.kind !== 'ok') continue;
          const value = link.scale === undefined ? got.value : (got.value as number) * link.scale;
          if (id === 'ray-sphere' && state.method === 'geometric') expectClose(value, want, name);
          else if (link.scale === undefined) expect(value, name).toEqual(want);
          else expectClose(value, want, name);
          compared++;
        }
        expect(compared).toBeGreaterThanOrEqual(3);
      });
    }
  }

  it('the projection onto a plane (onto = N) too', () => {
    const demo = byId.get('projection')!;
    const state = stateOf(demo, { onto: 'N' });
    const e = evaluate((constructionFromDemo('projection', state) as unknown as { construction: never }).construction);
    const r = readoutsOf(demo, state);
    for (const [name, id] of [['p', 'p'], ['r', 'r'], ['p + r', 'sum'], ['B•N', 'BN'], ['|N|²', 'NN']]) expect(e.get(id), name).toMatchObject({ kind: 'ok', value: r[name] });
  });

  it('a missed ray: the hit is undefined in the construction and null in the demo', () => {
    const demo = byId.get('ray-sphere')!;
    const state = stateOf(demo, { v: [2, 0, 0], P0: [-4, 6, 0] });
    expect(readoutsOf(demo, state).t).toBeNull();
    const e = evaluate((constructionFromDemo('ray-sphere', state) as unknown as { construction: never }).construction);
    expect(e.get('t')).toMatchObject({ kind: 'undefined', root: 't', reason: 'no-real-roots' });
  });

  it('an unknown demo, or a state the format refuses, is invalid with the reason', () => {
    expect(constructionFromDemo('ray-tracer', {})).toMatchObject({ kind: 'invalid' });
    const bad = constructionFromDemo('dot-product', { u: [1, NaN, 0] });
    expect(bad.kind === 'invalid' && bad.errors[0].text).toBe('objects[0].value “u”: y: NaN is not a finite number');
  });
});
