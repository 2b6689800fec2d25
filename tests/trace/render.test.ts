// The fast renderer (src/trace/render.ts) on the default scene: deterministic, the same bytes
// tiled or whole, every sampled pixel equal to its ray tree's (tracePixel), the object-id buffer
// equal to the trees' hits; the acne option: without offset origins the shadow rays of the
// default scene hit their own surfaces (self-shadowed pixels), with them none does.
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_OPTIONS, DEFAULT_SCENE, compileScene, renderRegion, tracePixel, type CompiledScene, type TraceOptions,
} from '../../src/trace';

const W = 64, H = 48;
const compiled = (() => {
  const c = compileScene(DEFAULT_SCENE);
  if (c.kind !== 'ok') throw new Error(c.message);
  return c.value;
})();

function render(c: CompiledScene, options: TraceOptions, tile = 0): { rgba: Uint8ClampedArray; ids: Int32Array } {
  const rgba = new Uint8ClampedArray(4 * W * H), ids = new Int32Array(W * H);
  if (tile === 0) {
    renderRegion(c, options, W, H, 0, 0, W, H, rgba, ids);
    return { rgba, ids };
  }
  // Bands of `tile` rows, pasted in place.
  for (let y0 = 0; y0 < H; y0 += tile) {
    const h = Math.min(tile, H - y0);
    const part = new Uint8ClampedArray(4 * W * h), pid = new Int32Array(W * h);
    renderRegion(c, options, W, H, 0, y0, W, h, part, pid);
    rgba.set(part, 4 * W * y0);
    ids.set(pid, W * y0);
  }
  return { rgba, ids };
}

describe('renderRegion on the default scene', () => {
  const a = render(compiled, DEFAULT_OPTIONS);
  it('is deterministic, and tiled renders give the same bytes', () => {
    expect(render(compiled, DEFAULT_OPTIONS).rgba).toEqual(a.rgba);
    const tiled = render(compiled, DEFAULT_OPTIONS, 7);
    expect(tiled.rgba).toEqual(a.rgba);
    expect(tiled.ids).toEqual(a.ids);
  });
  it('sees every object of the scene and the sky, and is not blank', () => {
    const seen = new Set(a.ids);
    for (let k = -1; k < DEFAULT_SCENE.objects.length; k++) expect(seen.has(k), `object ${k}`).toBe(true);
  });
  it('each sampled pixel equals its ray tree: the bytes and the object hit', () => {
    for (let y = 1; y < H; y += 5) {
      for (let x = 2; x < W; x += 7) {
        const p = tracePixel(compiled, x, y, W, H, DEFAULT_OPTIONS);
        const i = y * W + x;
        expect([...a.rgba.subarray(4 * i, 4 * i + 4)], `pixel (${x}, ${y})`).toEqual(p.rgba);
        expect(a.ids[i]).toBe(p.ray.hit ? p.ray.hit.index : -1);
      }
    }
  });
  it('the depth changes the mirror sphere (its reflections), not the matte red one', () => {
    const flat = render(compiled, { ...DEFAULT_OPTIONS, depth: 0 });
    const mirror = DEFAULT_SCENE.objects.findIndex((o) => o.id === 'sphere-mirror');
    const red = DEFAULT_SCENE.objects.findIndex((o) => o.id === 'sphere-red');
    let mirrorDiff = 0, redDiff = 0;
    for (let i = 0; i < W * H; i++) {
      const differs = a.rgba[4 * i] !== flat.rgba[4 * i] || a.rgba[4 * i + 1] !== flat.rgba[4 * i + 1] || a.rgba[4 * i + 2] !== flat.rgba[4 * i + 2];
      if (a.ids[i] === mirror && differs) mirrorDiff++;
      if (a.ids[i] === red && differs) redDiff++;
    }
    expect(mirrorDiff).toBeGreaterThan(10);
    expect(redDiff).toBe(0);
  });
});

describe('shadow acne: offset origins on and off', () => {
  const on = render(compiled, DEFAULT_OPTIONS);
  const off = render(compiled, { ...DEFAULT_OPTIONS, offsetOrigins: false });
  it('without the offsets many pixels change (self-shadowed), and they only get darker', () => {
    let changed = 0, darker = 0;
    for (let i = 0; i < W * H; i++) {
      const sa = on.rgba[4 * i] + on.rgba[4 * i + 1] + on.rgba[4 * i + 2];
      const sb = off.rgba[4 * i] + off.rgba[4 * i + 1] + off.rgba[4 * i + 2];
      if (sa !== sb) changed++;
      if (sb < sa) darker++;
    }
    expect(changed).toBeGreaterThan(0.1 * W * H);
    expect(darker).toBeGreaterThan(0.9 * changed);
  });
  it('with the offsets no shadow ray is blocked by its own surface; without them many are', () => {
    let selfOn = 0, selfOff = 0, lit = 0;
    for (let y = 0; y < H; y += 3) {
      for (let x = 0; x < W; x += 3) {
        for (const [opts, count] of [[DEFAULT_OPTIONS, (n: number) => { selfOn += n; }], [{ ...DEFAULT_OPTIONS, offsetOrigins: false }, (n: number) => { selfOff += n; }]] as const) {
          const p = tracePixel(compiled, x, y, W, H, opts);
          const hit = p.ray.hit;
          if (!hit) continue;
          count(p.ray.shadows.filter((s) => s.blockedBy?.index === hit.index).length);
          if (opts === DEFAULT_OPTIONS) lit += p.ray.shadows.filter((s) => s.facing && !s.blockedBy).length;
        }
      }
    }
    expect(selfOn).toBe(0);
    expect(selfOff).toBeGreaterThan(20);
    expect(lit).toBeGreaterThan(50);
  });
});
