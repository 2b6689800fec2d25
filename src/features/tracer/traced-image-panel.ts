/**
 * The ray tracer's companion panel: the demo's scene ray traced by our core from the
 * same camera, beside the three.js view. The image is rendered off the main thread by the
 * progressive tracer (src/trace/progressive.ts: a pool of Web Workers), in passes that each
 * replace the last on screen — first primary rays and direct light at whatever resolution fits
 * the budget, then shadows, reflections and the full 640 × 480 — and restarted whenever the
 * scene changes (a drag supersedes the render in flight; src/trace/display.ts decides what may
 * replace what is shown), so the page never waits for it. A rays/s meter says how fast it goes.
 *
 * Click or tap a pixel (or focus the image and use the arrow keys) to pick it: the demo's state
 * gets the pixel, and the 3D view and the formula panel show its ray tree. The bounce buttons
 * step through the tree. The image is also what `vectorLab.tracedImage()` returns and what
 * Share & export saves as a PNG (traced-image.ts is that seam).
 */
import type { RayTracerResult } from '../../demos/ray-tracer';
import { IMAGE_HEIGHT, IMAGE_WIDTH, PICK } from '../../demos/lib/tracer-scene';
import {
  createProgressiveTracer, createTracerPool, inProcessWorker, mayShow,
  type PassPicture, type ProgressiveTracer, type TracedImage, type TracerPool, type TraceProgress,
} from '../../trace';
import { el } from '../../shell/dom/dom';
import { canvasToPng } from '../../shell/links/files';
import type { LabCore, PanelFactory } from '../../shell/lab/lab-types';
import type { Snapshot } from '../../shell/lab/snapshot';
import type { ShownPass, TraceCosts, TracedImageSection, TraceTiming } from './traced-image';
import './traced-image.css';

/** Timings kept. */
const KEEP = 100;
/** Pictures drawn kept (for the check that a stale pass never replaces a newer one). */
const KEEP_SHOWN = 400;
/** Idle probes of this thread's tracing cost at most (see ProgressiveTracer.probe). */
const MAX_PROBES = 12;

/** A pass with bands in that are not all drawn yet (the instant pass is pass −1, the workers' passes 0, 1, …). */
interface PendingPass {
  readonly generation: number;
  readonly final: boolean;
  done: number;
  total: number;
  /** Over the pass's buffer (no copy): the bands land in it as they come. */
  readonly image: ImageData;
  /** Rows arrived since the last draw: [y0, rows]. */
  dirty: [number, number][];
}

interface Waiter {
  readonly resolve: (image: TracedImage) => void;
  readonly reject: (error: Error) => void;
}

interface Render {
  readonly key: string;
  readonly start: number;
  /** The pool's generation of this render. */
  readonly generation: number;
  /** The passes' sizes and options, first to last (the instant pass first, when there is one). */
  readonly passes: TraceTiming['passes'];
  /** 1 when the render has an instant pass (the index of the workers' pass k in `passes` is k + offset). */
  readonly offset: number;
  firstMs: number | null;
  firstShownMs: number | null;
  fullMs: number | null;
  fullShownMs: number | null;
  rays: number;
  raysPerSecond: number;
  superseded: boolean;
  image: TracedImage | null;
  error: string | null;
}

const rate = (x: number) => (x >= 1e6 ? `${(x / 1e6).toFixed(2)} M` : x >= 1e3 ? `${(x / 1e3).toFixed(0)} k` : x.toFixed(0));
const seconds = (ms: number) => (ms < 1000 ? `${ms.toFixed(0)} ms` : `${(ms / 1000).toFixed(2)} s`);

function isTracerResult(r: unknown): r is RayTracerResult {
  return !!r && typeof r === 'object' && 'scene' in r && 'options' in r && 'pixel' in r && 'nodes' in r;
}

