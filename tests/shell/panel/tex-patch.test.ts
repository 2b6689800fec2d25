// Live numbers in typeset formulas (src/shell/panel/tex-patch.ts): a typeset row whose numbers are
// rewritten by the probe's template is exactly what KaTeX gives for the new numbers — checked
// string for string against KaTeX in Node, for every demo's rows along seeded drags.
import { beforeAll, describe, expect, it } from 'vitest';
import katex from 'katex';
import { demos } from '../../../src/demos/registry';
import type { DemoDefinition, DemoState, StateValue } from '../../../src/demos/types';
import {
  bindTemplate, fillProbe, htmlPieces, htmlTexts, MAX_PROBED, patchTexts, probeCode, probeTex, readProbe, skeletonDigits, splitNumbers, type ProbeTemplate,
} from '../../../src/shell/panel/tex-patch';
import { defaults, presetOf } from '../../demos/arbitraries';
import { rng } from '../../bench/harness';
import { loadDemoCodes } from '../../../src/demos/load';

// The full result of every demo (DemoDefinition.load: the ray tracer's ray tree).
beforeAll(() => loadDemoCodes(demos));

/** The formula panel's KaTeX call (formula-panel.ts). */
const typeset = (tex: string) => katex.renderToString(tex, { throwOnError: false, strict: 'ignore', trust: false, output: 'htmlAndMathml' });

/** The template of `tex`'s skeleton, bound to `tex`'s own typeset, or null. */
function templateFor(tex: string): ProbeTemplate | null {
  const split = splitNumbers(tex);
  const probe = probeTex(split);
  if (probe === null) return null;
  const t = readProbe(htmlTexts(typeset(probe)), split.numbers.length, skeletonDigits(split));
  return t && bindTemplate(t, split.numbers, htmlTexts(typeset(tex))) ? t : null;
}

/** `html` with its text nodes replaced by `texts` and its TeX annotation by `tex` (escaped as KaTeX escapes). */
function withTexts(html: string, texts: readonly string[], tex: string): string {
  const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&#x27;');
  let i = 0;
  let annotation = false;
  return html.split(/(<[^>]*>)/).map((p) => {
    if (p.startsWith('<')) annotation = p.startsWith('<annotation');
    return p === '' || p.startsWith('<') ? p : annotation ? esc(tex) : esc(texts[i++]);
  }).join('');
}

