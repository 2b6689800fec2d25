/**
 * What a demo is: a declaration. The shell (src/shell) turns the declared inputs into
 * draggable handles, lil-gui fields, URL state, keyboard nudging and undo — once, for every
 * demo alike. A demo only says what it computes with the core, what it draws and what its
 * formula panel shows. Everything here is pure (no three.js, no DOM), so demos are tested in
 * Node too.
 */
import type { Vec } from '../core/types';
import type { Drawable } from '../scene/drawables';
import type { TaskSpec } from './task-spec';

/** The notes' four parts (SPEC.md): I definitions, II operations, III applications, IV ray intersections. */
export type Part = 1 | 2 | 3 | 4;

export type { DemoState, StateValue } from './state-value';
import type { DemoState } from './state-value';

interface InputBase {
  /** The key in the state, the label in the scene and the symbol in the formula: the notes' symbol ("P0", "v", "N"). */
  readonly name: string;
  /** What it is, in words ("ray origin"), for the lil-gui field and the screen reader. */
  readonly description: string;
  /**
   * True in states where this input does not matter (e.g. w in the 2D mode of a demo): its
   * handle is not shown (its field stays). Pure, like the rest of the declaration.
   */
  readonly inactive?: (state: DemoState) => boolean;
}

/** A draggable point; dimension = the demo's `dim`. */
export interface PointInput extends InputBase {
  readonly kind: 'point';
  readonly default: Vec;
  /** Colour of its handle and label; defaults to 'input'. */
  readonly color?: import('../scene/drawables').ColorName;
  /**
   * 3D demos: true in states where this input stays in the plane z = 0 (e.g. a demo's 2D mode).
   * The shell then keeps its z at 0: drags move in that plane, nudges along z are ignored, its
   * z field is disabled, and a value set from outside (a link, setState) gets z = 0. Pure.
   */
  readonly planar?: (state: DemoState) => boolean;
}

/**
 * A draggable vector: its handle sits at its tip, `from + vector`, where `from` is another
 * point input's name, a fixed point, or the origin when omitted.
 */
export interface VectorInput extends InputBase {
  readonly kind: 'vector';
  readonly default: Vec;
  readonly from?: string | Vec;
  readonly color?: import('../scene/drawables').ColorName;
  /**
   * 3D demos: true in states where this input stays in the plane z = 0 (e.g. a demo's 2D mode).
   * The shell then keeps its z at 0: drags move in that plane, nudges along z are ignored, its
   * z field is disabled, and a value set from outside (a link, setState) gets z = 0. Pure.
   */
  readonly planar?: (state: DemoState) => boolean;
}

/** A number, with a slider range. */
export interface ScalarInput extends InputBase {
  readonly kind: 'scalar';
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
}

/** One of a few named options (a dropdown). */
export interface ChoiceInput extends InputBase {
  readonly kind: 'choice';
  readonly default: string;
  readonly options: readonly { readonly value: string; readonly label: string }[];
}

/** A yes/no switch (a checkbox). */
export interface ToggleInput extends InputBase {
  readonly kind: 'toggle';
  readonly default: boolean;
  /**
   * While this toggle is on, the state's numbers may reach ±valueLimit instead of ±VALUE_LIMIT
   * (src/demos/state.ts) — the precision lens's far scenes (±1e15). Off again only once every
   * number is back within the narrower limit.
   */
  readonly valueLimit?: number;
}

export type InputSpec = PointInput | VectorInput | ScalarInput | ChoiceInput | ToggleInput;

/** One row of the formula panel: the formula in symbols, with the live numbers, and the result (all TeX). */
export interface FormulaLine {
  readonly symbolic: string;
  readonly substituted?: string;
  readonly result?: string;
}

/** What the formula panel shows for the current state. */
export interface FormulaView {
  readonly lines: readonly FormulaLine[];
  /** Plain-text message for a degenerate or missing result, e.g. "the ray is parallel to the plane: N • v = 0". */
  readonly message?: string;
  /** 'warn' for a degenerate state or a miss; 'ok' otherwise. */
  readonly tone?: 'ok' | 'warn';
}

/** A readout value: a number, a tuple, or null when the quantity does not exist in this state. */
export type Readout = number | readonly number[] | null;

/**
 * A demo: one topic of SPEC.md. `R` is whatever `compute` returns (usually core results).
 */
