// The companion seam (src/shell/state/contributions.ts, src/surfaces/companions.ts): what a companion adds
// to a demo's outputs, and when the lens companion is shown.
import { describe, expect, it } from 'vitest';
import { COMPANION_CONDITIONS, COMPANIONS } from '../../../src/surfaces/features';
import { withContributions } from '../../../src/shell/state/contributions';
import { NO_OUTPUTS } from '../../../src/shell/state/run-demo';
import { demos } from '../../../src/demos/registry';
import { LENS_DEMOS } from '../../../src/lens';

const own = { ...NO_OUTPUTS, drawables: [{ kind: 'point', key: 'P0', at: [0, 0, 0] }] as const, readouts: { t: 2, P: [1, 2, 3] } };

describe('withContributions', () => {
  it('no contributions: the outputs themselves', () => {
    expect(withContributions(own, [])).toBe(own);
  });
  it('drawables after the demo\'s, readouts after the demo\'s; the demo\'s own name wins', () => {
    const out = withContributions(own, [
      { drawables: [{ kind: 'point', key: 'lens:verdict0', at: [1, 1, 1], color: 'bad', label: 'textbook: false miss ✗' }], readouts: { 'ulps textbook': 3, t: 99 } },
      { readouts: { 'ulps stable': 0 } },
      {},
    ]);
    expect(out.drawables.map((d) => d.key)).toEqual(['P0', 'lens:verdict0']);
    expect(out.readouts).toEqual({ t: 2, P: [1, 2, 3], 'ulps textbook': 3, 'ulps stable': 0 });
    expect(Object.keys(out.readouts)).toEqual(['t', 'P', 'ulps textbook', 'ulps stable']);
    // The demo's own outputs are not changed.
    expect(own.drawables).toHaveLength(1);
    expect(own.readouts).toEqual({ t: 2, P: [1, 2, 3] });
  });
});

describe('the companions of Construct mode', () => {
  it('"Edit as construction" on the demos the model expresses only; no Tasks section for a construction; its panel is named', () => {
    const find = (id: string) => demos.find((d) => d.id === id)!;
    expect(COMPANION_CONDITIONS['construct-entry']({}, find('cross-product'))).toBe(true);
    expect(COMPANION_CONDITIONS['construct-entry']({}, find('handedness'))).toBe(false);
    expect(COMPANION_CONDITIONS.task({}, find('cross-product'))).toBe(true);
    expect(COMPANION_CONDITIONS.task({}, { ...find('cross-product'), id: 'construct' })).toBe(false);
    expect(typeof COMPANIONS.construct).toBe('function');
  });
});

describe('the lens companion', () => {
  it('is named in companions.ts, shown only while the state has lens: true', () => {
    expect(typeof COMPANIONS.lens).toBe('function');
    const demo = demos[0];
    expect(COMPANION_CONDITIONS.lens({ lens: true }, demo)).toBe(true);
    expect(COMPANION_CONDITIONS.lens({ lens: false }, demo)).toBe(false);
    expect(COMPANION_CONDITIONS.lens({}, demo)).toBe(false);
  });
  it('every demo the lens knows asks for it and declares the lens toggle (off by default); no other demo does', () => {
    for (const d of demos) {
      const lens = d.inputs.find((i) => i.name === 'lens');
      if ((LENS_DEMOS as readonly string[]).includes(d.id)) {
        expect(d.panels).toContain('lens');
        expect(lens).toMatchObject({ kind: 'toggle', default: false, valueLimit: 1e15 });
      } else {
        expect(d.panels ?? []).not.toContain('lens');
        expect(lens).toBeUndefined();
      }
    }
  });
});
