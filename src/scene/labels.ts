/**
 * Text labels drawn into the WebGL canvas (so a PNG export includes them), built from the glyph
 * atlas (glyph-atlas.ts): a label is a handful of quads over the shared atlas texture. Changing a
 * label's text — a live number during a drag — rewrites one small vertex buffer: no canvas
 * drawing, no new texture, no texture upload, no new material.
 *
 * Labels keep a constant size on screen: the vertex shader offsets each quad from its anchor in
 * CSS pixels of the viewport being rendered. Before each render {@link LabelCache.layout} places
 * every label in screen space (label-layout.ts): no two overlap, none covers a handle or an
 * occluded rectangle, all stay inside the canvas (shifted inward, or wrapped when too wide), where
 * there is room none lies across the picture's segments (handed over by the view, see
 * {@link LabelCache.setSegments}), and a label moved far from its anchor gets a thin leader line
 * back to it. A label whose anchor is off
 * screen or behind the camera is not drawn.
 *
 * Resources: one atlas texture per view (re-uploaded only when a character is seen for the first
 * time); one geometry and one material per {@link LabelSlot}, reused for every text it shows and
 * disposed with it.
 */
import {
  BufferAttribute, BufferGeometry, CanvasTexture, Color, DoubleSide, Mesh, ShaderMaterial, Vector2,
  Vector3, Vector4, type Camera, type Object3D,
} from 'three';
import { GlyphAtlas, layoutText, SCALE, wrapText, type TextLayout } from './glyph-atlas';
import { alignedBox, LabelPlacer, NEAR_PX, type LabelRequest, type LayoutEnv, type Placement } from './label-layout';

const LAYOUT_CACHE = 256;
const NO_SEGMENTS = new Float64Array(0);
const NO_RECTS: readonly number[] = [];
/** The collision box is the drawn box minus this much halo padding (CSS px) left/right and top/bottom. */
const INSET_X = 2;
const INSET_Y = 4;
/** Collision boxes stay this far inside the canvas (CSS px). */
const MARGIN = 2;
/** Handles are kept this clear (radius, CSS px): a highlighted handle is 8 × 1.3 px in radius. */
export const HANDLE_CLEAR_PX = 11;
/** A label wider than this share of the canvas is wrapped (so it can still sit beside its anchor). */
const WRAP_SHARE = 0.7;
/** ... but never to less than this width (CSS px). */
const WRAP_MIN_PX = 160;
/** A leader line starts this far from its anchor (CSS px), so it does not cover the point it names. */
const LEADER_GAP = 3;

/** Which viewport a layout is for: the main view or the picture-in-picture inset. */
export type LabelPass = 0 | 1;

/** Placement order: the hot handle's tip first, then the demo's labels, then the world axes. */
export type LabelPriority = 0 | 1 | 2;

/** A label as laid out in the last main-view frame (CSS px, canvas coordinates, y down). */
export interface LabelBox {
  readonly text: string;
  /** The label's box (the text with a thin margin), as used for collisions. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  /** The point it names. */
  readonly ax: number;
  readonly ay: number;
  /** A leader line joins the box to its anchor. */
  readonly leader: boolean;
  /** Not drawn: its anchor is off screen or behind the camera. */
  readonly hidden: boolean;
  /** Characters that drew nothing (0 when every glyph shows). */
  readonly missingGlyphs: number;
}

const VERTEX = /* glsl */ `
uniform vec2 resolution;
uniform vec2 shift;
uniform vec4 leader;
varying vec2 vUv;
varying float vKind;
void main() {
  vUv = uv;
  vKind = position.z;
  vec4 clip = projectionMatrix * modelViewMatrix * vec4(0.0, 0.0, 0.0, 1.0);
  vec2 px = position.xy + shift;
  if (position.z > 1.5) {
    // The leader line: a 1.5 px wide quad from leader.xy to leader.zw.
    vec2 d = leader.zw - leader.xy;
    float l = length(d);
    vec2 n = l > 0.0 ? vec2(-d.y, d.x) / l : vec2(0.0);
    px = mix(leader.xy, leader.zw, position.x) + n * position.y * 0.75;
  }
  clip.xy += px * (2.0 / resolution) * clip.w;
  gl_Position = clip;
}`;

