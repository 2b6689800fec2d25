/**
 * Text labels drawn into the WebGL canvas (so a PNG export includes them), built from a glyph
 * atlas: every character is rasterized once (fill and white halo, at 2× for crisp text) into one
 * shared CanvasTexture, and a label is a handful of quads over it. Changing a label's text — a
 * live number during a drag — rewrites one small vertex buffer: no canvas drawing, no new
 * texture, no texture upload, no new material. Spacing comes from measureText of character pairs
 * (so kerning is kept), cached.
 *
 * Labels keep a constant size on screen: the vertex shader offsets each quad from its anchor in
 * CSS pixels of the viewport being rendered (see {@link LabelCache.layout}, which also nudges
 * labels that would overlap an earlier one).
 *
 * Resources: one atlas texture per view (re-uploaded only when a character is seen for the first
 * time); one geometry and one material per {@link LabelSlot}, reused for every text it shows and
 * disposed with it.
 */
import {
  BufferAttribute, BufferGeometry, CanvasTexture, Color, DoubleSide, LinearFilter, Mesh,
  NoColorSpace, ShaderMaterial, Vector2, Vector3, type Camera, type Object3D,
} from 'three';

const SCALE = 2; // atlas pixels per CSS pixel (crisp on 2× screens)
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
const LAYOUT_CACHE = 256;
/** Characters rasterized up front, so a drag that shows new digits never re-uploads the atlas. */
const PRELOAD = ' !"#$%&\'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~'
  + '°±·×÷θφαβγλμπ−–—′″•→←⊥∥≈≠≤≥∞√∑∫✓✗';
const PRELOAD_SUB = '0123456789ijkn';

const CODE_POINTS = 0x110000;
const FONTS = [`600 ${FONT_PX * SCALE}px ${FONT_FAMILY}`, `600 ${SUB_PX * SCALE}px ${FONT_FAMILY}`] as const;
type FontIndex = 0 | 1;

