// The world-axis colours (src/scene/palette.ts) are told apart from every other colour of the
// palette: CIE76 ΔE ≥ 30 in CIELAB (D65), label text colours included; and they keep the
// x reddish, y greenish, z bluish convention.
import { describe, expect, it } from 'vitest';
import { Color } from 'three';
import { PALETTE, textCss } from '../../src/scene/palette';
import type { ColorName } from '../../src/scene/drawables';

/** sRGB hex → CIELAB (D65). */
function lab(hex: number): [number, number, number] {
  const lin = [(hex >> 16) & 255, (hex >> 8) & 255, hex & 255].map((c) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  });
  const [r, g, b] = lin;
  const X = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const Y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const Z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t: number) => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
}
const deltaE = (a: number, b: number) => Math.hypot(...lab(a).map((x, i) => x - lab(b)[i]));
const hexOf = (css: string) => parseInt(css.slice(1), 16);

const AXES = ['x', 'y', 'z'] as const;
const OTHERS = (Object.keys(PALETTE) as ColorName[]).filter((n) => !(AXES as readonly string[]).includes(n));

describe('world-axis colours', () => {
  for (const axis of AXES) {
    it(`${axis} differs from every input, result and surface colour (lines and label text)`, () => {
      for (const other of OTHERS) {
        for (const [a, b] of [[PALETTE[axis], PALETTE[other]], [hexOf(textCss(axis, axis)), hexOf(textCss(other, other))]]) {
          expect(deltaE(a, b), `${axis} vs ${other}`).toBeGreaterThanOrEqual(30);
        }
      }
    });
  }

  it('keep the convention: x reddish, y greenish, z bluish', () => {
    const hue = (hex: number) => new Color(hex).getHSL({ h: 0, s: 0, l: 0 }).h * 360;
    const x = hue(PALETTE.x);
    expect(x < 20 || x > 330).toBe(true);
    expect(hue(PALETTE.y)).toBeGreaterThan(60);
    expect(hue(PALETTE.y)).toBeLessThan(160);
    expect(hue(PALETTE.z)).toBeGreaterThan(200);
    expect(hue(PALETTE.z)).toBeLessThan(250);
  });
});
