/**
 * The lab page's "Tasks" section, a companion panel (panel-section.ts) loaded the
 * first time a demo is shown: pick one of the demo's built-in tasks, or paste a task spec (JSON)
 * to try it — its prompt, Check button and feedback then appear above the figure, the link in
 * the address bar carries `task=`, and "Copy embed code" puts the task into the embed. In
 * Construct mode it offers the construction tasks (a task opens its own given objects).
 */
import type { DemoDefinition } from '../../demos/types';
import { el, uid } from '../../shell/dom/dom';
import type { LabCore, PanelFactory } from '../../shell/lab/lab-types';
import type { Snapshot } from '../../shell/lab/snapshot';
import type { PanelSection } from '../../shell/panel/panel-section';
import { CONSTRUCT_TASKS } from '../../tasks/construct/builtins';
import { CONSTRUCT_TASK_DEMO } from '../../tasks/construct/task';

const DEMO_INTRO = 'Try one of this demo’s tasks: its prompt and a Check button appear above the figure.';
const CONSTRUCT_INTRO = 'Try a construction task: it opens its given objects, and its prompt and a Check button appear above the figure.';
const DEMO_HELP = ['Goals compare the readouts of the Values: ', '. Share & export → Copy embed code then gives the iframe with this task.'];

/** The longest prompt shown in the list (the whole prompt appears above the figure). */
const OPTION_TEXT = 90;

function clipText(text: string, max: number): string {
  return text.length > max ? `${text.slice(0, max - 1).trimEnd()}…` : text;
}

class TaskPicker implements PanelSection {
  readonly element: HTMLElement;
  private readonly select: HTMLSelectElement;
  private readonly start: HTMLButtonElement;
  private readonly current: HTMLElement;
  private readonly currentText: HTMLElement;
  private readonly custom: HTMLTextAreaElement;
  private readonly customError: HTMLElement;
  private readonly readoutList: HTMLElement;
  private readonly intro: HTMLElement;
  private readonly help: HTMLElement;
  private readoutKey = '';
  private shownParam: string | null = null;

  constructor(private readonly lab: LabCore) {
    const selectId = uid('vgl-task-select');
    this.select = el('select', { id: selectId, class: 'vgl-task-select' });
    this.start = el('button', { type: 'button', class: 'vgl-button vgl-primary', 'data-action': 'start-task', text: 'Start' });
    this.start.addEventListener('click', () => this.choose(this.select.value || null));
    this.select.addEventListener('change', () => (this.start.disabled = !this.select.value));

    this.currentText = el('span');
    const stop = el('button', { type: 'button', class: 'vgl-button', 'data-action': 'stop-task', text: 'Stop the task' });
    stop.addEventListener('click', () => this.choose(null));
    this.current = el('p', { class: 'vgl-task-picker-current', hidden: true }, [this.currentText, stop]);

    const customId = uid('vgl-task-json');
    const errorId = uid('vgl-task-json-error');
    this.custom = el('textarea', {
      id: customId, class: 'vgl-task-json', rows: 6, spellcheck: 'false', 'aria-describedby': errorId,
      placeholder: '{ "id": "mine", "prompt": "…", "goals": [{ "readout": "…", "equals": 0, "tol": 0.1 }] }',
    });
    this.customError = el('p', { class: 'vgl-field-error', id: errorId, role: 'alert', hidden: true });
    const startCustom = el('button', { type: 'button', class: 'vgl-button', 'data-action': 'start-custom-task', text: 'Start this task' });
    startCustom.addEventListener('click', () => this.openCustom());
    this.readoutList = el('span', { class: 'vgl-task-readouts' });
    this.help = el('p', { class: 'vgl-muted vgl-task-hint-text' }, [DEMO_HELP[0], this.readoutList, DEMO_HELP[1]]);
    const custom = el('details', { class: 'vgl-task-custom' }, [
      el('summary', { text: 'Write your own task (JSON)' }),
      el('label', { for: customId, class: 'vgl-task-custom-label', text: 'Task spec' }),
      this.custom,
      this.customError,
      el('div', { class: 'vgl-buttons' }, [startCustom]),
      this.help,
    ]);
    this.intro = el('label', { for: selectId, class: 'vgl-task-picker-intro', text: DEMO_INTRO });

    this.element = el('section', { class: 'vgl-section vgl-task-picker', role: 'group', 'aria-label': 'Tasks' }, [
      el('h2', { text: 'Tasks' }),
      this.intro,
      el('div', { class: 'vgl-task-picker-row' }, [this.select, this.start]),
      this.current,
      custom,
    ]);
  }

  open(s: Snapshot): void {
    const demo = s.demo;
    const constructing = demo.id === CONSTRUCT_TASK_DEMO;
    // The built-in tasks as declared (their id and prompt): validating them needs the demo's complete result, maybe not loaded yet (types.ts `load`).
    const tasks = constructing ? CONSTRUCT_TASKS : demo.tasks ?? [];
    this.intro.textContent = constructing ? CONSTRUCT_INTRO : DEMO_INTRO;
    if (constructing) this.help.textContent = 'A construction task is JSON with "kind": "construct": its start, the reference, the tools (see the README’s “Ask your students”).';
    else this.help.replaceChildren(DEMO_HELP[0], this.readoutList, DEMO_HELP[1]);
    this.select.replaceChildren(
      el('option', { value: '', text: tasks.length ? 'Choose a task…' : 'This demo has no tasks' }),
      ...tasks.map((t) => el('option', { value: t.id, text: `${t.id}: ${clipText(t.prompt, OPTION_TEXT)}` })),
    );
    this.select.disabled = tasks.length === 0;
    this.start.disabled = true;
    this.customError.hidden = true;
    this.readoutKey = '';
    this.shownParam = null;
    this.showCurrent();
  }

  show(u: Snapshot): void {
    const names = Object.keys(u.readouts);
    const key = names.join('\u0000');
    if (key !== this.readoutKey) {
      this.readoutKey = key;
      this.readoutList.textContent = names.join(', ') || 'none';
    }
    this.showCurrent();
  }

  /** Shows which task is on (a task opened by a link, or from here). */
  private showCurrent(): void {
    const task = this.lab.tasks.current();
    const param = task?.param ?? null;
    if (param === this.shownParam) return;
    this.shownParam = param;
    this.current.hidden = !task;
    this.currentText.textContent = task ? `Working on “${task.id}”. ` : '';
    if (task && [...this.select.options].some((o) => o.value === task.id && task.param === task.id)) this.select.value = task.id;
    else this.select.value = '';
    this.start.disabled = !this.select.value;
  }

  private choose(task: string | null): void {
    this.lab.tasks.pick(task);
    this.showCurrent();
  }

  private openCustom(): void {
    const text = this.custom.value.trim();
    const problems = text.startsWith('{')
      ? this.lab.tasks.pick(text)
      : ['paste a task spec: a JSON object starting with “{”'];
    this.customError.hidden = problems.length === 0;
    this.customError.textContent = problems.join(' · ');
    this.showCurrent();
  }
}

/** The companion's factory (companions.ts names this module). */
export const createPanel: PanelFactory = (lab) => new TaskPicker(lab);