/** One character of one font in the atlas (atlas pixels). */
interface Glyph {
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
interface TextLayout {
  readonly glyphs: Glyph[];
  /** Pen x and baseline y of each glyph (atlas px, from the box's top-left). */
  readonly pos: number[];
  readonly width: number;
  readonly height: number;
  /** The atlas generation the glyphs belong to. */
  readonly generation: number;
}

/** Splits "P0" into "P" + subscript "0" (the notes' symbols), other text stays whole. */
function splitSubscript(text: string): [string, string] {
  const m = /^([A-Za-z]+'*)(\d+|[ijk])$/.exec(text);
  return m && m[1].length <= 3 && /\d/.test(m[2]) ? [m[1], m[2]] : [text, ''];
}

const VERTEX = /* glsl */ `
uniform vec2 resolution;
uniform vec2 shift;
varying vec2 vUv;
varying float vHalo;
void main() {
  vUv = uv;
  vHalo = position.z;
  vec4 clip = projectionMatrix * modelViewMatrix * vec4(0.0, 0.0, 0.0, 1.0);
  clip.xy += (position.xy + shift) * (2.0 / resolution) * clip.w;
  gl_Position = clip;
}`;

const FRAGMENT = /* glsl */ `
uniform sampler2D map;
uniform vec3 color;
varying vec2 vUv;
varying float vHalo;
void main() {
  float a = texture2D(map, vUv).a;
  if (a < 0.004) discard;
  gl_FragColor = vHalo > 0.5 ? vec4(1.0, 1.0, 1.0, 0.92 * a) : vec4(color, a);
  #include <colorspace_fragment>
}`;

/** The glyph atlas: one canvas, one texture, grown (taller) when full. */
class GlyphAtlas {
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
        const sb = String.fromCodePoint(b);
        w = m.measureText(sa + sb).width - m.measureText(sb).width;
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

export class LabelCache {
  readonly atlas = new GlyphAtlas();
  /** Shared by every label material: the atlas and the viewport size (CSS px) being rendered. */
  readonly mapUniform = { value: this.atlas.texture as CanvasTexture };
  readonly resolutionUniform = { value: new Vector2(1, 1) };
  /** Every slot currently showing a label (placed before each render). */
  readonly slots = new Set<LabelSlot>();
  private readonly layouts = new Map<string, TextLayout>();
  private readonly placed: number[] = [];
  private readonly v = new Vector3();

  /** The layout of `text` (cached, least recently used first out). */
  layoutOf(text: string): TextLayout {
    let l = this.layouts.get(text);
    if (l && l.generation === this.atlas.generation) {
      this.layouts.delete(text);
      this.layouts.set(text, l);
      return l;
    }
    l = this.build(text);
    this.layouts.set(text, l);
    if (this.layouts.size > LAYOUT_CACHE) this.layouts.delete(this.layouts.keys().next().value as string);
    return l;
  }

  /** Forgets cached layouts (demo switch). The atlas stays: its glyphs serve every demo. */
  purge(): void {
    this.layouts.clear();
  }

  dispose(): void {
    this.atlas.dispose();
    this.layouts.clear();
    this.slots.clear();
  }

  /** Kept for the view: the label size is set by {@link layout} (it needs both dimensions). */
  updateScales(_camera: Camera, heightCss: number): void {
    this.resolutionUniform.value.y = Math.max(1, heightCss);
  }

  /**
   * Sets the viewport size the labels are drawn for and moves labels that would overlap an
   * earlier one on screen up or down by whole label heights (greedy, in insertion order; a few
   * dozen labels at most). Call with the world matrices current, before each render.
   */
  layout(camera: Camera, widthCss: number, heightCss: number): void {
    this.resolutionUniform.value.set(Math.max(1, widthCss), Math.max(1, heightCss));
    const placed = this.placed;
    placed.length = 0;
    for (const s of this.slots) {
      s.refresh();
      const mesh = s.mesh;
      if (!mesh || !showing(mesh)) continue;
      const w = s.width;
      const h = s.height;
      s.shift.set(s.baseX, s.baseY);
      this.v.setFromMatrixPosition(mesh.matrixWorld).project(camera);
      if (this.v.z < -1 || this.v.z > 1) continue;
      // The label's box on screen (CSS px, y down).
      const x = ((this.v.x + 1) / 2) * widthCss + s.baseX;
      const y0 = ((1 - this.v.y) / 2) * heightCss - s.baseY - h;
      let y = y0;
      for (const t of TRIES) {
        y = y0 + t * h * 0.8;
        if (!overlaps(placed, x, y, w, h)) break;
      }
      if (y !== y0) s.shift.y = s.baseY - (y - y0);
      placed.push(x + 2, y + 3, w - 4, h - 6);
    }
    // Glyphs seen for the first time (in updates or just above) go up with this frame.
    this.atlas.flush();
    if (this.mapUniform.value !== this.atlas.texture) this.mapUniform.value = this.atlas.texture;
  }

  private build(text: string): TextLayout {
    const a = this.atlas;
    const [main, sub] = splitSubscript(text);
    const pad = PAD * SCALE;
    const base = pad + FONT_PX * SCALE * 0.95;
    const glyphs: Glyph[] = [];
    const pos: number[] = [];
    let x = pad;
    const run = (str: string, f: FontIndex, y: number) => {
      for (let i = 0; i < str.length;) {
        const cp = str.codePointAt(i)!;
        i += cp > 0xffff ? 2 : 1;
        const next = i < str.length ? str.codePointAt(i)! : -1;
        glyphs.push(a.glyph(cp, f));
        pos.push(x, y);
        x += a.advance(cp, next, f);
      }
    };
    run(main, 0, base);
    if (sub) {
      x += 1 * SCALE;
      run(sub, 1, base + FONT_PX * SCALE * 0.22);
    }
    const w = Math.ceil(x + pad);
    const h = Math.ceil(FONT_PX * SCALE * 1.25 + 2 * pad);
    return { glyphs, pos, width: w / SCALE, height: h / SCALE, generation: a.generation };
  }
}

const TRIES = [0, -1, 1, -2, 2];

/** Whether the box (x, y, w, h) overlaps one of `placed` (flat x, y, w, h quadruples). */
function overlaps(placed: readonly number[], x: number, y: number, w: number, h: number): boolean {
  for (let i = 0; i < placed.length; i += 4) {
    if (x < placed[i] + placed[i + 2] && placed[i] < x + w && y < placed[i + 1] + placed[i + 3] && placed[i + 1] < y + h) return true;
  }
  return false;
}

/** Visible with every ancestor. */
function showing(o: Object3D): boolean {
  for (let p: Object3D | null = o; p; p = p.parent) if (!p.visible) return false;
  return true;
}

const noRaycast = () => {};

/**
 * One label attached to a drawable: placed at an anchor point, offset up and to the right by a
 * few pixels (or centred on it). A text change rewrites the slot's vertex buffer in place.
 */
export class LabelSlot {
  mesh: Mesh | null = null;
  /** Size of the label box (CSS px). */
  width = 0;
  height = 0;
  /** The offset (CSS px, y up) of the box's bottom-left from the anchor, before overlap nudging. */
  baseX = 0;
  baseY = 0;
  /** What the shader adds to every vertex (CSS px): the base offset plus the layout's nudge. */
  readonly shift = new Vector2();
  private geometry: BufferGeometry | null = null;
  private material: ShaderMaterial | null = null;
  private readonly color = new Color();
  private text = '';
  private css = '';
  private offsetPx = NaN;
  private generation = -1;
  private capacity = 0; // quads

  /** `centred`: the text is centred on its anchor instead of sitting up and to the right of it. */
  constructor(private readonly cache: LabelCache, private readonly parent: Object3D, private readonly centred = false) {}

  /** Shows `text` at `at` (math coordinates), or hides the label when text is empty. */
  set(text: string | undefined, css: string, at: Vector3, offsetPx = 6): void {
    if (!text) {
      this.hide();
      return;
    }
    if (!this.mesh) this.create();
    if (css !== this.css) {
      this.css = css;
      this.color.setStyle(css);
    }
    if (text !== this.text || offsetPx !== this.offsetPx || this.generation !== this.cache.atlas.generation) {
      this.text = text;
      this.offsetPx = offsetPx;
      this.write();
    }
    this.mesh!.position.copy(at);
    this.mesh!.visible = true;
    this.cache.slots.add(this);
  }

  hide(): void {
    if (this.mesh) {
      this.mesh.visible = false;
      this.cache.slots.delete(this);
    }
  }

  /** Rewrites the vertices if the atlas grew since they were written (called by the cache). */
  refresh(): void {
    if (this.mesh && this.text && this.generation !== this.cache.atlas.generation) this.write();
  }

  dispose(): void {
    this.cache.slots.delete(this);
    if (this.mesh) {
      this.mesh.removeFromParent();
      this.mesh = null;
    }
    this.geometry?.dispose();
    this.material?.dispose();
    this.geometry = null;
    this.material = null;
    this.text = '';
  }

  private create(): void {
    this.material = new ShaderMaterial({
      uniforms: {
        map: this.cache.mapUniform,
        resolution: this.cache.resolutionUniform,
        color: { value: this.color },
        shift: { value: this.shift },
      },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      transparent: true,
      depthTest: false,
      depthWrite: false,
      side: DoubleSide,
    });
    this.geometry = this.allocate(16);
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.renderOrder = 10;
    this.mesh.frustumCulled = false;
    this.mesh.raycast = noRaycast;
    this.parent.add(this.mesh);
  }

  private allocate(quads: number): BufferGeometry {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(quads * 18), 3));
    g.setAttribute('uv', new BufferAttribute(new Float32Array(quads * 12), 2));
    g.setDrawRange(0, 0);
    this.capacity = quads;
    return g;
  }

  /** Writes the quads of the current text: every halo first, then every fill. */
  private write(): void {
    const layout = this.cache.layoutOf(this.text);
    const atlas = this.cache.atlas;
    this.generation = atlas.generation;
    let inked = 0;
    for (const g of layout.glyphs) if (g.ink) inked++;
    const quads = inked * 2;
    if (quads > this.capacity) {
      let cap = this.capacity;
      while (cap < quads) cap *= 2;
      const old = this.geometry!;
      this.geometry = this.allocate(cap);
      this.mesh!.geometry = this.geometry;
      old.dispose();
    }
    const g = this.geometry!;
    const posAttr = g.getAttribute('position') as BufferAttribute;
    const uvAttr = g.getAttribute('uv') as BufferAttribute;
    const P = posAttr.array as Float32Array;
    const U = uvAttr.array as Float32Array;
    const iw = 1 / atlas.canvas.width;
    const ih = 1 / atlas.canvas.height;
    const H = layout.height;
    let q = 0;
    for (let pass = 1; pass >= 0; pass--) {
      for (let i = 0; i < layout.glyphs.length; i++) {
        const gl = layout.glyphs[i];
        if (!gl.ink) continue;
        // The quad in CSS px from the box's bottom-left (y up).
        const x0 = (layout.pos[2 * i] + gl.left) / SCALE;
        const x1 = x0 + gl.width / SCALE;
        const y1 = H - (layout.pos[2 * i + 1] + gl.top) / SCALE;
        const y0 = y1 - gl.height / SCALE;
        const cx = gl.x + pass * gl.width;
        const u0 = cx * iw;
        const u1 = (cx + gl.width) * iw;
        const v1 = 1 - gl.y * ih;
        const v0 = 1 - (gl.y + gl.height) * ih;
        quad(P, U, q++, x0, y0, x1, y1, u0, v0, u1, v1, pass);
      }
    }
    posAttr.clearUpdateRanges();
    posAttr.addUpdateRange(0, q * 18);
    posAttr.needsUpdate = true;
    uvAttr.clearUpdateRanges();
    uvAttr.addUpdateRange(0, q * 12);
    uvAttr.needsUpdate = true;
    g.setDrawRange(0, q * 6);
    this.width = layout.width;
    this.height = layout.height;
    if (this.centred) {
      this.baseX = -layout.width / 2;
      this.baseY = -layout.height / 2;
    } else {
      this.baseX = this.offsetPx;
      this.baseY = this.offsetPx * 0.5;
    }
    this.shift.set(this.baseX, this.baseY);
  }
}

/** Two triangles (6 vertices) of quad `q`: position (x, y, halo flag) and uv. */
function quad(
  P: Float32Array, U: Float32Array, q: number,
  x0: number, y0: number, x1: number, y1: number, u0: number, v0: number, u1: number, v1: number, halo: number,
): void {
  const p = q * 18;
  const u = q * 12;
  // (x0, y0) (x1, y0) (x1, y1) / (x0, y0) (x1, y1) (x0, y1)
  P[p] = x0; P[p + 1] = y0; P[p + 2] = halo;
  P[p + 3] = x1; P[p + 4] = y0; P[p + 5] = halo;
  P[p + 6] = x1; P[p + 7] = y1; P[p + 8] = halo;
  P[p + 9] = x0; P[p + 10] = y0; P[p + 11] = halo;
  P[p + 12] = x1; P[p + 13] = y1; P[p + 14] = halo;
  P[p + 15] = x0; P[p + 16] = y1; P[p + 17] = halo;
  U[u] = u0; U[u + 1] = v0;
  U[u + 2] = u1; U[u + 3] = v0;
  U[u + 4] = u1; U[u + 5] = v1;
  U[u + 6] = u0; U[u + 7] = v0;
  U[u + 8] = u1; U[u + 9] = v1;
  U[u + 10] = u0; U[u + 11] = v1;
}
