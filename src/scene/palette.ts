/**
 * The lab's palette: one hex colour per {@link ColorName}, the same meaning in every demo.
 * `textColor` is a darker variant used for labels so light colours stay readable on white.
 *
 * The world-axis colours follow the x red, y green, z blue convention in shades of their own
 * (crimson, lime, navy), so that an axis is never mistaken for an input, a result or a hit:
 * each differs from every other palette colour by ΔE (CIE76) ≥ 30 (tests/scene/palette.test.ts).
 */
import type { ColorName } from './drawables';

export const PALETTE: Readonly<Record<ColorName, number>> = {
  input: 0x2563eb,
  input2: 0xea580c,
  input3: 0x9333ea,
  result: 0x16a34a,
  helper: 0x6b7280,
  hit: 0xdc2626,
  ok: 0x16a34a,
  bad: 0xdc2626,
  x: 0x9f1239,
  y: 0x84cc16,
  z: 0x1e3a8a,
  surface: 0x7dd3fc,
};

const TEXT: Partial<Record<ColorName, number>> = {
  surface: 0x0369a1,
  helper: 0x4b5563,
  result: 0x15803d,
  ok: 0x15803d,
  y: 0x65800a,
};

/** The hex colour of `name`, or of `fallback` when `name` is missing or unknown. */
export function colorHex(name: ColorName | undefined, fallback: ColorName): number {
  return (name !== undefined && PALETTE[name] !== undefined ? PALETTE[name] : PALETTE[fallback]);
}

/** A CSS colour for label text of colour `name`. */
export function textCss(name: ColorName | undefined, fallback: ColorName): string {
  const key = name !== undefined && PALETTE[name] !== undefined ? name : fallback;
  return '#' + (TEXT[key] ?? PALETTE[key]).toString(16).padStart(6, '0');
}
