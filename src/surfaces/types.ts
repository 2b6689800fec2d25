/**
 * The public types of the library (`vector-geometry-lab`, dist/lib/index.js): what `mount()`
 * takes and returns, and the `<vector-lab>` element. Self-contained on purpose — the generated
 * .d.ts of the library needs neither three.js nor any other package's types (the task spec's and
 * the check result's types come from src/demos/task-spec.ts and src/tasks, whose declarations
 * are plain data too).
 */

import type { TaskSpec } from '../demos/task-spec';
import type { TaskInfoJSON, TaskResultJSON } from '../features/tasks/task-json';

export type { EqualsGoal, ExistsGoal, GoalFeedback, GoalOf, RangeGoal, TaskGoal, TaskSpec } from '../demos/task-spec';

/** A value of a demo's state: a number, a yes/no, a choice, or a point / vector (2 or 3 numbers). */
export type StateValue = number | boolean | string | readonly number[];

/** A demo's state: input name → value (the input names are the notes' symbols, e.g. "P0", "r"). */
export type DemoStateJSON = Record<string, StateValue>;

/** A saved view: camera position and orbit target, in the scene's display coordinates. */
export interface CameraView {
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
}

/**
 * A construction of the reader's own: the JSON of the construction format
 * (`vector-geometry-lab/construct`): each object `{ id, type, value }` (free) or `{ id, op, args }`
 * (derived), with an optional label, color and hidden.
 */
export interface ConstructionJSON {
  readonly version: 1;
  readonly dimension: 2 | 3;
  readonly objects: readonly Readonly<Record<string, unknown>>[];
  readonly camera?: { readonly position?: readonly number[]; readonly target?: readonly number[] };
  readonly answer?: string;
}

/** What opening a construction did: `ok`, or the problems, each naming its object ("objects[2] “n”: unknown op “crosss”"). */
export interface ConstructionResult {
  readonly ok: boolean;
  readonly errors: readonly string[];
}

export interface MountOptions {
  /** The demo's id, e.g. "ray-sphere" (the `demo=` of the lab's links); not needed with `construction`. */
  demo?: string;
  /**
   * A construction to open in Construct mode instead of a demo: its JSON (an object or its
   * text) or a share link's code (the `construct=` of a link). It is checked before anything
   * runs; a bad one shows the demo list with a notice naming the object.
   */
  construction?: ConstructionJSON | Record<string, unknown> | string;
  /**
   * Values to start from, over the demo's defaults: an object or its JSON text. Each value is
   * validated against its input; bad ones are ignored with a visible notice.
   */
  state?: Record<string, unknown> | string;
  /** The side panel with the formula and the values: shown (default) or 'none'. */
  panel?: 'formula' | 'none' | boolean;
  /** The input fields (lil-gui): shown (default) or 'none'. */
  controls?: 'gui' | 'none' | boolean;
  /** True: no dragging or editing by the reader, only the camera moves (setState still works). */
  readonly?: boolean;
  /**
   * Keep the canvas's drawing buffer between frames, for a page that reads the canvas itself
   * (`canvas.toDataURL()`, `drawImage`). Off by default (it costs the GPU about a fifth of its
   * work per frame); `toPNG()` works either way.
   */
  preserveDrawingBuffer?: boolean;
  /** A saved view, `{ position, target }` or the link form "px,py,pz,tx,ty,tz". */
  camera?: CameraView | string;
  /** Show the world left- or right-handed (default right). */
  world?: 'left' | 'right';
  /** Which math axis points up on screen (default y). */
  up?: 'y' | 'z';
  /**
   * A task to pose: the id of one of the demo's built-in tasks (e.g. "graze"), a task
   * spec object, or its JSON text. The demo then starts in the task's start state (with `state`
   * over it), shows the prompt and a Check button, and keeps the task's locked inputs fixed.
   */
  task?: string | TaskSpec;
  /**
   * Keep the student's attempt (the state and, with a task, its checks, hints and status) in this
   * browser's localStorage under this key, so a reload resumes it. Letters, digits, ".", "_", "-"
   * and ":" (at most 64). Bad stored data is ignored.
   */
  persist?: string;
}

/** What `on('change')` listeners receive. */
export interface ChangeDetail {
  /** The demo shown, or null when the given id did not exist (the demo list is shown then). */
  readonly demo: string | null;
  /** A copy of the full state, or null without a demo. */
  readonly state: DemoStateJSON | null;
}

export type { TaskGoalResultJSON, TaskInfoJSON, TaskResultJSON, TaskStatusJSON } from '../features/tasks/task-json';

/** What setState did: the names it applied and the values it refused, with the reason. */
export interface SetStateResult {
  readonly applied: readonly string[];
  readonly rejected: readonly { readonly name: string; readonly reason: string }[];
}

/** The state file that "Save state (JSON)" writes and `importState` reads. */
export interface StateFileJSON {
  readonly format: 'vector-geometry-lab-state';
  readonly version: 1;
  readonly demo: string;
  readonly state: Readonly<Record<string, unknown>>;
  readonly world?: { readonly handedness: 'left' | 'right'; readonly up: 'y' | 'z' };
  readonly camera?: CameraView;
}

