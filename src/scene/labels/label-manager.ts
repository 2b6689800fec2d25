/**
 * Text labels drawn into the WebGL canvas (so a PNG export includes them), built from the glyph
 * atlas (glyph-atlas.ts): a label is a handful of quads over the shared atlas texture. Changing a
 * label's text — a live number during a drag — rewrites one small vertex buffer: no canvas
 * drawing, no new texture, no texture upload, no new material.
 *
 * Labels keep a constant size on screen: the vertex shader offsets each quad from its anchor in
 * CSS pixels of the viewport being rendered. Before each render {@link LabelManager.layout} places
 * every label in screen space (label-layout.ts): no two overlap, none covers a handle or an
 * occluded rectangle, all stay inside the canvas (shifted inward, or wrapped when too wide), where
 * there is room none lies across the picture's segments (handed over by the view, see
 * {@link LabelManager.setSegments}), and a label moved far from its anchor gets a thin leader line
 * back to it. A label whose anchor is off
 * screen or behind the camera is not drawn.
 *
 * Resources: one atlas texture per view (re-uploaded only when a character is seen for the first
 * time); one geometry and one material per {@link SceneLabel} (scene-label.ts), reused for every text it shows and
 * disposed with it.
 */
import { CanvasTexture, Vector2, Vector3, type Camera, type Object3D } from 'three';
import { LruMap } from '../../util/lru-map';
import { GlyphAtlas, layoutText, wrapText, type TextLayout } from './glyph-atlas';
import { alignedBox, LabelPlacer, NEAR_PX, type LabelRequest, type LayoutEnv, type Placement } from './label-layout';
import { INSET_X, INSET_Y, SceneLabel, type LabelHost, type LabelPass, type LabelPriority } from './scene-label';

export { SceneLabel, type LabelPass, type LabelPriority } from './scene-label';

const LAYOUT_CACHE = 256;
const NO_SEGMENTS = new Float64Array(0);
const NO_RECTS: readonly number[] = [];
/** Collision boxes stay this far inside the canvas (CSS px). */
const MARGIN = 2;
/** Handles are kept this clear (radius, CSS px): a highlighted handle is 8 × 1.3 px in radius. */
export const HANDLE_CLEAR_PX = 11;
/** A label wider than this share of the canvas is wrapped (so it can still sit beside its anchor). */
const WRAP_SHARE = 0.7;
/** ... but never to less than this width (CSS px). */
const WRAP_MIN_PX = 160;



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

/**
 * The labels of one view: the glyph atlas, the cached text layouts, and every label showing a
 * label, which {@link layout} places on screen before each render (main view and inset apart).
 */
export class LabelManager implements LabelHost {
  readonly atlas = new GlyphAtlas();
  /** Shared by every label material: the atlas and the viewport size (CSS px) being rendered. */
  readonly mapUniform = { value: this.atlas.texture as CanvasTexture };
  readonly resolutionUniform = { value: new Vector2(1, 1) };
  /** Every label currently showing (placed before each render). */
  readonly showing = new Set<SceneLabel>();
  /** The last main-view layout, in placement order. */
  readonly boxes: LabelBox[] = [];
  /** The objects of {@link boxes}, kept from frame to frame. */
  private readonly boxPool: { -readonly [K in keyof LabelBox]: LabelBox[K] }[] = [];
  private readonly layouts = new LruMap<string, TextLayout>(LAYOUT_CACHE);
  private readonly v = new Vector3();
  private readonly w = new Vector3();
  private readonly corner = { x: 0, y: 0 };
  private readonly placer = new LabelPlacer();
  private readonly env: LayoutEnv = { width: 1, height: 1, margin: MARGIN, discs: [], rects: NO_RECTS, segments: NO_SEGMENTS, segmentCount: 0 };
  private ordered: SceneLabel[] = [];
  private orderDirty = false;
  private readonly requests: LabelRequest[] = [];
  private readonly placements: Placement[] = [];
  private readonly shown: SceneLabel[] = [];
  private readonly discs: number[] = [];
  private discObjects: readonly Object3D[] = [];
  private occluded: readonly number[] = [];
  private segments: ArrayLike<number> = NO_SEGMENTS;
  private segmentCount = 0;

  /** The layout of `text` (cached, least recently used first out). */
  layoutOf(text: string): TextLayout {
    const kept = this.layouts.get(text);
    if (kept && kept.generation === this.atlas.generation) return kept;
    const l = layoutText(this.atlas, text);
    this.layouts.set(text, l);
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
    for (const s of this.showing) s.forget();
  }

  dispose(): void {
    this.atlas.dispose();
    this.layouts.clear();
    this.showing.clear();
    this.ordered = [];
  }

  /** The height (CSS px) of the viewport about to be rendered: the labels' quads keep their pixel size in it. */
  setViewportHeight(heightCss: number): void {
    this.resolutionUniform.value.y = Math.max(1, heightCss);
  }

  /** @internal a label started or stopped showing. */
  changed(label: SceneLabel, shows: boolean): void {
    if (shows === this.showing.has(label)) return;
    if (shows) this.showing.add(label);
    else this.showing.delete(label);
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
      this.ordered = [...this.showing].sort((a, b) => a.priority - b.priority || a.seq - b.seq);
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
