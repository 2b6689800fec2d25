/**
 * Construct mode's session: the construction document and its history, shown in the lab as a
 * demo. The document is shown as `constructionDemo(c)` under one id ({@link CONSTRUCT_DEMO_ID}),
 * registered in the lab's catalogue off the home page; the lab's drags, nudges and fields edit
 * that demo's state as for any demo, and the session (a part of the lab) folds each new state
 * back into the document — the moves of one gesture are one history entry. A structural edit (a
 * tool, a delete, a rename, an import) makes a new construction and a new demo definition,
 * which replaces the open one without moving the camera (`lab.redefine`). While the construction
 * is shown, the lab's undo and redo (the toolbar, Ctrl+Z) run this history instead of the
 * demo's, so they take back structural edits too.
 *
 * A construction task sets its rules here ({@link ConstructSession.setRules}): the given objects
 * stay (no delete, no rename), the locked ones do not move (no handle, across every edit), only
 * the allowed ops are offered. A counterexample is shown with {@link ConstructSession.preview}:
 * another construction in the figure, nothing of it editable, the history untouched — and
 * {@link ConstructSession.endPreview} (or undo / redo) shows the student's own again.
 */
import { emptyConstruction, evaluate, isDerived, serialize, type Construction, type Evaluation } from '../../../construct';
import type { DemoDefinition, DemoState } from '../../../demos/types';
import type { LabCore } from '../../../shell/lab/lab-types';
import type { Part } from '../../../shell/lab/parts';
import type { Snapshot } from '../../../shell/lab/snapshot';
import type { CameraView } from '../../../shell/links/parse-link';
import { constructionDemo, constructionFromState, constructionState, type ConstructionRun } from '../construction-demo';
import { canRedo, canUndo, commit, createHistory, redo, redoLabel, seal, undo, undoLabel, type History } from '../history';
import { handleParts } from '../handles';
import { encodeConstruction } from '../link-codec';
import { CONSTRUCT_DEMO_ID } from './names';

export { CONSTRUCT_DEMO_ID } from './names';

/** How a construction opens: its camera, the notice, a new history entry of the page, the keyboard in the scene (from the home page). */
export interface LoadOptions {
  readonly camera?: CameraView;
  readonly notice?: string;
  readonly push?: boolean;
  readonly focus?: boolean;
  /** The task being worked on stays (a construction task opens its construction). */
  readonly keepTask?: boolean;
}

/** What a {@link ConstructSession.onChange} call says changed. */
export interface SessionChange {
  /** True when rules were set that were not in force before: a task began (the panel unfolds its tools). */
  readonly rulesBegan: boolean;
}

/** What a construction task asks of Construct mode (see the file's header); ids of objects. */
export interface ConstructRules {
  /** Objects that cannot be deleted or renamed. */
  readonly given: ReadonlySet<string>;
  /** Free objects that cannot be moved. */
  readonly locked: ReadonlySet<string>;
  /** The ops offered (every free object's tool is). */
  readonly tools: ReadonlySet<string>;
  /** The object taken as the answer when none is marked (the reference answer's id). */
  readonly answer: string;
}

const EXPLANATION = 'A figure of your own. Pick a tool, then click the ground (or a plane) to place points, or click objects to build on them: '
  + 'every derived object is one operation of the notes, with its formula and live numbers. Drag the free objects and everything follows.';

/**
 * The demo a construction is shown as: its handles and fields, its formula, and links that carry
 * the construction (`linked`: another one's, fixed — a preview links to the student's own).
 */
export function demoOf(c: Construction, linked?: Construction): DemoDefinition<ConstructionRun> {
  const demo = constructionDemo(c, { id: CONSTRUCT_DEMO_ID, title: 'Construct', explanation: EXPLANATION });
  const link = linked ? () => `construct=${encodeConstruction(linked)}` : (state: DemoState) => `construct=${encodeConstruction(constructionFromState(c, state).construction)}`;
  return { ...demo, panels: [CONSTRUCT_DEMO_ID], link };
}

/** The object a construction's check takes as the answer: the one marked, else the one named like the reference's. */
export function answerOf(c: Construction, fallback: string): string | null {
  return c.answer ?? (c.objects.some((o) => o.id === fallback) ? fallback : null);
}