const FRAGMENT = /* glsl */ `
uniform sampler2D map;
uniform vec3 color;
uniform float alpha;
varying vec2 vUv;
varying float vKind;
void main() {
  if (alpha < 0.004) discard;
  if (vKind > 1.5) {
    gl_FragColor = vec4(color, 0.7 * alpha);
  } else {
    float a = texture2D(map, vUv).a * alpha;
    if (a < 0.004) discard;
    gl_FragColor = vKind > 0.5 ? vec4(1.0, 1.0, 1.0, 0.92 * a) : vec4(color, a);
  }
  #include <colorspace_fragment>
}`;

/** What a slot shows in one pass: the uniforms' values. */
interface PassState {
  shiftX: number;
  shiftY: number;
  leader: [number, number, number, number];
  alpha: number;
  /** The candidate taken last time (for stability), −1 before the first layout. */
  prev: number;
}

const newPass = (): PassState => ({ shiftX: 0, shiftY: 0, leader: [0, 0, 0, 0], alpha: 1, prev: -1 });

let sequence = 0;

/**
 * The labels of one view: the glyph atlas, the cached text layouts, and every slot showing a
 * label, which {@link layout} places on screen before each render (main view and inset apart).
 */
export class LabelCache {
  readonly atlas = new GlyphAtlas();
  /** Shared by every label material: the atlas and the viewport size (CSS px) being rendered. */
  readonly mapUniform = { value: this.atlas.texture as CanvasTexture };
  readonly resolutionUniform = { value: new Vector2(1, 1) };
  /** Every slot currently showing a label (placed before each render). */
  readonly slots = new Set<LabelSlot>();
  /** The last main-view layout, in placement order. */
  readonly boxes: LabelBox[] = [];
  /** The objects of {@link boxes}, kept from frame to frame. */
  private readonly boxPool: { -readonly [K in keyof LabelBox]: LabelBox[K] }[] = [];
  private readonly layouts = new Map<string, TextLayout>();
  private readonly v = new Vector3();
  private readonly w = new Vector3();
  private readonly corner = { x: 0, y: 0 };
  private readonly placer = new LabelPlacer();
  private readonly env: LayoutEnv = { width: 1, height: 1, margin: MARGIN, discs: [], rects: NO_RECTS, segments: NO_SEGMENTS, segmentCount: 0 };
  private ordered: LabelSlot[] = [];
  private orderDirty = false;
  private readonly requests: LabelRequest[] = [];
  private readonly placements: Placement[] = [];
  private readonly shown: LabelSlot[] = [];
  private readonly discs: number[] = [];
  private discObjects: readonly Object3D[] = [];
  private occluded: readonly number[] = [];
  private segments: ArrayLike<number> = NO_SEGMENTS;
  private segmentCount = 0;

  /** The layout of `text` (cached, least recently used first out). */
  layoutOf(text: string): TextLayout {
    let l = this.layouts.get(text);
    if (l && l.generation === this.atlas.generation) {
      this.layouts.delete(text);
      this.layouts.set(text, l);
      return l;
    }
    l = layoutText(this.atlas, text);
    this.layouts.set(text, l);
    if (this.layouts.size > LAYOUT_CACHE) this.layouts.delete(this.layouts.keys().next().value as string);
    return l;
  }

  /** `text` wrapped at spaces to `maxWidth` CSS px (padding included). */
  wrap(text: string, maxWidth: number): string {
    return wrapText(this.atlas, text, maxWidth);
  }

  /** The handles labels keep clear of (their world positions are read at each layout). */
  setDiscs(objects: readonly Object3D[]): void {
    this.discObjects = objects;
  }

  /** Rectangles of the main view that labels avoid: flat (x, y, w, h), CSS px, canvas coordinates. */
  setOccluded(rects: readonly number[]): void {
    this.occluded = rects;
  }

