/**
 * The glyph atlas of the scene labels, and the layout of a text over it. Every character is
 * rasterized once (fill and white halo, at 2× for crisp text) into one shared CanvasTexture;
 * spacing comes from measureText of character pairs (so kerning is kept), cached. A text laid out
 * here is a list of glyphs at pen positions, on one line or several (a text wrapped to a width).
 *
 * The atlas grows (taller) when full; every layout remembers the atlas generation it was made
 * for, so labels rewrite their UVs after a growth.
 */
import { CanvasTexture, LinearFilter, NoColorSpace } from 'three';

/** Atlas pixels per CSS pixel (crisp on 2× screens). */
export const SCALE = 2;
const FONT_PX = 15;
const SUB_PX = Math.round(FONT_PX * 0.72 * SCALE) / SCALE;
const FONT_FAMILY = 'ui-sans-serif, system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif';
/** The halo (white outline) line width, atlas pixels. */
const HALO = 4 * SCALE;
/** Margin around a glyph's ink box in its atlas cell: half the halo plus antialiasing. */
const CELL_PAD = HALO / 2 + 2;
/** Label padding (CSS px) around the text, as the label's box for placement. */
const PAD = 4;
const ATLAS_WIDTH = 1024;
const ATLAS_HEIGHT = 512;
const ATLAS_MAX_HEIGHT = 4096;
/** Characters rasterized up front, so a drag that shows new digits never re-uploads the atlas. */
const PRELOAD = ' !"#$%&\'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~'
  + '°±·×÷θφαβγλμπ−–—′″•→←⊥∥≈≠≤≥∞√∑∫✓✗';
const PRELOAD_SUB = '0123456789ijkn';
/**
 * The characters of numbers and tuples: the advance of each pair of them is measured in idle time
 * after the atlas is made, so that a drag, which shows digits never seen in that order before,
 * lays its labels out from the cache instead of measuring text (canvas measureText, slow on a phone).
 */
const NUMERIC = '0123456789.,−-+ ()=e×';

const CODE_POINTS = 0x110000;
const FONTS = [`600 ${FONT_PX * SCALE}px ${FONT_FAMILY}`, `600 ${SUB_PX * SCALE}px ${FONT_FAMILY}`] as const;
type FontIndex = 0 | 1;
/** Line height of a wrapped text (atlas px). */
const LINE = FONT_PX * SCALE * 1.25;

/** One character of one font in the atlas (atlas pixels). */
export interface Glyph {
  /** Ink box relative to the pen position on the baseline, grown by CELL_PAD (x right, y down). */
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
  /** Top-left of the fill cell; the halo cell is `width` to its right. */
  readonly x: number;
  readonly y: number;
  /** False for blank characters (space): advance only. */
  readonly ink: boolean;
}

/** A laid-out text: glyphs at pen positions, in atlas pixels of a box `width × height` (CSS px). */
export interface TextLayout {
  readonly glyphs: Glyph[];
  /** Pen x and baseline y of each glyph (atlas px, from the box's top-left). */
  readonly pos: number[];
  width: number;
  height: number;
  /** The atlas generation the glyphs belong to. */
  generation: number;
  /** Characters other than spaces that drew nothing (a font without them): 0 when all show. */
  missing: number;
}