/** The lab's input names of these free objects of `c` (their handles, a number's slider). */
function inputNames(c: Construction, ids: (id: string) => boolean): Set<string> {
  const names = new Set<string>();
  for (const o of c.objects) {
    if (isDerived(o) || !ids(o.id)) continue;
    if (o.type === 'scalar') names.add(o.id);
    else for (const p of handleParts(o)) names.add(p.name);
  }
  return names;
}

/** The construction a camera view belongs in (display coordinates, as the lab's camera). */
function cameraOf(c: Construction): CameraView | undefined {
  const p = c.camera?.position;
  const t = c.camera?.target;
  return p && t ? { position: [p[0], p[1], p[2]], target: [t[0], t[1], t[2]] } : undefined;
}

export class ConstructSession implements Part {
  private history: History;
  /** The demos this session made (a snapshot of one of them is the construction shown). */
  private readonly ours = new WeakSet<DemoDefinition<any>>();
  private gestures = 0;
  private offActions: (() => void)[] = [];
  /** Bumped when a construction is loaded (not by edits) or previewed: the tools start afresh. */
  generation = 0;
  private taskRules: ConstructRules | null = null;
  /** The construction previewed (a counterexample), or null. */
  private previewed: Construction | null = null;
  /** The camera before the preview (it may frame the previewed figure anew), put back when the preview ends. */
  private cameraBefore: CameraView | null = null;
  private readonly listeners = new Set<(change: SessionChange) => void>();

  constructor(private readonly lab: LabCore, first?: Construction) {
    this.history = createHistory(first ?? emptyConstruction());
  }

  /** The construction now (with the last moves). */
  get construction(): Construction {
    return this.history.present.construction;
  }

  /** The construction now, evaluated (the last update's when it is shown). */
  get evaluation(): Evaluation {
    const s = this.lab.snapshot;
    const run = s && this.ours.has(s.demo) ? (s.result as ConstructionRun | undefined) : undefined;
    return run?.evaluation.construction === this.construction ? run.evaluation : evaluate(this.construction);
  }

  /** True while the lab shows this session's construction. */
  get shown(): boolean {
    const d = this.lab.currentDemo;
    return !!d && this.ours.has(d);
  }

  /** The rules of the construction task being worked on, or null. */
  get rules(): ConstructRules | null {
    return this.taskRules;
  }

  /** True while a preview (a counterexample) is shown instead of the construction. */
  get previewing(): boolean {
    return this.previewed !== null;
  }

  /** Calls `fn` when the rules or the preview change (the panel rebuilds its tools); returns the unsubscribe function. */
  onChange(fn: (change: SessionChange) => void): () => void {
    this.listeners.add(fn);
    return () => void this.listeners.delete(fn);
  }

  /** A construction task's rules (null: none): shown at once when the construction is. */
  setRules(rules: ConstructRules | null): void {
    const began = rules !== null && rules !== this.taskRules;
    this.taskRules = rules;
    this.previewed = null;
    if (this.shown) this.redefine(this.construction);
    this.changed(began);
  }

  /** Shows `c` instead of the construction (a counterexample): nothing of it can be edited, the history stays as it is. */
  preview(c: Construction): void {
    if (!this.previewed) this.cameraBefore = this.lab.view.getCamera();
    this.previewed = c;
    this.generation++;
    this.redefine(c);
    this.changed();
  }

  /** Shows the construction again, exactly as it was before the preview, from the camera it had then. */
  endPreview(): void {
    if (!this.previewed) return;
    this.previewed = null;
    this.generation++;
    this.redefine(this.construction);
    if (this.cameraBefore) this.lab.view.setCamera(this.cameraBefore);
    this.cameraBefore = null;
    this.changed();
  }

  /** What undo would take back ("add n = cross(u, v)"), or null. */
  get undoLabel(): string | null {
    return undoLabel(this.history);
  }

  get redoLabel(): string | null {
    return redoLabel(this.history);
  }

  /** The construction as JSON (the format of src/construct), with the lab's camera when it is shown. */
  json(): Record<string, unknown> {
    const out = serialize(this.construction);
    const cam = this.shown ? this.lab.view.getCamera() : null;
    if (cam) out.camera = { position: [...cam.position], target: [...cam.target] };
    else delete out.camera;
    return out;
  }

