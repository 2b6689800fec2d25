/**
 * The lab's public types, apart from the Lab class itself, so that the modules around it
 * (share-actions.ts, api.ts, mount.ts) can name what they use without importing lab.ts back.
 */
import type { DemoDefinition, Part } from '../../demos/types';
import type { SceneView } from '../../scene/view';
import type { WorldOptions } from '../../scene/world';
import type { LiveRegion } from '../dom/live-region';
import type { Notice } from '../dom/notice';
import type { PanelSection } from '../panel/panel-section';
import type { CameraView, EmbedLayout } from '../links/parse-link';
import type { MutableState, Rejection } from './state';

export interface LabOptions {
  readonly demos: readonly DemoDefinition<any>[];
  /** The titles of the notes' parts (missing ones: the breadcrumb shows the demo's title alone). */
  readonly partTitles: Readonly<Partial<Record<Part, string>>>;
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
  /** Keep the task being worked on (internal: {@link Lab.openTask} shows its demo). */
  readonly keepTask?: boolean;
}

/** Options of `Lab.openTask`: those of show, and a persist key. */
export interface OpenTaskOptions extends ShowOptions {
  /** Keep the attempt in localStorage under this key (already validated). */
  readonly persist?: string;
}

/** What sharing, exporting and importing (share-actions.ts) need of a lab. */
export interface LabCore {
  readonly demoList: readonly DemoDefinition<any>[];
  readonly currentDemo: DemoDefinition<any> | null;
  readonly options: EmbedLayout;
  readonly notice: Notice;
  readonly live: LiveRegion;
  readonly sceneView: SceneView | null;
  readonly isDisposed: boolean;
  /** The task being worked on, in its link form (a built-in id or a spec's JSON), or null: links and embed code carry it. */
  readonly taskLink?: string | null;
  getState(): MutableState | null;
  getWorld(): WorldOptions;
  setWorld(w: Partial<WorldOptions>): WorldOptions;
  getCamera(): CameraView | null;
  setCamera(camera: unknown): boolean;
  edit(values: MutableState, continuous: boolean): void;
  /** Frames the picture again when a state from outside moved it out of view. */
  frameIfOutOfView(): void;
  show(id: string, opts?: ShowOptions): boolean;
  /** The companion panel `name` (src/surfaces/companions.ts) once it has loaded, else undefined. */
  companion(name: string): PanelSection | undefined;
}