export class TracedImagePanel implements TracedImageSection {
  readonly kind = 'traced-image' as const;
  /** Right under the title: the image is the demo's second picture, next to the 3D view. */
  readonly placement = 'top' as const;
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  /** A canvas per pass size (putImageData needs one of the pass's size; drawImage scales it up). */
  private readonly passCanvases = new Map<string, CanvasRenderingContext2D>();
  private readonly marker: HTMLElement;
  private readonly status: HTMLElement;
  private readonly meter: HTMLElement;
  private readonly stepText: HTMLElement;
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly message: HTMLElement;
  private pool: TracerPool | null = null;
  private tracer: ProgressiveTracer | null = null;
  private workers = 0;
  private render: Render | null = null;
  private readonly history: Render[] = [];
  private waiters: Waiter[] = [];
  /** The current render's passes with bands in that are not drawn yet: the last report and the rows to draw. */
  private pending = new Map<number, PendingPass>();
  /** What is on screen, and the log of what was drawn. */
  private onScreen: PassPicture | null = null;
  private readonly shownLog: ShownPass[] = [];
  /** The scene last traced, for the idle probes; and how many were made. */
  private traced: { compiled: NonNullable<RayTracerResult['compiled']>; options: RayTracerResult['options'] } | null = null;
  private probes = 0;
  private frame = 0;
  private pixel: readonly [number, number] = [0, 0];
  private step = 0;
  private last = 0;
  private noImage: string | null = null;
  private disposed = false;

  constructor(private readonly ctxPanel: LabCore) {
    this.canvas = el('canvas', {
      class: 'vgl-traced-canvas', width: IMAGE_WIDTH, height: IMAGE_HEIGHT, tabindex: 0, role: 'img',
      'aria-label': 'The scene ray traced from the camera. Click a pixel to see its rays; arrow keys move the picked pixel.',
    });
    this.ctx = this.canvas.getContext('2d')!;
    this.ctx.fillStyle = '#e2e8f0';
    this.ctx.fillRect(0, 0, IMAGE_WIDTH, IMAGE_HEIGHT);
    this.marker = el('div', { class: 'vgl-traced-marker', 'aria-hidden': 'true' });
    this.message = el('p', { class: 'vgl-traced-message', hidden: true });
    const frame = el('div', { class: 'vgl-traced-frame' }, [this.canvas, this.marker, this.message]);
    this.status = el('span', { class: 'vgl-traced-status', role: 'status', text: 'starting the tracer…' });
    this.meter = el('output', { class: 'vgl-traced-meter', 'aria-label': 'rays per second' });
    const button = (action: string, text: string, label: string, delta: number) => {
      const b = el('button', { type: 'button', class: 'vgl-button vgl-traced-step', 'data-action': action, text, 'aria-label': label });
      b.addEventListener('click', () => this.ctxPanel.setState({ [PICK.step]: this.step + delta }));
      return b;
    };
    this.prev = button('bounce-prev', '◀', 'previous bounce', -1);
    this.next = button('bounce-next', '▶', 'next bounce', 1);
    this.stepText = el('span', { class: 'vgl-traced-step-text' });
    const readonly = ctxPanel.options.readonly;
    this.element = el('section', { class: 'vgl-section vgl-traced', role: 'group', 'aria-label': 'Traced image' }, [
      el('h2', { text: 'Traced image' }),
      frame,
      el('div', { class: 'vgl-traced-bar' }, [this.status, this.meter]),
      el('div', { class: 'vgl-traced-bounces' }, [this.prev, this.stepText, this.next]),
      el('p', { class: 'vgl-traced-hint', text: readonly ? 'The picked pixel’s rays are drawn in the 3D view.' : 'Click or tap a pixel: its rays appear in the 3D view and the formula.' }),
    ]);
    if (!readonly) {
      this.canvas.addEventListener('click', (e) => this.pickAt(e.clientX, e.clientY));
      this.canvas.addEventListener('keydown', (e) => this.key(e));
    }
  }

  /** What {@link showPick} last showed (pixel, step, last step). */
  private pickShown = '';

  // ------------------------------------------------------------ the panel seam