/** Splits "P0" into "P" + subscript "0" (the notes' symbols), other text stays whole. */
function splitSubscript(text: string): [string, string] {
  const m = /^([A-Za-z]+'*)(\d+|[ijk])$/.exec(text);
  return m && m[1].length <= 3 && /\d/.test(m[2]) ? [m[1], m[2]] : [text, ''];
}

/** The glyph atlas: one canvas, one texture, grown (taller) when full. */
export class GlyphAtlas {
  canvas = document.createElement('canvas');
  texture: CanvasTexture;
  /** Bumped when the atlas grows (UVs of every label change). */
  generation = 0;
  private ctx: CanvasRenderingContext2D;
  private readonly glyphs = new Map<number, Glyph>();
  private readonly advances = new Map<number, number>();
  private readonly measure: CanvasRenderingContext2D[];
  private cursorX = 0;
  private cursorY = 0;
  private rowHeight = 0;
  private dirty = false;
  private disposed = false;

  constructor() {
    this.canvas.width = ATLAS_WIDTH;
    this.canvas.height = ATLAS_HEIGHT;
    this.ctx = this.context(this.canvas);
    this.texture = this.makeTexture();
    // One measuring context per font, so the font string is parsed once.
    this.measure = FONTS.map((f) => {
      const c = document.createElement('canvas').getContext('2d')!;
      c.font = f;
      return c;
    });
    for (const ch of PRELOAD) this.glyph(ch.codePointAt(0)!, 0);
    for (const ch of PRELOAD_SUB) this.glyph(ch.codePointAt(0)!, 1);
    this.warmNumbers();
  }

  /** Measures the advances of the {@link NUMERIC} pairs, a slice per idle period. */
  private warmNumbers(): void {
    const idle = globalThis.requestIdleCallback;
    if (typeof idle !== 'function') return;
    const cps = [...NUMERIC].map((c) => c.codePointAt(0)!);
    let k = 0;
    const step = (deadline: IdleDeadline) => {
      while (k < cps.length * cps.length && deadline.timeRemaining() > 1) {
        const a = cps[Math.floor(k / cps.length)];
        const b = cps[k % cps.length];
        this.advance(a, b, 0);
        this.advance(a, b, 1);
        k++;
      }
      if (k < cps.length * cps.length && !this.disposed) idle(step);
    };
    idle(step);
  }

  /** The glyph of the code point `cp` in font `f`, rasterized on first use. */
  glyph(cp: number, f: FontIndex): Glyph {
    const key = f * CODE_POINTS + cp;
    let g = this.glyphs.get(key);
    if (!g) {
      g = this.rasterize(String.fromCodePoint(cp), f);
      this.glyphs.set(key, g);
    }
    return g;
  }

  /** The pen advance of code point `a` followed by `b` (−1: nothing), kerning included, atlas pixels. */
  advance(a: number, b: number, f: FontIndex): number {
    const key = (f * CODE_POINTS + a) * (CODE_POINTS + 1) + (b + 1); // < 2^53: a number, no string
    let w = this.advances.get(key);
    if (w === undefined) {
      const m = this.measure[f];
      const sa = String.fromCodePoint(a);
      if (b < 0) w = m.measureText(sa).width;
      else {
        w = m.measureText(sa + String.fromCodePoint(b)).width - this.advance(b, -1, f);
      }
      this.advances.set(key, w);
    }
    return w;
  }

  /** Marks the texture for upload when glyphs were added since the last call. */
  flush(): void {
    if (!this.dirty) return;
    this.dirty = false;
    this.texture.needsUpdate = true;
  }

  dispose(): void {
    this.disposed = true;
    this.texture.dispose();
  }

  private context(c: HTMLCanvasElement): CanvasRenderingContext2D {
    const ctx = c.getContext('2d')!;
    ctx.lineJoin = 'round';
    ctx.lineWidth = HALO;
    ctx.fillStyle = '#fff';
    ctx.strokeStyle = '#fff';
    return ctx;
  }

  private makeTexture(): CanvasTexture {
    const t = new CanvasTexture(this.canvas);
    t.colorSpace = NoColorSpace; // only alpha (coverage) is read
    t.minFilter = LinearFilter;
    t.magFilter = LinearFilter;
    t.generateMipmaps = false;
    return t;
  }

  private rasterize(ch: string, f: FontIndex): Glyph {
    const m = this.measure[f].measureText(ch);
    const inkW = m.actualBoundingBoxLeft + m.actualBoundingBoxRight;
    const inkH = m.actualBoundingBoxAscent + m.actualBoundingBoxDescent;
    if (!(inkW > 0 && inkH > 0)) return { left: 0, top: 0, width: 0, height: 0, x: 0, y: 0, ink: false };
    const width = Math.ceil(inkW + 2 * CELL_PAD);
    const height = Math.ceil(inkH + 2 * CELL_PAD);
    if (this.cursorX + 2 * width > ATLAS_WIDTH) {
      this.cursorX = 0;
      this.cursorY += this.rowHeight;
      this.rowHeight = 0;
    }
    if (this.cursorY + height > this.canvas.height) this.grow(this.cursorY + height);
    const x = this.cursorX;
    const y = this.cursorY;
    this.cursorX += 2 * width;
    this.rowHeight = Math.max(this.rowHeight, height);
    // The pen position inside the cell (glyph origin on the baseline).
    const ox = CELL_PAD + m.actualBoundingBoxLeft;
    const oy = CELL_PAD + m.actualBoundingBoxAscent;
    const ctx = this.ctx;
    ctx.font = FONTS[f];
    ctx.fillText(ch, x + ox, y + oy);
    ctx.strokeText(ch, x + width + ox, y + oy);
    ctx.fillText(ch, x + width + ox, y + oy);
    this.dirty = true;
    return { left: -ox, top: -oy, width, height, x, y, ink: true };
  }

  /** Doubles the canvas height (keeping what is drawn) and replaces the texture. */
  private grow(needed: number): void {
    let h = this.canvas.height;
    while (h < needed && h < ATLAS_MAX_HEIGHT) h *= 2;
    if (h === this.canvas.height) {
      // Full at the maximum size (thousands of distinct characters): start over.
      this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
      this.glyphs.clear();
      this.cursorX = this.cursorY = this.rowHeight = 0;
    } else {
      const next = document.createElement('canvas');
      next.width = ATLAS_WIDTH;
      next.height = h;
      const ctx = this.context(next);
      ctx.drawImage(this.canvas, 0, 0);
      this.canvas = next;
      this.ctx = ctx;
      const old = this.texture;
      this.texture = this.makeTexture();
      old.dispose();
    }
    this.generation++;
  }
}


/** The width (CSS px, padding included) `text` takes on one line in the main font. */
export function lineWidth(atlas: GlyphAtlas, text: string): number {
  let x = 0;
  for (let i = 0; i < text.length;) {
    const cp = text.codePointAt(i)!;
    i += cp > 0xffff ? 2 : 1;
    x += atlas.advance(cp, i < text.length ? text.codePointAt(i)! : -1, 0);
  }
  return (x + 2 * PAD * SCALE) / SCALE;
}

/**
 * `text` with line breaks (\n) at spaces so that each line is at most `maxWidth` CSS px wide
 * (padding included) where words allow; a word longer than that stays whole.
 */
export function wrapText(atlas: GlyphAtlas, text: string, maxWidth: number): string {
  const words = text.split(' ');
  const lines: string[] = [];
  let line = '';
  for (const w of words) {
    const next = line ? `${line} ${w}` : w;
    if (line && lineWidth(atlas, next) > maxWidth) {
      lines.push(line);
      line = w;
    } else line = next;
  }
  lines.push(line);
  return lines.join('\n');
}

/**
 * Lays out `text` (lines split at \n; a one-line "P0" gets its subscript) over the atlas — into
 * `into` when given (its arrays are reused: a label whose text changes on every move of a drag
 * lays it out without allocating), else into a new layout.
 */
export function layoutText(atlas: GlyphAtlas, text: string, into?: TextLayout): TextLayout {
  const out = into ?? { glyphs: [], pos: [], width: 0, height: 0, generation: 0, missing: 0 };
  const { glyphs, pos } = out;
  glyphs.length = 0;
  pos.length = 0;
  const lines = text.includes('\n') ? text.split('\n') : null;
  const count = lines ? lines.length : 1;
  const pad = PAD * SCALE;
  let width = 0;
  pen.missing = 0;
  for (let row = 0; row < count; row++) {
    const ln = lines ? lines[row] : text;
    const base = pad + FONT_PX * SCALE * 0.95 + row * LINE;
    const split = lines ? null : splitSubscript(ln);
    const main = split ? split[0] : ln;
    const sub = split ? split[1] : '';
    pen.x = pad;
    layoutRun(atlas, main, 0, base, glyphs, pos);
    if (sub) {
      pen.x += 1 * SCALE;
      layoutRun(atlas, sub, 1, base + FONT_PX * SCALE * 0.22, glyphs, pos);
    }
    width = Math.max(width, pen.x);
  }
  out.width = Math.ceil(width + pad) / SCALE;
  out.height = Math.ceil(LINE * count + 2 * pad) / SCALE;
  out.generation = atlas.generation;
  out.missing = pen.missing;
  return out;
}

/** The pen of {@link layoutText}'s runs: its x and the characters that drew nothing so far. */
const pen = { x: 0, missing: 0 };

/** Adds the glyphs of `str` in font `f` on the baseline `y` from the pen's x, moving the pen. */
function layoutRun(atlas: GlyphAtlas, str: string, f: FontIndex, y: number, glyphs: Glyph[], pos: number[]): void {
  for (let i = 0; i < str.length;) {
    const cp = str.codePointAt(i)!;
    i += cp > 0xffff ? 2 : 1;
    const next = i < str.length ? str.codePointAt(i)! : -1;
    const g = atlas.glyph(cp, f);
    if (!g.ink && cp !== 0x20) pen.missing++;
    glyphs.push(g);
    pos.push(pen.x, y);
    pen.x += atlas.advance(cp, next, f);
  }
}