/** One mounted demo. Every method is safe to call after destroy() (it then does nothing). */
export interface VectorLabInstance {
  /** The element given to mount(). */
  readonly element: HTMLElement;
  /** The demo shown, or null. */
  readonly demo: string | null;
  /** A copy of the full state, or null. */
  getState(): DemoStateJSON | null;
  /** Merges values into the state (validated like a link: bad ones are refused, listed in `rejected`). */
  setState(partial: Record<string, unknown>): SetStateResult;
  /** Calls `fn` after every change of the state (drag, field, setState); returns the unsubscribe function. */
  on(event: 'change', fn: (detail: ChangeDetail) => void): () => void;
  /** Calls `fn` with the result after every check of the task (the Check button or `check()`). */
  on(event: 'task', fn: (result: TaskResultJSON) => void): () => void;
  /** Removes the demo: frees the WebGL context, every listener and timer, and empties the element. */
  destroy(): void;
  /** The demo's named values (numbers, tuples, null where undefined), or null. */
  readouts(): Record<string, number | number[] | null> | null;
  /** The notice shown (what was ignored), or null. */
  notice(): string | null;
  getCamera(): CameraView | null;
  /** Moves the camera to a saved view; false when the view is refused. */
  setCamera(camera: CameraView | string): boolean;
  /** The scene as a PNG, labels included (null without WebGL). */
  toPNG(): Promise<Blob | null>;
  /** The state as a state file object (JSON.stringify it to save it). */
  exportState(): StateFileJSON | null;
  /** Restores a state file (its JSON text or the parsed object); false when refused (a notice says why). */
  importState(file: string | object): boolean;
  /** Resolves when the scene is drawn and the formula typeset for the current state. */
  idle(): Promise<void>;
  /**
   * Where each handle is on screen (CSS pixels, relative to the browser's viewport), e.g. to point
   * at one in a tutorial; `locked` marks the points a task fixes (drawn there, not draggable).
   */
  handles(): { readonly name: string; readonly x: number; readonly y: number; readonly visible: boolean; readonly locked?: boolean }[];
  /**
   * Checks the task now, as the Check button does (it counts as an attempt), and returns the
   * result (also sent to `on('task')`); a refused check (solved already, no checks left, the
   * solution shown) counts nothing and says so in `refused`. Null without a task.
   */
  check(): TaskResultJSON | null;
  /** The last check's score (0 before any check, and without a task): H5P's getScore(). */
  getScore(): number;
  /** 1 with a task, 0 without: H5P's getMaxScore(). */
  getMaxScore(): number;
  /** Starts the task over: its start state, no checks, no hints (H5P's resetTask). */
  resetTask(): void;
  /** Moves to the task's solution (animated unless the reader prefers reduced motion); false when it has none. */
  showSolution(): boolean;
  /** The task being worked on, or null. */
  getTask(): TaskInfoJSON | null;
  /** Why the task could not be opened (a bad spec, an unknown id), or null. */
  taskError(): string | null;
  /** Construct mode: the construction shown (its JSON, with the camera as seen now), or null when a demo is shown. */
  getConstruction(): ConstructionJSON | null;
  /**
   * Opens a construction in Construct mode (as mount's `construction`). A bad one changes
   * nothing: `errors` name the objects, as the notice does.
   */
  setConstruction(construction: ConstructionJSON | Record<string, unknown> | string): Promise<ConstructionResult>;
}

/** The instance methods a `<vector-lab>` element has too (they do nothing while it is not connected). */
export type VectorLabElementMethods = Pick<VectorLabInstance,
  'getState' | 'setState' | 'readouts' | 'notice' | 'getCamera' | 'setCamera' | 'toPNG' | 'exportState' | 'importState' | 'idle'
  | 'getConstruction' | 'setConstruction'>;

/**
 * A `<vector-lab demo="ray-sphere" state='{"r": 2}'>` element (defined by `defineVectorLab()` or
 * by importing `vector-geometry-lab/element`). Attributes: demo, state (JSON), panel="none",
 * controls="none", readonly, camera, world, up, and for a construction instead of a demo
 * `construction` (its JSON or a link's code) or `construction-src` (the URL of its JSON file). It fires a {@link VectorLabChangeEvent} named
 * `change` after every change of the state.
 */
export interface VectorLabElement extends HTMLElement, VectorLabElementMethods {
  /** The mounted instance (null while the element is not connected). */
  readonly instance: VectorLabInstance | null;
}

/** The class `defineVectorLab()` registers (and returns). */
export interface VectorLabElementClass {
  new (): VectorLabElement;
  readonly prototype: VectorLabElement;
  /** The attributes the element follows: demo, state, panel, controls, readonly, camera, world, up. */
  readonly observedAttributes: readonly string[];
}

/** The `change` event of `<vector-lab>` (it bubbles): `event.detail` is `{ demo, state }`. */
export type VectorLabChangeEvent = CustomEvent<ChangeDetail>;

declare global {
  interface HTMLElementTagNameMap {
    /** Defined by `defineVectorLab()` or `import 'vector-geometry-lab/element'`. */
    'vector-lab': VectorLabElement;
  }
}
