/**
 * The lab's types, apart from the Lab class itself: its options, what its parts may use of it
 * ({@link LabCore}: the headless lab the parts subscribe to and act on), and the results of its
 * calls — so that the modules around it can name them without importing lab.ts back.
 */
import type { DemoDefinition, DemoState, Part as NotesPart } from '../../demos/types';
import type { WorldOptions } from '../../scene/world';
import type { LiveRegion } from '../dom/live-region';
import type { Notice } from '../dom/notice';
import type { CameraView, EmbedLayout } from '../links/parse-link';
import type { ShareCallbacks } from '../links/share-panel';
import type { PanelSection } from '../panel/panel-section';
import type { LabView } from '../stage/lab-view';
import type { Stage } from '../stage/stage';
import type { ActionName, ActionTable } from './actions';
import type { LabTasks, TaskSource } from './lab-tasks';
import type { Parts } from './parts';
import type { DemoSession } from '../state/session';
import type { Snapshot } from './snapshot';
import type { MutableState, Rejection } from '../state/state';

/** What a companion panel's module exports as `createPanel`: its section, for one lab. */
export type PanelFactory = (lab: LabCore) => PanelSection;

/** A companion panel's module, loaded the first time a demo asks for it by name (`panels: [...]`). */
export type CompanionLoader = () => Promise<{ readonly createPanel: PanelFactory }>;

/**
 * The optional parts a lab is assembled with (src/surfaces says which): the shell imports none
 * of them, it loads them through these.
 */
export interface LabFeatures {
  /** Companion panels by name (the task picker, the precision lens, the traced image). */
  readonly companions: Readonly<Record<string, CompanionLoader>>;
  /** Companions shown only in some states (the lens while its toggle is on) or demos: loaded when first shown. */
  readonly conditions?: Readonly<Record<string, (state: DemoState, demo: DemoDefinition<any>) => boolean>>;
  /** Companions of every demo, besides those a demo asks for (the lab page's Tasks). */
  readonly everyDemo?: readonly string[];
  /** Where the task machinery comes from. */
  readonly tasks: TaskSource;
  /** The lab page's Share & export: its callbacks, loaded with it after the first frame (none in embeds). */
  readonly share?: (lab: LabCore) => Promise<ShareCallbacks>;
  /** Files dropped on the lab open as state files (the lab page). */
  readonly drops?: (lab: LabCore, signal: AbortSignal) => void;
  /**
   * Construct mode, when the lab has it: opens a construction link's code (`#construct=<code>`;
   * '' for an empty construction) — the shell carries the code, the feature reads it. The home
   * page then has a Construct entry.
   */
  readonly construct?: (lab: LabCore, code: string, opts: ConstructOpening) => void;
}

/** How a construction link opens (its camera, what the notice says of the rest of the link, a new history entry, the keyboard in the scene). */
export interface ConstructOpening {
  readonly camera?: CameraView;
  readonly notice?: string;
  readonly push?: boolean;
  readonly focus?: boolean;
}

export interface LabOptions {
  readonly demos: readonly DemoDefinition<any>[];
  /** The titles of the notes' parts (missing ones: the breadcrumb shows the demo's title alone). */
  readonly partTitles: Readonly<Partial<Record<NotesPart, string>>>;
  readonly features: LabFeatures;
  /** Keep `location.hash` in sync and follow it (the lab's own page). Default true. */
  readonly urlSync?: boolean;
  /** Undo / redo keys anywhere on the page, not only inside the root element. Default true. */
  readonly globalKeys?: boolean;
  /** Set document.title to the demo's title. Default: the value of urlSync. */
  readonly setTitle?: boolean;
  /**
   * 'page': the lab's own page (header, picker, full panel, share & export). 'embed': one demo
   * inside another page or an iframe — the scene and, per `embed`, the formula panel. Default 'page'.
   */
  readonly layout?: 'page' | 'embed';
  /** Layout options (panel, controls, readonly); they apply to either layout. */
  readonly embed?: Partial<EmbedLayout>;
  /** The lab fills the whole window (the lab page, embed.html). Default: layout === 'page'. */
  readonly fill?: boolean;
  /**
   * The wheel and touch gestures zoom / orbit only after a click, a tap or focus inside the
   * lab, so a page that embeds it keeps scrolling over it. Default: layout === 'embed'.
   */
  readonly activateOnClick?: boolean;
  /** Where share links point (URLs of the lab page and of embed.html). Default: from `location`. */
  readonly links?: { readonly lab: string; readonly embed: string };
}

