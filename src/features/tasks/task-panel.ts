/**
 * The task bar above the figure: the prompt, Check, hints one at a time, Show
 * solution, Try again, the checks left, and the feedback of the last check in words — and for
 * a construction task, the object marked as the answer and the counterexample of a failed check
 * (Show where it differs, Back to my construction). A view
 * only: src/features/tasks/task-control.ts owns the task session and calls {@link TaskPanel.show} with
 * what to show; the buttons call back. Everything is real buttons; the feedback and the hints
 * are polite live regions; after a button that disappears or becomes disabled, focus moves to
 * what it produced (the feedback, the new hint, Try again) instead of being lost.
 * Text only: nothing here is ever inserted as HTML.
 */
import { el, uid } from '../../shell/dom/dom';

/** The feedback of the last check (or why a check was refused). */
export interface TaskFeedback {
  /** ok: solved; bad: a goal fails; info: a refusal, the solution shown. */
  readonly tone: 'ok' | 'bad' | 'info';
  /** "Not yet: 1 of 2 goals holds." */
  readonly title: string;
  /** One line per goal that matters ("Δ = 1.3: the ray still cuts the sphere twice"), and what of the state was ignored. */
  readonly lines: readonly string[];
}

/** A kind's own part of the bar: a construction task's answer to mark and the counterexample of its last check. */
export interface TaskExtras {
  /** The answer: the objects that can be marked, the one marked ('' for none), and what the answer must be. */
  readonly answer?: {
    readonly options: readonly { readonly value: string; readonly text: string }[];
    readonly value: string;
    readonly disabled: boolean;
  };
  /** The last check's counterexample: offered (`showing` null), or shown in the figure (where, and the two values). */
  readonly difference?: { readonly showing: { readonly where: string; readonly values: string } | null } | null;
}

/** What the bar shows. */
export interface TaskView {
  readonly prompt: string;
  /** "2 of 3 checks left"; empty for unlimited checks. */
  readonly attempts: string;
  /** Inputs the student cannot change (named in the bar). */
  readonly locked: readonly string[];
  readonly canCheck: boolean;
  /** The hints shown so far. */
  readonly hints: readonly string[];
  /** How many hints the task has. */
  readonly hintCount: number;
  readonly canShowSolution: boolean;
  readonly hasSolution: boolean;
  readonly canTryAgain: boolean;
  readonly feedback: TaskFeedback | null;
  /** The figure changed since the check the feedback is about. */
  readonly stale: boolean;
  /** The kind's own controls (null: none). */
  readonly extras?: TaskExtras | null;
}

/** What the bar's buttons do (the task control's actions). */
export interface TaskPanelCallbacks {
  check(): void;
  hint(): void;
  solution(): void;
  tryAgain(): void;
  /** The object marked as the answer ('' for none). */
  answer(id: string): void;
  /** Show where it differs (the counterexample in the figure). */
  difference(): void;
  /** Back to the student's own figure. */
  back(): void;
}

type Action = 'check' | 'hint' | 'solution' | 'tryAgain' | 'difference' | 'back';

/** "P0", "P0 and r", "P0, C and r". */
export function listText(names: readonly string[]): string {
  if (names.length <= 1) return names.join('');
  return `${names.slice(0, -1).join(', ')} and ${names[names.length - 1]}`;
}

/** Sets an element's text only when it differs (show() runs on every change of the figure). */
function setText(e: HTMLElement, text: string): void {
  if (e.textContent !== text) e.textContent = text;
}

/** The task bar: a `<section aria-label="Task">` the lab places above the figure. */
export class TaskPanel {
  readonly element: HTMLElement;
  private readonly prompt: HTMLElement;
  private readonly meta: HTMLElement;
  private readonly buttons: Record<Action, HTMLButtonElement>;
  private readonly feedback: HTMLElement;
  private readonly hints: HTMLOListElement;
  private readonly errorEl: HTMLElement;
  private readonly body: HTMLElement;
  private readonly answerRow: HTMLElement;
  private readonly answerSelect: HTMLSelectElement;
  /** The answer's options as they were last rendered (JSON). */
  private answerOptions = '';
  private readonly differenceBox: HTMLElement;
  private readonly differenceText: HTMLElement;
  private lastFeedback: TaskFeedback | null = null;
  private shownHints = 0;