export interface DemoDefinition<R = unknown> {
  /** URL id, e.g. 'ray-sphere'. */
  readonly id: string;
  readonly title: string;
  readonly part: Part;
  /** SPEC.md topic numbers this demo covers. */
  readonly topics: readonly number[];
  /** A short explanation in our own words (a few sentences, plain text). */
  readonly explanation: string;
  /** 2D demos use a top view and keep drags in the plane z = 0; their point/vector tuples have 2 entries. */
  readonly dim: 2 | 3;
  readonly inputs: readonly InputSpec[];
  /**
   * 3D only: the direction from the scene toward the camera when the demo opens (math
   * coordinates, any length), for a picture that is not seen edge-on. Default: a fixed oblique view.
   */
  readonly view?: Vec;
  /** The notes' worked example, as a partial state (merged over the defaults); `view` as above, for it (default: the demo's). */
  readonly preset?: { readonly label: string; readonly state: DemoState; readonly view?: Vec };
  /**
   * Built-in tasks (at least two per demo, ids unique): what a course page can ask the
   * student to do with this demo, in the notes' terms, checked against the readouts below. See
   * task-spec.ts; src/tasks validates and checks them.
   */
  readonly tasks?: readonly TaskSpec[];
  /**
   * Code the demo needs for its complete result but not for its first picture (a deep link
   * draws before it is in: see src/shell/lab/module-source.ts), e.g. `() => import('./lib/tracer-trace')`; it resolves once
   * that code is there (the demo keeps it in a module-level cache of loaded code) and may be
   * called again (it then resolves at once).
   *
   * The contract: the shell calls it just after the demo's first frame. Until it resolves,
   * `compute`, `draw`, `formula`, `readouts` and `describe` still work and give a first picture;
   * the readouts that need the loaded code are null and the formula's message and `describe` say
   * what is still being worked out (e.g. "Tracing the picked pixel…"). Once it resolves the shell
   * runs the demo again (the panels, the scene, the readouts and the task checks show the full
   * result) and `idle()` waits for that; a rejected load is shown as the demo's error in the
   * panel. Anything else that needs the full result (the task checker, tests) awaits
   * `loadDemoCode(demo)` (load.ts) first.
   */
  readonly load?: () => Promise<unknown>;
  /** Pure: computes the topic's result from the state with `src/core`. Must not throw for any finite state. */
  compute(state: DemoState): R;
  /** Pure: the picture. */
  draw(state: DemoState, result: R): readonly Drawable[];
  /** Pure: the formula panel. */
  formula(state: DemoState, result: R): FormulaView;
  /** Pure: the panel's named values as numbers (keys are the notes' symbols). */
  readouts(state: DemoState, result: R): Readonly<Record<string, Readout>>;
  /**
   * Pure: the picture in words, for the current state — the scene's text alternative for a
   * reader who cannot see the canvas. One to three plain-text sentences in the demo's
   * own words, e.g. "The ray from P0 (−4, 3, 0) along v = ⟨2, 0, 0⟩ enters the sphere at t = 0.5,
   * P = (−3, 3, 0), and leaves at t = 4.5."; numbers through `numText` / `ptText` / `vecText`
   * (format.ts); a degenerate state is explained as in the formula's message.
   */
  describe(state: DemoState, result: R): string;
  /**
   * The readouts that are square matrices, given flat row by row (9 or 16 numbers): the panel
   * shows them as rows (the readouts API keeps the flat numbers).
   */
  readonly matrixReadouts?: readonly string[];
  /**
   * Companion panels this demo asks for, by name (e.g. 'task'): the shell loads each one lazily
   * and shows it as a section of the demo's panel, between the values and the inputs. The names
   * are those of src/surfaces/companions.ts; an unknown name is skipped.
   */
  readonly panels?: readonly string[];
  /**
   * What a link to this demo in `state` says instead of `demo=<id>&state=<JSON>` (the address
   * bar, Copy link, the embed code): a construction of the reader's own links as
   * `construct=<code>`, which reopens it wherever it is opened. Pure; `key=value` pairs, URI-encoded.
   */
  readonly link?: (state: DemoState) => string;
}

/** Identity helper that keeps `R` inferred: `export default defineDemo({ ... })`. */
export function defineDemo<R>(demo: DemoDefinition<R>): DemoDefinition<R> {
  return demo;
}