  /**
   * The main view's segments that labels keep off: flat (x0, y0, x1, y1, weight) in CSS px,
   * canvas coordinates, `count` of them (read at each layout; the caller keeps the array current).
   */
  setSegments(flat: ArrayLike<number>, count: number): void {
    this.segments = flat;
    this.segmentCount = count;
  }

  /** Forgets cached layouts (demo switch). The atlas stays: its glyphs serve every demo. */
  purge(): void {
    this.layouts.clear();
    this.forget();
  }

  /** Forgets where labels were (a new picture: the next layout starts from the preferred places). */
  forget(): void {
    for (const s of this.slots) s.forget();
  }

  dispose(): void {
    this.atlas.dispose();
    this.layouts.clear();
    this.slots.clear();
    this.ordered = [];
  }

  /** Kept for the view: the label size is set by {@link layout} (it needs both dimensions). */
  updateScales(_camera: Camera, heightCss: number): void {
    this.resolutionUniform.value.y = Math.max(1, heightCss);
  }

  /** @internal a slot started or stopped showing. */
  changed(slot: LabelSlot, showing: boolean): void {
    if (showing === this.slots.has(slot)) return;
    if (showing) this.slots.add(slot);
    else this.slots.delete(slot);
    this.orderDirty = true;
  }

  /**
   * Sets the viewport size (CSS px) the labels are drawn for and places every label for this
   * camera. Call with the world matrices current, before each render. The main view (pass 0)
   * avoids the handles and the occluded rectangles; the inset (pass 1) only keeps its labels apart.
   */
  layout(camera: Camera, widthCss: number, heightCss: number, pass: LabelPass = 0): void {
    const W = Math.max(1, widthCss);
    const H = Math.max(1, heightCss);
    this.resolutionUniform.value.set(W, H);
    if (this.orderDirty) {
      this.ordered = [...this.slots].sort((a, b) => a.priority - b.priority || a.seq - b.seq);
      this.orderDirty = false;
    }
    const main = pass === 0;
    if (main) this.boxes.length = 0;
    const v = this.v;
    const discs = this.discs;
    discs.length = 0;
    if (main) {
      for (const o of this.discObjects) {
        if (!visibleInScene(o)) continue;
        v.setFromMatrixPosition(o.matrixWorld).project(camera);
        if (v.z < -1 || v.z > 1) continue;
        discs.push(((v.x + 1) / 2) * W, ((1 - v.y) / 2) * H, HANDLE_CLEAR_PX);
      }
    }
    const shown = this.shown;
    shown.length = 0;
    const requests = this.requests;
    const maxWidth = Math.min(W - 2 * MARGIN + 2 * INSET_X, Math.max(WRAP_MIN_PX, WRAP_SHARE * W));
    for (const s of this.ordered) {
      const mesh = s.mesh;
      if (!mesh || !visibleInScene(mesh)) continue;
      if (main) s.fitWidth(maxWidth);
      s.refresh();
      v.setFromMatrixPosition(mesh.matrixWorld).project(camera);
      const ax = ((v.x + 1) / 2) * W;
      const ay = ((1 - v.y) / 2) * H;
      const off = !(v.z >= -1 && v.z <= 1 && ax >= 0 && ax <= W && ay >= 0 && ay <= H);
      if (off) {
        s.hideIn(pass);
        if (main) this.pushBox(s.shown, ax, ay, 0, 0, ax, ay, false, true, s.missing);
        continue;
      }
      const r = requests[shown.length] ?? (requests[shown.length] = { ax: 0, ay: 0, w: 0, h: 0, px: 0, py: 0, onAnchor: false, prev: -1, ux: 0, uy: 0, slide: false });
      r.ax = ax;
      r.ay = ay;
      r.w = s.width - 2 * INSET_X;
      r.h = s.height - 2 * INSET_Y;
      r.px = s.baseX + INSET_X;
      r.py = -s.baseY - s.height + INSET_Y;
      r.ux = 0;
      r.uy = 0;
      r.slide = s.slide;
      if (s.away && mesh.parent) {
        // Preferably beyond the anchor, away from `away` (an arrow's tail: off its head; an
        // angle's vertex: out through its opening, right past the anchor).
        this.w.copy(s.away).applyMatrix4(mesh.parent.matrixWorld).project(camera);
        const ux = ax - ((this.w.x + 1) / 2) * W;
        const uy = ay - ((1 - this.w.y) / 2) * H;
        const len = Math.hypot(ux, uy);
        if (len > 4 && this.w.z >= -1 && this.w.z <= 1) {
          r.ux = ux / len;
          r.uy = uy / len;
          alignedBox(ax, ay, r.w, r.h, r.ux, r.uy, s.slide ? 0 : NEAR_PX, this.corner);
          r.px = this.corner.x - ax;
          r.py = this.corner.y - ay;
        }
      }
      r.onAnchor = s.centred;
      r.prev = s.prevIn(pass);
      shown.push(s);
    }
    const env = this.env;
    env.width = W;
    env.height = H;
    env.discs = discs;
    env.rects = main ? this.occluded : NO_RECTS;
    env.segments = main ? this.segments : NO_SEGMENTS;
    env.segmentCount = main ? this.segmentCount : 0;
    const placed = this.placer.place(requests, shown.length, env, this.placements);
    for (let i = 0; i < shown.length; i++) {
      const s = shown[i];
      const r = requests[i];
      const p = placed[i];
      s.placeIn(pass, r, p);
      if (main) {
        this.pushBox(s.shown, p.x, p.y, r.w, r.h, r.ax, r.ay, p.leader, false, s.missing);
      }
    }
    for (const s of this.ordered) s.apply(pass);
    // Glyphs seen for the first time (in updates or just above) go up with this frame.
    this.atlas.flush();
    if (this.mapUniform.value !== this.atlas.texture) this.mapUniform.value = this.atlas.texture;
  }

