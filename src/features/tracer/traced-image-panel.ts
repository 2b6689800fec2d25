/**
 * The ray tracer's companion panel (issue 8): the demo's scene ray traced by our core from the
 * same camera, beside the three.js view. The image is rendered off the main thread by the
 * tracer pool (src/trace/pool.ts: Web Workers), progressively — a 320 × 240 pass first, then the
 * full 640 × 480 — and restarted whenever the scene changes (a drag cancels the render in
 * flight), so the page never waits for it. A rays/s meter says how fast it goes.
 *
 * Click or tap a pixel (or focus the image and use the arrow keys) to pick it: the demo's state
 * gets the pixel, and the 3D view and the formula panel show its ray tree. The bounce buttons
 * step through the tree. The image is also what `vectorLab.tracedImage()` returns and what
 * Share & export saves as a PNG (traced-image.ts is that seam).
 */
import type { RayTracerResult } from '../../demos/ray-tracer';
import { IMAGE_HEIGHT, IMAGE_WIDTH, PICK } from '../../demos/lib/tracer-scene';
import { createTracerPool, inProcessWorker, type TracedImage, type TracerPool, type TraceProgress } from '../../trace';
import { el } from '../../shell/dom/dom';
import { canvasToPng } from '../../shell/links/files';
import type { LabCore, PanelFactory } from '../../shell/lab/lab-types';
import type { Snapshot } from '../../shell/lab/snapshot';
import type { TracedImageSection, TraceTiming } from './traced-image';
import './traced-image.css';

/** The coarse pass's reduction in each direction: 320 × 240 first. */
const COARSE = 2;
/** Timings kept. */
const KEEP = 100;

interface Waiter {
  readonly resolve: (image: TracedImage) => void;
  readonly reject: (error: Error) => void;
}

interface Render {
  readonly key: string;
  readonly start: number;
  coarseMs: number | null;
  coarseShownMs: number | null;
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
  private readonly passes: Record<'coarse' | 'full', HTMLCanvasElement>;
  private readonly marker: HTMLElement;
  private readonly status: HTMLElement;
  private readonly meter: HTMLElement;
  private readonly stepText: HTMLElement;
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly message: HTMLElement;
  private pool: TracerPool | null = null;
  private workers = 0;
  private render: Render | null = null;
  private readonly history: Render[] = [];
  private waiters: Waiter[] = [];
  private pending: { coarse: TraceProgress | null; full: TraceProgress | null } = { coarse: null, full: null };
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
    const pass = (w: number, h: number) => el('canvas', { width: w, height: h });
    this.passes = { coarse: pass(Math.ceil(IMAGE_WIDTH / COARSE), Math.ceil(IMAGE_HEIGHT / COARSE)), full: pass(IMAGE_WIDTH, IMAGE_HEIGHT) };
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

  timings(): { renders: TraceTiming[]; workers: number } {
    const renders = this.history.map(({ start, coarseMs, coarseShownMs, fullMs, fullShownMs, rays, raysPerSecond, superseded }) =>
      ({ startedAt: start, coarseMs, coarseShownMs, fullMs, fullShownMs, rays, raysPerSecond, superseded }));
    return { renders, workers: this.workers };
  }

  // ------------------------------------------------------------ rendering

  private ensurePool(): TracerPool {
    if (this.pool) return this.pool;
    try {
      this.pool = createTracerPool({ coarse: COARSE });
    } catch {
      // No module workers here (an old browser, a strict page): the same tiles on this thread, one per task.
      this.pool = createTracerPool({ coarse: COARSE, workers: 1, createWorker: inProcessWorker });
    }
    this.workers = this.pool.workerCount;
    this.pool.onProgress((p) => this.progress(p));
    return this.pool;
  }

  private start(r: RayTracerResult, key: string): void {
    if (this.render && !this.render.image) this.render.superseded = true;
    const render: Render = {
      key, start: performance.now(), coarseMs: null, coarseShownMs: null, fullMs: null, fullShownMs: null,
      rays: 0, raysPerSecond: 0, superseded: false, image: null, error: null,
    };
    this.render = render;
    this.history.push(render);
    if (this.history.length > KEEP) this.history.shift();
    this.pending = { coarse: null, full: null };
    this.status.textContent = `tracing ${this.passes.coarse.width} × ${this.passes.coarse.height}…`;
    this.ensurePool().render({ scene: r.scene, options: r.options, width: IMAGE_WIDTH, height: IMAGE_HEIGHT }).then((image) => {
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
    if (!r || this.disposed) return;
    const now = performance.now() - r.start;
    r.rays = p.rays;
    r.raysPerSecond = p.raysPerSecond;
    if (p.done === p.total) {
      if (p.pass === 'coarse') r.coarseMs = now;
      else r.fullMs = now;
    }
    this.pending[p.pass] = p;
    if (!this.frame) this.frame = requestAnimationFrame(() => this.draw());
  }

  /** Draws what arrived since the last frame: the coarse pass scaled up, the full pass's bands over it. */
  private draw(): void {
    this.frame = 0;
    const r = this.render;
    if (!r || this.disposed) return;
    const now = performance.now() - r.start;
    for (const pass of ['coarse', 'full'] as const) {
      const p = this.pending[pass];
      if (!p) continue;
      const c = this.passes[pass];
      c.getContext('2d')!.putImageData(new ImageData(p.image.data as Uint8ClampedArray<ArrayBuffer>, p.image.width, p.image.height), 0, 0);
      // Bands not done yet are transparent (alpha 0): what is shown there stays until they come.
      this.ctx.drawImage(c, 0, 0, IMAGE_WIDTH, IMAGE_HEIGHT);
      if (p.done === p.total) {
        if (pass === 'coarse') r.coarseShownMs ??= now;
        else r.fullShownMs ??= now;
      }
    }
    const full = this.pending.full, coarse = this.pending.coarse;
    if (full && full.done === full.total) this.status.textContent = `${IMAGE_WIDTH} × ${IMAGE_HEIGHT} in ${seconds(r.fullMs ?? now)} (${this.workers} worker${this.workers === 1 ? '' : 's'})`;
    else if (full) this.status.textContent = `${IMAGE_WIDTH} × ${IMAGE_HEIGHT}: ${Math.round((100 * full.done) / full.total)} %`;
    else if (coarse) this.status.textContent = `${coarse.image.width} × ${coarse.image.height} preview: ${Math.round((100 * coarse.done) / coarse.total)} %`;
    this.meter.textContent = `${rate(r.raysPerSecond)} rays/s`;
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
