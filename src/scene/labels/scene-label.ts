/**
 * One text label of the scene, drawn into the WebGL canvas from the glyph atlas: a handful of
 * quads over the shared atlas texture, in one small vertex buffer that a text change rewrites in
 * place (a live number during a drag: no canvas drawing, no texture upload, no new material).
 * The quads keep a constant size on screen: the vertex shader offsets each from its anchor in CSS
 * pixels of the viewport being rendered; the label manager (label-manager.ts) places it.
 */
import {
  BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, ShaderMaterial, Vector2, Vector3, Vector4, type Object3D,
} from 'three';
import { layoutText, SCALE, type GlyphAtlas, type TextLayout } from './glyph-atlas';
import type { LabelRequest, Placement } from './label-layout';

/** The collision box is the drawn box minus this much halo padding (CSS px) left/right and top/bottom. */
export const INSET_X = 2;
export const INSET_Y = 4;
/** A leader line starts this far from its anchor (CSS px), so it does not cover the point it names. */
const LEADER_GAP = 3;

/** Which viewport a layout is for: the main view or the picture-in-picture inset. */
export type LabelPass = 0 | 1;

/** Placement order: the hot handle's tip first, then the demo's labels, then the world axes. */
export type LabelPriority = 0 | 1 | 2;

/** What a label needs of the manager that places it: the atlas, text layouts, the shared uniforms. */
export interface LabelHost {
  readonly atlas: GlyphAtlas;
  readonly mapUniform: { value: unknown };
  readonly resolutionUniform: { value: Vector2 };
  layoutOf(text: string): TextLayout;
  wrap(text: string, widthPx: number): string;
  /** A label started or stopped showing. */
  changed(label: SceneLabel, showing: boolean): void;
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

/** What a label shows in one pass: the uniforms' values. */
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

const noRaycast = () => {};

/**
 * One label attached to a drawable: placed at an anchor point, preferably up and to the right of
 * it by a few pixels (or centred on it); the layout moves it when that place is taken. A text
 * change rewrites the label's vertex buffer in place.
 */
export class SceneLabel {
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
  /** The layout of `drawn`, the label's own (rewritten in place when the text changes). */
  private readonly layout: TextLayout = { glyphs: [], pos: [], width: 0, height: 0, generation: -1, missing: 0 };

  /**
   * `centred`: the text is centred on its anchor instead of sitting up and to the right of it.
   * `priority`: placement order (0: the dragged handle's tip; 2: the world axes).
   */
  constructor(
    private readonly cache: LabelHost, private readonly parent: Object3D,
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
    // Unwrapped, the label's own layout is the text's (only a wrapped label asks the cache).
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
    // Laid out into the label's own arrays: the cache would keep every text of a drag (a new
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
