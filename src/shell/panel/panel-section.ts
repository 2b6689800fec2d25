/**
 * The seam of the demo panel: each part of it (the formula, the values, the inputs, share &
 * export, and any companion panel a demo asks for) is a {@link PanelSection} — an element and a
 * {@link Part} of the panel: it is opened for each demo, shown each snapshot, closed on the home
 * page. src/shell/panel/panels.ts keeps them in order.
 *
 * A new companion panel (a task picker, a precision lens, a traced image…) is
 *  1. a module of a feature room (src/features/<name>/) exporting `createPanel: PanelFactory`
 *     (shell/lab/lab-types.ts): it gets the lab (LabCore) to read and act on;
 *  2. one line in the lab's features (src/surfaces/features.ts) naming it;
 *  3. in a demo's declaration, `panels: ['<name>']`.
 * The shell loads it lazily the first time a demo asks for it, and shows it between the values
 * and the inputs (or at the top, see {@link PanelSection.placement}). It may change the state
 * through the lab (`lab.setState`: validated, one undo entry).
 *
 * A companion may also add to the demo's own outputs ({@link PanelSection.contribute}): drawables
 * merged into the scene and readouts merged into the values table and `vectorLab.readouts()` —
 * the precision lens draws its verdicts ("textbook: false miss ✗") and adds `ulps textbook`…
 * this way. The shell asks for them in every update, before the snapshot is made; a contribution
 * that becomes ready later (a module still loading) asks for a new round with `lab.refresh()`.
 * A companion shown only in some states (the lens while its toggle is on) has a condition in the
 * lab's features: it is loaded the first time its condition holds and hidden while it does not.
 */
import type { DemoDefinition, DemoState, Readout } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';
import type { Part } from '../lab/parts';

/** What a section adds to the demo's own outputs for a state (see {@link PanelSection.contribute}). */
export interface PanelContribution {
  /** Drawn with the demo's drawables; keys should start with the section's name ("lens:…") to stay apart from the demo's. */
  readonly drawables?: readonly Drawable[];
  /** Added after the demo's own readouts (a demo's readout of the same name wins). */
  readonly readouts?: Readonly<Record<string, Readout>>;
}

/** What a contribution is made from: the demo, its state and what its `compute` returned. */
export interface ContributionInput {
  readonly demo: DemoDefinition<any>;
  readonly state: DemoState;
  readonly result: unknown;
}

/** One section of the demo panel. */
export interface PanelSection extends Part {
  /** Its element, usually a `<section class="vgl-section" aria-label="…">`; the panel places it. */
  readonly element: HTMLElement;
  /**
   * Where a companion goes: 'top' right under the demo's title, before the formula (the ray
   * tracer's image, the demo's main picture after the 3D view); otherwise between the values
   * and the inputs.
   */
  readonly placement?: 'top';
  /**
   * Called in every update while the section is shown, before the snapshot is made: what it adds
   * to the demo's outputs for this state. Must be quick and must not throw (a throw is dropped).
   * Null for nothing.
   */
  contribute?(u: ContributionInput): PanelContribution | null;
}
