/**
 * A tiny PNG decoder for the browser tests (8-bit RGB / RGBA, not interlaced: what Chromium's
 * screenshots are), with node:zlib for the inflate, and pixel statistics against a background.
 */
import { inflateSync } from 'node:zlib';

export interface DecodedPng {
  readonly width: number;
  readonly height: number;
  /** 3 (RGB) or 4 (RGBA). */
  readonly channels: 3 | 4;
  /** Rows top to bottom, `channels` bytes per pixel. */
  readonly data: Uint8Array;
}

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

export function decodePng(buf: Buffer): DecodedPng {
  if (!SIGNATURE.every((b, i) => buf[i] === b)) throw new Error('not a PNG');
  let pos = 8;
  let width = 0, height = 0, depth = 0, type = -1, interlace = 0;
  const idat: Buffer[] = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const kind = buf.toString('latin1', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      depth = body[8];
      type = body[9];
      interlace = body[12];
    } else if (kind === 'IDAT') idat.push(body);
    else if (kind === 'IEND') break;
    pos += 12 + len;
  }
  if (depth !== 8 || (type !== 2 && type !== 6) || interlace !== 0) {
    throw new Error(`unsupported PNG: bit depth ${depth}, colour type ${type}, interlace ${interlace}`);
  }
  const channels = type === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const data = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1;
    const row = y * stride;
    const up = row - stride;
    for (let x = 0; x < stride; x++) {
      const r = raw[src + x];
      const a = x >= channels ? data[row + x - channels] : 0;
      const b = y > 0 ? data[up + x] : 0;
      const c = x >= channels && y > 0 ? data[up + x - channels] : 0;
      let v: number;
      switch (filter) {
        case 0: v = r; break;
        case 1: v = r + a; break;
        case 2: v = r + b; break;
        case 3: v = r + ((a + b) >> 1); break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v = r + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
          break;
        }
        default: throw new Error(`bad PNG filter ${filter} in row ${y}`);
      }
      data[row + x] = v & 0xff;
    }
  }
  return { width, height, channels, data };
}

export interface PixelStats {
  readonly total: number;
  /** Pixels that differ from the background by more than a little (grid lines included). */
  readonly inked: number;
  /** Strongly coloured pixels (chroma ≥ 60): the demo's drawables, labels and the thin world axes; never the gray grid. */
  readonly coloured: number;
  /** Distinct colours after quantizing to 4 bits a channel. */
  readonly colours: number;
}

/** Pixel statistics of a decoded image against the background colour `bg`. */
export function pixelStats(img: DecodedPng, bg: readonly [number, number, number]): PixelStats {
  let inked = 0, coloured = 0;
  const seen = new Set<number>();
  const n = img.width * img.height;
  for (let i = 0; i < n; i++) {
    const o = i * img.channels;
    const r = img.data[o], g = img.data[o + 1], b = img.data[o + 2];
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 40) inked++;
    if (Math.max(r, g, b) - Math.min(r, g, b) >= 60) coloured++;
    seen.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  return { total: n, inked, coloured, colours: seen.size };
}

/** The rectangle (x, y, w, h) of an image, clipped to it (e.g. the canvas out of a page screenshot). */
export function crop(img: DecodedPng, x: number, y: number, w: number, h: number): DecodedPng {
  const x0 = Math.max(0, Math.round(x)), y0 = Math.max(0, Math.round(y));
  const x1 = Math.min(img.width, Math.round(x + w)), y1 = Math.min(img.height, Math.round(y + h));
  const c = img.channels;
  const data = new Uint8Array(Math.max(0, x1 - x0) * Math.max(0, y1 - y0) * c);
  for (let row = y0; row < y1; row++) {
    data.set(img.data.subarray((row * img.width + x0) * c, (row * img.width + x1) * c), (row - y0) * (x1 - x0) * c);
  }
  return { width: Math.max(0, x1 - x0), height: Math.max(0, y1 - y0), channels: c, data };
}