  /** Opens `c` afresh (a new history) in the lab: a link, a file, a message, "Edit as construction". */
  load(c: Construction, opts: LoadOptions = {}): void {
    this.generation++;
    this.history = createHistory(c);
    this.previewed = null;
    // A construction of another task, or none: the rules go (a task sets its own once it begins).
    this.taskRules = null;
    const demo = this.define(c);
    this.lab.show(demo.id, { state: constructionState(evaluate(c)), camera: opts.camera ?? cameraOf(c), notice: opts.notice, push: opts.push, keepTask: opts.keepTask });
    if (opts.focus) this.lab.stage.view?.canvas.focus({ preventScroll: true });
    this.changed();
  }

  /** A structural edit: `c` becomes the construction (one history entry, `label` says what it did). */
  apply(c: Construction, label: string): void {
    if (c === this.construction) return;
    this.previewed = null;
    this.history = commit(seal(this.history), c, { label });
    this.redefine(c);
  }

  undo(): boolean {
    return this.travel(() => undo(this.history), undoLabel(this.history), 'Undone');
  }

  redo(): boolean {
    return this.travel(() => redo(this.history), redoLabel(this.history), 'Redone');
  }

  /** A demo opened: this session's undo and redo run while it is one of its demos. */
  open(s: Snapshot): void {
    const mine = this.ours.has(s.demo);
    if (mine && this.offActions.length === 0) {
      const { actions, session } = this.lab;
      // Before a new state is folded in (the snapshot is made first), the demo's own history says there is something to undo.
      this.offActions = [
        actions.override('undo', () => void this.undo(), () => canUndo(this.history) || session.canUndo),
        // The demo's own history holds the edits since the construction was last defined: one of them ends the redo branch.
        actions.override('redo', () => void this.redo(), () => canRedo(this.history) && !session.canUndo),
      ];
    } else if (!mine) this.release();
  }

  /** Folds the state of each update of this session's demo into the construction. */
  show(s: Snapshot): void {
    // A preview is not the construction: nothing of it goes into the history.
    if (!this.ours.has(s.demo) || this.previewed) return;
    if (!s.gesture) {
      this.history = seal(this.history);
      this.gestures++;
    }
    const run = s.result as ConstructionRun | undefined;
    const prev = this.construction;
    if (s.quiet || !run || run.construction === prev) return;
    const next = run.construction;
    const moved = next.objects.filter((o, i) => o !== prev.objects[i]).map((o) => o.id);
    this.history = commit(this.history, next, { label: `move ${moved.join(', ') || 'objects'}`, merge: s.gesture ? `gesture ${this.gestures}` : undefined });
  }

  close(): void {
    this.release();
  }

  dispose(): void {
    this.release();
  }

  private changed(rulesBegan = false): void {
    const change: SessionChange = { rulesBegan };
    for (const fn of [...this.listeners]) fn(change);
  }

  /** The demo of `c`, registered in the lab's catalogue (off the home page). */
  private define(c: Construction): DemoDefinition<ConstructionRun> {
    const demo = demoOf(c, this.previewed ? this.construction : undefined);
    this.ours.add(demo);
    this.lab.catalogue.register(demo, { listed: false });
    return demo;
  }

  /** Shows `c` in place of the construction shown (camera and panels kept); opens it when another demo is shown. */
  private redefine(c: Construction): void {
    const demo = this.define(c);
    const state = constructionState(evaluate(c));
    if (!this.shown || !this.lab.navigation.redefine(demo, state, this.lockedInputs(c))) this.lab.show(demo.id, { state, keepTask: !!this.taskRules });
  }

  /** The inputs kept fixed in `c`: a task's locked objects', every one in a preview. */
  private lockedInputs(c: Construction): ReadonlySet<string> {
    if (this.previewed) return inputNames(c, () => true);
    const rules = this.taskRules;
    return rules ? inputNames(c, (id) => rules.locked.has(id)) : new Set();
  }

  private travel(step: () => History, label: string | null, said: string): boolean {
    this.lab.commit();
    // Undo or redo while a counterexample is shown: back to the construction as it was, no step taken.
    if (this.previewed) {
      this.endPreview();
      this.lab.live.announce('Back to your construction');
      return true;
    }
    const next = step();
    if (next === this.history) return false;
    this.history = next;
    this.redefine(this.construction);
    this.lab.live.announce(label ? `${said}: ${label}` : said);
    return true;
  }

  private release(): void {
    for (const off of this.offActions.splice(0)) off();
  }
}