  show(u: Snapshot): void {
    const r = u.result;
    if (!isTracerResult(r)) return this.none('The traced image needs the ray tracer demo’s scene.');
    this.pixel = r.pixel;
    this.step = r.step;
    this.last = Math.max(0, r.nodes.length - 1);
    this.showPick();
    if (!r.compiled) return this.none(`No image: ${r.cameraMessage ?? 'the camera has no frame'}.`);
    this.noImage = null;
    this.message.hidden = true;
    const key = JSON.stringify([r.scene, r.options]);
    if (this.render?.key !== key) this.start(r, key);
  }

  close(): void {
    this.pool?.cancel();
  }

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.frame);
    this.pool?.dispose();
    this.pool = null;
    this.rejectAll('the traced image panel was closed');
  }

  // ------------------------------------------------------------ what the shell asks (traced-image.ts)

  image(): Promise<TracedImage> {
    const r = this.render;
    if (this.noImage !== null) return Promise.reject(new Error(this.noImage));
    if (r?.image) return Promise.resolve(r.image);
    return new Promise((resolve, reject) => this.waiters.push({ resolve, reject }));
  }

  async png(): Promise<Blob | null> {
    const img = await this.image();
    const c = el('canvas', { width: img.width, height: img.height });
    c.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(img.data), img.width, img.height), 0, 0);
    return canvasToPng(c);
  }

  timings(): { renders: TraceTiming[]; workers: number; shown: ShownPass[]; costs: TraceCosts | null } {
    const renders = this.history.map((r) => ({
      startedAt: r.start, generation: r.generation, passes: r.passes, firstPass: r.passes[0] ?? null, firstMs: r.firstMs, firstShownMs: r.firstShownMs,
      fullMs: r.fullMs, fullShownMs: r.fullShownMs, rays: r.rays, raysPerSecond: r.raysPerSecond, superseded: r.superseded,
    }));
    const costs = this.tracer ? { workers: this.tracer.costs, instant: this.tracer.instantCosts } : null;
    return { renders, workers: this.workers, shown: [...this.shownLog], costs };
  }

  // ------------------------------------------------------------ rendering

  private ensureTracer(): ProgressiveTracer {
    if (this.tracer) return this.tracer;
    try {
      this.pool = createTracerPool();
    } catch {
      // No module workers here (an old browser, a strict page): the same tiles on this thread, one per task.
      this.pool = createTracerPool({ workers: 1, createWorker: inProcessWorker });
    }
    this.workers = this.pool.workerCount;
    this.pool.onProgress((p) => this.progress(p));
    return (this.tracer = createProgressiveTracer(this.pool));
  }

  private start(r: RayTracerResult, key: string): void {
    if (this.render && !this.render.image) this.render.superseded = true;
    const tracer = this.ensureTracer();
    const start = performance.now();
    // A tiny picture traced here, now, is in the frame that shows the scene moved (progressive.ts).
    const instant = r.compiled ? tracer.instant(r.compiled, r.options, IMAGE_WIDTH, IMAGE_HEIGHT) : null;
    this.traced = r.compiled ? { compiled: r.compiled, options: r.options } : null;
    const done = tracer.render(r.scene, r.options, IMAGE_WIDTH, IMAGE_HEIGHT);
    const info = (p: { width: number; height: number; options: { shadows: boolean; depth: number } }, onThread: boolean) =>
      ({ width: p.width, height: p.height, shadows: p.options.shadows, depth: p.options.depth, instant: onThread });
    const render: Render = {
      key, start, generation: tracer.generation, offset: instant ? 1 : 0,
      passes: [...(instant ? [info(instant.pass, true)] : []), ...tracer.plan.map((p) => info(p, false))],
      firstMs: instant ? performance.now() - start : null, firstShownMs: null, fullMs: null, fullShownMs: null,
      rays: 0, raysPerSecond: 0, superseded: false, image: null, error: null,
    };
    this.render = render;
    this.history.push(render);
    if (this.history.length > KEEP) this.history.shift();
    this.pending.clear();
    if (instant) {
      const { width: w, height: h, data } = instant.image;
      this.pending.set(-1, { generation: render.generation, final: false, done: 1, total: 1, image: new ImageData(data as Uint8ClampedArray<ArrayBuffer>, w, h), dirty: [] });
      if (!this.frame) this.frame = requestAnimationFrame(() => this.draw());
    }
    const first = render.passes[0];
    this.status.textContent = `tracing ${first.width} × ${first.height}…`;
    done.then((image) => {
      if (!image || this.render !== render) return;
      render.image = image;
      const waiters = this.waiters;
      this.waiters = [];
      for (const w of waiters) w.resolve(image);
    }, (e: unknown) => {
      if (this.render !== render) return;
      render.error = e instanceof Error ? e.message : String(e);
      this.status.textContent = `the tracer failed: ${render.error}`;
      this.rejectAll(render.error);
    });
  }

  private progress(p: TraceProgress): void {
    const r = this.render;
    if (!r || this.disposed || p.generation !== r.generation) return;
    const now = performance.now() - r.start;
    r.rays = p.rays;
    r.raysPerSecond = p.raysPerSecond;
    if (p.done === p.total) {
      r.firstMs ??= now;
      if (p.final) r.fullMs = now;
    }
    const entry = this.pending.get(p.pass);
    if (entry && entry.image.data === p.image.data) {
      entry.done = p.done;
      entry.dirty.push([p.band.y0, p.band.h]);
    } else {
      const image = new ImageData(p.image.data as Uint8ClampedArray<ArrayBuffer>, p.image.width, p.image.height);
      this.pending.set(p.pass, { generation: p.generation, final: p.final, done: p.done, total: p.total, image, dirty: [[p.band.y0, p.band.h]] });
    }
    if (!this.frame) this.frame = requestAnimationFrame(() => this.draw());
  }

  /** The 2D context of the pass canvas of a size. */
  private passCanvas(w: number, h: number): CanvasRenderingContext2D {
    const key = `${w}x${h}`;
    let c = this.passCanvases.get(key);
    if (!c) this.passCanvases.set(key, c = el('canvas', { width: w, height: h }).getContext('2d')!);
    return c;
  }

  /**
   * Draws what arrived since the last frame and may replace what is on screen (display.ts): a
   * new scene's pass once complete, a later pass of the scene shown band by band over it.
   */
  private draw(): void {
    this.frame = 0;
    const r = this.render;
    if (!r || this.disposed) return;
    const now = performance.now() - r.start;
    for (const k of [...this.pending.keys()].sort((a, b) => a - b)) {
      const e = this.pending.get(k)!;
      const pic: PassPicture = { generation: e.generation, pass: k, complete: e.done === e.total };
      if (!mayShow(this.onScreen, pic)) continue;
      const { width: w, height: h } = e.image;
      const c = this.passCanvas(w, h);
      const same = this.onScreen?.generation === pic.generation && this.onScreen.pass === k;
      // A pass newly on screen is put whole (its missing bands are transparent: what is there stays).
      if (same) for (const [y0, rows] of e.dirty) c.putImageData(e.image, 0, 0, 0, y0, w, rows);
      else c.putImageData(e.image, 0, 0);
      e.dirty = [];
      this.ctx.drawImage(c.canvas, 0, 0, IMAGE_WIDTH, IMAGE_HEIGHT);
      this.onScreen = pic;
      this.shownLog.push({ generation: pic.generation, pass: k, final: e.final, complete: pic.complete, width: w, height: h, at: performance.now() });
      if (this.shownLog.length > KEEP_SHOWN) this.shownLog.shift();
      if (!pic.complete) continue;
      this.pending.delete(k);
      r.firstShownMs ??= now;
      if (e.final) {
        r.fullShownMs ??= now;
        this.probeWhenIdle();
      } else this.tracer?.shown(pic.generation, k);
    }
    const shown = this.onScreen?.generation === r.generation ? r.passes[this.onScreen.pass + r.offset] : null;
    const partial = this.onScreen?.generation === r.generation ? this.pending.get(this.onScreen.pass) : undefined;
    if (r.fullShownMs !== null) this.status.textContent = `${IMAGE_WIDTH} × ${IMAGE_HEIGHT} in ${seconds(r.fullMs ?? now)} (${this.workers} worker${this.workers === 1 ? '' : 's'})`;
    else if (shown && partial) this.status.textContent = `${shown.width} × ${shown.height}: ${Math.round((100 * partial.done) / partial.total)} %`;
    else if (shown) this.status.textContent = `${shown.width} × ${shown.height} preview${shown.shadows ? '' : ', direct light'}`;
    this.meter.textContent = `${rate(r.raysPerSecond)} rays/s`;
  }

  /** Once the full image is up: measures the instant pass's cost on this thread at an idle moment, until it fits (progressive.ts). */
  private probeWhenIdle(): void {
    if (this.probes >= MAX_PROBES) return;
    const idle = (globalThis as { requestIdleCallback?: (f: () => void) => number }).requestIdleCallback ?? ((f: () => void) => setTimeout(f, 100));
    idle(() => {
      const t = this.traced;
      if (t && !this.disposed && this.tracer?.probe(t.compiled, t.options, IMAGE_WIDTH, IMAGE_HEIGHT)) this.probes++;
    });
  }

  private none(text: string): void {
    this.pool?.cancel();
    this.noImage = text;
    if (this.render && !this.render.image) this.render.superseded = true;
    this.render = null;
    this.message.textContent = text;
    this.message.hidden = false;
    this.status.textContent = 'no image';
    this.meter.textContent = '';
    this.rejectAll(text);
  }

  private rejectAll(text: string): void {
    const waiters = this.waiters;
    this.waiters = [];
    for (const w of waiters) w.reject(new Error(text));
  }

  // ------------------------------------------------------------ picking

  /** Picks the image pixel under the viewport point (x, y). */
  private pickAt(x: number, y: number): void {
    const b = this.canvas.getBoundingClientRect();
    if (b.width <= 0 || b.height <= 0) return;
    const px = Math.floor(((x - b.left) / b.width) * IMAGE_WIDTH);
    const py = Math.floor(((y - b.top) / b.height) * IMAGE_HEIGHT);
    if (px < 0 || py < 0 || px >= IMAGE_WIDTH || py >= IMAGE_HEIGHT) return;
    this.pick(px, py);
  }

  private pick(px: number, py: number): void {
    this.ctxPanel.setState({ [PICK.x]: px, [PICK.y]: py });
    this.ctxPanel.live.announce(`Picked pixel (${px}, ${py})`);
  }

  private key(e: KeyboardEvent): void {
    const d = e.shiftKey ? 10 : 1;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, -d], ArrowDown: [0, d] };
    const m = moves[e.key];
    if (!m) return;
    e.preventDefault();
    const clamp = (v: number, n: number) => Math.max(0, Math.min(n - 1, v));
    this.pick(clamp(this.pixel[0] + m[0], IMAGE_WIDTH), clamp(this.pixel[1] + m[1], IMAGE_HEIGHT));
  }

  private showPick(): void {
    // A drag of the scene keeps the pick: nothing to rewrite then.
    const key = `${this.pixel[0]},${this.pixel[1]},${this.step},${this.last}`;
    if (key === this.pickShown) return;
    this.pickShown = key;
    this.marker.style.left = `${((this.pixel[0] + 0.5) / IMAGE_WIDTH) * 100}%`;
    this.marker.style.top = `${((this.pixel[1] + 0.5) / IMAGE_HEIGHT) * 100}%`;
    this.stepText.textContent = `bounce ${this.step} of ${this.last}`;
    this.prev.disabled = this.step <= 0;
    this.next.disabled = this.step >= this.last;
    this.canvas.setAttribute('aria-label', `The scene ray traced from the camera, ${IMAGE_WIDTH} × ${IMAGE_HEIGHT}; picked pixel (${this.pixel[0]}, ${this.pixel[1]}). Click a pixel to see its rays; arrow keys move the picked pixel.`);
  }
}

export const createPanel: PanelFactory = (ctx) => new TracedImagePanel(ctx);
