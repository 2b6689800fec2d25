/**
 * `window.vectorLab`: the automation API of the lab page, for browser tests and scripting.
 * Everything returned is plain JSON-compatible data (copies), so `page.evaluate` can return it.
 *
 * @example
 * ```ts
 * await page.goto(`${base}/#demo=dot-product`);
 * await page.evaluate(() => vectorLab.idle());
 * const [u] = await page.evaluate(() => vectorLab.handles());
 * await page.mouse.move(u.x, u.y); await page.mouse.down();
 * await page.mouse.move(u.x + 40, u.y); await page.mouse.up();
 * const r = await page.evaluate(() => vectorLab.readouts());
 * ```
 */
import type { DemoDefinition, FormulaView, Part, StateValue } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';
import type { LabelOnScreen } from '../../scene/view';
import type { WorldOptions } from '../../scene/world';
import type { ConstructionJSON, TaskInfoJSON, TaskResultJSON } from '../types';
import { TRACER_PANEL, type ShownPass, type TraceCosts, type TraceTiming } from '../../features/tracer/traced-image';
import type { ChangeEvent, Lab, SetStateResult } from '../../shell/lab/lab';
import { parsePersistKey } from '../../shell/links/parse-link';
import { lazyConstruct } from '../lazy-construct';
import { constructionOf, drawables, fieldErrors, formula, handlePositions, labError, readouts, sceneSentence, taskMachine, typesetTimes } from '../lab-queries';

/** One entry of {@link VectorLabApi.demos}. */
export interface DemoSummary {
  readonly id: string;
  readonly title: string;
  readonly part: Part;
  readonly dim: 2 | 3;
  readonly topics: readonly number[];
}

/** A handle on screen: CSS pixels relative to the browser viewport (use with `page.mouse`). */
export interface HandleOnScreen {
  /** The input's name (its state key), e.g. "P0". */
  readonly name: string;
  readonly x: number;
  readonly y: number;
  /** False when it is behind the camera or outside the canvas (then x / y are not clickable). */
  readonly visible: boolean;
  /** A point a task locks: drawn there, but it has no handle (it cannot be dragged). */
  readonly locked?: boolean;
}

