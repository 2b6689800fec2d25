/**
 * embed.html's content height, for a host page that lets the iframe follow it: a
 * `vector-lab:resize` message — and, with `lti=1`, Canvas' `lti.frameResize` — whenever it
 * changes (a ResizeObserver on the task bar: a hint, the feedback of a check, a narrower frame).
 *
 * The figure fills whatever the frame gives it, so the document's own height says nothing; the
 * content height is the task bar's height plus the figure's height as the frame first showed it
 * (the author's `height=` minus the bar then, at least {@link MIN_FIGURE}). So a host that
 * follows the messages grows the frame by what the bar grows, and the figure keeps its size;
 * a host that does not keeps its frame, and the figure gives the bar the room.
 */

/** The smallest figure height (CSS px) the content height allows for. */
export const MIN_FIGURE = 240;

/** Where the frame's height goes. */
export interface FrameHeightOptions {
  readonly window: Window;
  /** Posts the content height (CSS px, an integer). */
  readonly post: (height: number) => void;
}

/** The content height of a frame of `viewport` px whose bars are `bars` px now, with the figure's `figure` px (null: not known yet). */
export function contentHeight(bars: number, figure: number | null, viewport: number): { height: number; figure: number } {
  const f = figure ?? Math.max(MIN_FIGURE, viewport - bars);
  // Rounded, not ceiled: at first the height is exactly the frame's own, whatever the bar's fractions.
  return { height: Math.round(bars + f), figure: f };
}

/** Follows the bars above the figure and posts the content height when it changes (see the file's header). */
export class FrameHeight {
  private figure: number | null = null;
  private last = -1;
  private observer: ResizeObserver | null = null;
  private bars: readonly HTMLElement[] = [];

  constructor(private readonly opts: FrameHeightOptions) {}

  /** Follows the height of `bars` (the elements above the figure); replaces what was followed before. */
  watch(bars: readonly HTMLElement[]): void {
    this.observer?.disconnect();
    this.bars = bars;
    const RO = (this.opts.window as Window & { ResizeObserver?: typeof ResizeObserver }).ResizeObserver;
    if (RO) {
      this.observer = new RO(() => this.measure());
      for (const b of bars) this.observer.observe(b);
    }
    this.measure();
  }

  /** Measures now and posts the height when it changed. */
  measure(): void {
    const bars = this.bars.reduce((sum, b) => sum + (b.isConnected ? b.getBoundingClientRect().height : 0), 0);
    const c = contentHeight(bars, this.figure, this.opts.window.innerHeight);
    this.figure = c.figure;
    if (c.height === this.last) return;
    this.last = c.height;
    this.opts.post(c.height);
  }

  dispose(): void {
    this.observer?.disconnect();
    this.observer = null;
  }
}
