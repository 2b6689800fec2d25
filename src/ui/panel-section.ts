/**
 * The seam of the demo panel: each part of it (the formula, the values, the inputs, share &
 * export, and any companion panel a demo asks for) is a {@link PanelSection} — an element plus
 * what to do when a demo opens and after each update. src/app/panels.ts keeps them in order.
 *
 * A new companion panel (a task with a Check button, a precision lens, a traced image…) is
 *  1. a module in src/ui (or a layer it may import) exporting `createPanel: PanelFactory`;
 *  2. one line in src/app/companions.ts naming it, e.g. `task: () => import('../ui/task-panel')`;
 *  3. in a demo's declaration, `panels: ['task']`.
 * The shell loads it lazily the first time a demo asks for it, and shows it between the values
 * and the inputs. It gets the state, the result and the readouts after every update, and may
 * change the state through {@link PanelContext.setState} (validated, one undo entry).
 */
import type { DemoDefinition, DemoState, FormulaView, Readout } from '../demos/types';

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
  /** Applies a partial state as a user edit (validated like a link; one undo entry). */
  setState(partial: Record<string, unknown>): void;
  /** Says `text` to screen readers (the lab's live region). */
  announce(text: string): void;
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
  /** Back to the home page. */
  close?(): void;
  /** The lab is going away. */
  dispose?(): void;
}

/** What a companion panel's module exports as `createPanel`. */
export type PanelFactory = (ctx: PanelContext) => PanelSection;