export interface VectorLabApi {
  /** Every demo, in the notes' order: `{ id, title, part, dim, topics }`. */
  readonly demos: readonly DemoSummary[];
  /** The current demo's id, or null on the home page (a getter: always current). */
  readonly demo: string | null;
  /** Shows a demo (with an optional partial state, validated; replaces the history entry). False (and the home page with a notice) for an unknown id. */
  show(id: string, state?: Record<string, unknown>): boolean;
  /** Back to the home page (the picker). */
  home(): void;
  /** A copy of the full state of the current demo (defaults merged with changes), or null on the home page. */
  getState(): Record<string, StateValue> | null;
  /**
   * Merges a partial state, each value validated against its input like the URL (type, tuple
   * length, finite numbers; scalars clamped into [min, max]). Bad values are ignored and listed
   * in `rejected`. Makes one undo entry. Runs the update synchronously.
   */
  setState(partial: Record<string, unknown>): SetStateResult;
  /** Listens to every state change and demo switch; returns the unsubscribe function. */
  on(event: 'change', fn: (e: ChangeEvent) => void): () => void;
  /** The current demo's readouts as plain data (numbers, number arrays, null), or null on the home page. */
  readouts(): Record<string, number | number[] | null> | null;
  /** The current formula view (TeX lines, message, tone), or null. */
  formula(): FormulaView | null;
  /** The message the demo's formula panel shows (degenerate cases), or null. */
  message(): string | null;
  /** The error a throwing demo raised in its last update (shown in the panel), or null. */
  error(): string | null;
  /** The notice banner's text (bad link, refused values), or null when none is shown. */
  notice(): string | null;
  /** Every handle's screen position, in the order of the demo's inputs. */
  handles(): HandleOnScreen[];
  /** World display options: right- or left-handed, y or z up. */
  getWorld(): WorldOptions;
  setWorld(w: Partial<WorldOptions>): WorldOptions;
  /** Undo / redo one step (a drag gesture, a field edit, a nudge, a setState; in Construct mode any edit of the construction). False when there is none. */
  undo(): boolean;
  redo(): boolean;
  /**
   * Construct mode: the construction shown, as the JSON of src/construct (`{ version: 1,
   * dimension, objects, camera }`, the camera as seen now), or null when the lab shows none.
   */
  construction(): ConstructionJSON | null;
  /**
   * Opens a construction in Construct mode: its JSON (an object or text) or a share link's code.
   * It is checked first; a bad one changes nothing and `errors` name the objects (as the notice
   * does). A promise: Construct mode loads the first time.
   */
  setConstruction(construction: unknown): Promise<{ ok: boolean; errors: string[] }>;
  /** Frames every drawable and handle. */
  fitView(): void;
  /** The camera: position and orbit target (display coordinates), or null on the home page / without a view. */
  getCamera(): { position: number[]; target: number[] } | null;
  /** Puts the camera at a saved view (validated); false when refused. */
  setCamera(camera: { position: readonly number[]; target: readonly number[] }): boolean;
  /**
   * The scene's text alternative: the demo's own sentence for the current state (its
   * `describe`), as the canvas's description holds it; '' on the home page.
   */
  sceneDescription(): string;
  /** Resolves when the scene has been rendered and the formula typeset for the current state. */
  idle(): Promise<void>;
  /**
   * Poses a task with the current demo (or `demo`): a built-in task's id, a spec's JSON text or a
   * spec object; `state` over its start. On the home page or in Construct mode (`demo:
   * 'construct'`), a construction task in Construct mode. Resolves with false when the task was refused
   * (`taskError()` says why). The first task of a page loads the task machinery first; once it
   * has loaded the task is open when the call returns, before the promise resolves.
   */
  startTask(task: unknown, options?: { demo?: string; state?: Record<string, unknown>; persist?: string }): Promise<boolean>;
  /** Ends the task (the state stays). */
  stopTask(): void;
  /** The task being worked on, or null. */
  getTask(): TaskInfoJSON | null;
  /** Why the last task asked for could not be opened, or null. */
  taskError(): string | null;
  /** Check (counts an attempt); null without a task. */
  check(): TaskResultJSON | null;
  /** Shows the next hint; false when there is none. */
  hint(): boolean;
  /** Moves to the solution (animated); false when the task has none. */
  showSolution(): boolean;
  /** Back to the task's start state, Check available again. */
  tryAgain(): void;
  /** The task from scratch (H5P's resetTask). */
  resetTask(): void;
  getScore(): number;
  getMaxScore(): number;
  /** Listens to every check's result; returns the unsubscribe function. */
  onTask(fn: (r: TaskResultJSON) => void): () => void;
  /**
   * The ray tracer's image (demo `ray-tracer`): resolves once the image of the current
   * scene is complete (when the scene changes meanwhile, the newer scene's image) as
   * `{ width, height, data }`, `data` the RGBA bytes (4 per pixel, rows from the top) in base64 —
   * a string survives page.evaluate and postMessage; decode it with
   * `Uint8Array.from(atob(data), (c) => c.charCodeAt(0))`. Rejects on a demo without a traced
   * image, or while the camera has no frame (lookat = eye, up along the view).
   */
  tracedImage(): Promise<{ width: number; height: number; data: string }>;
  /**
   * Picks pixel (x, y) of the traced image (image pixels, row 0 at the top: 0 … 639, 0 … 479),
   * as a click on it does: the demo's picked pixel is set (one undo entry), and the 3D view and
   * the formula show its ray tree. False on a demo without a traced image, or for a pixel outside
   * it. A promise: the ray tracer's helpers load the first time (the pick is made before it resolves).
   */
  pickPixel(x: number, y: number): Promise<boolean>;
  /** Test and diagnostics helpers. */
  readonly debug: {
    /** renderer.info.memory: live GPU geometries and textures (flat across demo switches). */
    memory(): { geometries: number; textures: number } | null;
    /** ms of each update (compute + draw + formula + readouts + scene sync), the last 500. KaTeX typesetting is excluded (it runs once per animation frame). */
    updateTimes(): number[];
    /** The last update split: the demo's compute + draw + formula + readouts, and the scene sync (ms). */
    lastUpdate(): { demo: number; sync: number };
    /** ms of each KaTeX typesetting pass (at most one per animation frame), the last 200. */
    typesetTimes(): number[];
    /** When each of those passes started (performance.now()), in step with typesetTimes(). */
    typesetStarts(): number[];
    /** Frames rendered so far. */
    renderCount(): number;
    /** True while the WebGL context is lost. */
    contextLost(): boolean;
    /** The main camera (three.js coordinates): position, orbit target, up. */
    camera(): { position: number[]; target: number[]; up: number[] } | null;
    /** Objects the reconciler keeps for the current drawables. */
    objectCount(): number;
    /** The drawables of the last update. */
    drawables(): readonly Drawable[];
    /** The canvas as a PNG data URL (labels included). */
    snapshot(): string | null;
    /** The ARIA live region's last announcement. */
    announcement(): string;
    /** Messages under number fields that refused bad text (field → message). */
    fieldErrors(): Record<string, string>;
    /** Every label of the main view as last drawn: text, box and anchor (CSS px, viewport coordinates), leader line, hidden (anchor off screen), glyphs missing. */
    labelRects(): LabelOnScreen[];
    /** Whether the current drawables are all framed in the canvas (false: a fit would move the camera). */
    contentInView(): boolean;
    /** Adds a demo at run time (tests). It appears in the picker and can be shown. */
    registerDemo(demo: DemoDefinition<any>): void;
    /**
     * The traced image's last renders (their passes; ms from the state change that started each
     * to its first picture and its full image, data in and frame drawn; rays, rays/s), the number
     * of workers, the last pictures drawn (render, pass, complete) and the measured costs per
     * pixel; null until the ray tracer's panel has loaded.
     */
    tracer(): { renders: TraceTiming[]; workers: number; shown: ShownPass[]; costs: TraceCosts | null } | null;
  };
}

