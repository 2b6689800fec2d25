/**
 * The precision lens's marks in the scene: where a method gets the answer
 * qualitatively wrong — a false miss, a false hit, a hit behind P0, the wrong side, the wrong
 * sign — a red point with a short label ("textbook: false miss ✗") at the place the mistake is
 * about: the true hit a method missed, the point a method wrongly reports, or the test point p.
 * Pure (plain drawables, src/scene/drawables.ts), so it is tested in Node; the lens panel
 * contributes them to the scene (PanelSection.contribute).
 */
import type { Vec } from '../../core/types';
import type { DemoState } from '../../demos/types';
import type { LensReport, MethodId, VerdictKind } from '../../lens';
import type { Drawable } from '../../scene/drawables';

/** The methods' short names in the scene's labels. */
export const METHOD_SHORT: Readonly<Record<MethodId, string>> = { textbook: 'textbook', float32: 'float32', stable: 'stable' };

/** The verdicts' short words. */
export const VERDICT_WORDS: Readonly<Record<VerdictKind, string>> = {
  'false-miss': 'false miss',
  'false-hit': 'false hit',
  'behind-origin': 'hit behind P0',
  'wrong-side': 'wrong side',
  'wrong-sign': 'wrong sign',
};

/** Every drawable the lens adds starts with this key prefix. */
export const MARK_PREFIX = 'lens:';

function finite(p: readonly number[] | null | undefined): p is Vec {
  return !!p && p.length >= 2 && p.every(Number.isFinite);
}

/** Where a verdict is drawn: the true hit for a false miss, else the method's own point; the demo's test point (p) or P0 without one. */
function anchorOf(report: LensReport, method: MethodId, kind: VerdictKind, state: DemoState): Vec | null {
  const m = report.methods.find((x) => x.method === method);
  const exact = report.exact.point;
  const own = m?.point ?? null;
  const candidates = kind === 'false-miss' ? [exact, own] : [own, exact];
  for (const c of candidates) if (finite(c)) return report.demo === 'point-in-polygon' ? [c[0], c[1]] : c;
  for (const name of ['p', 'P0']) {
    const v = state[name];
    if (Array.isArray(v) && finite(v)) return v;
  }
  return null;
}

/**
 * The scene marks of a report: one red point per place, labelled with every method wrong there
 * ("textbook, float32: false miss ✗"). Empty when every method is right.
 */
export function verdictMarks(report: LensReport, state: DemoState): Drawable[] {
  const groups = new Map<string, { at: Vec; words: string[] }>();
  for (const v of report.verdicts) {
    const at = anchorOf(report, v.method, v.kind, state);
    if (!at) continue;
    const key = at.join(',');
    const g = groups.get(key) ?? { at, words: [] };
    g.words.push(`${METHOD_SHORT[v.method]}: ${VERDICT_WORDS[v.kind]}`);
    groups.set(key, g);
  }
  return [...groups.values()].map((g, i): Drawable => ({
    kind: 'point',
    key: `${MARK_PREFIX}verdict${i}`,
    at: g.at,
    color: 'bad',
    size: 1.3,
    label: `${joinWords(g.words)} ✗`,
  }));
}

/** "textbook: false miss", "textbook, float32: false miss" (same words merged), or a list. */
function joinWords(words: readonly string[]): string {
  const byKind = new Map<string, string[]>();
  for (const w of words) {
    const [who, what] = w.split(': ');
    byKind.set(what, [...(byKind.get(what) ?? []), who]);
  }
  return [...byKind].map(([what, who]) => `${who.join(', ')}: ${what}`).join('; ');
}
