/**
 * The formula panel's place in the lab's first chunk: what the lab asks of the formula
 * panel — show a view, wait until it is typeset, the typesetting times — while the panel itself
 * (src/shell/panel/formula-panel.ts, with its digit patching, src/shell/panel/tex-patch.ts) loads just after the
 * first frame, as KaTeX does: a deep link draws its demo first and typesets after. The last view
 * shown before then is kept, and shown once the panel is in.
 */
import type { FormulaView } from '../../demos/types';
import { afterNextFrame } from '../dom/dom';
import type { FormulaPanel } from './formula-panel';

export class FormulaSlot {
  private panel: FormulaPanel | null = null;
  /** The last view shown before the panel was in (undefined: none). */
  private pending: FormulaView | null | undefined = undefined;
  private disposed = false;
  private readonly loading: Promise<void>;

  constructor(host: HTMLElement) {
    this.loading = new Promise<void>((resolve) => afterNextFrame(resolve))
      .then(() => import('./formula-panel'))
      .then(({ FormulaPanel }) => {
        if (this.disposed) return;
        this.panel = new FormulaPanel(host);
        if (this.pending !== undefined) this.panel.show(this.pending);
        this.pending = undefined;
      }, () => {
        /* offline without the chunk: the scene, the values and the fields still work */
      });
  }

  /** Shows a formula view (null: nothing), at the panel's next frame once it is in. */
  show(view: FormulaView | null): void {
    if (this.panel) this.panel.show(view);
    else this.pending = view;
  }

  /** ms of each KaTeX typesetting pass (none before the panel is in). */
  get typesetTimes(): readonly number[] {
    return this.panel?.typesetTimes ?? [];
  }

  /** When each of those passes started (performance.now()). */
  get typesetStarts(): readonly number[] {
    return this.panel?.typesetStarts ?? [];
  }

  /** Resolves when the panel is in and shows the last view, typeset. */
  async idle(): Promise<void> {
    await this.loading;
    await this.panel?.idle();
  }

  dispose(): void {
    this.disposed = true;
    this.panel?.dispose();
    this.panel = null;
  }
}
