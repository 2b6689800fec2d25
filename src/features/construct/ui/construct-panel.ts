/**
 * Construct mode's companion panel (`panels: ['construct']`, at the top of the demo panel): the
 * tool bar and the object list over the lab's Construct session, and the clicks in the 3D view
 * that tools pick with. It shows each snapshot of the construction (the list's values follow a
 * drag) and adds to the picture the new points a tool has placed but not yet added. Its edits go
 * through the session: each is one history entry, undone with the lab's Undo.
 */
import { removeWithDependents, renameObject, setDisplay, type Construction, type EditResult } from '../../../construct';
import { el } from '../../../shell/dom/dom';
import type { LabCore, PanelFactory } from '../../../shell/lab/lab-types';
import type { Snapshot } from '../../../shell/lab/snapshot';
import type { PanelContribution, PanelSection } from '../../../shell/panel/panel-section';
import type { ConstructionRun } from '../construction-demo';
import { sessionOf } from './open';
import { ObjectListView } from './object-list-view';
import { ScenePointer } from './scene-pointer';
import { answerOf, type ConstructSession } from './session';
import { ToolBarView } from './tool-bar-view';
import { nextSlot, ToolController } from './tool-controller';
import './construct.css';

class ConstructPanel implements PanelSection {
  readonly element: HTMLElement;
  readonly placement = 'top' as const;
  private readonly session: ConstructSession;
  private readonly tools: ToolController;
  private readonly bar: ToolBarView;
  private readonly list: ObjectListView;
  private readonly pointer: ScenePointer;
  private readonly undoLine: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly hintText: HTMLElement;
  private last: Snapshot | null = null;
  /** The Tools and Objects folds of an embed (none in the full page, where nothing is folded). */
  private readonly folds: readonly HTMLDetailsElement[];
  private readonly offSession: () => void;

  constructor(private readonly lab: LabCore) {
    this.session = sessionOf(lab);
    this.tools = new ToolController(lab, this.session);
    this.bar = new ToolBarView(this.tools, () => this.revealFigure());
    this.list = new ObjectListView({
      rename: (id, to) => this.edit(renameObject(this.construction, id, to), `rename ${id} → ${to}`, () => this.list.focusName(to)),
      setShown: (id, shown) => void this.edit(setDisplay(this.construction, id, { hidden: !shown }), `${shown ? 'show' : 'hide'} ${id}`),
      setColor: (id, color) => void this.edit(setDisplay(this.construction, id, { color }), `colour ${id}`),
      remove: (id) => {
        const r = removeWithDependents(this.construction, id);
        this.session.apply(r.construction, `delete ${r.removed.join(', ')}`);
        lab.live.announce(`Deleted ${r.removed.join(', ')}`);
      },
      pick: (id) => {
        this.tools.pick(id);
        // A slot that only takes a place (a vector's tip) is typed next.
        const s = this.tools.active;
        const slot = s && nextSlot(s);
        if (slot?.takes.kind === 'place') this.bar.focusField();
      },
    });
    this.pointer = new ScenePointer(lab, this.session, this.tools);
    this.undoLine = el('p', { class: 'vgl-construct-undo' });
    // What the tool waits for, over the figure too (on a phone the panel is out of sight below it); the panel's prompt is the one read out.
    this.hintText = el('span', { 'aria-hidden': 'true' });
    const done = el('button', { type: 'button', class: 'vgl-button', text: 'Done', title: 'End the tool (Esc)', 'data-construct': 'done' });
    done.addEventListener('click', () => this.tools.cancel());
    this.hint = el('div', { class: 'vgl-construct-hint', hidden: true }, [this.hintText, done]);
    lab.stage.whenCreated((view) => view.canvas.parentElement?.append(this.hint));
    // In an embed (a figure in a course page) the tools and the list are folded, so that the formula is in sight.
    const fold = (summary: string, body: HTMLElement): HTMLElement => (lab.layout === 'embed'
      ? el('details', { class: 'vgl-construct-fold' }, [el('summary', { text: summary }), body])
      : body);
    const tools = fold('Tools', this.bar.element);
    const objects = fold('Objects', this.list.element);
    this.folds = [tools, objects].filter((f): f is HTMLDetailsElement => f instanceof HTMLDetailsElement);
    this.element = el('section', { class: 'vgl-section vgl-construct', role: 'group', 'aria-label': 'Construct' }, [
      el('h2', { text: 'Construct' }), tools, objects, this.undoLine,
    ]);
    // Read-only (an embed that shows a construction): the list of values, nothing to edit.
    this.bar.element.hidden = lab.options.readonly;
    this.list.readonly = lab.options.readonly;
    this.tools.onChange(() => {
      this.render();
      // The new points of a tool in use are drawn: a new round of the picture.
      lab.refresh();
    });
    // A task's rules or a counterexample shown: the tools and the list follow. A task asks the
    // student to build: the tools and the list unfold when it begins — here, not in render (every
    // frame of a drag), so that the student can fold them again.
    this.offSession = this.session.onChange((change) => {
      if (change.rulesBegan) this.unfold();
      this.render();
    });
    // A task that began before the panel was made.
    if (this.session.rules) this.unfold();
  }