  constructor(private readonly cb: TaskPanelCallbacks) {
    const promptId = uid('vgl-task-prompt');
    this.prompt = el('p', { class: 'vgl-task-prompt', id: promptId });
    const button = (action: Action, text: string, primary = false) => {
      const b = el('button', { type: 'button', class: primary ? 'vgl-button vgl-primary' : 'vgl-button', 'data-task': action, text });
      b.addEventListener('click', () => this.run(action));
      return b;
    };
    this.buttons = {
      check: button('check', 'Check', true),
      hint: button('hint', 'Hint'),
      solution: button('solution', 'Show solution'),
      tryAgain: button('tryAgain', 'Try again'),
      difference: button('difference', 'Show where it differs'),
      back: button('back', 'Back to my construction', true),
    };
    this.buttons.check.setAttribute('aria-describedby', promptId);
    this.meta = el('p', { class: 'vgl-task-meta' });
    const answerId = uid('vgl-task-answer');
    this.answerSelect = el('select', { id: answerId, class: 'vgl-task-answer', 'data-task': 'answer' });
    this.answerSelect.addEventListener('change', () => this.cb.answer(this.answerSelect.value));
    this.answerRow = el('span', { class: 'vgl-task-answer-row', hidden: true }, [el('label', { for: answerId, text: 'Your answer' }), this.answerSelect]);
    const b = this.buttons;
    const actions = el('div', { class: 'vgl-task-actions' }, [this.answerRow, b.check, b.hint, b.solution, b.tryAgain, b.difference, b.back]);
    // What the figure shows while a counterexample is in it (said by the lab's live region when it is shown).
    this.differenceText = el('div', { class: 'vgl-task-difference-text' });
    this.differenceBox = el('div', { class: 'vgl-task-difference', role: 'group', 'aria-label': 'Where it differs', hidden: true }, [this.differenceText]);
    // Live regions stay in the page (empty when there is nothing to say): a region that appears
    // together with its text is not always read out.
    this.feedback = el('div', { class: 'vgl-task-feedback', role: 'status', 'aria-live': 'polite', tabindex: '-1' });
    this.hints = el('ol', { class: 'vgl-task-hints', 'aria-label': 'Hints', 'aria-live': 'polite' });
    this.body = el('div', { class: 'vgl-task-body' }, [
      el('div', { class: 'vgl-task-head' }, [el('p', { class: 'vgl-task-kicker', text: 'Task' }), el('div', { class: 'vgl-task-text' }, [this.prompt, this.meta])]),
      actions, this.feedback, this.differenceBox, this.hints,
    ]);
    this.errorEl = el('p', { class: 'vgl-task-error', role: 'alert', hidden: true });
    this.element = el('section', { class: 'vgl-task', role: 'group', 'aria-label': 'Task', hidden: true }, [this.body, this.errorEl]);
  }

  /** Shows a task (the bar appears, or updates in place: focus stays where it is). */
  show(view: TaskView): void {
    this.element.hidden = false;
    this.element.classList.remove('vgl-task-failed');
    this.body.hidden = false;
    this.errorEl.hidden = true;
    setText(this.prompt, view.prompt);
    const meta = [view.attempts];
    if (view.locked.length) meta.push(`${listText(view.locked)} ${view.locked.length === 1 ? 'is' : 'are'} fixed`);
    setText(this.meta, meta.filter(Boolean).join(' · '));

    const { check, hint, solution, tryAgain } = this.buttons;
    check.disabled = !view.canCheck;
    hint.hidden = view.hintCount === 0;
    hint.disabled = view.hints.length >= view.hintCount;
    setText(hint, view.hints.length >= view.hintCount && view.hintCount > 0
      ? (view.hintCount === 1 ? 'Hint shown' : 'All hints shown')
      : view.hintCount > 1 ? `Hint ${view.hints.length + 1} of ${view.hintCount}` : 'Hint');
    solution.hidden = !view.hasSolution;
    solution.disabled = !view.canShowSolution;
    tryAgain.hidden = !view.canTryAgain;

    this.renderHints(view.hints);
    this.renderFeedback(view.feedback);
    this.feedback.classList.toggle('vgl-task-stale', view.stale);
    this.renderExtras(view.extras ?? null);
  }