  /** Appends a box to {@link boxes}, reusing the object that had its place in the last frame (a layout per frame allocates none). */
  private pushBox(text: string, x: number, y: number, width: number, height: number, ax: number, ay: number, leader: boolean, hidden: boolean, missingGlyphs: number): void {
    const i = this.boxes.length;
    const b = this.boxPool[i] ?? (this.boxPool[i] = { text, x, y, width, height, ax, ay, leader, hidden, missingGlyphs });
    b.text = text;
    b.x = x;
    b.y = y;
    b.width = width;
    b.height = height;
    b.ax = ax;
    b.ay = ay;
    b.leader = leader;
    b.hidden = hidden;
    b.missingGlyphs = missingGlyphs;
    this.boxes.push(b);
  }

  /** Puts back the uniforms of an earlier layout of `pass` (after the inset was drawn). */
  restore(pass: LabelPass, widthCss: number, heightCss: number): void {
    this.resolutionUniform.value.set(Math.max(1, widthCss), Math.max(1, heightCss));
    for (const s of this.ordered) s.apply(pass);
  }
}

/** Visible with every ancestor. */
export function visibleInScene(o: Object3D): boolean {
  for (let p: Object3D | null = o; p; p = p.parent) if (!p.visible) return false;
  return true;
}

const noRaycast = () => {};

/**
 * One label attached to a drawable: placed at an anchor point, preferably up and to the right of
 * it by a few pixels (or centred on it); the layout moves it when that place is taken. A text
 * change rewrites the slot's vertex buffer in place.
 */
export class LabelSlot {
  mesh: Mesh | null = null;
  /** Size of the drawn label box (CSS px). */
  width = 0;
  height = 0;
  /** The preferred offset (CSS px, y up) of the box's bottom-left from the anchor. */
  baseX = 0;
  baseY = 0;
  /** Creation order: labels of equal priority are placed in this order. */
  readonly seq = sequence++;
  /** Non-space characters of the text that drew nothing. */
  missing = 0;
  /** A point (same coordinates as the anchor) the label prefers to sit away from, or null. */
  away: Vector3 | null = null;
  /** The label names an opening (an angle's): it slides outward, away from `away`, before trying elsewhere. */
  slide = false;
  private readonly shift = new Vector2();
  private readonly leader = new Vector4();
  private readonly alpha = { value: 1 };
  private readonly passes: [PassState, PassState] = [newPass(), newPass()];
  private geometry: BufferGeometry | null = null;
  private material: ShaderMaterial | null = null;
  private readonly color = new Color();
  private text = '';
  /** The text as drawn: `text`, or `text` wrapped to {@link wrapWidth}. */
  private drawn = '';
  private wrapWidth = Infinity;
  private css = '';
  private offsetPx = NaN;
  /** The offset the vertices were last written for. */
  private written = NaN;
  private generation = -1;
  private capacity = 0; // quads
  /** The layout of `drawn`, the slot's own (rewritten in place when the text changes). */
  private readonly layout: TextLayout = { glyphs: [], pos: [], width: 0, height: 0, generation: -1, missing: 0 };