  private get construction(): Construction {
    return this.session.construction;
  }

  open(s: Snapshot): void {
    this.show(s);
  }

  show(s: Snapshot): void {
    this.last = s;
    this.render();
  }

  contribute(): PanelContribution | null {
    const drawn = this.tools.pendingDrawables();
    return drawn.length ? { drawables: drawn } : null;
  }

  dispose(): void {
    this.offSession();
    this.pointer.dispose();
    this.hint.remove();
  }

  close(): void {
    this.hint.hidden = true;
  }

  /** A tool was started with a pointer: the figure, where it is used, is brought into view when it is out of it (a phone's panel is below it). */
  private revealFigure(): void {
    const canvas = this.lab.stage.view?.canvas;
    if (!canvas) return;
    const r = canvas.getBoundingClientRect();
    if (r.top < 0 || r.bottom > window.innerHeight) canvas.scrollIntoView({ block: 'nearest' });
  }

  /** Opens the Tools and Objects folds (an embed's). */
  private unfold(): void {
    for (const f of this.folds) f.open = true;
  }

  private render(): void {
    const s = this.last;
    const run = s?.result as ConstructionRun | undefined;
    const e = run?.evaluation ?? this.session.evaluation;
    const rules = this.session.rules;
    const previewing = this.session.previewing;
    this.bar.build(e.construction.dimension, rules?.tools ?? null);
    this.bar.refresh();
    // A counterexample shown is no construction to edit: no tools, values only.
    this.bar.element.hidden = this.lab.options.readonly || previewing;
    this.list.readonly = this.lab.options.readonly || previewing;
    this.list.given = rules?.given ?? new Set();
    this.list.answer = rules ? answerOf(e.construction, rules.answer) : null;
    this.list.show(e, this.tools.active);
    const active = !!this.tools.active && this.session.shown;
    this.lab.stage.view?.canvas.classList.toggle('vgl-construct-tool', active);
    this.hint.hidden = !active;
    if (active && this.hintText.textContent !== this.tools.prompt) this.hintText.textContent = this.tools.prompt;
    const u = this.session.undoLabel;
    const r = this.session.redoLabel;
    const line = [u ? `Undo: ${u}` : '', r ? `Redo: ${r}` : ''].filter(Boolean).join(' · ');
    if (this.undoLine.textContent !== line) this.undoLine.textContent = line;
  }

  /** A structural edit from the list: applied (one history entry), or its problem in words. */
  private edit(r: EditResult, label: string, then?: () => void): string | null {
    if (r.kind !== 'ok') return r.errors[0]?.message ?? 'refused';
    this.session.apply(r.construction, label);
    then?.();
    return null;
  }
}

/** The companion panel's factory (src/surfaces/features.ts names it `construct`). */
export const createPanel: PanelFactory = (lab: LabCore) => new ConstructPanel(lab);
