/**
 * The seam of the demo panel: each part of it (the formula, the values, the inputs, share &
 * export, and any companion panel a demo asks for) is a {@link PanelSection} — an element plus
 * what to do when a demo opens and after each update. src/shell/panel/panels.ts keeps them in order.
 *
 * A new companion panel (a task with a Check button, a precision lens, a traced image…) is
 *  1. a module of a feature room (src/features/<name>/) exporting `createPanel: PanelFactory`;
 *  2. one line in src/surfaces/companions.ts naming it, e.g. `task: () => import('../ui/task-picker')`;
 *  3. in a demo's declaration, `panels: ['task']`.
 * The shell loads it lazily the first time a demo asks for it, and shows it between the values
 * and the inputs. It gets the state, the result and the readouts after every update, and may
 * change the state through {@link PanelContext.setState} (validated, one undo entry).
 *
 * A companion may also add to the demo's own outputs ({@link PanelSection.contribute}): drawables
 * merged into the scene and readouts merged into the values table and `vectorLab.readouts()` —
 * the precision lens draws its verdicts ("textbook: false miss ✗") and adds `ulps textbook`…
 * this way. The shell asks for them in every update, before the scene and the panel are shown;
 * a contribution that becomes ready later (a module still loading) asks for a new round with
 * {@link PanelContext.refresh}. A companion shown only in some states (the lens while its toggle
 * is on) is named in `COMPANION_CONDITIONS` (src/surfaces/companions.ts): it is loaded the first
 * time its condition holds and hidden while it does not.
 */
import type { DemoDefinition, DemoState, FormulaView, Readout } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';

/** What the panel shows after an update. */
export interface PanelUpdate {
  readonly demo: DemoDefinition<any>;
  readonly state: DemoState;
  /** What the demo's `compute` returned (undefined when it threw). */
  readonly result: unknown;
  readonly readouts: Readonly<Record<string, Readout>>;
  readonly formula: FormulaView | null;
  /** The error the demo raised, or null. */
  readonly error: string | null;
}

/** What a section may ask of the lab. */
export interface PanelContext {
  /** 'page': the lab's own page; 'embed': a demo inside another page. */
  readonly layout: 'page' | 'embed';
  /** True in a read-only embed: a section must not offer to change the state. */
  readonly readonly?: boolean;
  /** Applies a partial state as a user edit (validated like a link; one undo entry). */
  setState(partial: Record<string, unknown>): void;
  /** Says `text` to screen readers (the lab's live region). */
  announce(text: string): void;
  /**
   * Runs the lab's update again for the same state (no undo entry, no change event), so that
   * every section's {@link PanelSection.contribute} is asked anew — e.g. once the module behind
   * a contribution has loaded.
   */
  refresh?(): void;
  /**
   * The lab page's task picker: opens a task of the demo shown — a built-in task's id
   * or a spec's JSON text; null ends the task. Returns the problems when the task is refused
   * (nothing changes then), else an empty list. Absent where tasks cannot be picked.
   */
  openTask?(task: string | null): readonly string[];
  /** The task being worked on (its id, and its link form: the id or the spec's JSON), or null. */
  currentTask?(): { readonly id: string; readonly param: string } | null;
}

/** What a section adds to the demo's own outputs for a state (see {@link PanelSection.contribute}). */
export interface PanelContribution {
  /** Drawn with the demo's drawables; keys should start with the section's name ("lens:…") to stay apart from the demo's. */
  readonly drawables?: readonly Drawable[];
  /** Added after the demo's own readouts (a demo's readout of the same name wins). */
  readonly readouts?: Readonly<Record<string, Readout>>;
}

/** One section of the demo panel. */
export interface PanelSection {
  /** Its element, usually a `<section class="vgl-section" aria-label="…">`; the panel places it. */
  readonly element: HTMLElement;
  /**
   * Where a companion goes: 'top' right under the demo's title, before the formula (the ray
   * tracer's image, the demo's main picture after the 3D view); otherwise between the values
   * and the inputs.
   */
  readonly placement?: 'top';
  /** A demo opened (a demo switch, or the same demo re-shown): rebuild for it. */
  open?(demo: DemoDefinition<any>, state: DemoState): void;
  /** After every update of the state (drag, field, undo, setState…). */
  update?(u: PanelUpdate): void;
  /**
   * Called in every update while the section is shown, before the scene and the panel show the
   * demo's outputs: what it adds to them for this state. Must be quick and must not throw (a
   * throw is dropped). Null for nothing.
   */
  contribute?(u: Pick<PanelUpdate, 'demo' | 'state' | 'result'>): PanelContribution | null;
  /** Resolves when the section shows the last update (e.g. after work in a worker); the lab's idle() waits for it. */
  idle?(): Promise<void>;
  /** Back to the home page. */
  close?(): void;
  /** The lab is going away. */
  dispose?(): void;
}

/** What a companion panel's module exports as `createPanel`. */
export type PanelFactory = (ctx: PanelContext) => PanelSection;
