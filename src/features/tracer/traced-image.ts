/**
 * What the rest of the shell may ask of the ray tracer's companion panel (traced-image-panel.ts,
 * loaded lazily): its name in companions.ts, the image once the current scene's is complete, its
 * PNG, and its render timings. Types and tiny helpers only, so that the shell and the surfaces (the API, Share &
 * export) can use the panel without loading it, the tracer pool or the workers up front.
 */
import type { CostModel, TracedImage } from '../../trace';
import type { PanelSection } from '../../shell/panel/panel-section';

/** The companion's name (a demo asks for it with `panels: ['tracer']`). */
export const TRACER_PANEL = 'tracer';

/** One pass of a render: its image size, what it traces, and whether it was traced on the page's own thread (the instant pass). */
export interface TracePassInfo {
  readonly width: number;
  readonly height: number;
  readonly shadows: boolean;
  readonly depth: number;
  readonly instant: boolean;
}

/** The timings of one render of the traced image, in ms from the state change that started it. */
export interface TraceTiming {
  /** performance.now() when the render started (in the update of the state change). */
  readonly startedAt: number;
  /** The tracer's generation of the render (a newer scene has a higher one). */
  readonly generation: number;
  /** The planned passes, first to last (the last is the full image), and the first of them. */
  readonly passes: readonly TracePassInfo[];
  readonly firstPass: TracePassInfo | null;
  /** The first pass's last band arrived, and the frame that first shows a picture of the scene was drawn. */
  readonly firstMs: number | null;
  readonly firstShownMs: number | null;
  /** The full image's last band arrived (and was drawn). */
  readonly fullMs: number | null;
  readonly fullShownMs: number | null;
  /** Rays traced for the render (primary, shadow, reflection) and their rate over all workers. */
  readonly rays: number;
  readonly raysPerSecond: number;
  /** True when a newer scene cut the render short. */
  readonly superseded: boolean;
}

/** A picture drawn: which render and pass (−1: the instant pass), whether the pass was complete, its size, and when (performance.now()). */
export interface ShownPass {
  readonly generation: number;
  readonly pass: number;
  readonly final: boolean;
  readonly complete: boolean;
  readonly width: number;
  readonly height: number;
  readonly at: number;
}

/** What tracing costs as the tracer measured it: ms per pixel of each pass kind in a worker, and on the page's own thread (the instant pass). */
export interface TraceCosts {
  readonly workers: CostModel;
  readonly instant: CostModel;
}

/** The traced-image companion, as the shell sees it. */
export interface TracedImageSection extends PanelSection {
  readonly kind: 'traced-image';
  /** The current scene's full image, once complete; rejects when there is none (no camera frame). */
  image(): Promise<TracedImage>;
  /** That image as a PNG. */
  png(): Promise<Blob | null>;
  /** The last renders' timings, oldest first (at most 100), the number of workers, the last pictures drawn (at most 400), and the measured costs. */
  timings(): { readonly renders: readonly TraceTiming[]; readonly workers: number; readonly shown: readonly ShownPass[]; readonly costs: TraceCosts | null };
}

/** True for the traced-image companion. */
export function isTracedImageSection(s: PanelSection | undefined | null): s is TracedImageSection {
  return !!s && (s as Partial<TracedImageSection>).kind === 'traced-image';
}

/** RGBA bytes as base64 (what `vectorLab.tracedImage()` returns: a string survives page.evaluate). */
export function bytesToBase64(data: Uint8ClampedArray | Uint8Array): string {
  let s = '';
  const CHUNK = 0x8000;
  for (let i = 0; i < data.length; i += CHUNK) s += String.fromCharCode(...data.subarray(i, i + CHUNK));
  return btoa(s);
}
