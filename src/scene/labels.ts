/**
 * Text labels drawn into the WebGL canvas (so a PNG export includes them): sprites with a
 * CanvasTexture, one texture per text + colour, shared by every sprite that shows it and
 * reference-counted. Unused textures are kept in a small LRU (a drag that changes a label's
 * text does not churn) and purged when the demo changes.
 *
 * Labels keep a constant size on screen (`sizeAttenuation: false`); {@link LabelCache.updateScales}
 * converts their CSS pixel size to sprite scale for the viewport being rendered.
 */
import { CanvasTexture, LinearFilter, SRGBColorSpace, Sprite, SpriteMaterial, Vector3, type Camera, type Object3D } from 'three';

const SCALE = 2; // canvas pixels per CSS pixel (crisp on 2× screens)
const FONT_PX = 15;
const FONT_FAMILY = 'ui-sans-serif, system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif';
const LRU_LIMIT = 64;

interface LabelEntry {
  readonly key: string;
  readonly texture: CanvasTexture;
  readonly material: SpriteMaterial;
  /** Size in CSS pixels. */
  readonly width: number;
  readonly height: number;
  refs: number;
}

/** Splits "P0" into "P" + subscript "0" (the notes' symbols), other text stays whole. */
function splitSubscript(text: string): [string, string] {
  const m = /^([A-Za-z]+'*)(\d+|[ijk])$/.exec(text);
  return m && m[1].length <= 3 && /\d/.test(m[2]) ? [m[1], m[2]] : [text, ''];
}

export class LabelCache {
  private readonly entries = new Map<string, LabelEntry>();
  private readonly unused = new Map<string, LabelEntry>();
  /** Every sprite currently showing a label (scaled before each render). */
  readonly sprites = new Set<Sprite>();

  acquire(text: string, css: string): LabelEntry {
    const key = css + '\u0000' + text;
    let e = this.entries.get(key);
    if (!e) {
      e = this.create(key, text, css);
      this.entries.set(key, e);
    }
    if (e.refs === 0) this.unused.delete(key);
    e.refs++;
    return e;
  }

  release(e: LabelEntry): void {
    e.refs--;
    if (e.refs > 0) return;
    this.unused.set(e.key, e);
    while (this.unused.size > LRU_LIMIT) {
      const oldest = this.unused.keys().next().value as string;
      this.drop(oldest);
    }
  }

  /** Disposes every texture no sprite uses. */
  purge(): void {
    for (const key of [...this.unused.keys()]) this.drop(key);
  }

  dispose(): void {
    for (const e of this.entries.values()) {
      e.texture.dispose();
      e.material.dispose();
    }
    this.entries.clear();
    this.unused.clear();
    this.sprites.clear();
  }

  /** Sets every label's scale so it is `width × height` CSS pixels in a viewport `heightCss` tall. */
  updateScales(camera: Camera, heightCss: number): void {
    const p11 = camera.projectionMatrix.elements[5];
    const k = 2 / (Math.max(1, heightCss) * p11);
    for (const s of this.sprites) {
      const { width, height } = s.userData as { width: number; height: number };
      s.scale.set(width * k, height * k, 1);
    }
  }

  /**
   * Moves labels that would overlap an earlier one on screen up or down by whole label heights
   * (greedy, in insertion order; a few dozen labels at most). Call after updateScales, with the
   * world matrices current.
   */
  layout(camera: Camera, widthCss: number, heightCss: number): void {
    const placed = this.placed;
    placed.length = 0;
    for (const s of this.sprites) {
      if (!s.visible || !s.parent?.visible) continue;
      const d = s.userData as { width: number; height: number; cx: number; cy: number };
      s.center.set(d.cx, d.cy);
      this.v.setFromMatrixPosition(s.matrixWorld).project(camera);
      if (this.v.z < -1 || this.v.z > 1) continue;
      const x = ((this.v.x + 1) / 2) * widthCss - d.cx * d.width;
      const y0 = ((1 - this.v.y) / 2) * heightCss + d.cy * d.height - d.height;
      let y = y0;
      const tries = [0, -1, 1, -2, 2];
      for (const t of tries) {
        y = y0 + t * d.height * 0.8;
        if (!placed.some((r) => x < r[0] + r[2] && r[0] < x + d.width && y < r[1] + r[3] && r[1] < y + d.height)) break;
      }
      if (y !== y0) s.center.y = d.cy + (y - y0) / d.height;
      placed.push([x + 2, y + 3, d.width - 4, d.height - 6]);
    }
  }

  private readonly placed: [number, number, number, number][] = [];
  private readonly v = new Vector3();

  private drop(key: string): void {
    const e = this.entries.get(key);
    this.unused.delete(key);
    if (!e) return;
    this.entries.delete(key);
    e.texture.dispose();
    e.material.dispose();
  }

  private create(key: string, text: string, css: string): LabelEntry {
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d')!;
    const [main, sub] = splitSubscript(text);
    const font = `600 ${FONT_PX * SCALE}px ${FONT_FAMILY}`;
    const subFont = `600 ${Math.round(FONT_PX * 0.72 * SCALE)}px ${FONT_FAMILY}`;
    ctx.font = font;
    const wMain = ctx.measureText(main).width;
    ctx.font = subFont;
    const wSub = sub ? ctx.measureText(sub).width + 1 * SCALE : 0;
    const pad = 4 * SCALE;
    const w = Math.ceil(wMain + wSub + 2 * pad);
    const h = Math.ceil(FONT_PX * SCALE * 1.25 + 2 * pad);
    canvas.width = w;
    canvas.height = h;
    const base = pad + FONT_PX * SCALE * 0.95;
    const draw = (fill: boolean) => {
      ctx.font = font;
      if (fill) ctx.fillText(main, pad, base);
      else ctx.strokeText(main, pad, base);
      if (sub) {
        ctx.font = subFont;
        const x = pad + wMain + 1 * SCALE;
        const y = base + FONT_PX * SCALE * 0.22;
        if (fill) ctx.fillText(sub, x, y);
        else ctx.strokeText(sub, x, y);
      }
    };
    ctx.lineJoin = 'round';
    ctx.lineWidth = 4 * SCALE;
    ctx.strokeStyle = 'rgba(255,255,255,0.92)';
    draw(false);
    ctx.fillStyle = css;
    draw(true);

    const texture = new CanvasTexture(canvas);
    texture.colorSpace = SRGBColorSpace;
    texture.minFilter = LinearFilter;
    texture.generateMipmaps = false;
    const material = new SpriteMaterial({ map: texture, sizeAttenuation: false, depthTest: false, depthWrite: false, transparent: true });
    return { key, texture, material, width: w / SCALE, height: h / SCALE, refs: 0 };
  }
}

/**
 * One label attached to a drawable: a sprite placed at an anchor point, offset up and to the
 * right by a few pixels. Text changes swap the shared texture; nothing else is allocated.
 */
export class LabelSlot {
  private sprite: Sprite | null = null;
  private entry: LabelEntry | null = null;

  /** `centred`: the text is centred on its anchor instead of sitting up and to the right of it. */
  constructor(private readonly cache: LabelCache, private readonly parent: Object3D, private readonly centred = false) {}

  /** Shows `text` at `at` (math coordinates), or hides the label when text is empty. */
  set(text: string | undefined, css: string, at: Vector3, offsetPx = 6): void {
    if (!text) {
      this.hide();
      return;
    }
    const key = css + '\u0000' + text;
    if (!this.entry || this.entry.key !== key) {
      const next = this.cache.acquire(text, css);
      if (this.entry) this.cache.release(this.entry);
      this.entry = next;
      if (!this.sprite) {
        this.sprite = new Sprite(next.material);
        this.sprite.renderOrder = 10;
        this.sprite.frustumCulled = false;
        this.parent.add(this.sprite);
      }
      this.sprite.material = next.material;
      this.sprite.userData.width = next.width;
      this.sprite.userData.height = next.height;
      if (this.centred) this.sprite.center.set(0.5, 0.5);
      else this.sprite.center.set(-offsetPx / next.width, -offsetPx * 0.5 / next.height);
      this.sprite.userData.cx = this.sprite.center.x;
      this.sprite.userData.cy = this.sprite.center.y;
    }
    this.sprite!.position.copy(at);
    this.sprite!.visible = true;
    this.cache.sprites.add(this.sprite!);
  }

  hide(): void {
    if (this.sprite) {
      this.sprite.visible = false;
      this.cache.sprites.delete(this.sprite);
    }
  }

  dispose(): void {
    if (this.entry) this.cache.release(this.entry);
    this.entry = null;
    if (this.sprite) {
      this.cache.sprites.delete(this.sprite);
      this.sprite.removeFromParent();
      this.sprite = null;
    }
  }
}