describe('splitNumbers, probeCode, readProbe', () => {
  it('splits a TeX string at its numbers', () => {
    expect(splitNumbers('\\langle 1.25, -2, 3 \\rangle + a_{2}')).toEqual({ skeleton: '\\langle #, -#, # \\rangle + a_{#}', numbers: ['1.25', '2', '3', '2'] });
  });
  it('the digit of an unbraced script is part of the structure (t_{0} and t_0 typeset differently)', () => {
    expect(splitNumbers('P_0 + t^2 x^12 = 3')).toEqual({ skeleton: 'P_0 + t^2 x^1# = #', numbers: ['2', '3'] });
  });
  it('a one-digit group with a script is part of the structure (KaTeX places scripts of one character apart)', () => {
    expect(splitNumbers('{2}^{x} + {3.5}^{x} + {-2}^{x}')).toEqual({ skeleton: '{2}^{x} + {#}^{x} + {-#}^{x}', numbers: ['3.5', '2'] });
    const fill = (tex: string) => {
      const split = splitNumbers(tex);
      const probe = typeset(probeTex(split)!);
      return fillProbe(htmlPieces(probe), readProbe(htmlTexts(probe), split.numbers.length, skeletonDigits(split))!, split.numbers, tex);
    };
    for (const tex of ['t = {2}^{\\text{front}}', 't = {3.5}^{\\text{front}}', 't = {-3.482}^{\\text{front}}']) expect(fill(tex), tex).toBe(typeset(tex));
  });
  it('probe codes are five digits without a 9 inside, so no code reads across two', () => {
    const codes = Array.from({ length: MAX_PROBED }, (_, i) => probeCode(i));
    expect(new Set(codes).size).toBe(MAX_PROBED);
    for (const c of codes) expect(c).toMatch(/^1[0-8]{3}9$/);
    expect(probeTex({ skeleton: '#', numbers: Array(MAX_PROBED + 1).fill('1') })).toBeNull();
  });
  it('reads a code split by a superscript on its last digit (10^{7}: "1000" then "9")', () => {
    const t = readProbe(['x', '1000', '9', '10019'], 2)!;
    expect(t.nodes).toEqual([
      [{ kind: 'text', text: 'x' }],
      [{ kind: 'number', index: 0, part: 'head' }],
      [{ kind: 'number', index: 0, part: 'tail' }],
      [{ kind: 'number', index: 1, part: 'all' }],
    ]);
    expect(t.hidden).toEqual([]);
  });
  it('refuses digits that belong to no code, codes of numbers that do not exist, other splits', () => {
    expect(readProbe(['10009', '2'], 1)).toBeNull();
    expect(readProbe(['10019'], 1)).toBeNull();
    expect(readProbe(['100', '09'], 1)).toBeNull();
  });
  it('a number seen in no text node (a size) is hidden: it may not change', () => {
    const t = readProbe(['a', '10009'], 2)!;
    expect(t.hidden).toEqual([1]);
    expect(patchTexts(t, ['3', '2'], ['4', '2'], ['a', '3'])).toEqual(['a', '4']);
    expect(patchTexts(t, ['3', '2'], ['4', '5'], ['a', '3'])).toBeNull();
  });
  it('a split number cannot become one digit', () => {
    const t = readProbe(['1000', '9'], 1)!;
    expect(patchTexts(t, ['10'], ['12'], ['1', '0'])).toEqual(['1', '2']);
    expect(patchTexts(t, ['10'], ['7'], ['1', '0'])).toBeNull();
  });
  it('keeps the literal text of the nodes as they are (spaces where KaTeX wrote no-break spaces)', () => {
    const t = readProbe(['t\u00a0=\u00a010009\u00a0front'], 1)!;
    expect(bindTemplate(t, ['3.5'], ['t = 3.5 front'])).toBe(true);
    expect(patchTexts(t, ['3.5'], ['12.25'], ['t = 3.5 front'])).toEqual(['t = 12.25 front']);
    expect(bindTemplate(t, ['3.5'], ['t = 3.6 front'])).toBe(false);
  });
  it('htmlTexts decodes what KaTeX escapes', () => {
    expect(htmlTexts('<span>a &amp; b</span><b>&lt;&#x27;&quot;&gt;</b>&#8722;')).toEqual(['a & b', '<\'">', '−']);
  });
  it('htmlTexts leaves out the TeX source in the MathML annotation', () => {
    expect(htmlTexts('<mn>2</mn><annotation encoding="application/x-tex">t^2</annotation><b>x</b>')).toEqual(['2', 'x']);
  });
});

/** A drag of one point or vector input of `demo`: `steps` small seeded moves from `start`. */
function dragStates(demo: DemoDefinition<unknown>, start: Record<string, StateValue>, steps: number, seed: number): DemoState[] {
  const random = rng(seed);
  const tuples = demo.inputs.filter((i) => i.kind === 'point' || i.kind === 'vector');
  if (tuples.length === 0) return [];
  const input = tuples[Math.floor(random() * tuples.length)];
  const out: DemoState[] = [];
  let v = [...(start[input.name] as number[])];
  const dir = v.map(() => random() - 0.5);
  for (let s = 0; s < steps; s++) {
    v = v.map((x, k) => x + dir[k] * 0.37 + (random() - 0.5) * 0.05);
    if (demo.dim === 2 && v.length > 2) v[2] = 0;
    out.push({ ...start, [input.name]: v.map((x) => Math.round(x * 1e4) / 1e4) } as DemoState);
  }
  return out;
}

