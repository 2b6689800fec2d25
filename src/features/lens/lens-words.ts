/**
 * The precision lens's words and numbers: a method's value with all its digits, an error's
 * size, its ulps and bits lost in words, and what the farther control moves. The one place
 * numbers are not cleaned by the display rule (src/core/display.ts): the lens is about the
 * digits a display would round away.
 */
import type { LensDemoId, LensMethod } from '../../lens';
import { minusSign, numberText as numText } from '../../core/display';

/** What the farther control moves, per demo. */
export const FARTHER_WORDS: Readonly<Record<LensDemoId, string>> = {
  'ray-sphere': "moves the sphere's centre C 10^k times farther along the ray; its offset from the ray, r and v stay, so the ray meets it the same way.",
  'ray-plane': "moves the plane's point Q 10^k times farther from P0 (N stays): t grows 10^k-fold.",
  'ray-polygon': 'slides the polygon 10^k times farther along the ray; its shape stays, and the ray meets it at the same place of it.',
  'point-in-polygon': 'moves the whole figure, polygon and p, (10^k − 1) times its width away from the origin; shape and p’s place stay.',
  'line-line': 'slides the second line along the first, so the crossing is 10^k times farther from P0, at the same angle.',
};

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** "×10⁶". */
export function factorText(k: number): string {
  return k === 0 ? '×1' : `×10${String(k).split('').map((d) => SUPERSCRIPT[Number(d)]).join('')}`;
}

/**
 * A method's value with every digit it has: the lens is about the digits a display rule would
 * round away, so this is the one place numbers are not cleaned (src/core/display.ts): float64 in its
 * shortest round-trip form, float32 in the shortest decimal that rounds back to the same float32.
 */
export function fullDigits(x: number, format: 'float64' | 'float32'): string {
  if (!Number.isFinite(x)) return numText(x);
  if (format === 'float32') {
    for (let p = 1; p <= 9; p++) {
      const t = x.toPrecision(p);
      if (Math.fround(Number(t)) === x) return minusSign(String(Number(t)));
    }
  }
  return minusSign(String(x));
}

/**
 * An error size in three significant digits ("5.23e−10", "0"): never cleaned to 0 as the
 * display rule would (an error of 1e−16 is the point here).
 */
export function errorSize(x: number): string {
  if (!Number.isFinite(x)) return numText(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return minusSign(a >= 1e-3 && a < 1e4 ? String(Number(x.toPrecision(3))) : x.toExponential(2).replace('e+', 'e'));
}

/** A method's answer in words, unless it only repeats the value shown above it ("hit at t = 1.000e+7"). */
export function answerWords(answer: string): string {
  return /^hit at t = [^\s]+$/.test(answer) ? '' : answer;
}

/** "0 ulps: correctly rounded", "31415 ulps · 15 of 53 bits lost", "4.4e18 ulps · all 53 bits lost". */
export function errorText(m: Pick<LensMethod, 'ulps' | 'bitsLost' | 'format' | 'ulps64'>): string {
  if (m.ulps === null || m.bitsLost === null) return 'no value to compare';
  if (m.ulps === 0) return '0 ulps: correctly rounded';
  const of = m.format === 'float32' ? 24 : 53;
  const also = m.format === 'float32' && m.ulps64 !== null ? ` (${numText(m.ulps64)} float64 ulps)` : '';
  // More bits than the format has: the error is as large as the value itself (often a wrong sign).
  const bits = m.bitsLost >= of ? `all ${of} bits lost` : `${Math.round(m.bitsLost * 10) / 10} of ${of} bits lost`;
  return `${numText(m.ulps)} ${m.ulps === 1 ? 'ulp' : 'ulps'}${also} · ${bits}`;
}