/** What `on('change')` listeners receive. */
export interface ChangeEvent {
  readonly demo: string | null;
  readonly state: MutableState | null;
}

/** The outcome of a state change from outside (API, URL). */
export interface SetStateResult {
  readonly applied: readonly string[];
  readonly rejected: readonly Rejection[];
}

/** Options of {@link LabCore.show}. */
export interface ShowOptions {
  readonly state?: unknown;
  readonly push?: boolean;
  readonly notice?: string;
  readonly camera?: CameraView;
  /** Keep the task being worked on (the task seam shows its demo with it). */
  readonly keepTask?: boolean;
  /** Do not write the address (the caller writes it once it is done). */
  readonly noAddress?: boolean;
}

/** Options of opening a task: those of show, and a persist key. */
export interface OpenTaskOptions extends ShowOptions {
  /** Keep the attempt in localStorage under this key (already validated). */
  readonly persist?: string;
}

/**
 * The lab as its parts see it: the session and the stage to read, the snapshot of the last
 * update, and the calls that change it. The Lab implements it; every part, section and feature
 * takes it instead of a bag of callbacks.
 */
export interface LabCore {
  readonly root: HTMLElement;
  readonly layout: 'page' | 'embed';
  readonly options: EmbedLayout;
  readonly notice: Notice;
  readonly live: LiveRegion;
  readonly session: DemoSession;
  readonly stage: Stage;
  readonly parts: Parts;
  readonly tasks: LabTasks;
  /** The snapshot of the last update (null on the home page). */
  readonly snapshot: Snapshot | null;
  /** The demos the lab offers; `register` adds one (`listed: false`: not on the home page, a construction's). */
  readonly catalogue: {
    readonly all: readonly DemoDefinition<any>[];
    find(id: string): DemoDefinition<any> | undefined;
    register(demo: DemoDefinition<any>, opts?: { readonly listed?: boolean }): void;
  };
  /** The lab's commands; a mode runs its own undo / redo instead ({@link ActionTable.override}). */
  readonly actions: Pick<ActionTable, 'override' | 'isOverridden'>;
  readonly currentDemo: DemoDefinition<any> | null;
  readonly isDisposed: boolean;
  /** The task being worked on, in its link form (a built-in id or a spec's JSON), or null: links and embed code carry it. */
  readonly taskLink: string | null;
  getState(): MutableState | null;
  /** Applies a partial state from outside (validated; one undo entry). */
  setState(partial: unknown): SetStateResult;
  /** A user edit (`continuous`: part of a gesture, one undo entry until {@link commit}); returns the inputs refused as locked. */
  edit(values: MutableState, continuous: boolean): readonly string[];
  /** The edits with values to check: typed fields, the notes' preset, Reset (lab-edits.ts). */
  readonly edits: {
    fields(values: MutableState, continuous: boolean): void;
    preset(): void;
    reset(): void;
  };
  /** Ends a continuous edit. */
  commit(): void;
  /** Runs the update again for the same state (a companion's contribution is ready): no undo entry, no change event. */
  refresh(): void;
  /** Runs one of the lab's actions (undo, redo, fit, preset, reset); false when it cannot run now. */
  run(action: ActionName): boolean;
  /** The world, the camera, the framing. */
  readonly view: LabView;
  show(id: string, opts?: ShowOptions): boolean;
  readonly navigation: {
    /**
     * Replaces the open demo's definition with `demo` (the same id: a construction after a
     * structural edit) in `state` (validated): the camera, the panel's scroll position and the
     * parts stay (they are opened for it, not switched); no history entry. False when no demo
     * with that id is open.
     */
    redefine(demo: DemoDefinition<any>, state: unknown): boolean;
  };
  /** The home page. */
  home(opts?: { push?: boolean; notice?: string }): void;
  /** The panel's section `name` (a companion, 'formula panel', 'fields', 'share') once it has loaded, else undefined. */
  section<S extends PanelSection>(name: string): S | undefined;
}