/** Builds the API object for one lab. */
export function createApi(lab: Lab): VectorLabApi {
  return {
    get demos() {
      // The demos offered: a construction shown as a demo is not one of them.
      return lab.catalogue.listed.map((d) => ({ id: d.id, title: d.title, part: d.part, dim: d.dim, topics: [...d.topics] }));
    },
    get demo() {
      return lab.demoId;
    },
    // Scripted navigation replaces the history entry (a test may switch demos hundreds of times).
    show: (id, state) => lab.show(String(id), { state }),
    home: () => lab.home(),
    getState: () => lab.getState(),
    setState: (partial) => lab.setState(partial),
    on: (event, fn) => lab.on(event, fn),
    readouts: () => readouts(lab),
    formula: () => {
      const f = formula(lab);
      return f ? JSON.parse(JSON.stringify(f)) : null;
    },
    message: () => formula(lab)?.message ?? null,
    error: () => labError(lab),
    notice: () => lab.notice.message,
    handles: () => handlePositions(lab),
    getWorld: () => ({ ...lab.view.world }),
    setWorld: (w) => ({ ...lab.view.setWorld(w) }),
    // Construct mode runs its own history: the action, as the toolbar and the keys run it.
    undo: () => (lab.actions.isOverridden('undo') ? lab.run('undo') : lab.undo()),
    redo: () => (lab.actions.isOverridden('redo') ? lab.run('redo') : lab.redo()),
    construction: () => constructionOf(lab),
    setConstruction: async (c) => {
      const r = (await lazyConstruct.load()).openConstruction(lab, c, { what: 'The construction' });
      return { ok: r.ok, errors: [...r.errors] };
    },
    fitView: () => lab.view.fit(),
    getCamera: () => {
      const c = lab.view.getCamera();
      return c ? { position: [...c.position], target: [...c.target] } : null;
    },
    setCamera: (camera) => lab.view.setCamera(camera),
    sceneDescription: () => sceneSentence(lab),
    idle: () => lab.idle(),
    startTask: async (task, options = {}) => {
      const demo = options.demo ?? lab.demoId;
      const persist = options.persist === undefined ? undefined : parsePersistKey(options.persist);
      if (!lab.tasks.request(demo === null ? null : String(demo), task, { state: options.state, persist: persist?.ok ? persist.value : undefined })) {
        lab.show(String(demo));
        return false;
      }
      await lab.tasks.opened(); // the first task of a page waits for the task machinery to load
      return !!taskMachine(lab)?.spec;
    },
    stopTask: () => lab.tasks.pick(null),
    getTask: () => taskMachine(lab)?.info() ?? null,
    taskError: () => taskMachine(lab)?.error ?? null,
    check: () => taskMachine(lab)?.check() ?? null,
    hint: () => taskMachine(lab)?.hint() ?? false,
    showSolution: () => taskMachine(lab)?.showSolution() ?? false,
    tryAgain: () => taskMachine(lab)?.tryAgain(),
    resetTask: () => taskMachine(lab)?.reset(),
    getScore: () => taskMachine(lab)?.getScore() ?? 0,
    getMaxScore: () => taskMachine(lab)?.getMaxScore() ?? 0,
    onTask: (fn) => lab.tasks.onResult((r) => fn(r as unknown as TaskResultJSON)),
    // The ray tracer's helpers load when first asked for (a deep link does not wait for them).
    tracedImage: async () => {
      const t = await import('../../features/tracer/traced-image-api');
      return t.tracedImageBase64(await t.tracedSection(lab));
    },
    pickPixel: async (x, y) => (await import('../../features/tracer/traced-image-api')).pickTracedPixel(lab, x, y),
    debug: {
      memory: () => lab.stage.view?.memory() ?? null,
      updateTimes: () => [...lab.updateTimes],
      typesetTimes: () => [...typesetTimes(lab).times],
      typesetStarts: () => [...typesetTimes(lab).starts],
      lastUpdate: () => ({ ...lab.lastUpdate }),
      renderCount: () => lab.stage.view?.renderCount ?? 0,
      contextLost: () => lab.stage.view?.contextLost ?? false,
      camera: () => {
        const v = lab.stage.view;
        return v ? { position: v.camera.position.toArray(), target: v.controls.target.toArray(), up: v.camera.up.toArray() } : null;
      },
      objectCount: () => lab.stage.view?.reconciler.size ?? 0,
      drawables: () => JSON.parse(JSON.stringify(drawables(lab))),
      snapshot: () => lab.stage.view?.toDataURL() ?? null,
      announcement: () => lab.live.text,
      fieldErrors: () => Object.fromEntries(fieldErrors(lab)),
      labelRects: () => lab.stage.view?.labelRects() ?? [],
      contentInView: () => lab.stage.view?.contentInView(drawables(lab)) ?? true,
      registerDemo: (demo) => lab.catalogue.register(demo),
      tracer: () => {
        const s = lab.section(TRACER_PANEL);
        return s && 'timings' in s ? JSON.parse(JSON.stringify((s as { timings(): unknown }).timings())) : null;
      },
    },
  };
}