  /**
   * `centred`: the text is centred on its anchor instead of sitting up and to the right of it.
   * `priority`: placement order (0: the dragged handle's tip; 2: the world axes).
   */
  constructor(
    private readonly cache: LabelCache, private readonly parent: Object3D,
    readonly centred = false, readonly priority: LabelPriority = 1,
  ) {}

  /** The text shown (as given, before wrapping). */
  get shown(): string {
    return this.text;
  }

  /**
   * Shows `text` at `at` (math coordinates), or hides the label when text is empty. With `away`
   * (e.g. an arrow's tail) the label prefers the side of `at` facing away from that point.
   */
  set(text: string | undefined, css: string, at: Vector3, offsetPx = 6, away?: Vector3): void {
    if (!text) {
      this.hide();
      return;
    }
    if (!this.mesh) this.create();
    if (css !== this.css) {
      this.css = css;
      this.color.setStyle(css);
    }
    if (text !== this.text) {
      this.text = text;
      this.wrapWidth = Infinity;
    }
    if (offsetPx !== this.offsetPx) this.offsetPx = offsetPx;
    this.write();
    this.mesh!.position.copy(at);
    if (away) (this.away ??= new Vector3()).copy(away);
    else this.away = null;
    this.mesh!.visible = true;
    this.cache.changed(this, true);
  }

  hide(): void {
    if (this.mesh) {
      this.mesh.visible = false;
      this.cache.changed(this, false);
    }
  }

  /** Rewrites the vertices if the atlas grew since they were written (called by the cache). */
  refresh(): void {
    if (this.mesh && this.text && this.generation !== this.cache.atlas.generation) this.write(true);
  }

  /** Wraps the text when its one-line box is wider than `maxWidth` CSS px (called by the cache). */
  fitWidth(maxWidth: number): void {
    const w = Math.floor(maxWidth);
    if (w === this.wrapWidth || (this.wrapWidth === Infinity && this.width <= maxWidth)) return;
    // Unwrapped, the slot's own layout is the text's (only a wrapped label asks the cache).
    const oneLine = this.drawn === this.text ? this.layout.width : this.cache.layoutOf(this.text).width;
    this.wrapWidth = oneLine > maxWidth ? w : Infinity;
    this.write(true);
  }

  /** @internal the candidate taken in the last layout of `pass`. */
  prevIn(pass: LabelPass): number {
    return this.passes[pass].prev;
  }

  /** @internal not drawn in `pass` (anchor off screen). */
  hideIn(pass: LabelPass): void {
    const st = this.passes[pass];
    st.alpha = 0;
    st.prev = -1;
  }

  /** @internal stores where the layout of `pass` put the label: the shift and the leader line. */
  placeIn(pass: LabelPass, r: LabelRequest, p: Placement): void {
    const st = this.passes[pass];
    st.alpha = 1;
    st.prev = p.candidate;
    // Collision box top-left (y down) → drawn box bottom-left relative to the anchor (y up).
    st.shiftX = p.x - INSET_X - r.ax;
    st.shiftY = r.ay - (p.y - INSET_Y + this.height);
    const l = st.leader;
    if (p.leader) {
      // From near the anchor to the nearest point of the box.
      const nx = Math.max(p.x, Math.min(r.ax, p.x + r.w)) - r.ax;
      const ny = Math.max(p.y, Math.min(r.ay, p.y + r.h)) - r.ay;
      const len = Math.hypot(nx, ny) || 1;
      l[0] = (nx / len) * LEADER_GAP;
      l[1] = -(ny / len) * LEADER_GAP;
      l[2] = nx;
      l[3] = -ny;
    } else l.fill(0);
  }