  private renderExtras(x: TaskExtras | null): void {
    const a = x?.answer;
    this.answerRow.hidden = !a;
    if (a) {
      const key = JSON.stringify(a.options);
      if (key !== this.answerOptions) {
        this.answerOptions = key;
        this.answerSelect.replaceChildren(...a.options.map((o) => el('option', { value: o.value, text: o.text })));
      }
      if (this.answerSelect.value !== a.value) this.answerSelect.value = a.value;
      this.answerSelect.disabled = a.disabled;
    }
    const d = x?.difference;
    this.differenceBox.hidden = !d?.showing;
    // The box says what the verdict says, position by position: the verdict steps aside (on a phone the figure would be pushed below the screen).
    this.element.classList.toggle('vgl-task-showing-difference', !!d?.showing);
    this.buttons.difference.hidden = !d || !!d.showing;
    this.buttons.back.hidden = !d?.showing;
    const text = d?.showing ? [d.showing.where, d.showing.values] : [];
    if ([...this.differenceText.children].map((e) => e.textContent).join('\n') !== text.join('\n')) {
      this.differenceText.replaceChildren(...text.map((t) => el('p', { text: t })));
    }
  }

  /** The task could not be opened: say why, in the bar (a polite alert), with nothing to press. */
  showError(message: string): void {
    this.element.hidden = false;
    this.element.classList.add('vgl-task-failed');
    this.body.hidden = true;
    this.errorEl.hidden = false;
    this.errorEl.textContent = message;
    this.lastFeedback = null;
    this.shownHints = 0;
  }

  /** No task: the bar goes away. */
  hide(): void {
    this.element.hidden = true;
    this.lastFeedback = null;
    this.shownHints = 0;
    this.hints.replaceChildren();
    this.feedback.replaceChildren();
  }

  private renderHints(hints: readonly string[]): void {
    if (hints.length < this.shownHints) {
      this.hints.replaceChildren();
      this.shownHints = 0;
    }
    for (let i = this.shownHints; i < hints.length; i++) {
      this.hints.append(el('li', { class: 'vgl-task-hint', tabindex: '-1', text: hints[i] }));
    }
    this.shownHints = hints.length;
  }

  private renderFeedback(f: TaskFeedback | null): void {
    if (f === this.lastFeedback) return;
    this.lastFeedback = f;
    this.feedback.dataset.tone = f?.tone ?? '';
    if (!f) {
      this.feedback.replaceChildren();
      return;
    }
    // New nodes each time, so that a screen reader announces a repeated verdict too.
    const title = el('p', { class: 'vgl-task-verdict', text: f.title });
    const lines = f.lines.length ? el('ul', { class: 'vgl-task-goals' }, f.lines.map((t) => el('li', { text: t }))) : null;
    const stale = el('p', { class: 'vgl-task-stale-note', text: 'You have changed the figure since this check.' });
    this.feedback.replaceChildren(title, ...(lines ? [lines] : []), stale);
  }

  /** A button was pressed: run it, then keep the keyboard focus somewhere useful. */
  private run(action: Action): void {
    const pressed = this.buttons[action];
    this.cb[action]();
    if (this.element.hidden || (!pressed.disabled && !pressed.hidden)) return;
    let next: HTMLElement | null = null;
    if (action === 'hint') next = this.hints.lastElementChild as HTMLElement | null;
    else if (action === 'tryAgain') next = this.buttons.check.disabled ? null : this.buttons.check;
    else if (action === 'solution' && !this.buttons.tryAgain.hidden) next = this.buttons.tryAgain;
    else if (action === 'difference') next = this.buttons.back.hidden ? null : this.buttons.back;
    else if (action === 'back') next = this.buttons.difference.hidden ? null : this.buttons.difference;
    if (!next && this.lastFeedback) next = this.feedback;
    next?.focus();
  }
}