/** Every row of the formula view (symbolic, substituted, result), by line and key. */
function rowsOf(demo: DemoDefinition<unknown>, state: DemoState): Map<string, string> {
  const rows = new Map<string, string>();
  demo.formula(state, demo.compute(state)).lines.forEach((l, i) => {
    for (const k of ['symbolic', 'substituted', 'result'] as const) if (l[k]) rows.set(`${i}.${k}`, l[k]!);
  });
  return rows;
}

describe('a patched row is what KaTeX typesets for the new numbers, in every demo', () => {
  for (const demo of demos) {
    // KaTeX in Node: about a second per demo, several on a loaded machine.
    it(`${demo.id}: seeded drags from the defaults and the preset`, { timeout: 30_000 }, () => {
      let patched = 0, changed = 0;
      for (const [k, start] of [defaults(demo), presetOf(demo)].entries()) {
        for (let seed = 1; seed <= 3; seed++) {
          const states = dragStates(demo, start as Record<string, StateValue>, 12, seed * 10 + k);
          let prev = states.length ? rowsOf(demo, states[0]) : new Map<string, string>();
          for (const s of states.slice(1)) {
            const rows = rowsOf(demo, s);
            for (const [key, tex] of rows) {
              const before = prev.get(key);
              if (before === undefined || before === tex) continue;
              changed++;
              const a = splitNumbers(before), b = splitNumbers(tex);
              if (a.skeleton !== b.skeleton) continue;
              const template = templateFor(before);
              if (!template) continue;
              const oldHtml = typeset(before);
              const texts = patchTexts(template, a.numbers, b.numbers, htmlTexts(oldHtml));
              if (!texts) continue;
              patched++;
              expect(withTexts(oldHtml, texts, tex), `${key}: ${before} → ${tex}`).toBe(typeset(tex));
            }
            prev = rows;
          }
        }
      }
      // Today 92–100 % per demo: a drag frame typesets a row only when its structure changes.
      expect(changed, `${demo.id}: the drag changes some rows`).toBeGreaterThan(0);
      expect(patched / changed, `${demo.id}: ${patched} of ${changed} changed rows patched`).toBeGreaterThan(0.8);
    });
  }
});

describe('a structure met again is filled from its probe: exactly what KaTeX typesets', () => {
  it('fills a probe with numbers, and its annotation with the TeX', () => {
    const tex = '\\langle 1.25, -2, 3 \\rangle \\cdot t^2 = 10^{3}';
    const split = splitNumbers(tex);
    const probe = typeset(probeTex(split)!);
    const template = readProbe(htmlTexts(probe), split.numbers.length, skeletonDigits(split))!;
    expect(fillProbe(htmlPieces(probe), template, split.numbers, tex)).toBe(typeset(tex));
  });
  it('refuses what the template cannot show (a split number of one digit)', () => {
    const split = splitNumbers('10^{3}');
    const probe = typeset(probeTex(split)!);
    const template = readProbe(htmlTexts(probe), 2)!;
    expect(fillProbe(htmlPieces(probe), template, ['7', '3'], '7^{3}')).toBeNull();
  });
  for (const demo of demos) {
    it(`${demo.id}: every substituted and result row of seeded drags`, { timeout: 30_000 }, () => {
      let filled = 0, rows = 0;
      for (const [k, start] of [defaults(demo), presetOf(demo)].entries()) {
        for (const s of [start as DemoState, ...dragStates(demo, start as Record<string, StateValue>, 8, 7 + k)]) {
          for (const [key, tex] of rowsOf(demo, s)) {
            if (key.endsWith('symbolic')) continue;
            const split = splitNumbers(tex);
            const probeSource = probeTex(split);
            if (split.numbers.length === 0 || probeSource === null) continue;
            rows++;
            const probe = typeset(probeSource);
            const template = readProbe(htmlTexts(probe), split.numbers.length, skeletonDigits(split));
            const html = template && fillProbe(htmlPieces(probe), template, split.numbers, tex);
            if (!html) continue;
            filled++;
            expect(html, `${key}: ${tex}`).toBe(typeset(tex));
          }
        }
      }
      if (rows > 0) expect(filled / rows, `${demo.id}: ${filled} of ${rows} rows filled`).toBeGreaterThan(0.8);
    });
  }
});