  /** @internal sets the uniforms from the layout of `pass`. */
  apply(pass: LabelPass): void {
    const st = this.passes[pass];
    this.shift.set(st.shiftX, st.shiftY);
    this.leader.set(st.leader[0], st.leader[1], st.leader[2], st.leader[3]);
    this.alpha.value = st.alpha;
  }

  /** @internal forgets earlier placements. */
  forget(): void {
    for (const st of this.passes) st.prev = -1;
  }

  dispose(): void {
    this.cache.changed(this, false);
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
        leader: { value: this.leader },
        alpha: this.alpha,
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

  /** A geometry for `quads` quads; quad 0 is the leader line (placed by the shader). */
  private allocate(quads: number): BufferGeometry {
    const g = new BufferGeometry();
    const P = new Float32Array(quads * 18);
    const U = new Float32Array(quads * 12);
    quad(P, U, 0, 0, -1, 1, 1, 0, 0, 0, 0, 2);
    g.setAttribute('position', new BufferAttribute(P, 3));
    g.setAttribute('uv', new BufferAttribute(U, 2));
    g.setDrawRange(0, 0);
    this.capacity = quads;
    return g;
  }

  /**
   * Writes the quads of the current text (every halo first, then every fill) when the text, its
   * wrapping, the offset or the atlas changed since the last write — or always with `force`.
   */
  private write(force = false): void {
    const atlas = this.cache.atlas;
    const drawn = this.wrapWidth === Infinity ? this.text : this.cache.wrap(this.text, this.wrapWidth);
    if (!force && drawn === this.drawn && this.generation === atlas.generation && this.offsetPx === this.written) return;
    this.drawn = drawn;
    this.written = this.offsetPx;
    // Laid out into the slot's own arrays: the cache would keep every text of a drag (a new
    // one per move) until it was pushed out, long enough for the collector to promote them.
    const layout = layoutText(atlas, drawn, this.layout);
    this.generation = atlas.generation;
    let inked = 0;
    for (let i = 0; i < layout.glyphs.length; i++) if (layout.glyphs[i].ink) inked++;
    const quads = 1 + inked * 2;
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
    let q = 1;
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
    this.missing = layout.missing;
    if (this.centred) {
      this.baseX = -layout.width / 2;
      this.baseY = -layout.height / 2;
    } else {
      this.baseX = this.offsetPx;
      this.baseY = this.offsetPx * 0.5;
    }
  }
}

/** Two triangles (6 vertices) of quad `q`: position (x, y, kind: 0 fill, 1 halo, 2 leader) and uv. */
function quad(
  P: Float32Array, U: Float32Array, q: number,
  x0: number, y0: number, x1: number, y1: number, u0: number, v0: number, u1: number, v1: number, kind: number,
): void {
  const p = q * 18;
  const u = q * 12;
  // (x0, y0) (x1, y0) (x1, y1) / (x0, y0) (x1, y1) (x0, y1)
  P[p] = x0; P[p + 1] = y0; P[p + 2] = kind;
  P[p + 3] = x1; P[p + 4] = y0; P[p + 5] = kind;
  P[p + 6] = x1; P[p + 7] = y1; P[p + 8] = kind;
  P[p + 9] = x0; P[p + 10] = y0; P[p + 11] = kind;
  P[p + 12] = x1; P[p + 13] = y1; P[p + 14] = kind;
  P[p + 15] = x0; P[p + 16] = y1; P[p + 17] = kind;
  U[u] = u0; U[u + 1] = v0;
  U[u + 2] = u1; U[u + 3] = v0;
  U[u + 4] = u1; U[u + 5] = v1;
  U[u + 6] = u0; U[u + 7] = v0;
  U[u + 8] = u1; U[u + 9] = v1;
  U[u + 10] = u0; U[u + 11] = v1;
}
